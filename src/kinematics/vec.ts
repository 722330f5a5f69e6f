// Vector math on plain tuples for the pure core (three.js stays in the avatar binding): [x, y, z] in
// the humanoid frame, metres (+X the avatar's left, +Y up, +Z forward), and the scalar ease they are
// blended with. Rotations are in ./quat.ts.

export type Vec3 = [number, number, number];

export const add = (a: Readonly<Vec3>, b: Readonly<Vec3>): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Readonly<Vec3>, b: Readonly<Vec3>): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Readonly<Vec3>, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: Readonly<Vec3>, b: Readonly<Vec3>): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Readonly<Vec3>, b: Readonly<Vec3>): Vec3 => crossInto([0, 0, 0], a, b);
/** a × b written into `out`, which may be a or b (for loops over many trial poses). */
export function crossInto(out: Vec3, a: Readonly<Vec3>, b: Readonly<Vec3>): Vec3 {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}
export const length = (a: Readonly<Vec3>): number => hypot(a[0], a[1], a[2]);
export const distance = (a: Readonly<Vec3>, b: Readonly<Vec3>): number => hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/**
 * √(x² + y² + z² [+ w²]): Math.hypot of three or four numbers, computed step for step as Node 20's
 * V8 does it (each scaled by the largest, squares Kahan-summed, the last compensation dropped), so
 * to the same bits, but without the builtin's per-call array and argument loops: about 4× faster,
 * and synthesis takes the length of millions of trial vectors. Plain IEEE arithmetic and sqrt, so
 * every engine gets these same bits (engines' own Math.hypot differ in the last bit).
 * Example: hypot(3, 4, 12) → 13
 */
export function hypot(x: number, y: number, z: number, w?: number): number {
  const ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z), aw = w === undefined ? 0 : Math.abs(w);
  // NaN is no maximum (the comparisons fail); an infinite one wins over NaN, as in Math.hypot.
  let max = ax > 0 ? ax : 0;
  if (ay > max) max = ay;
  if (az > max) max = az;
  if (aw > max) max = aw;
  if (max === Infinity) return Infinity;
  if (Number.isNaN(x) || Number.isNaN(y) || Number.isNaN(z) || (w !== undefined && Number.isNaN(w))) return Number.NaN;
  if (max === 0) return 0;
  // Kahan summation of the scaled squares, one term at a time (a local function would cost a call
  // and, under tsx, a name per call): n = a / max, summand = n² − c, sum' = sum + summand,
  // c = (sum' − sum) − summand.
  let n = ax / max;
  let sum = n * n;
  let c = 0;
  n = ay / max;
  let summand = n * n - c;
  let next = sum + summand;
  c = next - sum - summand;
  sum = next;
  n = az / max;
  summand = n * n - c;
  next = sum + summand;
  c = next - sum - summand;
  sum = next;
  if (w !== undefined) {
    n = aw / max;
    summand = n * n - c;
    sum += summand;
  }
  return Math.sqrt(sum) * max;
}
export function unit(a: Readonly<Vec3>): Vec3 {
  const n = length(a) || 1;
  return [a[0] / n, a[1] / n, a[2] / n];
}
export const lerp3 = (a: Readonly<Vec3>, b: Readonly<Vec3>, t: number): Vec3 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];

/** Hermite ease 3t² − 2t³ of t ∈ [0, 1]: 0 → 0, 1 → 1, zero speed at both ends. */
export const smoothstep = (t: number): number => t * t * (3 - 2 * t);
