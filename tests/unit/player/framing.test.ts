// The Front camera that follows the signs (src/player/framing.ts): how far it moves to hold points,
// and its path over a clip. Units: metres, humanoid frame (+y up, the camera looks along −z).
import { describe, expect, it } from 'vitest';
import { FollowPath, shiftToHold, type PresetView } from '../../../src/player/framing.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

// A camera 2 m in front of the box centred at 1.4 m, looking straight at it: the picture is
// ±tan(15°)·2 m = ±0.536 m about 1.4 m at the box's depth.
const VIEW: PresetView = { fov: 30, position: [0, 1.4, 2.1], target: [0, 1.4, 0.1] };
const HALF = Math.tan(Math.PI / 12) * 2 * 0.97; // with the 3 % edge

describe('shiftToHold', () => {
  it('does not move for points already in the picture', () => {
    expect(shiftToHold(VIEW, [0, 1.4, 0.1, 0.2, 1.0, 0.1, -0.2, 1.8, 0.1])).toBe(0);
  });
  it('moves down just enough for a point under the bottom edge, up for one over the top', () => {
    expect(shiftToHold(VIEW, [0, 1.4 - HALF - 0.1, 0.1])).toBeCloseTo(-0.1, 6);
    expect(shiftToHold(VIEW, [0, 1.4 + HALF + 0.05, 0.1])).toBeCloseTo(0.05, 6);
  });
  it('a point nearer the camera needs less of a move: the picture is smaller there', () => {
    const near = shiftToHold(VIEW, [0, 1.4 - HALF - 0.1, 0.6]);
    expect(near).toBeLessThan(-0.1);
  });
  it('when the points cannot all fit, the highest are kept', () => {
    const top = 1.4 + HALF + 0.05;
    const s = shiftToHold(VIEW, [0, top, 0.1, 0, 1.4 - HALF - 0.5, 0.1]);
    expect(s).toBeCloseTo(0.05, 6);
  });
});

describe('FollowPath', () => {
  // Two signs: a flat hand in front of the stomach, then one at the forehead (ASL "father").
  const signs = parseNotation('M560x620S2ff00482x483S15a00493x551 AS14c20S20600S30007M539x518S30007482x483S14c20516x468S20600491x471').signs;
  const clip = synthesize(signs, { skeleton: DEFAULT_SKELETON });
  // A small picture (±0.2 m about the chest), so that both signs need it to move.
  const small: PresetView = { fov: 30, position: [0, 1.3, 0.1 + 0.2 / Math.tan(Math.PI / 12)], target: [0, 1.3, 0.1] };
  const path = new FollowPath(clip, DEFAULT_SKELETON, small, []).all();
  const [low, high] = clip.spans;

  it('holds still over each sign, the low one lower, and rests at 0 at both ends', () => {
    for (const s of [low!, high!]) for (let f = s.start; f < s.end; f++) expect(path[f]).toBe(path[s.start]);
    expect(path[low!.start]!).toBeLessThan(-0.05);
    expect(path[high!.start]!).toBeGreaterThan(0.05);
    expect(path[0]).toBe(0);
    expect(path[clip.frameCount - 1]).toBe(0);
  });
  it('glides between signs without a jump (smoothstep: no step larger than 1.5 × the mean)', () => {
    const from = low!.end - 1;
    const to = high!.start;
    const mean = Math.abs(path[to]! - path[from]!) / (to - from);
    for (let f = from; f < to; f++) {
      expect(path[f + 1]!).toBeGreaterThanOrEqual(path[f]!);
      expect(path[f + 1]! - path[f]!).toBeLessThanOrEqual(1.5 * mean + 1e-6);
    }
  });
  it('is worked out as frames ask: the first frame (at rest) poses no hand, a sign is posed once, when a frame first needs it', () => {
    let reads = 0;
    const counted = new Proxy(DEFAULT_SKELETON, { get: (target, key, receiver) => (key === 'sites' && reads++, Reflect.get(target, key, receiver)) });
    const lazy = new FollowPath(clip, counted, small, []);
    expect(low!.start).toBeGreaterThan(0); // synthesized clips start at rest
    expect(lazy.at(0)).toBe(0);
    expect(reads, 'the first frame').toBe(0);
    lazy.at(1); // the glide into the first sign
    const first = reads;
    expect(first).toBeGreaterThan(0);
    for (let f = 1; f < low!.end; f++) lazy.at(f);
    expect(reads, 'the first sign posed once').toBe(first);
    lazy.at(low!.end); // the glide from it to the second
    expect(reads).toBeGreaterThan(first);
    // Asked in any order, the same shift at every frame as the whole path at once.
    const again = new FollowPath(clip, DEFAULT_SKELETON, small, []);
    for (let f = clip.frameCount - 1; f >= 0; f -= 3) expect(again.at(f)).toBe(path[f]);
    expect(again.all()).toEqual(path);
    expect(again.at(-5)).toBe(path[0]);
    expect(again.at(clip.frameCount + 5)).toBe(path[clip.frameCount - 1]);
  });
});
