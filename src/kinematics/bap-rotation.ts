// BAP values ⇄ joint rotations. Each joint has at most one BAP per axis; they compose in the order
// tables/bap.ts declares (BAP_COMPOSITION): q = Rx · Rz · Ry, twist about the bone first.
import { BAPS, BAP_COMPOSITION, BAP_UNITS } from '../../tables/bap.ts';
import type { HAnimJointName } from '../../tables/hanim-joints.ts';
import { axisAngleInto, mulInto, type Quat, IDENTITY } from './quat.ts';

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const;
type Axis = keyof typeof AXES;

/** The rotation BAPs of one joint: column index (BAP id − 1) and sign per axis, −1 where none. */
export interface JointBaps {
  readonly joint: HAnimJointName;
  readonly column: Record<Axis, number>;
  readonly sign: Record<Axis, 1 | -1>;
}

if (BAP_COMPOSITION.order.join('') !== 'yzx') {
  throw new Error('bap-rotation decomposes q = Rx·Rz·Ry; tables/bap.ts declares another order');
}

/** Rotation BAPs grouped by the joint they turn (translations 181–183 excluded). */
export const JOINT_BAPS: ReadonlyMap<HAnimJointName, JointBaps> = (() => {
  const map = new Map<HAnimJointName, { joint: HAnimJointName; column: Record<Axis, number>; sign: Record<Axis, 1 | -1> }>();
  for (const bap of BAPS) {
    if (bap.unit !== 'angle') continue;
    let entry = map.get(bap.joint);
    if (!entry) {
      entry = { joint: bap.joint, column: { x: -1, y: -1, z: -1 }, sign: { x: 1, y: 1, z: 1 } };
      map.set(bap.joint, entry);
    }
    if (entry.column[bap.axis] !== -1) throw new Error(`two BAPs turn ${bap.joint} about ${bap.axis}`);
    entry.column[bap.axis] = bap.id - 1;
    entry.sign[bap.axis] = bap.sign;
  }
  return map;
})();

const STEP = BAP_UNITS.angle.step;

/**
 * A joint's rotation from a row of BAP values (MPEG-4 units, BAP id i at row[offset + i − 1]).
 * Example: with r_elbow_flexion (id 39, −X) = 157080 → axisAngle([−1, 0, 0], π/2).
 */
export function jointRotation(row: ArrayLike<number>, offset: number, baps: JointBaps): Readonly<Quat> {
  // BAP_COMPOSITION.order (y, z, x; checked above) written out: synthesis calls this for every
  // joint of every frame, and a loop over axis names looks each column up by a string key.
  const { column, sign } = baps;
  const y = column.y < 0 ? 0 : (row[offset + column.y] ?? 0);
  const z = column.z < 0 ? 0 : (row[offset + column.z] ?? 0);
  const x = column.x < 0 ? 0 : (row[offset + column.x] ?? 0);
  // Shared and never written: most joints are at rest in most frames.
  if (y === 0 && z === 0 && x === 0) return IDENTITY;
  // Read-only too, so the joint's last answer is given again for the same values.
  const slot = column.y >= 0 ? column.y : column.z >= 0 ? column.z : column.x;
  let last = LAST[slot];
  if (last && last.baps === baps && last.y === y && last.z === z && last.x === x) return last.q;
  // q = Rx · Rz · Ry, each turn multiplied in place onto the one answer array.
  const q: Quat = [0, 0, 0, 1];
  if (y !== 0) mulInto(q, axisAngleInto(TURN, AXES.y, sign.y * y * STEP), q);
  if (z !== 0) mulInto(q, axisAngleInto(TURN, AXES.z, sign.z * z * STEP), q);
  if (x !== 0) mulInto(q, axisAngleInto(TURN, AXES.x, sign.x * x * STEP), q);
  if (!last) LAST[slot] = last = { baps, x, y, z, q };
  last.baps = baps;
  last.x = x;
  last.y = y;
  last.z = z;
  last.q = q;
  return q;
}

/** jointRotation's scratch for the turn about one axis. */
const TURN: Quat = [0, 0, 0, 0];
/** Each joint's last rotation from jointRotation and the BAP values it came from, in the slot of
 * one of its columns (y, else z, else x: an array index, not a WeakMap lookup per call): a hand
 * keeps its shape over most frames of a sign (over the dictionary, 4 in 5 turning joints are asked
 * again with the values of their last call). A slot keeps the last of the joints sharing it (a
 * JointBaps made apart from JOINT_BAPS may share a column); another is answered anew. */
const LAST: ({ baps: JointBaps; x: number; y: number; z: number; q: Readonly<Quat> } | undefined)[] = new Array(BAPS.length).fill(undefined);

/**
 * The BAP angles (radians, before the table's sign) that reproduce rotation q as Rx(a)·Rz(b)·Ry(c).
 * Axes a joint lacks must be zero in q for an exact answer; they are dropped.
 */
export function decompose(q: Readonly<Quat>): { x: number; y: number; z: number } {
  const y = decomposeY(q);
  return { x: decomposeX(q, y), z: decomposeZ(q), y };
}

// |R01| = |sin z| above this is gimbal lock for x and y (cos z < 4.5e-5): there R21, R11, R02 and
// R00 are all cos z times a factor, so x and y each come out of atan2 of rounding noise (1e-4 rad
// apart from the rotation at cos z ≈ 1e-12) and only their sum or difference is defined.
const GIMBAL_LOCK = 1 - 1e-9;

// Each angle of decompose alone, from the rotation matrix entries it needs: x from R21 and R11, z
// from R01, y (decomposeY) from R02 and R00. At gimbal lock x is taken from the sum or difference
// R10 and R12 define, given the y the joint keeps (0 when it has no y axis).
function decomposeX(q: Readonly<Quat>, keptY: number): number {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const sinZ = -2 * (x * y - z * w);
  if (Math.abs(sinZ) < GIMBAL_LOCK) return Math.atan2(2 * (y * z + x * w), 1 - 2 * (x * x + z * z));
  const r10 = 2 * (x * y + z * w), r12 = 2 * (y * z - x * w);
  // z = +π/2: R10 = cos(a − b), R12 = sin(b − a); z = −π/2: R10 = −cos(a + b), R12 = −sin(a + b).
  const a = sinZ > 0 ? keptY - Math.atan2(r12, r10) : Math.atan2(-r12, -r10) - keptY;
  return Math.atan2(Math.sin(a), Math.cos(a));
}

function decomposeZ(q: Readonly<Quat>): number {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  return Math.asin(Math.max(-1, Math.min(1, -(2 * (x * y - z * w)))));
}

/** decompose(q).y alone (the twist about the bone), for the arm solver's many trial poses. */
export function decomposeY(q: Readonly<Quat>): number {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  return Math.atan2(2 * (x * z + y * w), 1 - 2 * (y * y + z * z));
}

/** Writes the BAP values of rotation q for one joint into row (MPEG-4 units, rounded). */
export function writeJointRotation(q: Readonly<Quat>, baps: JointBaps, row: Int32Array, offset: number): void {
  // Only the angles of the axes the joint has (the arms on every frame, every turning joint of a
  // transition), without decompose's object.
  const { column, sign } = baps;
  const y = column.y >= 0 ? decomposeY(q) : 0;
  if (column.y >= 0) row[offset + column.y] = Math.round((y * sign.y) / STEP);
  if (column.z >= 0) row[offset + column.z] = Math.round((decomposeZ(q) * sign.z) / STEP);
  if (column.x >= 0) row[offset + column.x] = Math.round((decomposeX(q, y) * sign.x) / STEP);
}
