// Signs → one clip: neutral → first sign → … → last sign → neutral, with transition frames in each of
// the paper's three cases, and pauses for punctuation. Transitions interpolate each joint's rotation
// by quaternion slerp with ease in/out (default) or each BAP linearly (the paper); FAPs linearly.
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import { jointRotation, writeJointRotation } from '../kinematics/bap-rotation.ts';
import { slerpArc, slerpAt, type Quat, type SlerpArc } from '../kinematics/quat.ts';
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
  // Rows are copied within the clip (copyWithin: no view objects for a hold's every frame).
  const repeatRow = () => {
    bap.copyWithin(at * BAP_COUNT, (at - 1) * BAP_COUNT, at * BAP_COUNT);
    fap.copyWithin(at * FAP_COUNT, (at - 1) * FAP_COUNT, at * FAP_COUNT);
    at++;
  };

  const transition = (toBap: Int32Array, toFap: Int32Array) => {
    // Frames at, …, at+T−1 blend from the frame before `at` to the target row (row 0 of toBap/toFap).
    const prev = at - 1;
    const slerp = options.interpolation === 'slerp';
    const turning = slerp ? turningJoints(bap, prev, toBap, rig) : [];
    // Columns equal at both ends keep their value on every frame (a + (b − a)·u = a): the row before
    // is copied and only the others are blended; a turning joint's columns are written by its slerp.
    const bapColumns = changingColumns(bap, prev, toBap, BAP_COUNT, turning);
    const fapColumns = changingColumns(fap, prev, toFap, FAP_COUNT, []);
    for (let i = 0; i < T; i++) {
      const u = (i + 1) / (T + 1);
      blendRow(bap, prev, toBap, bap, at + i, slerp ? smoothstep(u) : u, bapColumns, turning);
      fap.copyWithin((at + i) * FAP_COUNT, prev * FAP_COUNT, (prev + 1) * FAP_COUNT);
      for (const c of fapColumns) {
        const a = fap[prev * FAP_COUNT + c]!;
        const b = toFap[c]!;
        fap[(at + i) * FAP_COUNT + c] = Math.round(a + (b - a) * u);
      }
    }
    at += T;
  };

  for (const p of parts) {
    if (p.kind === 'pause') {
      for (let i = 0, n = Math.round(p.seconds * options.frameRate); i < n; i++) repeatRow();
      continue;
    }
    const f = p.frames;
    transition(f.bap, f.fap);
    const start = at;
    bap.set(f.bap, at * BAP_COUNT);
    fap.set(f.fap, at * FAP_COUNT);
    at += f.frames;
    spans.push({ sign: p.sign, start, end: at });
    for (let i = 0, hold = holdOf(p.sign); i < hold; i++) repeatRow();
  }
  if (signs.length > 0) {
    const neutralBap = new Int32Array(BAP_COUNT);
    const neutralFap = new Int32Array(FAP_COUNT);
    transition(neutralBap, neutralFap);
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

/** A joint a transition turns: its BAP columns and the arc between its rotations at both ends. */
interface Turning {
  baps: Rig['driven'][number]['baps'];
  arc: SlerpArc;
}

/** The driven joints not at rest on both sides of a transition (the rest blend linearly to zeros),
 * with the arc between their two rotations: the same for every frame of the transition, so made
 * once. `b` is the target row (its row 0). */
function turningJoints(a: Int32Array, aFrame: number, b: Int32Array, rig: Rig): Turning[] {
  const rowA = a.subarray(aFrame * BAP_COUNT, (aFrame + 1) * BAP_COUNT);
  const turning: Turning[] = [];
  for (const d of rig.driven) {
    if (still(rowA, d.baps) && still(b, d.baps)) continue;
    turning.push({ baps: d.baps, arc: slerpArc(jointRotation(rowA, 0, d.baps), jointRotation(b, 0, d.baps)) });
  }
  return turning;
}

const still = (row: Int32Array, baps: Turning['baps']) => {
  const { x, y, z } = baps.column;
  return (x < 0 || row[x] === 0) && (y < 0 || row[y] === 0) && (z < 0 || row[z] === 0);
};

/** The columns (of `stride`) that differ between row `aFrame` of a and row 0 of b, but those of the
 * turning joints. */
function changingColumns(a: Int32Array, aFrame: number, b: Int32Array, stride: number, turning: readonly Turning[]): number[] {
  const ao = aFrame * stride;
  const skip = new Uint8Array(stride);
  for (const t of turning) for (const c of [t.baps.column.x, t.baps.column.y, t.baps.column.z]) if (c >= 0) skip[c] = 1;
  const columns: number[] = [];
  for (let c = 0; c < stride; c++) if (!skip[c] && a[ao + c] !== b[c]) columns.push(c);
  return columns;
}

/** Slerp's scratch rotation. */
const BLENDED: Quat = [0, 0, 0, 0];

/** One blended BAP row over the row before (copied): the changing `columns` linearly by `e`, each
 * turning joint by slerp along its arc (with the eased `e`; slerp mode only has turning joints). */
function blendRow(a: Int32Array, aFrame: number, b: Int32Array, out: Int32Array, outFrame: number, e: number, columns: readonly number[], turning: readonly Turning[]) {
  const ao = aFrame * BAP_COUNT;
  const oo = outFrame * BAP_COUNT;
  out.copyWithin(oo, ao, ao + BAP_COUNT);
  // Translations and joints the avatar lacks blend linearly; the rest by slerp.
  for (const c of columns) out[oo + c] = Math.round(a[ao + c]! + (b[c]! - a[ao + c]!) * e);
  for (const t of turning) writeJointRotation(slerpAt(BLENDED, t.arc, e), t.baps, out, oo);
}
