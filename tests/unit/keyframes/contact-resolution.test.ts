// contact.ts alone: what a contact lands on (a place's site and normal, or the other hand's surface
// that faces the touching hand), the touching part and turn chosen once, the stand-off before a
// touch, where in a place's area it lands, a turn that reaches, and the misses reported.
import { describe, expect, it } from 'vitest';
import { contactAim, contactGoal, contactReports, recordMiss, reachTurn, slideWithin } from '../../../src/keyframes/contact.ts';
import { handTracks, type HandFrame, type HandTrack } from '../../../src/keyframes/hand-track.ts';
import { handProgress } from '../../../src/keyframes/hand-progress.ts';
import { handGoal } from '../../../src/keyframes/hand-pose.ts';
import { handRotation, solveArm } from '../../../src/keyframes/arm-ik.ts';
import { signTiming } from '../../../src/keyframes/timing.ts';
import { IDENTITY, mul, rotate, type Quat } from '../../../src/kinematics/quat.ts';
import { add, distance, dot, scale, sub, type Vec3 } from '../../../src/kinematics/vec.ts';
import { forwardKinematics, siteFrame } from '../../../src/kinematics/skeleton.ts';
import type { ContactPlan } from '../../../src/interpret/plan.ts';
import { HAND, TWO_HANDS, planOf, rig, skeleton } from './sign-parts.ts';

const rest: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
const pose = forwardKinematics(skeleton, rest);
const onChest = planOf(`M520x540${HAND}S20500500x460`);
const chestContact = onChest.contacts[0]!;
const place = (name: string): ContactPlan => ({ ...chestContact, target: { kind: 'place', place: name } });

describe('contactGoal', () => {
  it("a place: its site on the posed body, its normal turned with it; on the head or not", () => {
    for (const [name, onHead] of [['forehead', true], ['chest', false]] as const) {
      const goal = contactGoal(rig, place(name), pose, {}, [0, 1.2, 0.3]);
      const site = rig.places.get(name)!;
      const frame = siteFrame(skeleton, pose, site);
      expect(goal).toEqual({ name, point: frame.position, normal: rotate(frame.rotation, site.normal), onHead });
    }
  });

  it("the other hand: the surface that faces the touching hand, or the one chosen on an earlier frame", () => {
    const left: ContactPlan = { ...chestContact, target: { kind: 'hand', side: 'l' } };
    const palm = contactGoal(rig, left, pose, {}, [0, 0, 0], 'l_palm');
    const inFront = add(palm.point, scale(palm.normal, 0.1));
    expect(contactGoal(rig, left, pose, {}, inFront).name).toBe('l_palm');
    expect(contactGoal(rig, left, pose, {}, sub(palm.point, scale(palm.normal, 0.1))).name).toBe('l_back');
    expect(contactGoal(rig, left, pose, {}, inFront, 'l_wrist').name).toBe('l_wrist');
  });
});

describe('slideWithin', () => {
  const goal = { point: [0, 1, 0] as Vec3, normal: [0, 0, 1] as Vec3 };
  it('no area, or the centre reaches: the centre', () => {
    expect(slideWithin(0, goal, () => 1)).toEqual([0, 0, 0]);
    // 4 mm at the centre is a touch (under half the 1 cm allowed), though the rim would reach better.
    expect(slideWithin(0.05, goal, (p) => 0.1 * distance(p, [0.04, 1, 0.006]))).toEqual([0, 0, 0]);
  });
  it('else the point of the area (half or whole radius, eight ways) nearest what the arm reaches', () => {
    const reached: Vec3 = [0.05, 1, 0.006];
    const o = slideWithin(0.05, goal, (p) => distance(p, reached));
    expect(Math.hypot(...o)).toBeCloseTo(0.05, 9);
    expect(o[0]).toBeCloseTo(0.05, 9);
    expect(dot(o, goal.normal)).toBeCloseTo(0, 12);
  });
});

describe('reachTurn', () => {
  const chain = rig.chains.r;
  const hand = planOf(`M520x540${HAND}`).hands.r!;
  const q = handRotation(chain, hand.finger, hand.palm);
  it('a place the hand reaches as written: no turn', () => {
    const reachable = solveArm(chain, pose, rig.palms.r.offset, hand.at, q);
    expect(reachable.miss).toBeLessThan(0.005);
    expect(reachTurn(chain, pose, rig.palms.r.offset, hand.at, q)).toEqual({ turn: [...IDENTITY], cost: reachable.miss });
  });
  it("a turn is taken only when its miss and its size (0.033 per radian) cost less than the hand as written", () => {
    // 30 cm up and forward of the hand as written: past what the arm reaches with the palm as written.
    const far: Vec3 = add(hand.at, [0, 0.3, 0.3]);
    const asWritten = solveArm(chain, pose, rig.palms.r.offset, far, q).miss;
    const r = reachTurn(chain, pose, rig.palms.r.offset, far, q);
    const angle = 2 * Math.acos(Math.min(1, Math.abs(r.turn[3])));
    expect(angle).toBeGreaterThan(0.25);
    expect(r.cost).toBeCloseTo(solveArm(chain, pose, rig.palms.r.offset, far, mul(r.turn, q)).miss + angle * 0.033, 9);
    expect(r.cost).toBeLessThan(asWritten);
  });
  it('told the cost its caller can use, gives the same answer when that answer is below it (turns past it untried)', () => {
    // 10 cm left of and 20 up, 15 forward of the hand as written: reached (0.6 mm) turned 0.9 rad.
    const turned: Vec3 = add(hand.at, [-0.1, 0.2, 0.15]);
    const r = reachTurn(chain, pose, rig.palms.r.offset, turned, q);
    expect(2 * Math.acos(Math.abs(r.turn[3]))).toBeCloseTo(0.9, 6);
    expect(reachTurn(chain, pose, rig.palms.r.offset, turned, q, r.cost + 1e-6)).toEqual(r);
    // Wanting less than the best there is: whatever it answers is no use to the caller (not below).
    const tight = r.cost / 2;
    expect(reachTurn(chain, pose, rig.palms.r.offset, turned, q, tight).cost).toBeGreaterThanOrEqual(tight);
  });
});

describe('contactAim', () => {
  const timing = signTiming(onChest, 10);
  const frame = (track: HandTrack, f: number): HandFrame => {
    const progress = handProgress(onChest, timing, track, f, 0);
    return { rig, track, chain: rig.chains.r, pose: forwardKinematics(skeleton, rest, track.poseJoints), local: rest, progress, goal: handGoal(track.plan, progress) };
  };
  it('chooses the surface, the touching part and its turn on the first frame and keeps them', () => {
    const [track] = handTracks(onChest, rig);
    const f0 = frame(track!, 0);
    const q = handRotation(f0.chain, f0.goal.finger, f0.goal.palm);
    const first = contactAim(f0, chestContact, {}, q);
    expect(track!.target).toBe(chestContact.target.kind === 'place' ? chestContact.target.place : '');
    const effector = track!.effector;
    expect(effector).toBeDefined();
    expect(first.effector).toBe(effector!.offset);
    const second = contactAim(frame(track!, 1), chestContact, {}, q);
    expect(track!.effector).toBe(effector);
    expect(second.hand).toEqual(first.hand);
    // Frame 0 stands off (3 cm out along the skin normal), frame 1 touches.
    expect(first.target).toEqual(add(second.target, scale(first.goal.normal, 0.03)));
  });
});

describe('misses', () => {
  const [track] = handTracks(onChest, rig);
  const chain = rig.chains.r;
  const solution = (miss: number) => ({ ...solveArm(chain, pose, rig.palms.r.offset, track!.plan.at, IDENTITY), miss });
  it('keeps the largest miss, and says the place is out of reach when it is past the arm', () => {
    const t = { ...track!, effector: { part: 'palm' as const, offset: rig.palms.r.offset } };
    recordMiss(t, chain, pose, solution(0.02), t.effector.offset, t.plan.at);
    expect(t.miss).toBe(0.02);
    expect(t.why).toMatch(/^joint limit/);
    recordMiss(t, chain, pose, solution(0.01), t.effector.offset, [3, 0, 0]);
    expect([t.miss, t.why]).toEqual([0.02, expect.stringMatching(/^joint limit/)]);
    recordMiss(t, chain, pose, solution(0.5), t.effector.offset, [3, 0, 0]);
    expect([t.miss, t.why]).toEqual([0.5, 'out of reach']);
  });

  it('reports each contact that chose a part; warns only past 1 cm, with the hand, part, place, cm and why', () => {
    const base = { ...track!, effector: { part: 'index_tip' as const, offset: [0, 0, 0] as Vec3 }, target: 'r_chest' };
    const near = contactReports([{ ...base, miss: 0.009 }], 4);
    expect(near).toEqual({ contacts: [{ hand: 'r', part: 'index_tip', target: 'r_chest', miss: 0.009 }], diagnostics: [] });
    const far = contactReports([{ ...base, miss: 0.023, why: 'out of reach' }], 4);
    expect(far.diagnostics).toEqual([{ severity: 'warning', code: 'synth.contact-miss', sign: 4, message: "the right hand's index tip misses r chest by 2.3 cm (out of reach)" }]);
    expect(contactReports([{ ...track! }], 4)).toEqual({ contacts: [], diagnostics: [] });
    expect(contactReports(handTracks(planOf(`M540x540${TWO_HANDS}`), rig), 0).contacts).toEqual([]);
  });
});
