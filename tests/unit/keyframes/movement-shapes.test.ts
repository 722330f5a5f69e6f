// The movement shape table (tables/movements.ts MOVEMENT_SHAPES) against what reads it: every
// shape is used by a symbol row; a finger movement's sampler moves only the fingers and the others
// never do; interpret gives a finger movement to every hand present, another by its arrow's fill.
import { describe, expect, it } from 'vitest';
import { MOVEMENTS, MOVEMENT_SHAPES } from '../../../tables/movements.ts';
import { samplePath } from '../../../src/keyframes/paths.ts';
import { HAND, TWO_HANDS, UP, planOf } from './sign-parts.ts';

const written = planOf(`M520x540${HAND}${UP}`).movements[0]!;
const times = Array.from({ length: 21 }, (_, i) => i / 20);

describe('MOVEMENT_SHAPES', () => {
  it('every shape is used by a movement symbol', () => {
    const used = new Set([...MOVEMENTS.values()].map((r) => r.shape));
    expect(Object.keys(MOVEMENT_SHAPES).filter((s) => !used.has(s as never))).toEqual([]);
  });

  it("a finger movement's path moves only the fingers; any other moves the hand or turns it, never the fingers", () => {
    const wrong: string[] = [];
    for (const [base, row] of MOVEMENTS) {
      if (row.k === 0) continue;
      const samples = times.map((t) => samplePath({ ...written, row }, t));
      const fingers = samples.some((s) => Math.abs(s.fingers) > 1e-3);
      const hand = samples.some((s) => Math.hypot(...s.offset) > 1e-3 || Math.abs(s.turn) > 1e-3);
      const isFinger = MOVEMENT_SHAPES[row.shape].fingers;
      if (isFinger ? !fingers || hand : fingers || !hand) wrong.push(`S${base.toString(16)} ${row.shape}`);
    }
    expect(wrong).toEqual([]);
  });
});

describe('which hands a movement moves', () => {
  it('a finger movement (S216 squeeze), drawn for the right hand: both hands present squeeze', () => {
    expect(planOf(`M540x540${TWO_HANDS}S21600495x520`).movements[0]!.hands.sort()).toEqual(['l', 'r']);
  });
  it('a straight arrow with fill 0: the right hand only', () => {
    expect(planOf(`M540x540${TWO_HANDS}S22a00495x520`).movements[0]!.hands).toEqual(['r']);
  });
});
