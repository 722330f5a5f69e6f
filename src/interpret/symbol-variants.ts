// What the face (./face-variants.ts) and body (./body-variants.ts) symbol readers share: a symbol's
// fill·16 + rotation key, the page direction a rotation writes, and the sparse-frame arithmetic their
// rows are expanded with.
import { pageAngle, pageVector } from './orientation.ts';

/** A sparse parameter id → value map, being built. */
export type Frame = Record<number, number>;
/** A page direction: +x = page right = signer's right, +y = page up. */
export type Dir = readonly [dx: number, dy: number];

const FILLS = [0, 1, 2, 3, 4, 5] as const;
const ROTATIONS = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] as const;

/** The variant key of a fill (0–5) and rotation (0–15). */
export function variantKey(fill: number, rotation: number): number {
  return fill * 16 + rotation;
}

/** One value for every fill and rotation, from `fn`. */
export function byFillRotation<T>(fn: (fill: number, rotation: number) => T): Map<number, T> {
  const m = new Map<number, T>();
  for (const f of FILLS) for (const r of ROTATIONS) m.set(variantKey(f, r), fn(f, r));
  return m;
}

/** Rounds to 1e-6 so that directions like sin(π) read exactly 0 (never −0). */
function clean(v: number): number {
  const r = Math.round(v * 1e6) / 1e6;
  return Object.is(r, -0) ? 0 : r;
}

/** Direction of rotation r on the page (pageAngle): 0…7 counter-clockwise in 45° steps from up, 8…15 mirrored. */
export function rotationDirection(rotation: number): Dir {
  const [dx, dy] = pageVector(pageAngle(rotation).angle);
  return [clean(dx), clean(dy)];
}

/** Whole parameter units (never −0). */
export function roundFrame(frame: Readonly<Frame>): Frame {
  const out: Frame = {};
  for (const [k, v] of Object.entries(frame)) out[Number(k)] = Math.round(v) + 0;
  return out;
}

export function scale(frame: Readonly<Frame>, k: number): Frame {
  const out: Frame = {};
  for (const [id, v] of Object.entries(frame)) out[Number(id)] = v * k;
  return out;
}

/** Sum of frames, parameter by parameter. */
export function sum(...frames: readonly Readonly<Frame>[]): Frame {
  const out: Frame = {};
  for (const f of frames) for (const [id, v] of Object.entries(f)) out[Number(id)] = (out[Number(id)] ?? 0) + v;
  return out;
}

/** A frame with the ids of `frames`, all 0. */
export function zeroOf(...frames: readonly Readonly<Frame>[]): Frame {
  const out: Frame = {};
  for (const f of frames) for (const id of Object.keys(f)) out[Number(id)] = 0;
  return out;
}
