// face-trunk.ts alone: a sign's frame count with face and trunk key frames, their placement every
// step frames with linear interpolation between, the face's head BAPs over the trunk's, and which
// symbols it reports as not animated.
import { describe, expect, it } from 'vitest';
import { faceAndTrunkRows, mergeBap, placeSparse } from '../../../src/keyframes/face-trunk.ts';
import { signTiming } from '../../../src/keyframes/timing.ts';
import { faceKeyframes } from '../../../src/interpret/face.ts';
import { BAP_COUNT, FAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { HAND, UP, planOf } from './sign-parts.ts';

describe('placeSparse', () => {
  it('puts n key frames every (frames − 1)/(n − 1) frames and interpolates each id linearly; an id a key lacks is 0 there', () => {
    const rows = new Int32Array(21 * 3);
    placeSparse([new Map([[1, 0], [3, 30]]), new Map([[1, 100]]), new Map([[1, -50]])], rows, 3, 21);
    const id1 = Array.from({ length: 21 }, (_, f) => rows[f * 3]!);
    expect([id1[0], id1[5], id1[10], id1[15], id1[20]]).toEqual([0, 50, 100, 25, -50]);
    expect([rows[0 * 3 + 2], rows[5 * 3 + 2], rows[10 * 3 + 2]]).toEqual([30, 15, 0]);
    expect(Array.from({ length: 21 }, (_, f) => rows[f * 3 + 1])).toEqual(Array(21).fill(0));
  });

  it('one key frame holds over the whole sign', () => {
    const rows = new Int32Array(5);
    placeSparse([new Map([[1, 7]])], rows, 1, 5);
    expect([...rows]).toEqual([7, 7, 7, 7, 7]);
  });
});

describe('mergeBap', () => {
  it("the face's head BAPs win over the trunk's; the shorter list holds its last key", () => {
    const merged = mergeBap([{ bap: new Map([[1, 10]]) }], [{ bap: new Map([[1, 1], [2, 2]]) }, { bap: new Map([[2, 5]]) }]);
    expect(merged.map((m) => Object.fromEntries(m))).toEqual([{ 1: 10, 2: 2 }, { 1: 10, 2: 5 }]);
  });
});

describe('faceAndTrunkRows', () => {
  // S31800: a face symbol of 7 key frames (fill 0, rotation 0).
  const face = planOf('M520x540S31800482x483');
  const keys = faceKeyframes(face.face).keyframes.length;

  it('a still hand with a face of n key frames gets (n − 1)·P + 1 frames, BAP and FAP rows alike', () => {
    expect(keys).toBe(7);
    const rows = faceAndTrunkRows(face, signTiming(face, 10), 10, 0);
    expect(rows.frames).toBe(61);
    expect(rows.bap.length).toBe(61 * BAP_COUNT);
    expect(rows.fap.length).toBe(61 * FAP_COUNT);
    expect(faceAndTrunkRows(face, signTiming(face, 4), 4, 0).frames).toBe(25);
  });

  it('the key frames land on the rows every (frames − 1)/(n − 1) frames', () => {
    const rows = faceAndTrunkRows(face, signTiming(face, 10), 10, 0);
    const kf = faceKeyframes(face.face).keyframes;
    kf.forEach((k, i) => {
      for (const [id, v] of k.fap) expect(rows.fap[i * 10 * FAP_COUNT + id - 1]).toBe(v);
    });
  });

  it('a moving hand keeps its own frame count when it is longer', () => {
    const plan = { ...planOf(`M520x540${HAND}${UP}`), face: face.face };
    expect(faceAndTrunkRows(plan, { movement: 80, contact: 0, total: 80, k: 4 }, 10, 0).frames).toBe(80);
  });

  it('reports face symbols that move nothing, but not those the plan read as places', () => {
    const circle = planOf('M520x540S2ff00482x483');
    expect(circle.places.map((p) => p.key)).toEqual(['S2ff00']);
    expect(faceAndTrunkRows(circle, signTiming(circle, 10), 10, 3).diagnostics).toEqual([]);
    const unplaced = faceAndTrunkRows({ ...circle, places: [] }, signTiming(circle, 10), 10, 3).diagnostics;
    expect(unplaced).toMatchObject([{ severity: 'warning', code: 'synth.not-animated', sign: 3 }]);
    expect(unplaced[0]!.message).toMatch(/^S2ff00 not animated: the head circle/);
  });
});
