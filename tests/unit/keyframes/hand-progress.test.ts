// hand-progress.ts alone: where a hand is in its sign at frame f — eased path time, the paths'
// offsets, alternation, contact phases (stand off / touch, or sliding along the skin), the segment
// of a hand-shape change.
import { describe, expect, it } from 'vitest';
import { handProgress, shapeSegment } from '../../../src/keyframes/hand-progress.ts';
import { samplePath } from '../../../src/keyframes/paths.ts';
import { signTiming } from '../../../src/keyframes/timing.ts';
import { smoothstep, type Vec3 } from '../../../src/kinematics/vec.ts';
import { CONTACTS } from '../../../tables/movements.ts';
import type { ContactPlan, SignPlan } from '../../../src/interpret/plan.ts';
import { HAND, TWO_HANDS, UP, planOf } from './sign-parts.ts';

const moving = planOf(`M520x540${HAND}${UP}`);
const movement = moving.movements[0]!;
const end = samplePath(movement, 1).offset;
const track = { movements: [movement], endOffset: end };
const touch = (base: number): ContactPlan => ({ ...planOf(`M520x540${HAND}S20500500x460`).contacts[0]!, row: CONTACTS.get(base)! });
const frames = (plan: SignPlan, t: Parameters<typeof handProgress>[2], order = 0) => {
  const timing = signTiming(plan, 10);
  return Array.from({ length: timing.total }, (_, f) => handProgress(plan, timing, t, f, order));
};

describe('path time', () => {
  it('runs 0 → 1 over the movement frames, eased as written (smooth: smoothstep of f / (N − 1))', () => {
    const p = frames(moving, track);
    expect(p).toHaveLength(20);
    p.forEach((x, f) => expect(x.t).toBe(smoothstep(f / 19)));
    expect(p[19]!.offset).toEqual(end);
    expect(p.every((x) => x.shape === x.t && x.contact === undefined)).toBe(true);
  });

  it('a tense movement starts fast: 1 − (1 − u)³', () => {
    const p = frames({ ...moving, easing: 'tense' }, track);
    expect(p[1]!.t).toBeCloseTo(1 - (1 - 1 / 19) ** 3, 12);
  });

  it('alternating: the second hand runs half a repetition behind the first', () => {
    const plan = { ...moving, alternation: 'alternating' as const };
    const first = frames(plan, track, 0);
    const second = frames(plan, track, 1);
    const f = 5;
    expect(first[f]!.offset).toEqual(samplePath(movement, first[f]!.t % 1.000001).offset);
    expect(second[f]!.offset).toEqual(samplePath(movement, (second[f]!.t + 0.5) % 1.000001).offset);
  });

  it('every other time (uneven): the first hand moves in the first half, the second in the second', () => {
    const plan = { ...moving, alternation: 'uneven' as const };
    const first = frames(plan, track, 0);
    const second = frames(plan, track, 1);
    expect(first).toHaveLength(40);
    expect(first[19]!.t).toBe(1);
    expect(second.slice(0, 21).every((x) => x.t === 0)).toBe(true);
    expect(second[39]!.t).toBe(1);
  });
});

describe('contact phases', () => {
  const still = planOf(`M520x540${HAND}S20500500x460`);
  const none = { movements: [], endOffset: [0, 0, 0] as Vec3 };
  it('a single touch: stood off, then touching (2 frames after the movement)', () => {
    expect(frames(still, { ...none, contact: touch(0x205) }).map((x) => x.contact)).toEqual([1, 0]);
  });

  it('a repeated touch: off, on, off, on', () => {
    const plan = { ...still, contacts: [touch(0x206)] };
    expect(frames(plan, { ...none, contact: touch(0x206) }).map((x) => x.contact)).toEqual([1, 0, 1, 0]);
  });

  it('after a movement: no contact phase while the hand moves, then the touch', () => {
    const plan = { ...moving, contacts: [touch(0x205)] };
    const p = frames(plan, { ...track, contact: touch(0x205) });
    expect(p).toHaveLength(22);
    expect(p.slice(0, 20).every((x) => x.contact === undefined && x.along.every((v) => v === 0))).toBe(true);
    expect(p.slice(20).map((x) => x.contact)).toEqual([1, 0]);
  });

  it('brushing and rubbing (CONTACT_KINDS slides) touch on every frame and move along the skin', () => {
    for (const base of [0x20e, 0x211]) {
      const plan = { ...moving, contacts: [touch(base)] };
      const p = frames(plan, { ...track, contact: touch(base) });
      expect(p.every((x) => x.contact === 0)).toBe(true);
      expect(p[10]!.along).toEqual(p[10]!.offset);
      expect(Math.hypot(...p[10]!.along)).toBeGreaterThan(0.01);
    }
  });
});

describe('hand-shape segments', () => {
  const hand = planOf(`M520x540${TWO_HANDS}`).hands.r!;
  const b = { ...hand, base: 0x203 };
  const c = { ...hand, base: 0x1f5 };
  it('one shape: the hand itself', () => {
    expect(shapeSegment(hand, 0.7)).toEqual({ a: hand, b: hand, u: 0 });
  });
  it('a change into two shapes: each takes half the time', () => {
    const changing = { ...hand, then: [b, c] };
    expect(shapeSegment(changing, 0.25)).toMatchObject({ a: changing, b, u: 0.5 });
    const late = shapeSegment(changing, 0.75);
    expect(late.a).toBe(b);
    expect(late.b).toBe(c);
    expect(late.u).toBeCloseTo(0.5, 12);
    expect(shapeSegment(changing, 1).b).toBe(c);
  });
});
