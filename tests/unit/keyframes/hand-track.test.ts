// hand-track.ts alone: which hands a sign has, in the order their arms are solved (a hand touched
// by the other first), which joints each reads from the body's pose, and where its paths end.
import { describe, expect, it } from 'vitest';
import { handTracks } from '../../../src/keyframes/hand-track.ts';
import { samplePath } from '../../../src/keyframes/paths.ts';
import { ancestry } from '../../../src/kinematics/skeleton.ts';
import { add } from '../../../src/kinematics/vec.ts';
import type { ContactPlan } from '../../../src/interpret/plan.ts';
import { HAND, TWO_HANDS, UP, planOf, rig } from './sign-parts.ts';

const twoHands = planOf(`M540x540${TWO_HANDS}`);
const onChest = planOf(`M540x540${TWO_HANDS}S20500495x470`);
const touchesLeft: ContactPlan = { ...onChest.contacts[0]!, hand: 'r', target: { kind: 'hand', side: 'l' } };

describe('handTracks', () => {
  it('one track per hand written, right first when nothing touches a hand', () => {
    expect(handTracks(twoHands, rig).map((t) => [t.plan.side, t.touched])).toEqual([['r', false], ['l', false]]);
    expect(handTracks(planOf(`M520x540${HAND}`), rig).map((t) => t.plan.side)).toEqual(['r']);
  });

  it('a hand the other touches is solved first and marked touched; the touching hand reads the whole pose', () => {
    const tracks = handTracks({ ...twoHands, contacts: [touchesLeft] }, rig);
    expect(tracks.map((t) => [t.plan.side, t.touched])).toEqual([['l', true], ['r', false]]);
    expect(tracks[1]!.contact).toBe(touchesLeft);
    expect(tracks[1]!.poseJoints).toBeUndefined();
  });

  it('a hand reads its shoulder chain, and the chain of the place it touches', () => {
    const onForehead: ContactPlan = { ...onChest.contacts[0]!, target: { kind: 'place', place: 'forehead' } };
    const [right, left] = handTracks({ ...onChest, contacts: [onForehead] }, rig);
    const head = rig.places.get('forehead')!.parent;
    const arm = ancestry(rig.skeleton, [rig.chains.r.shoulder]);
    expect(arm).not.toContain(head);
    expect(right!.poseJoints).toEqual(ancestry(rig.skeleton, [rig.chains.r.shoulder, head]));
    expect(right!.poseJoints).toContain(head);
    expect(left!.poseJoints).toEqual(ancestry(rig.skeleton, [rig.chains.l.shoulder]));
  });

  it("a hand's movements are the ones it performs, and its end offset is where they all end", () => {
    const plan = planOf(`M520x540${HAND}${UP}${UP.replace('S22a00500x520', 'S22a00500x530')}`);
    const [track] = handTracks(plan, rig);
    expect(track!.movements).toHaveLength(2);
    expect(track!.endOffset).toEqual(add(add([0, 0, 0], samplePath(plan.movements[0]!, 1).offset), samplePath(plan.movements[1]!, 1).offset));
  });
});
