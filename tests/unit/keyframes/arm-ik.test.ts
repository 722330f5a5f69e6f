// arm-ik.ts: whole-range solves given back (the same goal asked again returns the answer kept; a
// goal that differs in any input — here the hand's turn, in its last component alone; the body's
// pose — is solved anew; a frame's step from the last swivel is always solved), and the second pass
// that aims the wrist anew for the turn the wrist's range leaves.
import { describe, expect, it } from 'vitest';
import { handRotation, solveArm } from '../../../src/keyframes/arm-ik.ts';
import { IDENTITY, axisAngle, type Quat } from '../../../src/kinematics/quat.ts';
import { forwardKinematics } from '../../../src/kinematics/skeleton.ts';
import { HAND, jointNamed, planOf, rig, skeleton } from './sign-parts.ts';

const chain = rig.chains.r;
const hand = planOf(`M520x540${HAND}`).hands.r!;
const rest = forwardKinematics(skeleton, skeleton.joints.map(() => IDENTITY));
const q = handRotation(chain, hand.finger, hand.palm);

describe('solveArm, asked again', () => {
  it('gives back the whole-range answer for the same goal', () => {
    const first = solveArm(chain, rest, rig.palms.r.offset, hand.at, q);
    expect(solveArm(chain, rest, rig.palms.r.offset, [...hand.at], [...q] as Quat)).toBe(first);
  });

  it('solves anew a goal that differs in one input: the hand turn\'s last component, the trunk', () => {
    const first = solveArm(chain, rest, rig.palms.r.offset, hand.at, q);
    // [x, y, z, −w] is another turn (unit too) that agrees with q in all but the last number.
    const other: Quat = [q[0], q[1], q[2], -q[3]];
    const again = solveArm(chain, rest, rig.palms.r.offset, hand.at, other);
    expect(again).not.toBe(first);
    expect(again.shoulder).not.toEqual(first.shoulder);
    const local: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
    local[jointNamed('vl5')] = axisAngle([0, 1, 0], 0.2);
    const turned = solveArm(chain, forwardKinematics(skeleton, local), rig.palms.r.offset, hand.at, q);
    expect(turned).not.toBe(first);
    expect(turned.shoulder).not.toEqual(first.shoulder);
  });

  it("solves a frame's step from the last swivel every time", () => {
    const first = solveArm(chain, rest, rig.palms.r.offset, hand.at, q);
    const step = solveArm(chain, rest, rig.palms.r.offset, hand.at, q, first.swivel);
    expect(solveArm(chain, rest, rig.palms.r.offset, hand.at, q, first.swivel)).not.toBe(step);
  });
});

describe('solveArm, its second pass', () => {
  it('aims the wrist anew where the hand cannot turn as asked: a fingertip 0.1 mm from its place, not 10 cm', () => {
    const tip = skeleton.sites.find((s) => s.name === 'r_middle_distal_tip')!.position;
    const wrist = skeleton.joints[chain.wrist]!.center;
    const effector: [number, number, number] = [tip[0] - wrist[0], tip[1] - wrist[1], tip[2] - wrist[2]];
    // Fingers up, palm away from the signer at the chest: past the forearm's and wrist's range.
    const s = solveArm(chain, rest, effector, hand.at, handRotation(chain, [0, 1, 0], [0, 0, -1]));
    expect(s.turnMiss).toBeGreaterThan(0.5);
    expect(s.miss).toBeLessThan(1e-3);
  });
});
