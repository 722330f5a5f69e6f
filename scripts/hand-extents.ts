// What the signing hands need of the default (Front) view, over the real ASL dictionary
// (../shared/data/sgn4.spml, read in place): every sign is synthesized for each bundled avatar and
// the wrists and fingertips of the hands that sign (src/player/framing.ts signingHandPoints: forward
// kinematics from the clip's BAPs, as the avatar binding poses it) are projected, frame by frame of
// the sign, through the camera the app puts in a 640 px tall 4:3 view (src/player/stage.ts
// presetView and frontFollow, the app's own framing). Per avatar it prints how high and low the
// hands reach, the mouth's width in px, and the share of signs whose hands leave the picture:
//   - "before": the Front view as it was (12 cm over the head to 4 cm under the navel, fixed);
//   - "fixed": today's Front picture size (15.3 mouth widths tall) held still, at several heights;
//   - "follow": today's Front view, following the signs (what the app does).
//   npx tsx scripts/hand-extents.ts            (every sign; about 3 min of one core)
//   npx tsx scripts/hand-extents.ts 10         (every 10th sign, for a quick look)
// Units: metres (humanoid frame: +x the signer's left, +y up, +z forward), px of the 640 px view.
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { PerspectiveCamera, Vector3 } from 'three';
import { parseSpml } from '../src/notation/index.ts';
import type { Sign } from '../src/notation/types.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { loadAvatar } from '../src/avatar/load.ts';
import type { AvatarProfile } from '../src/avatar/profile.ts';
import { signingHandPoints, type PresetView } from '../src/player/framing.ts';
import { frame, frontFollow, presetView, restLandmarks, type RestLandmarks } from '../src/player/stage.ts';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const spml = path.resolve(root, '../shared/data/sgn4.spml');
const EVERY = Math.max(1, Number(process.argv[2] ?? 1) || 1);
const VIEW_H = 640;
const VIEW_W = (VIEW_H * 4) / 3;
const ASPECT = VIEW_W / VIEW_H;
/** Points per hand per frame: the wrist and five fingertips. */
const PER_FRAME = 6;

/** One sign's signing-hand points (x, y, z triples, hand by hand, frame by frame) and the frame
 * each triple belongs to, with the Front view's shift on every frame. */
interface SignHands {
  points: Float32Array;
  frames: Int32Array;
  shift: Float32Array;
}

interface Measured {
  name: string;
  rest: RestLandmarks;
  corners: [Vector3, Vector3];
  signs: SignHands[];
}

async function measure(name: 'ada' | 'ben', signs: readonly Sign[]): Promise<Measured> {
  const profile = JSON.parse(readFileSync(path.join(root, `public/avatars/${name}.json`), 'utf8')) as AvatarProfile;
  const avatar = await loadAvatar(new Uint8Array(readFileSync(path.join(root, `public/avatars/${name}.glb`))), profile, { file: (uri) => readFileSync(path.join(root, 'public/avatars', uri)) });
  avatar.reset();
  const rest = restLandmarks(avatar);
  const corners: [Vector3, Vector3] = [new Vector3(...avatar.jointPosition('l_mouth_corner')), new Vector3(...avatar.jointPosition('r_mouth_corner'))];
  const view = presetView('front', rest, ASPECT);
  const out: SignHands[] = [];
  for (let i = 0; i < signs.length; i += EVERY) {
    const clip = synthesize([signs[i]!], { skeleton: avatar.skeleton });
    const shift = frontFollow(clip, avatar.skeleton, rest, view).all();
    const points: number[] = [];
    const frames: number[] = [];
    for (const span of clip.spans) {
      const p = signingHandPoints(clip, avatar.skeleton, span.start, span.end);
      const n = span.end - span.start;
      for (let k = 0; k < p.length / 3; k++) frames.push(span.start + (Math.floor(k / PER_FRAME) % n));
      points.push(...p);
    }
    out.push({ points: Float32Array.from(points), frames: Int32Array.from(frames), shift });
  }
  return { name, rest, corners, signs: out };
}

function cameraOf(view: PresetView, up = 0): PerspectiveCamera {
  const camera = new PerspectiveCamera(view.fov, ASPECT, 0.01, 30);
  camera.position.set(view.position[0], view.position[1] + up, view.position[2]);
  camera.lookAt(new Vector3(view.target[0], view.target[1] + up, view.target[2]));
  camera.updateMatrixWorld();
  return camera;
}

const v = new Vector3();
/** Where a point is drawn: px of the 640 px tall view from its top left corner. */
function px(camera: PerspectiveCamera, x: number, y: number, z: number): [number, number] {
  v.set(x, y, z).project(camera);
  return [((v.x + 1) / 2) * VIEW_W, ((1 - v.y) / 2) * VIEW_H];
}

interface Verdict {
  mouth: number;
  /** Signs with a wrist or a fingertip outside the picture on some frame, and with a wrist outside. */
  out: number;
  wristOut: number;
  byEdge: Record<'top' | 'bottom' | 'side', number>;
  /** Signs whose camera moves at all, and the largest move (m). */
  moving: number;
  mostMove: number;
  examples: number[];
}

/** Judges a camera (`follow`: with the sign's shift per frame, else held at `view`). */
function judge(m: Measured, view: PresetView, follow: boolean): Verdict {
  const still = cameraOf(view);
  const [a, b] = m.corners.map((c) => px(still, c.x, c.y, c.z));
  const verdict: Verdict = { mouth: Math.hypot(a![0] - b![0], a![1] - b![1]), out: 0, wristOut: 0, byEdge: { top: 0, bottom: 0, side: 0 }, moving: 0, mostMove: 0, examples: [] };
  const cameras = new Map<number, PerspectiveCamera>();
  const at = (up: number) => {
    const key = Math.round(up * 1e4);
    let c = cameras.get(key);
    if (!c) cameras.set(key, (c = cameraOf(view, key / 1e4)));
    return c;
  };
  m.signs.forEach((s, i) => {
    const most = follow ? Math.max(...s.shift.map(Math.abs)) : 0;
    if (most > 0.02) verdict.moving++;
    verdict.mostMove = Math.max(verdict.mostMove, most);
    let out = false;
    let wrist = false;
    const edges = new Set<keyof Verdict['byEdge']>();
    for (let k = 0; k < s.frames.length; k++) {
      const camera = follow ? at(s.shift[s.frames[k]!]!) : still;
      const [x, y] = px(camera, s.points[3 * k]!, s.points[3 * k + 1]!, s.points[3 * k + 2]!);
      const edge = y < 0 ? 'top' : y > VIEW_H ? 'bottom' : x < 0 || x > VIEW_W ? 'side' : null;
      if (!edge) continue;
      out = true;
      edges.add(edge);
      if (k % PER_FRAME === 0) wrist = true;
    }
    if (out && verdict.examples.length < 10) verdict.examples.push(i * EVERY);
    if (out) verdict.out++;
    if (wrist) verdict.wristOut++;
    for (const e of edges) verdict.byEdge[e]++;
  });
  return verdict;
}

/** Per sign the highest and lowest point of its hands relative to the top of the head, and the
 * farthest sideways from the midline; quantiles over the signs (m). */
function reach(m: Measured) {
  const high: number[] = [];
  const low: number[] = [];
  const side: number[] = [];
  for (const s of m.signs) {
    if (s.frames.length === 0) continue;
    let [hi, lo, sd] = [-Infinity, Infinity, 0];
    for (let k = 0; k < s.frames.length; k++) {
      hi = Math.max(hi, s.points[3 * k + 1]!);
      lo = Math.min(lo, s.points[3 * k + 1]!);
      sd = Math.max(sd, Math.abs(s.points[3 * k]!));
    }
    high.push(hi - m.rest.top);
    low.push(m.rest.top - lo);
    side.push(sd);
  }
  const q = (xs: number[], f: number) => [...xs].sort((x, y) => x - y)[Math.min(xs.length - 1, Math.floor(f * xs.length))]!;
  return { high: (f: number) => q(high, f), low: (f: number) => q(low, f), side: (f: number) => q(side, f), signing: high.length };
}

const pct = (n: number, of: number) => `${((100 * n) / of).toFixed(1)} %`;
const cm = (x: number) => `${(100 * x).toFixed(1)} cm`;

function line(m: Measured, label: string, r: Verdict) {
  const n = m.signs.length;
  const move = r.moving ? `; camera moves in ${pct(r.moving, n)} of signs, at most ${cm(r.mostMove)}` : '';
  console.log(`  ${label}: mouth ${r.mouth.toFixed(1)} px; hands leave the picture in ${r.out} signs (${pct(r.out, n)}: top ${r.byEdge.top}, bottom ${r.byEdge.bottom}, side ${r.byEdge.side}), a wrist in ${r.wristOut} (${pct(r.wristOut, n)})${move}`);
  if (r.examples.length) console.log(`    e.g. dictionary signs no. ${r.examples.join(', ')} (0-based, in file order)`);
}

async function main() {
  if (!existsSync(spml)) return console.log(`hand-extents: ${spml} not found; nothing to measure`);
  const signs = parseSpml(readFileSync(spml, 'utf8')).entries.flatMap((e) => (e.sign ? [e.sign] : []));
  for (const name of ['ada', 'ben'] as const) {
    const t0 = performance.now();
    const m = await measure(name, signs);
    const r = reach(m);
    const { rest } = m;
    console.log(`${name}: ${m.signs.length} signs (${r.signing} with a hand signing), ${Math.round((performance.now() - t0) / 1000)} s; top of the head ${rest.top.toFixed(3)} m, chin ${rest.chin.toFixed(3)}, navel ${rest.waist.toFixed(3)}; mouth ${cm(rest.mouth!.width)} wide`);
    console.log(`  the hands' highest point over the top of the head: 99 % of signs ≤ ${cm(r.high(0.99))}, 95 % ≤ ${cm(r.high(0.95))}, median ${cm(r.high(0.5))}, max ${cm(r.high(1))}`);
    console.log(`  the hands' lowest point under the top of the head: 99 % of signs ≤ ${cm(r.low(0.99))}, 95 % ≤ ${cm(r.low(0.95))}, median ${cm(r.low(0.5))}, max ${cm(r.low(1))}`);
    console.log(`  farthest sideways from the midline: 99 % ≤ ${cm(r.side(0.99))}, max ${cm(r.side(1))}`);
    const halfWidth = rest.elbows + 0.15;
    line(m, 'before (fixed, 12 cm over the head to 4 cm under the navel)', judge(m, frame(ASPECT, halfWidth, rest.waist - 0.04, rest.top + 0.12, 0.1), false));
    const front = presetView('front', rest, ASPECT);
    const height = (front.position[2] - front.target[2]) * 2 * Math.tan((front.fov * Math.PI) / 360);
    for (const over of [0.12, 0.05, 0.01]) line(m, `fixed, today's size (${cm(height)}), top edge ${cm(over)} over the head`, judge(m, frame(ASPECT, halfWidth, rest.top + over - height, rest.top + over, front.target[2]), false));
    line(m, 'follow (the app: today\'s size, following the signs)', judge(m, front, true));
  }
}

await main();
