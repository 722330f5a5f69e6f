// hand-parts.ts alone: the parts of a hand that can touch (from the wrist, in its current shape),
// which of them the writing makes touch first, and the surfaces of a posed hand or forearm.
import { describe, expect, it } from 'vitest';
import { handParts, handSurfaces, touchingParts } from '../../../src/keyframes/hand-parts.ts';
import { writeFingers } from '../../../src/keyframes/hand-pose.ts';
import { handRotation } from '../../../src/keyframes/arm-ik.ts';
import { jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { IDENTITY, axisAngle, rotate, type Quat } from '../../../src/kinematics/quat.ts';
import { add, distance, dot, scale, sub, unit, type Vec3 } from '../../../src/kinematics/vec.ts';
import { forwardKinematics, sitePosition } from '../../../src/kinematics/skeleton.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { HAND, planOf, rig, skeleton } from './sign-parts.ts';

const rest: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
const chain = rig.chains.r;
const length = (v: Vec3) => Math.hypot(...v);

/** Local rotations with the right hand's fingers in the shape `base`. */
function shaped(base: number): Readonly<Quat>[] {
  const hand = { ...planOf(`M520x540${HAND}`).hands.r!, base };
  const bap = new Int32Array(BAP_COUNT);
  writeFingers(skeleton, hand, { t: 0, shape: 0, offset: [0, 0, 0], turn: 0, fingers: 0, along: [0, 0, 0], endOffset: [0, 0, 0] }, bap, 0, 'r');
  const local = [...rest];
  for (const d of rig.fingers.r) local[d.index] = jointRotation(bap, 0, d.baps);
  return local;
}

describe('handParts', () => {
  it('five fingertips, palm, back, the little-finger edge and the knuckles, with unit normals', () => {
    const parts = handParts(rig, 'r', rest);
    expect(parts.map((p) => p.part)).toEqual(['thumb_tip', 'index_tip', 'middle_tip', 'ring_tip', 'pinky_tip', 'palm', 'back', 'ulnar_edge', 'knuckles']);
    for (const p of parts) expect(length(p.normal)).toBeCloseTo(1, 9);
  });

  it('the palm is the palm site from the wrist; the back is a hand thickness (2.6 cm) behind it', () => {
    const parts = handParts(rig, 'r', rest);
    const palm = parts.find((p) => p.part === 'palm')!;
    const back = parts.find((p) => p.part === 'back')!;
    for (let i = 0; i < 3; i++) expect(palm.offset[i]).toBeCloseTo(rig.palms.r.offset[i]!, 9);
    expect(distance(palm.offset, back.offset)).toBeCloseTo(0.026, 9);
    expect(dot(sub(back.offset, palm.offset), chain.restPalm)).toBeCloseTo(-0.026, 9);
    expect(back.normal).toEqual(scale(chain.restPalm, -1));
  });

  it('in a fist the fingertips curl back toward the wrist', () => {
    const open = handParts(rig, 'r', rest).find((p) => p.part === 'index_tip')!;
    const fist = handParts(rig, 'r', shaped(0x203)).find((p) => p.part === 'index_tip')!;
    expect(length(fist.offset)).toBeLessThan(length(open.offset) - 0.04);
  });
});

describe('touchingParts', () => {
  const flat = planOf(`M520x540${HAND}`).hands.r!;
  const hand = handRotation(chain, flat.finger, flat.palm);
  const finger = rotate(hand, chain.restFinger);
  const palm = rotate(hand, chain.restPalm);
  // The flat hand as written (thumb along the palm), not the skeleton's rest fingers.
  const local = shaped(flat.base);
  const first = (point: Vec3, normal: Vec3) => touchingParts(rig, 'r', local, hand, { point, normal }, flat.at, undefined)[0]!.part;

  it('a place ahead of the fingers: a fingertip; in front of the palm: the palm; behind the hand: its back', () => {
    expect(first(add(flat.at, scale(finger, 0.3)), scale(finger, -1))).toMatch(/^(index|middle|ring)_tip$/);
    expect(first(add(flat.at, scale(palm, 0.2)), scale(palm, -1))).toBe('palm');
    expect(first(add(flat.at, scale(palm, -0.2)), palm)).toBe('back');
  });

  it('every part is offered once, best first', () => {
    const all = touchingParts(rig, 'r', local, hand, { point: add(flat.at, scale(palm, 0.2)), normal: scale(palm, -1) }, flat.at);
    expect(all.map((p) => p.part).sort()).toEqual(handParts(rig, 'r', rest).map((p) => p.part).sort());
  });
});

describe('handSurfaces', () => {
  const pose = forwardKinematics(skeleton, rest);
  it("the hand's seven surfaces; the back faces away from the palm, a hand thickness behind it", () => {
    const s = handSurfaces(rig, 'l', pose, false);
    expect(s.map((x) => x.name)).toEqual(['l_palm', 'l_back', 'l_fingers', 'l_fingertips', 'l_radial_edge', 'l_ulnar_edge', 'l_wrist']);
    const palm = s[0]!;
    const back = s[1]!;
    expect(palm.normal).toEqual(rotate(pose.rotation[rig.chains.l.wrist]!, rig.chains.l.restPalm));
    expect(back.normal).toEqual(scale(palm.normal, -1));
    expect(distance(palm.point, back.point)).toBeCloseTo(0.026, 9);
  });

  it('each hand surface where its part of the posed hand is: fingertips at the middle fingertip, the fingers between its last two joints, the edges beside the index and little knuckles', () => {
    const shaped = forwardKinematics(skeleton, [...rest.slice(0, rig.chains.r.wrist), axisAngle([0, 0, 1], 0.4), ...rest.slice(rig.chains.r.wrist + 1)]);
    const at = (name: string) => shaped.position[skeleton.joints.findIndex((j) => j.name === name)]!;
    const s = new Map(handSurfaces(rig, 'r', shaped, false).map((x) => [x.name, x]));
    expect(s.get('r_fingertips')!.point).toEqual(sitePosition(skeleton, shaped, rig.sites.get('r_middle_distal_tip')!));
    expect(s.get('r_palm')!.point).toEqual(sitePosition(skeleton, shaped, rig.palms.r.site));
    const n = s.get('r_palm')!.normal;
    expect(distance(s.get('r_fingers')!.point, add(scale(add(at('r_middle2'), at('r_middle3')), 0.5), scale(n, 0.008)))).toBeLessThan(1e-12);
    const radial = unit(sub(at('r_index1'), at('r_pinky1')));
    expect(s.get('r_radial_edge')!.normal).toEqual(radial);
    expect(distance(s.get('r_radial_edge')!.point, at('r_index1'))).toBeCloseTo(0.011, 9);
    expect(distance(s.get('r_ulnar_edge')!.point, at('r_pinky1'))).toBeCloseTo(0.011, 9);
  });

  it('the forearm: four sides a forearm radius (2.8 cm) from its middle', () => {
    const s = handSurfaces(rig, 'l', pose, true);
    expect(s.map((x) => x.name)).toEqual(['l_forearm_inside', 'l_forearm_back', 'l_forearm_top', 'l_forearm_under']);
    const mid = scale(add(pose.position[rig.chains.l.elbow]!, pose.position[rig.chains.l.wrist]!), 0.5);
    for (const x of s) {
      expect(distance(x.point, mid)).toBeCloseTo(0.028, 9);
      expect(dot(sub(x.point, mid), x.normal)).toBeCloseTo(0.028, 9);
    }
  });

  it('the forearm sides turn with the skin at mid forearm, not all the way with a pronated hand', () => {
    const turned = [...rest];
    const axis = unit(sub(skeleton.joints[rig.chains.l.wrist]!.center, skeleton.joints[rig.chains.l.elbow]!.center));
    turned[rig.chains.l.wrist] = axisAngle(axis, 1.2);
    const p = forwardKinematics(skeleton, turned);
    const inside = handSurfaces(rig, 'l', p, true)[0]!.normal;
    const withHand = rotate(p.rotation[rig.chains.l.wrist]!, rig.chains.l.restPalm);
    expect(Math.acos(Math.min(1, dot(inside, withHand)))).toBeGreaterThan(0.3);
  });
});
