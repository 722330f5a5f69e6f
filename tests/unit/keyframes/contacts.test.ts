// Contacts on real ASL dictionary signs (../shared/data/sgn4.spml, by entry id): the page → body
// reading names the place a signer touches, and on the posed skeleton of the bundled avatar ada the
// written part of the hand ends within 1 cm of that place. The pose is rebuilt here from the clip's
// BAPs alone (forward kinematics), and the hand parts and the other hand's surfaces are measured
// from its joints and sites, not taken from the synthesis. Units: metres, humanoid frame.
import { describe, expect, it } from 'vitest';
import { parseSpml } from '../../../src/notation/index.ts';
import type { Sign } from '../../../src/notation/types.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { interpretSign } from '../../../src/interpret/interpret.ts';
import { landmarks } from '../../../src/interpret/space.ts';
import { signFrames } from '../../../src/keyframes/sign-frames.ts';
import { makeRig } from '../../../src/keyframes/rig.ts';
import type { ContactReport } from '../../../src/keyframes/contact.ts';
import { JOINT_BAPS, jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { forwardKinematics, sitePosition, type Pose } from '../../../src/kinematics/skeleton.ts';
import { IDENTITY, rotate, type Quat } from '../../../src/kinematics/quat.ts';
import { add, scale, sub, unit, type Vec3 } from '../../../src/kinematics/vec.ts';
import { armChain } from '../../../src/keyframes/arm-ik.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { hasShared, readShared } from '../notation/shared-data.ts';

const SPML = 'sgn4.spml';
const skeleton = DEFAULT_SKELETON;
const body = landmarks(skeleton);
const rig = makeRig(skeleton, body);

/** Entry id → what it is, the place (or other-hand surface) it touches, and the part that touches. */
const CASES: { id: number; what: string; target: RegExp; part?: RegExp }[] = [
  { id: 3396, what: 'LOVE: fists crossed on the chest (a star by each)', target: /^[rl]_chest$/ },
  { id: 2970, what: 'TIRED: bent hands, fingertips on the chest', target: /^[rl]_chest$/, part: /_tip$/ },
  { id: 3650, what: 'PHONE: Y hand at the cheek', target: /^r_cheek$/ },
  { id: 2476, what: 'HOME: flat O at the cheek', target: /^r_cheek$/ },
  { id: 113, what: 'FATHER: thumb of the 5 hand on the forehead', target: /^forehead$/, part: /^thumb_tip$/ },
  { id: 733, what: 'MOTHER: thumb of the 5 hand on the chin (star just below the head circle)', target: /^chin$/, part: /^thumb_tip$/ },
  { id: 205, what: 'THINK: index at the side of the forehead (star at the upper right rim)', target: /^r_forehead$/, part: /^index_tip$/ },
  { id: 224, what: 'an index at the temple (star at the right rim, brow height)', target: /^r_temple$/, part: /^index_tip$/ },
  { id: 73, what: 'a hand at the mouth (star in the lower head circle)', target: /^mouth$/ },
  { id: 1687, what: 'MY: flat hand, palm on the chest (no head drawn)', target: /^chest$/, part: /^palm$/ },
  { id: 159, what: 'a grasp: palm on the other palm', target: /^l_palm$/, part: /^palm$/ },
  { id: 767, what: 'a strike of the two palms', target: /^l_palm$/, part: /^palm$/ },
  { id: 163, what: 'a brush across the other hand', target: /^l_/ },
  { id: 59, what: 'a rub on the other palm', target: /^l_palm$/ },
  { id: 1140, what: 'a rub between the hands (S213)', target: /^l_/ },
];

const TOUCH = 0.01;

/** The skeleton posed by the clip's BAP row `frame`. */
function posed(bap: Int32Array, frame: number): Pose {
  const local: Readonly<Quat>[] = skeleton.joints.map((j) => {
    const baps = JOINT_BAPS.get(j.name);
    return baps ? jointRotation(bap, frame * BAP_COUNT, baps) : IDENTITY;
  });
  return forwardKinematics(skeleton, local);
}

const joint = (pose: Pose, name: string) => pose.position[skeleton.joints.findIndex((j) => j.name === name)]!;
const site = (pose: Pose, name: string) => sitePosition(skeleton, pose, skeleton.sites.find((s) => s.name === name)!);

/** Palm normal and radial direction (pinky knuckle → index knuckle) of a posed hand. */
function handAxes(pose: Pose, side: 'l' | 'r') {
  const chain = armChain(skeleton, side);
  return { n: rotate(pose.rotation[chain.wrist]!, chain.restPalm), radial: unit(sub(joint(pose, `${side}_index1`), joint(pose, `${side}_pinky1`))), finger: rotate(pose.rotation[chain.wrist]!, chain.restFinger), chain };
}

/** Where a named part of a hand is in a pose: fingertips and palm are sites; the back is 2.6 cm
 * behind the palm, the little-finger edge 1.1 cm out from its knuckle, the knuckles 1.2 cm ahead of
 * the middle knuckle. */
function handPart(pose: Pose, side: 'l' | 'r', part: string): Vec3 {
  const { n, radial, finger } = handAxes(pose, side);
  if (part.endsWith('_tip')) return site(pose, `${side}_${part.replace('_tip', '')}_distal_tip`);
  const palm = site(pose, `${side}_palm`);
  if (part === 'palm') return palm;
  if (part === 'back') return sub(palm, scale(n, 0.026));
  if (part === 'ulnar_edge') return sub(joint(pose, `${side}_pinky1`), scale(radial, 0.011));
  if (part === 'knuckles') return add(joint(pose, `${side}_middle1`), scale(finger, 0.012));
  throw new Error(`unknown hand part ${part}`);
}

/** The target point: a place of the table moved with its joint, or a surface of the other hand. */
function targetPoint(pose: Pose, target: string): Vec3 {
  const place = body.places.get(target);
  if (place) return sitePosition(skeleton, pose, { name: 'forehead', parent: place.parent, position: place.at });
  const side = target[0] as 'l' | 'r';
  const surface = target.slice(2);
  const { n, radial, chain } = handAxes(pose, side);
  const palm = site(pose, `${side}_palm`);
  const mid = scale(add(pose.position[chain.elbow]!, pose.position[chain.wrist]!), 0.5);
  const points: Record<string, () => Vec3> = {
    palm: () => palm,
    back: () => sub(palm, scale(n, 0.026)),
    fingers: () => add(scale(add(joint(pose, `${side}_middle2`), joint(pose, `${side}_middle3`)), 0.5), scale(n, 0.008)),
    fingertips: () => site(pose, `${side}_middle_distal_tip`),
    radial_edge: () => add(joint(pose, `${side}_index1`), scale(radial, 0.011)),
    ulnar_edge: () => sub(joint(pose, `${side}_pinky1`), scale(radial, 0.011)),
    wrist: () => sub(pose.position[chain.wrist]!, scale(n, 0.013)),
    forearm_inside: () => add(mid, scale(n, 0.028)),
    forearm_back: () => sub(mid, scale(n, 0.028)),
    forearm_top: () => add(mid, scale(radial, 0.028)),
    forearm_under: () => sub(mid, scale(radial, 0.028)),
  };
  const at = points[surface];
  if (!at) throw new Error(`unknown target ${target}`);
  return at();
}

/** Closest approach of the touching part to its target over the sign's frames. */
function closest(sign: Sign, c: ContactReport): number {
  const clip = synthesize([sign], { holdFrames: 0 });
  const { start, end } = clip.spans[0]!;
  let best = Infinity;
  for (let f = start; f < end; f++) {
    const pose = posed(clip.bap, f);
    best = Math.min(best, Math.hypot(...sub(handPart(pose, c.hand, c.part), targetPoint(pose, c.target))));
  }
  return best;
}

const dictionary = hasShared(SPML) ? new Map(parseSpml(readShared(SPML)).entries.flatMap((e) => (e.sign ? [[String(e.id), e.sign] as const] : []))) : undefined;

describe.skipIf(!dictionary)('contacts on real ASL dictionary signs touch the written place with the written part of the hand', () => {
  if (!dictionary) console.log(`contacts: ../shared/data/${SPML} not found; real-sign contact tests skipped`);
  for (const k of CASES) {
    it(`entry ${k.id}, ${k.what}`, () => {
      const sign = dictionary!.get(String(k.id));
      expect(sign, `entry ${k.id} in ${SPML}`).toBeDefined();
      const reports = signFrames(interpretSign(sign!, body), rig, 10, 0).contacts;
      expect(reports.length).toBeGreaterThan(0);
      for (const c of reports) {
        expect(c.target, `entry ${k.id}: what the ${c.hand} hand touches`).toMatch(k.target);
        if (k.part) expect(c.part, `entry ${k.id}: the part of the ${c.hand} hand`).toMatch(k.part);
        const d = closest(sign!, c);
        console.log(`entry ${k.id}: ${c.hand} ${c.part} → ${c.target}: ${(d * 1000).toFixed(1)} mm`);
        // A trunk place names an area of skin (its extent): a touch anywhere in it is at the place.
        expect(d, `entry ${k.id}: ${c.hand} ${c.part} to ${c.target}`).toBeLessThan(TOUCH + (body.places.get(c.target)?.row.extent ?? 0));
      }
    });
  }
});
