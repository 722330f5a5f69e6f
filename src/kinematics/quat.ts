// Minimal rotation math on plain tuples for the pure core (three.js stays in the avatar binding).
// Quaternions are [x, y, z, w], unit length; vectors (./vec.ts) [x, y, z] in the humanoid frame, metres.
import { cross, dot, hypot, unit, type Vec3 } from './vec.ts';

export type Quat = [number, number, number, number];

export const IDENTITY: Readonly<Quat> = [0, 0, 0, 1];

/** Rotation by `angle` radians about the unit `axis`. Example: axisAngle([0, 0, 1], Math.PI) ≈ [0, 0, 1, 0] */
export function axisAngle(axis: Readonly<Vec3>, angle: number): Quat {
  return axisAngleInto([0, 0, 0, 0], axis, angle);
}

/** axisAngle written into `out` (the *Into forms let a loop over many trial poses reuse its arrays). */
export function axisAngleInto(out: Quat, axis: Readonly<Vec3>, angle: number): Quat {
  const s = Math.sin(angle / 2);
  out[0] = axis[0] * s;
  out[1] = axis[1] * s;
  out[2] = axis[2] * s;
  out[3] = Math.cos(angle / 2);
  return out;
}

/** a·b: b applied first, then a. */
export function mul(a: Readonly<Quat>, b: Readonly<Quat>): Quat {
  return mulInto([0, 0, 0, 0], a, b);
}

/** a·b written into `out`, which may be a or b. */
export function mulInto(out: Quat, a: Readonly<Quat>, b: Readonly<Quat>): Quat {
  // Indexed reads, not destructuring: this is the hottest function of synthesis, and destructuring
  // runs the array iterator where V8 cannot prove the tuple's shape.
  return productInto(out, a[0], a[1], a[2], a[3], b);
}

export function conjugate(q: Readonly<Quat>): Quat {
  return [-q[0], -q[1], -q[2], q[3]];
}

/** conj(a)·b written into `out` (the turn from a to b), which may be a or b. */
export function conjugateMulInto(out: Quat, a: Readonly<Quat>, b: Readonly<Quat>): Quat {
  return productInto(out, -a[0], -a[1], -a[2], a[3], b);
}

// The Hamilton product (ax, ay, az, aw)·b into out; everything is read before out is written.
function productInto(out: Quat, ax: number, ay: number, az: number, aw: number, b: Readonly<Quat>): Quat {
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

export function normalize(q: Readonly<Quat>): Quat {
  return normalizeInto([0, 0, 0, 0], q);
}

/** normalize written into `out`, which may be q. */
export function normalizeInto(out: Quat, q: Readonly<Quat>): Quat {
  const n = hypot(q[0], q[1], q[2], q[3]) || 1;
  out[0] = q[0] / n;
  out[1] = q[1] / n;
  out[2] = q[2] / n;
  out[3] = q[3] / n;
  return out;
}

/** Rotates vector v by q. Example: rotate(axisAngle([0, 0, 1], Math.PI / 2), [1, 0, 0]) ≈ [0, 1, 0] */
export function rotate(q: Readonly<Quat>, v: Readonly<Vec3>): Vec3 {
  return rotateInto([0, 0, 0], q, v);
}

/** rotate written into `out`, which may be v. */
export function rotateInto(out: Vec3, q: Readonly<Quat>, v: Readonly<Vec3>): Vec3 {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  // t = 2·(q.xyz × v); v' = v + w·t + q.xyz × t
  const tx = 2 * (y * vz - z * vy);
  const ty = 2 * (z * vx - x * vz);
  const tz = 2 * (x * vy - y * vx);
  out[0] = vx + w * tx + (y * tz - z * ty);
  out[1] = vy + w * ty + (z * tx - x * tz);
  out[2] = vz + w * tz + (x * ty - y * tx);
  return out;
}

/** Spherical linear interpolation, shortest path. */
export function slerp(a: Readonly<Quat>, b: Readonly<Quat>, t: number): Quat {
  return slerpAt([0, 0, 0, 0], slerpArc(a, b), t);
}

/** The shortest arc from a to b, set up once for sampling at many t (slerpAt): b on a's side,
 * and the angle between them. */
export interface SlerpArc {
  a: Readonly<Quat>;
  b: Quat;
  cos: number;
  theta: number;
  sin: number;
}

export function slerpArc(a: Readonly<Quat>, b: Readonly<Quat>): SlerpArc {
  const to: Quat = [b[0], b[1], b[2], b[3]];
  let cos = a[0] * to[0] + a[1] * to[1] + a[2] * to[2] + a[3] * to[3];
  if (cos < 0) {
    cos = -cos;
    to[0] = -to[0];
    to[1] = -to[1];
    to[2] = -to[2];
    to[3] = -to[3];
  }
  // Nearly equal rotations are interpolated linearly and normalized (slerpAt): no angle needed.
  const theta = cos > 0.9995 ? 0 : Math.acos(cos);
  return { a, b: to, cos, theta, sin: cos > 0.9995 ? 0 : Math.sin(theta) };
}

/** slerp(arc.a, arc.b, t) written into `out`. */
export function slerpAt(out: Quat, arc: SlerpArc, t: number): Quat {
  const { a, b } = arc;
  if (arc.cos > 0.9995) {
    out[0] = a[0] + (b[0] - a[0]) * t;
    out[1] = a[1] + (b[1] - a[1]) * t;
    out[2] = a[2] + (b[2] - a[2]) * t;
    out[3] = a[3] + (b[3] - a[3]) * t;
    return normalizeInto(out, out);
  }
  const wa = Math.sin((1 - t) * arc.theta) / arc.sin;
  const wb = Math.sin(t * arc.theta) / arc.sin;
  out[0] = a[0] * wa + b[0] * wb;
  out[1] = a[1] * wa + b[1] * wb;
  out[2] = a[2] * wa + b[2] * wb;
  out[3] = a[3] * wa + b[3] * wb;
  return out;
}

/** The shortest rotation taking unit vector `from` onto unit vector `to`. */
export function fromTo(from: Readonly<Vec3>, to: Readonly<Vec3>): Quat {
  const d = dot(from, to);
  if (d < -0.999999) {
    // Opposite: turn half way round any axis perpendicular to `from`.
    const axis = Math.abs(from[0]) < 0.9 ? cross(from, [1, 0, 0]) : cross(from, [0, 1, 0]);
    return axisAngle(unit(axis), Math.PI);
  }
  const c = cross(from, to);
  return normalize([c[0], c[1], c[2], 1 + d]);
}

/** Rotation whose columns are the given orthonormal axes (images of X, Y, Z). */
export function fromBasis(x: Readonly<Vec3>, y: Readonly<Vec3>, z: Readonly<Vec3>): Quat {
  return fromBasisInto([0, 0, 0, 0], x, y, z);
}

/** fromBasis written into `out`. */
export function fromBasisInto(out: Quat, x: Readonly<Vec3>, y: Readonly<Vec3>, z: Readonly<Vec3>): Quat {
  const m00 = x[0], m10 = x[1], m20 = x[2];
  const m01 = y[0], m11 = y[1], m21 = y[2];
  const m02 = z[0], m12 = z[1], m22 = z[2];
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    out[0] = (m21 - m12) * s;
    out[1] = (m02 - m20) * s;
    out[2] = (m10 - m01) * s;
    out[3] = 0.25 / s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    out[0] = 0.25 * s;
    out[1] = (m01 + m10) / s;
    out[2] = (m02 + m20) / s;
    out[3] = (m21 - m12) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    out[0] = (m01 + m10) / s;
    out[1] = 0.25 * s;
    out[2] = (m12 + m21) / s;
    out[3] = (m02 - m20) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    out[0] = (m02 + m20) / s;
    out[1] = (m12 + m21) / s;
    out[2] = 0.25 * s;
    out[3] = (m10 - m01) / s;
  }
  return normalizeInto(out, out);
}

/** Angle in radians between two rotations. */
export function angleBetween(a: Readonly<Quat>, b: Readonly<Quat>): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}
