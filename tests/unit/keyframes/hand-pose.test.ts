// hand-pose.ts alone: the finger BAPs of a frame (shapes fitted to the skeleton and blended, finger
// movements' flexion added on the flexion joints only, within limits) and the hand as written.
import { describe, expect, it } from 'vitest';
import { handGoal, writeFingers } from '../../../src/keyframes/hand-pose.ts';
import { fittedHandshape } from '../../../src/keyframes/hand-closure.ts';
import type { Progress } from '../../../src/keyframes/hand-progress.ts';
import { handshapeBapIds } from '../../../src/interpret/handshape.ts';
import { BAPS } from '../../../tables/bap.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { add, scale, unit, type Vec3 } from '../../../src/kinematics/vec.ts';
import { HAND, planOf, skeleton } from './sign-parts.ts';

const flat = planOf(`M520x540${HAND}`).hands.r!;
const fist = { ...planOf('M520x540S20300490x480').hands.r!, finger: [1, 0, 0] as Vec3, palm: [0, 0, -1] as Vec3 };
const changing = { ...flat, then: [fist] };
const progress = (shape: number, fingers = 0): Progress => ({ t: shape, shape, offset: [0.01, 0.02, 0.03], turn: 0, fingers, along: [0, 0, 0], endOffset: [0, 0, 0] });
const ids = handshapeBapIds('r');
const name = new Map<number, string>(BAPS.map((b) => [b.id, b.name]));
const row = (hand: typeof flat, p: Progress) => {
  const bap = new Int32Array(2 * BAP_COUNT).fill(-7);
  writeFingers(skeleton, hand, p, bap, BAP_COUNT, 'r');
  return bap;
};

describe('writeFingers', () => {
  const a = fittedHandshape(skeleton, flat.base, 'r')!;
  const b = fittedHandshape(skeleton, fist.base, 'r')!;

  it("writes the fitted shape's values into the given row only", () => {
    const bap = row(flat, progress(0));
    ids.forEach((id, k) => expect(bap[BAP_COUNT + id - 1]).toBe(a[k]));
    expect(bap.subarray(0, BAP_COUNT).every((v) => v === -7)).toBe(true);
  });

  it('blends the shapes of a change by its progress', () => {
    const bap = row(changing, progress(0.5));
    expect(ids.some((_, k) => a[k] !== b[k])).toBe(true);
    ids.forEach((id, k) => expect(bap[BAP_COUNT + id - 1]).toBe(Math.round(a[k]! + (b[k]! - a[k]!) * 0.5)));
  });

  it('finger movements add flexion on the finger flexion joints only, kept within −0.3 … 1.6 rad', () => {
    const bap = row(flat, progress(0, 0.5));
    let flexions = 0;
    ids.forEach((id, k) => {
      const n = name.get(id)!;
      const flexion = n.endsWith('_flexion') && !n.includes('thumb') && !n.includes('0_');
      if (flexion) flexions++;
      expect(bap[BAP_COUNT + id - 1]).toBe(flexion ? Math.max(-0.3e5, Math.min(1.6e5, a[k]! + 0.5e5)) : a[k]);
    });
    expect(flexions).toBe(12);
    const curled = row(flat, progress(0, 5));
    ids.forEach((id) => expect(curled[BAP_COUNT + id - 1]!).toBeLessThanOrEqual(1.6e5));
  });

  it('a shape the table lacks leaves the row as it was', () => {
    expect(row({ ...flat, base: 0x2ff }, progress(0)).every((v) => v === -7)).toBe(true);
  });
});

describe('handGoal', () => {
  it('the written place moved by the path offset; finger and palm blended between the shapes and unit', () => {
    const g = handGoal(changing, progress(0.5));
    expect(g.at).toEqual(add(flat.at, [0.01, 0.02, 0.03]));
    expect(g.finger).toEqual(unit(add(scale(flat.finger, 0.5), scale(fist.finger, 0.5))));
    expect(g.palm).toEqual(unit(add(scale(flat.palm, 0.5), scale(fist.palm, 0.5))));
    expect(handGoal(changing, progress(0)).finger).toEqual(unit(flat.finger));
  });
});
