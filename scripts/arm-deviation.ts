/**
 * How far this tree's arms are from a baseline checkout's, over the whole SignPuddle ASL dictionary
 * (../shared/data), each sign synthesized alone by both: per frame, each palm's and elbow's place
 * (forward kinematics of the BAP rows, metres) and the hand's turn (radians). Prints the largest,
 * the 99.9th percentile and how many frames are off by more than 1 and 2 mm, with the worst signs.
 * A check of a change that moves the arms (arm-frame.ts interpolating between solves), not a test.
 *
 *   npx tsx scripts/arm-deviation.ts /path/to/baseline-checkout [sign limit]
 */
import { baselineAndDictionary } from './baseline-checkout.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { makeRig } from '../src/keyframes/rig.ts';
import { landmarks } from '../src/interpret/space.ts';
import { DEFAULT_SKELETON } from '../src/kinematics/default-skeleton.ts';
import { forwardKinematics, sitePosition, type Pose } from '../src/kinematics/skeleton.ts';
import { jointRotation } from '../src/kinematics/bap-rotation.ts';
import { IDENTITY, angleBetween, type Quat } from '../src/kinematics/quat.ts';
import { BAP_COUNT, type FbaClip } from '../src/mpeg4/clip.ts';

const { base, baseRoot, entries } = await baselineAndDictionary('arm-deviation.ts');
const skeleton = DEFAULT_SKELETON;
const rig = makeRig(skeleton, landmarks(skeleton));

function poses(clip: FbaClip): Pose[] {
  const out: Pose[] = [];
  const local: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
  for (let f = 0; f < clip.frameCount; f++) {
    for (const d of rig.driven) local[d.index] = jointRotation(clip.bap, f * BAP_COUNT, d.baps);
    out.push(forwardKinematics(skeleton, local));
  }
  return out;
}

const palm: number[] = [];
const elbow: number[] = [];
const turn: number[] = [];
const worst: { id: string; palm: number; elbow: number; turn: number }[] = [];
let changedSigns = 0;
let frames = 0;
for (const { id, sign } of entries) {
  const now = synthesize([sign]);
  const was = base.synthesize([sign]);
  if (now.frameCount !== was.frameCount) throw new Error(`sign ${id}: frames ${was.frameCount} → ${now.frameCount}`);
  const a = poses(was);
  const b = poses(now);
  let m = { id, palm: 0, elbow: 0, turn: 0 };
  for (let f = 0; f < a.length; f++) {
    frames++;
    for (const side of ['r', 'l'] as const) {
      const chain = rig.chains[side];
      const pa = sitePosition(skeleton, a[f]!, rig.palms[side].site);
      const pb = sitePosition(skeleton, b[f]!, rig.palms[side].site);
      const dp = Math.hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]);
      const ea = a[f]!.position[chain.elbow]!;
      const eb = b[f]!.position[chain.elbow]!;
      const de = Math.hypot(ea[0] - eb[0], ea[1] - eb[1], ea[2] - eb[2]);
      const dt = angleBetween(a[f]!.rotation[chain.wrist]!, b[f]!.rotation[chain.wrist]!);
      palm.push(dp);
      elbow.push(de);
      turn.push(dt);
      m = { id, palm: Math.max(m.palm, dp), elbow: Math.max(m.elbow, de), turn: Math.max(m.turn, dt) };
    }
  }
  if (m.palm > 1e-6 || m.elbow > 1e-6 || m.turn > 1e-6) changedSigns++;
  worst.push(m);
}

const summary = (name: string, values: number[], unit: (v: number) => string, over: number[]) => {
  const s = Float64Array.from(values).sort();
  const q = (p: number) => unit(s[Math.min(s.length - 1, Math.floor(p * s.length))]!);
  const counts = over.map((o) => `> ${unit(o)}: ${values.filter((v) => v > o).length}`).join(', ');
  console.log(`  ${name}: largest ${unit(s[s.length - 1]!)}, 99.9 % ${q(0.999)}, 99 % ${q(0.99)}; hand-frames ${counts}`);
};
const mm = (v: number) => `${(v * 1000).toFixed(2)} mm`;
const deg = (v: number) => `${((v * 180) / Math.PI).toFixed(2)}°`;
console.log(`${entries.length} signs, ${frames} frames; ${changedSigns} signs' arms differ from ${baseRoot}`);
summary('palm', palm, mm, [0.001, 0.002, 0.005]);
summary('elbow', elbow, mm, [0.002, 0.005, 0.01]);
summary('hand turn', turn, deg, [Math.PI / 360, Math.PI / 180, Math.PI / 90]);
for (const key of ['palm', 'elbow'] as const) {
  const top = [...worst].sort((x, y) => y[key] - x[key]).slice(0, 5);
  console.log(`  worst ${key}: ${top.map((w) => `${w.id} ${mm(w[key])}`).join(', ')}`);
}
