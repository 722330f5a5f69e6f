// The paper's rules (Papadogiorgaki et al., §2.2–2.3), one test each, read as the paper states them.
import { describe, expect, it } from 'vitest';
import { parseNotation } from '../../../src/notation/index.ts';
import { synthesize, type SynthesisOptions } from '../../../src/keyframes/synthesize.ts';
import { placeKeyframes } from '../../../src/keyframes/timing.ts';
import { JOINT_BAPS, jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { angleBetween } from '../../../src/kinematics/quat.ts';

const paper: SynthesisOptions = { holdFrames: 0, multiplier: 10 };
const clipOf = (fsw: string, options: SynthesisOptions = paper) => synthesize(parseNotation(fsw).signs, options);
const signFrames = (fsw: string, options: SynthesisOptions = paper) => {
  const span = clipOf(fsw, options).spans[0]!;
  return span.end - span.start;
};

// A right flat hand, palm toward the signer, in front of the chest, and arrows written beside it.
const HAND = 'S15a00490x480';
const UP = 'S22a00500x520'; // wall plane, straight, small: k = 1
const UP_DOUBLE = 'S22f00500x520'; // wall plane, double straight: k = 2

describe('static gestures', () => {
  it('a sign with no movement, contact or timing symbol is one frame', () => {
    expect(signFrames(`M520x520${HAND}`)).toBe(1);
  });
});

describe('dynamic gestures: N = k·D·P', () => {
  it('one movement symbol at normal speed: N = k · 2 · P', () => {
    expect(signFrames(`M520x540${HAND}${UP}`)).toBe(1 * 2 * 10);
    expect(signFrames(`M520x540${HAND}${UP_DOUBLE}`)).toBe(2 * 2 * 10);
  });

  it('P is the multiplier', () => {
    expect(signFrames(`M520x540${HAND}${UP}`, { ...paper, multiplier: 6 })).toBe(1 * 2 * 6);
  });

  it('slow motion is D = 3 (3/2 of normal), fast D = 1 (1/2 of normal)', () => {
    const normal = signFrames(`M520x540${HAND}${UP}`);
    expect(signFrames(`M520x540${HAND}${UP}S2f800520x500`)).toBe((normal * 3) / 2);
    expect(signFrames(`M520x540${HAND}${UP}S2f700520x500`)).toBe(normal / 2);
  });

  it('several movement symbols: the maximum of their frame counts', () => {
    expect(signFrames(`M520x540${HAND}${UP}${UP_DOUBLE.replace('500x520', '470x520')}`)).toBe(2 * 2 * 10);
  });

  it('a contact symbol adds 2 frames (single) or 4 (double or multiple)', () => {
    const base = signFrames(`M520x540${HAND}${UP}`);
    expect(signFrames(`M520x540${HAND}${UP}S20500500x470`)).toBe(base + 2);
    expect(signFrames(`M520x540${HAND}${UP}S20600500x470`)).toBe(base + 4);
    expect(signFrames(`M520x520${HAND}S20500500x470`)).toBe(2);
  });

  it('uneven alternation ("every other time", S2FD) doubles: N = 2·k·D·P', () => {
    const two = 'M540x540S15a00460x480S15a08510x480S22a00470x520S22a10520x520';
    expect(signFrames(`${two}S2fd00500x460`)).toBe(2 * signFrames(two));
  });

  it('uneven alternation: first one hand moves while the other is still, then the other', () => {
    const clip = clipOf('M540x540S15a00460x480S15a08510x480S22a00470x520S22a10520x520S2fd00500x460');
    const { start, end } = clip.spans[0]!;
    const half = start + (end - start) / 2;
    const rShoulder = 33 - 1; // r_shoulder_flexion column
    const lShoulder = 32 - 1;
    const at = (f: number, c: number) => clip.bap[f * 186 + c]!;
    // First half: the right shoulder changes, the left holds; second half the reverse.
    expect(at(half - 1, rShoulder)).not.toBe(at(start, rShoulder));
    expect(at(half - 1, lShoulder)).toBe(at(start, lShoulder));
    expect(at(end - 1, rShoulder)).toBe(at(half, rShoulder));
    expect(at(end - 1, lShoulder)).not.toBe(at(half, lShoulder));
  });
});

describe('hand shape changes', () => {
  it('two shapes of one hand, the later written below: the fingers go from the first to the second', () => {
    const clip = clipOf('M530x560S20300490x470S14c00490x520'); // fist, then open spread hand
    const { start, end } = clip.spans[0]!;
    expect(end - start).toBe(1 * 2 * 10);
    const indexFlexion = 162 - 1; // r_index1_flexion
    expect(clip.bap[start * 186 + indexFlexion]!).toBeGreaterThan(100_000);
    // …and ends as the open hand alone is made (its straight index, fitted on the avatar's hand).
    const open = clipOf('M520x520S14c00490x480');
    expect(clip.bap[(end - 1) * 186 + indexFlexion]!).toBe(open.bap[open.spans[0]!.start * 186 + indexFlexion]!);
    expect(Math.abs(clip.bap[(end - 1) * 186 + indexFlexion]!)).toBeLessThan(50_000);
  });
});

describe('facial animation (§2.3)', () => {
  it('FAP key frames go every step = (N − 1)/(n − 1) frames (the paper\'s N/(n−1) on frames 0…N−1)', () => {
    expect(placeKeyframes(3, 21)).toEqual([0, 10, 20]);
    expect(placeKeyframes(2, 20)).toEqual([0, 19]);
    expect(placeKeyframes(1, 5)).toEqual([0]);
  });

  it('the FAP sequence has exactly as many frames as the BAP sequence, at the same frame rate', () => {
    const clip = clipOf(`M540x540${HAND}${UP}S30a00482x482`);
    expect(clip.fap.length / 68).toBe(clip.frameCount);
    expect(clip.bap.length / 186).toBe(clip.frameCount);
  });

  it('facial FAPs rise over the sign and are interpolated linearly between key frames', () => {
    const clip = clipOf(`M540x540${HAND}${UP}S30a00482x482`); // eyebrows raised
    expect(clip.fapMask.slice(30, 36).some((m) => m === 1)).toBe(true);
    const { start, end } = clip.spans[0]!;
    const brow = (f: number) => clip.fap[f * 68 + 30]!; // raise_l_i_eyebrow, FAP 31
    expect(brow(end - 1)).toBeGreaterThan(0);
    for (let f = start + 1; f < end; f++) expect(Math.abs(brow(f) - brow(f - 1))).toBeLessThanOrEqual(Math.abs(brow(end - 1) - brow(start)) + 1);
  });
});

describe('sentences: neutral → sign → … → neutral', () => {
  const two = `M520x540${HAND}${UP} M520x520S14c20490x480`;
  const options = { ...paper, transitionFrames: 6 };

  it('(a) from the neutral position to the first frame of the first sign', () => {
    const clip = clipOf(two, options);
    expect([...clip.bap.subarray(0, 186)].every((v) => v === 0)).toBe(true);
    expect(clip.spans[0]!.start).toBe(1 + 6);
  });

  it('(b) from the end frame of one sign to the start frame of the next', () => {
    const clip = clipOf(two, options);
    const [a, b] = clip.spans;
    expect(b!.start - a!.end).toBe(6);
    // The shoulder turns along the shortest arc between the two poses (slerp): the middle frame
    // lies on the geodesic, so its angles to both ends add up to the whole turn.
    const shoulder = JOINT_BAPS.get('r_shoulder')!;
    const q = (f: number) => jointRotation(clip.bap, f * 186, shoulder);
    const before = q(a!.end - 1);
    const after = q(b!.start);
    const mid = q(a!.end + 2);
    expect(angleBetween(before, mid) + angleBetween(mid, after)).toBeCloseTo(angleBetween(before, after), 3);
    expect(angleBetween(before, after)).toBeGreaterThan(0.05);
  });

  it('(c) from the end frame of the last sign back to the neutral position', () => {
    const clip = clipOf(two, options);
    const last = clip.frameCount - 1;
    expect([...clip.bap.subarray(last * 186, (last + 1) * 186)].every((v) => v === 0)).toBe(true);
    expect(last - clip.spans[1]!.end).toBe(6);
  });

  it('linear interpolation (the paper) and slerp with ease (default) give the same end points', () => {
    const linear = clipOf(two, { ...options, interpolation: 'linear' });
    const slerp = clipOf(two, options);
    expect(linear.frameCount).toBe(slerp.frameCount);
    const f = linear.spans[1]!.start;
    expect(linear.bap.subarray(f * 186, f * 186 + 186)).toEqual(slerp.bap.subarray(f * 186, f * 186 + 186));
  });

  it('a sign can be held longer than the others (fingerspelled letters held as the viewer asks)', () => {
    const clip = clipOf(two, { ...options, holdFrames: 2, holds: [undefined, 15] });
    const plain = clipOf(two, { ...options, holdFrames: 2 });
    expect(clip.frameCount - plain.frameCount).toBe(13);
    expect(clip.spans[1]!.start - clip.spans[0]!.end).toBe(plain.spans[1]!.start - plain.spans[0]!.end);
  });

  it('a sign that fails (here a malformed sign object from a caller) costs only itself: a diagnostic and the rest of the clip', () => {
    const [a, b] = parseNotation(two).signs;
    const broken = { lane: 'M', max: [500, 500], symbols: null } as unknown as NonNullable<typeof a>;
    const clip = synthesize([a!, broken, b!], options);
    expect(clip.spans.map((s) => s.sign)).toEqual([0, 2]);
    const failed = clip.diagnostics.find((d) => d.code === 'synth.failed');
    expect(failed?.sign).toBe(1); // the second sign, 0-based
    expect(failed?.message).toMatch(/^could not be animated/);
  });

  it('punctuation is a pause, not a sign', () => {
    const clip = clipOf(`M520x540${HAND}${UP} S38700463x496 M520x520S14c20490x480`, options);
    expect(clip.spans.map((s) => s.sign)).toEqual([0, 2]);
    expect(clip.spans[1]!.start - clip.spans[0]!.end).toBeGreaterThan(6);
  });

  it('a sign that cannot be animated yields a diagnostic and the rest of the clip', () => {
    const clip = clipOf(`M520x540${HAND}${UP} M520x520S37e00490x480`, options);
    expect(clip.spans).toHaveLength(2);
    expect(clip.diagnostics.some((d) => d.code === 'synth.not-animated' && d.message.includes('S37e00'))).toBe(true);
  });
});
