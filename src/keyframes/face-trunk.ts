// A sign's rows before the hands are made: how many frames it has, and its face and trunk key
// frames placed on the BAP timeline (the paper's step rule) and interpolated linearly in between,
// so BAP and FAP frame counts are always equal.
import { BAP_COUNT, FAP_COUNT } from '../mpeg4/clip.ts';
import type { SignPlan } from '../interpret/plan.ts';
import { faceKeyframes } from '../interpret/face.ts';
import { bodyKeyframes } from '../interpret/body.ts';
import { placeKeyframes, type SignTiming } from './timing.ts';
import type { Diagnostic } from '../diagnostic.ts';

export interface SignRows {
  frames: number;
  bap: Int32Array; // frames × 186
  fap: Int32Array; // frames × 68
  /** The BAP ids the face and trunk key frames write (every other BAP is 0 on every row). */
  bapIds: ReadonlySet<number>;
  /** The face and trunk symbols that move nothing, as diagnostics. */
  diagnostics: Diagnostic[];
}

/** A symbol the synthesis does not animate, as the warning it reports. */
export const notAnimated = (s: { key: string; reason: string }, sign: number): Diagnostic => ({ severity: 'warning', code: 'synth.not-animated', sign, message: `${s.key} not animated: ${s.reason}` });

/** Frames per key-frame step (the paper's P) is `multiplier`; the hands' frames are `timing.total`. */
export function faceAndTrunkRows(plan: SignPlan, timing: SignTiming, multiplier: number, signIndex: number): SignRows {
  const face = faceKeyframes(plan.face);
  const trunk = bodyKeyframes(plan.body);
  // A face or body animation of several key frames needs time even on a still hand: P frames per
  // key-frame step (past the paper, where a static sign is one frame and a blink would be lost).
  const keys = Math.max(face.keyframes.length, trunk.keyframes.length);
  const n = Math.max(timing.total, keys > 1 ? (keys - 1) * multiplier + 1 : 1);
  const bap = new Int32Array(n * BAP_COUNT);
  const fap = new Int32Array(n * FAP_COUNT);
  // The face and trunk tables do not move anything for place symbols (head circle, ears, limbs …):
  // the plan has read them as places.
  const placed = new Set(plan.places.map((p) => p.key));
  const diagnostics = [...face.notAnimated, ...trunk.notAnimated].filter((s) => !placed.has(s.key)).map((s) => notAnimated(s, signIndex));
  placeSparse(face.keyframes.map((k) => k.fap), fap, FAP_COUNT, n);
  const bapIds = placeSparse(mergeBap(face.keyframes, trunk.keyframes), bap, BAP_COUNT, n);
  return { frames: n, bap, fap, bapIds, diagnostics };
}

/** Places sparse key frames (value by 1-based id) every step frames and interpolates linearly
 * between them. Returns the ids written (the other values of `rows` are left as they are). */
export function placeSparse(keys: Map<number, number>[], rows: Int32Array, stride: number, frames: number): ReadonlySet<number> {
  const ids = new Set<number>();
  if (keys.length === 0) return ids;
  const at = placeKeyframes(keys.length, frames);
  for (const k of keys) for (const id of k.keys()) ids.add(id);
  for (const id of ids) {
    for (let i = 0; i < keys.length; i++) {
      const a = keys[i]!.get(id) ?? 0;
      const b = keys[Math.min(i + 1, keys.length - 1)]!.get(id) ?? 0;
      const from = at[i]!;
      const to = i + 1 < keys.length ? at[i + 1]! : frames - 1;
      for (let f = from; f <= to; f++) {
        const u = to === from ? 0 : (f - from) / (to - from);
        rows[f * stride + id - 1] = Math.round(a + (b - a) * u);
      }
    }
  }
  return ids;
}

/** The face's head BAPs over the trunk's, key frame by key frame (the shorter list holds its last). */
export function mergeBap(face: { bap: Map<number, number> }[], body: { bap: Map<number, number> }[]): Map<number, number>[] {
  const n = Math.max(face.length, body.length);
  const pick = (list: { bap: Map<number, number> }[], i: number) => list[Math.min(i, list.length - 1)]?.bap ?? new Map<number, number>();
  return Array.from({ length: n }, (_, i) => new Map([...pick(body, i), ...pick(face, i)]));
}
