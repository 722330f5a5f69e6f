// Where hands written just outside the head circle, above or below the face's written heights, with
// no contact, end up on the avatar (the SignPuddle ASL dictionary ../shared/data/sgn4.spml, read in
// place; docs/signwriting-conventions.md "a hand pushed out below the chin's level"): for every
// one-handed sign whose hand glyph is of the wall plane with the fingers up the page (rotations 0,
// 1, 7 and their mirrors) and whose centre is under the circle (|u| < 1, 0.9 < v < 1.6), over it
// (−1.6 < v < −0.6), or beside and below / above it (|u| < 2.8), the sign is synthesized for the
// bundled avatar ada and its first frame posed by forward kinematics from the BAP rows. Per group it
// prints where the highest fingertip and the palm centre are against the face's landmarks on that
// frame (heights above the chin, and which of forehead, eyes, nose, mouth, chin, below the chin the
// fingertip is nearest in height), a few named signs, and the hands under the circle whose
// fingertip is at neither the mouth nor the chin.
//   npx tsx scripts/hand-near-edge.ts              (every such sign; about a minute)
//   npx tsx scripts/hand-near-edge.ts 1071 3336    (also print these entries)
// Units: metres, humanoid frame (+y up, +z forward); v in head radii below the circle's centre.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSpml, type Sign } from '../src/notation/index.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { makeRig } from '../src/keyframes/rig.ts';
import { glyphCentre, glyphSize, landmarks } from '../src/interpret/space.ts';
import { handPlane } from '../src/interpret/orientation.ts';
import { isHandshapeBase } from '../src/interpret/handshape.ts';
import { DEFAULT_SKELETON } from '../src/kinematics/default-skeleton.ts';
import { forwardKinematics, sitePosition, type Pose } from '../src/kinematics/skeleton.ts';
import { jointRotation } from '../src/kinematics/bap-rotation.ts';
import { IDENTITY, type Quat } from '../src/kinematics/quat.ts';
import { BAP_COUNT } from '../src/mpeg4/clip.ts';
import type { Vec3 } from '../src/kinematics/vec.ts';
import { CONTACTS } from '../tables/movements.ts';
import type { HAnimSiteName } from '../tables/hanim-joints.ts';

const spml = resolve(import.meta.dirname, '../../shared/data/sgn4.spml');
if (!existsSync(spml)) {
  console.log(`hand-near-edge: ${spml} not found; nothing to measure`);
  process.exit(0);
}
const shown = new Set(process.argv.slice(2));
const skeleton = DEFAULT_SKELETON;
const rig = makeRig(skeleton, landmarks(skeleton));
const site = (name: string) => {
  const s = skeleton.sites.find((x) => x.name === name);
  if (!s) throw new Error(`no site ${name}`);
  return s;
};
const FACE = ['forehead', 'r_eye', 'nose_tip', 'mouth', 'chin'] as const;
const TIPS = ['thumb', 'index', 'middle', 'ring', 'pinky'].map((f) => `distal_tip`.replace(/^/, `${f}_`));

/** The first frame of the sign posed: palm centre, highest fingertip and the face's landmarks. */
function posed(sign: Sign, side: 'r' | 'l') {
  const clip = synthesize([sign], { skeleton, holdFrames: 0 });
  const local: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
  const f = clip.spans[0]!.start;
  for (const d of rig.driven) local[d.index] = jointRotation(clip.bap, f * BAP_COUNT, d.baps);
  const pose: Pose = forwardKinematics(skeleton, local);
  const at = (name: string) => sitePosition(skeleton, pose, site(name as HAnimSiteName));
  const tips = TIPS.map((t) => at(`${side}_${t}`));
  const tip = tips.reduce((a, b) => (b[1] > a[1] ? b : a));
  return { palm: at(`${side}_palm`), tip, face: Object.fromEntries(FACE.map((n) => [n, at(n)])) as Record<(typeof FACE)[number], Vec3> };
}

const nearestInHeight = (y: number, face: Record<(typeof FACE)[number], Vec3>) => {
  if (y < face.chin[1]! - 0.015) return 'below chin';
  return FACE.reduce((a, b) => (Math.abs(face[b][1]! - y) < Math.abs(face[a][1]! - y) ? b : a));
};

const entries = parseSpml(readFileSync(spml, 'utf8')).entries;
const rows: { id: string; gloss: string; where: 'below' | 'above' | 'beside and below' | 'beside and above'; tipAboveChin: number; palmAboveChin: number; tipNear: string; tipFront: number }[] = [];
for (const e of entries) {
  const sign = e.sign;
  if (!sign) continue;
  const head = sign.symbols.find((s) => s.base === 0x2ff || s.base === 0x300);
  if (!head || sign.symbols.some((s) => CONTACTS.has(s.base))) continue;
  const hands = sign.symbols.filter((s) => isHandshapeBase(s.base));
  if (hands.length !== 1) continue;
  const hand = hands[0]!;
  const c = glyphCentre(head);
  const radius = glyphSize(head)[0] / 2;
  const g = glyphCentre(hand);
  const u = (g.x - c.x) / radius;
  const v = (g.y - c.y) / radius;
  // Pushed out just below the circle (the chin) or above it (the forehead), beside the middle of the face.
  const where = v > 0.9 && v < 1.6 && Math.abs(u) < 1 ? 'below' : v < -0.6 && v > -1.6 && Math.abs(u) < 1 ? 'above' : v > 0.9 && v < 1.6 && Math.abs(u) < 2.8 ? 'beside and below' : v < -0.6 && v > -1.6 && Math.abs(u) < 2.8 ? 'beside and above' : undefined;
  const up = [0, 1, 7, 8, 9, 15].includes(hand.rotation);
  if (!where || !up || handPlane(hand.fill).plane !== 'wall') continue;
  const side = hand.rotation >= 8 && g.x < c.x ? 'l' : 'r';
  const p = posed(sign, side);
  const chin = p.face.chin[1]!;
  rows.push({ id: e.id, gloss: e.glosses[0] ?? '', where, tipAboveChin: p.tip[1]! - chin, palmAboveChin: p.palm[1]! - chin, tipNear: nearestInHeight(p.tip[1]!, p.face), tipFront: p.tip[2]! - p.face.chin[2]! });
  if (shown.has(e.id)) {
    const fmt = (a: readonly number[]) => a.map((x) => x.toFixed(3)).join(', ');
    console.log(`entry ${e.id} ${e.glosses[0] ?? ''}: ${e.fsw}`);
    console.log(`  highest fingertip ${fmt(p.tip)}, palm ${fmt(p.palm)}; ${FACE.map((n) => `${n} ${fmt(p.face[n])}`).join('; ')}`);
  }
}

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)]! : NaN;
};
const cm = (x: number) => `${(x * 100).toFixed(1)} cm`;
for (const where of ['below', 'above', 'beside and below', 'beside and above'] as const) {
  const rs = rows.filter((r) => r.where === where);
  console.log(`hands written ${where} the head circle (just), wall plane, fingers up, no contact: ${rs.length} signs`);
  if (!rs.length) continue;
  console.log(`  highest fingertip above the chin: median ${cm(median(rs.map((r) => r.tipAboveChin)))}; palm centre: median ${cm(median(rs.map((r) => r.palmAboveChin)))}; fingertip in front of the chin: median ${cm(median(rs.map((r) => r.tipFront)))}`);
  const near = new Map<string, number>();
  for (const r of rs) near.set(r.tipNear, (near.get(r.tipNear) ?? 0) + 1);
  console.log(`  fingertip nearest in height to: ${['forehead', 'r_eye', 'nose_tip', 'mouth', 'chin', 'below chin'].map((n) => `${n} ${near.get(n) ?? 0}`).join(', ')}`);
}
const glossed = rows.filter((r) => /^(thank|good|eat|say|mother|please|wrong|hawaii|girl|taste|drink|speak|tell|sweet|bread|lucky|love)/i.test(r.gloss));
for (const r of glossed) console.log(`  ${r.where} entry ${r.id} ${r.gloss}: fingertip ${cm(r.tipAboveChin)} above the chin (nearest ${r.tipNear}), palm ${cm(r.palmAboveChin)}`);
const astray = rows.filter((r) => r.where === 'below' && !['mouth', 'chin'].includes(r.tipNear));
console.log(`below the circle, fingertip not at the mouth or chin: ${astray.length} signs${astray.length ? ':' : ''}`);
for (const r of astray.slice(0, 20)) console.log(`  entry ${r.id} ${r.gloss}: fingertip ${cm(r.tipAboveChin)} above the chin (nearest ${r.tipNear}), palm ${cm(r.palmAboveChin)}`);
