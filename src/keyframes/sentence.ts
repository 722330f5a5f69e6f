// Signs → one clip: neutral → first sign → … → last sign → neutral, with transition frames in each of
// the paper's three cases, and pauses for punctuation. Transitions interpolate each joint's rotation
// by quaternion slerp with ease in/out (default) or each BAP linearly (the paper); FAPs linearly.
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import { jointRotation, writeJointRotation } from '../kinematics/bap-rotation.ts';
import { slerp, type Quat } from '../kinematics/quat.ts';
import { smoothstep } from '../kinematics/vec.ts';
import type { Diagnostic } from '../diagnostic.ts';
import type { SignFrames } from './sign-frames.ts';
import type { Rig } from './rig.ts';

export interface SentenceOptions {
  frameRate: number;
  /** Frames of each transition (neutral → sign, sign → sign, sign → neutral). */
  transitionFrames: number;
  /** Frames a sign's last pose is held before the next transition (0 = the paper: static signs are one frame). */
  holdFrames: number;
  /** Per sign (by index), a hold that replaces holdFrames: fingerspelled letters held as the viewer asks. */
  holds?: readonly (number | undefined)[];
  interpolation: 'slerp' | 'linear';
}

export type Part = { kind: 'sign'; sign: number; frames: SignFrames } | { kind: 'pause'; sign: number; seconds: number };

/** Frames one part adds to a clip: a sign's transition, frames and hold, or a pause.
 * @example partFrames({ kind: 'pause', sign: 0, seconds: 0.4 }, { frameRate: 25, … }) // → 10 */
export function partFrames(p: Part, options: SentenceOptions): number {
  const T = Math.max(0, Math.round(options.transitionFrames));
  if (p.kind === 'pause') return Math.round(p.seconds * options.frameRate);
  return T + p.frames.frames + Math.max(0, Math.round(options.holds?.[p.sign] ?? options.holdFrames));
}

export function assemble(parts: readonly Part[], rig: Rig, options: SentenceOptions, diagnostics: Diagnostic[]): FbaClip {
  const signs = parts.filter((p): p is Extract<Part, { kind: 'sign' }> => p.kind === 'sign');
  const T = Math.max(0, Math.round(options.transitionFrames));
  const holdOf = (sign: number) => Math.max(0, Math.round(options.holds?.[sign] ?? options.holdFrames));
  // Count frames: neutral, then per part its frames (+ hold) and a transition before each sign, a final transition and neutral.
  let total = 1;
  for (const p of parts) total += partFrames(p, options);
  if (signs.length > 0) total += T + 1;
  const bap = new Int32Array(total * BAP_COUNT);
  const fap = new Int32Array(total * FAP_COUNT);
  const spans: FbaClip['spans'] = [];
  let at = 1; // frame 0 is neutral (all zeros)
  const copyRow = (from: Int32Array, fromFrame: number, to: Int32Array, toFrame: number, stride: number) => to.set(from.subarray(fromFrame * stride, (fromFrame + 1) * stride), toFrame * stride);

  const transition = (toBap: Int32Array, toFap: Int32Array, toFrame: number) => {
    // Frames at, …, at+T−1 blend from the frame before `at` to the target row.
    const prev = at - 1;
    const turning = options.interpolation === 'slerp' ? turningJoints(bap, prev, toBap, toFrame, rig) : [];
    for (let i = 0; i < T; i++) {
      const u = (i + 1) / (T + 1);
      blendRow(bap, prev, toBap, toFrame, bap, at + i, u, turning, options.interpolation);
      for (let c = 0; c < FAP_COUNT; c++) {
        const a = fap[prev * FAP_COUNT + c]!;
        const b = toFap[toFrame * FAP_COUNT + c]!;
        fap[(at + i) * FAP_COUNT + c] = Math.round(a + (b - a) * u);
      }
    }
    at += T;
  };

  for (const p of parts) {
    if (p.kind === 'pause') {
      const n = Math.round(p.seconds * options.frameRate);
      for (let i = 0; i < n; i++) {
        copyRow(bap, at - 1, bap, at, BAP_COUNT);
        copyRow(fap, at - 1, fap, at, FAP_COUNT);
        at++;
      }
      continue;
    }
    const f = p.frames;
    transition(f.bap, f.fap, 0);
    const start = at;
    bap.set(f.bap, at * BAP_COUNT);
    fap.set(f.fap, at * FAP_COUNT);
    at += f.frames;
    spans.push({ sign: p.sign, start, end: at });
    for (let i = 0, hold = holdOf(p.sign); i < hold; i++) {
      copyRow(bap, at - 1, bap, at, BAP_COUNT);
      copyRow(fap, at - 1, fap, at, FAP_COUNT);
      at++;
    }
  }
  if (signs.length > 0) {
    const neutralBap = new Int32Array(BAP_COUNT);
    const neutralFap = new Int32Array(FAP_COUNT);
    transition(neutralBap, neutralFap, 0);
    at++; // the closing neutral frame stays zero
  }
  // The rows were counted exactly, so they are returned as they are (a copy only if not).
  const rows = (values: Int32Array, stride: number) => (values.length === at * stride ? values : values.slice(0, at * stride));
  return { frameRate: options.frameRate, frameCount: at, bap: rows(bap, BAP_COUNT), bapMask: movingColumns(bap, BAP_COUNT), fap: rows(fap, FAP_COUNT), fapMask: movingColumns(fap, FAP_COUNT), spans, diagnostics };
}

/** 1 per column that is not zero in some row (rows of `stride` values). */
function movingColumns(values: Int32Array, stride: number): Uint8Array {
  const mask = new Uint8Array(stride);
  for (let o = 0; o < values.length; o += stride) for (let c = 0; c < stride; c++) if (values[o + c] !== 0) mask[c] = 1;
  return mask;
}

/** A joint a transition turns: its BAP columns and its rotations at both ends. */
interface Turning {
  baps: Rig['driven'][number]['baps'];
  from: Readonly<Quat>;
  to: Readonly<Quat>;
}

/** The driven joints not at rest on both sides of a transition (the rest blend linearly to zeros),
 * with their two rotations: the same for every frame of the transition, so read once. */
function turningJoints(a: Int32Array, aFrame: number, b: Int32Array, bFrame: number, rig: Rig): Turning[] {
  const rowA = a.subarray(aFrame * BAP_COUNT, (aFrame + 1) * BAP_COUNT);
  const rowB = b.subarray(bFrame * BAP_COUNT, (bFrame + 1) * BAP_COUNT);
  const turning: Turning[] = [];
  for (const d of rig.driven) {
    if (still(rowA, d.baps) && still(rowB, d.baps)) continue;
    turning.push({ baps: d.baps, from: jointRotation(rowA, 0, d.baps), to: jointRotation(rowB, 0, d.baps) });
  }
  return turning;
}

const still = (row: Int32Array, baps: Turning['baps']) => {
  const { x, y, z } = baps.column;
  return (x < 0 || row[x] === 0) && (y < 0 || row[y] === 0) && (z < 0 || row[z] === 0);
};

/** One blended BAP row: per joint slerp of the two rotations (eased), or linear per BAP. */
function blendRow(a: Int32Array, aFrame: number, b: Int32Array, bFrame: number, out: Int32Array, outFrame: number, u: number, turning: readonly Turning[], mode: 'slerp' | 'linear') {
  const ao = aFrame * BAP_COUNT;
  const bo = bFrame * BAP_COUNT;
  const oo = outFrame * BAP_COUNT;
  if (mode === 'linear') {
    for (let c = 0; c < BAP_COUNT; c++) out[oo + c] = Math.round(a[ao + c]! + (b[bo + c]! - a[ao + c]!) * u);
    return;
  }
  const e = smoothstep(u);
  // Translations and joints the avatar lacks blend linearly; the rest by slerp.
  for (let c = 0; c < BAP_COUNT; c++) out[oo + c] = Math.round(a[ao + c]! + (b[bo + c]! - a[ao + c]!) * e);
  for (const t of turning) writeJointRotation(slerp(t.from, t.to, e), t.baps, out, oo);
}
