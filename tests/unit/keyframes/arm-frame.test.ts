// arm-frame.ts alone (and contact.ts reachAgain): one arm on one frame — the depth a free hand is
// drawn back to, the answer kept while the goal stays, the swivel carried on, the miss of a touching
// frame, a touch that no longer reaches turning anew a few times at most.
import { describe, expect, it } from 'vitest';
import { armFrame } from '../../../src/keyframes/arm-frame.ts';
import { reachAgain } from '../../../src/keyframes/contact.ts';
import { handTracks, type HandFrame, type HandTrack } from '../../../src/keyframes/hand-track.ts';
import { handProgress } from '../../../src/keyframes/hand-progress.ts';
import { handGoal } from '../../../src/keyframes/hand-pose.ts';
import { signTiming } from '../../../src/keyframes/timing.ts';
import { IDENTITY, type Quat } from '../../../src/kinematics/quat.ts';
import { forwardKinematics } from '../../../src/kinematics/skeleton.ts';
import type { SignPlan } from '../../../src/interpret/plan.ts';
import { HAND, UP, planOf, rig, skeleton } from './sign-parts.ts';

const rest: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
const frameOf = (plan: SignPlan, track: HandTrack, f: number): HandFrame => {
  const progress = handProgress(plan, signTiming(plan, 10), track, f, 0);
  return { rig, track, chain: rig.chains[track.plan.side], pose: forwardKinematics(skeleton, rest, track.poseJoints), local: rest, progress, goal: handGoal(track.plan, progress) };
};

describe('a free hand', () => {
  const plan = planOf(`M520x540${HAND}${UP}`);
  it('is drawn back to one of the depths tried on its first frame, and reaches the place there', () => {
    const [track] = handTracks(plan, rig);
    const { solution, touchMiss } = armFrame(frameOf(plan, track!, 0), {});
    expect([0, -0.04, -0.08, -0.12]).toContain(track!.depth);
    expect(solution.miss).toBeLessThan(0.005);
    expect(touchMiss).toBeUndefined();
    expect(track!.swivel).toBe(solution.swivel);
  });

  it('keeps its answer while the goal stays, and solves again when it moves', () => {
    const [track] = handTracks(plan, rig);
    const first = armFrame(frameOf(plan, track!, 0), {}).solution;
    expect(armFrame(frameOf(plan, track!, 0), {}).solution).toBe(first);
    const moved = armFrame(frameOf(plan, track!, 10), {}).solution;
    expect(moved).not.toBe(first);
    expect(track!.last?.solution).toBe(moved);
  });

  it('solves again when any part of the goal moves alone: the hand part that leads, or the shoulder parent turning', () => {
    const [track] = handTracks(plan, rig);
    const frame = frameOf(plan, track!, 0);
    const first = armFrame(frame, {}).solution;
    const side = track!.plan.side;
    const palm = rig.palms[side];
    const led = { ...rig, palms: { ...rig.palms, [side]: { ...palm, offset: [palm.offset[0], palm.offset[1] + 0.01, palm.offset[2]] } } };
    const byEffector = armFrame({ ...frame, rig: led }, {}).solution;
    expect(byEffector).not.toBe(first);
    const chain = rig.chains[side];
    const turned = frame.pose.rotation.map((q, j) => (j === chain.parent ? [Math.sin(0.05), 0, 0, Math.cos(0.05)] : q)) as Quat[];
    const byParent = armFrame({ ...frame, rig: led, pose: { ...frame.pose, rotation: turned } }, {}).solution;
    expect(byParent).not.toBe(byEffector);
    expect(armFrame({ ...frame, rig: led, pose: { ...frame.pose, rotation: turned } }, {}).solution).toBe(byParent);
  });
});

describe('a touching hand', () => {
  const plan = planOf(`M520x540${HAND}S20500500x460`);
  it('reports the miss of the frames it touches, not of those it stands off', () => {
    const [track] = handTracks(plan, rig);
    expect(armFrame(frameOf(plan, track!, 0), {}).touchMiss).toBeUndefined();
    const touching = armFrame(frameOf(plan, track!, 1), {});
    expect(touching.touchMiss).toBe(touching.solution.miss);
    expect(track!.miss).toBe(touching.solution.miss);
    expect(track!.effector).toBeDefined();
    expect(track!.depth).toBeUndefined();
  });

  it('a touch that misses swings the elbow wide, then turns anew at most three times', () => {
    const [track] = handTracks(plan, rig);
    const frame = frameOf(plan, track!, 1);
    armFrame(frame, {});
    const aim = { target: [0.9, 0.2, 0.9] as [number, number, number], effector: track!.effector!.offset, hand: [...IDENTITY] as Quat, goal: { point: [0.9, 0.2, 0.9] as [number, number, number], normal: [0, 0, -1] as [number, number, number] } };
    const poor = { ...track!.last!.solution, miss: 10 };
    for (let i = 0; i < 5; i++) reachAgain(frame, plan.contacts[0]!, aim, poor);
    expect(track!.returned).toBe(3);
    // No turns left: the wide swing of the elbow alone answers better than the poor solve.
    const wide = reachAgain(frame, plan.contacts[0]!, aim, poor);
    expect(wide.solution.miss).toBeLessThan(10);
    expect(track!.returned).toBe(3);
  });
});
