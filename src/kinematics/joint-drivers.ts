// Which BAP sets drive which joint of an avatar that lacks some H-Anim joints, and the rotation a
// joint gets from one frame. Pure: the three.js binding (src/avatar/binding.ts) and the exporters
// (src/export/) share it, so a file plays the pose the app shows.
//
// Joints the avatar lacks: vertebrae and foot joints fold into the nearest present ancestor (its
// rotation · theirs, in chain order: the bend happens one joint lower); metacarpals (index0…pinky0)
// and the sacroiliac, whose ancestor would swing the whole hand or the whole torso, fold into their
// present children instead (theirs · the child's); l_/r_metatarsal (toe flexion) is dropped when no
// joint takes it.
import { HANIM_JOINTS, type HAnimJointName } from '../../tables/hanim-joints.ts';
import { JOINT_BAPS, jointRotation, type JointBaps } from './bap-rotation.ts';
import { axisAngle, mul, IDENTITY, type Quat } from './quat.ts';
import { type Vec3 } from './vec.ts';
import { chainDepth, upTheChain } from './skeleton.ts';

/** The BAP sets one present joint composes: before · own · after. */
export interface JointDriver {
  joint: HAnimJointName;
  own: JointBaps | null;
  /** Missing descendants folded in after the joint's own rotation, in chain order. */
  after: JointBaps[];
  /** Missing ancestors folded in before it. */
  before: JointBaps[];
}

export interface JointDrivers {
  drivers: JointDriver[];
  /** Missing joints whose BAPs another joint takes. */
  folded: HAnimJointName[];
  /** Missing joints whose BAPs no joint takes. */
  dropped: HAnimJointName[];
}

const FOLD_INTO_CHILDREN = /^(sacroiliac|[lr]_(index|middle|ring|pinky)0)$/;
const DROP_WHEN_MISSING = /^[lr]_metatarsal$/;
const PARENT = HANIM_JOINTS as Record<string, { parent: string | null }>;
const hanimParent = (name: string) => PARENT[name]?.parent;

/**
 * The drivers of the joints an avatar has. Example: an avatar without vl1…vl5 has the sacroiliac's
 * driver fold nothing and vl5's BAPs in `after` of the nearest present spine joint below the neck.
 */
export function jointDrivers(present: ReadonlySet<HAnimJointName>): JointDrivers {
  const drivers = new Map<HAnimJointName, JointDriver>();
  const driverOf = (joint: HAnimJointName): JointDriver => {
    let d = drivers.get(joint);
    if (!d) {
      d = { joint, own: null, after: [], before: [] };
      drivers.set(joint, d);
    }
    return d;
  };
  const folded: HAnimJointName[] = [];
  const dropped: HAnimJointName[] = [];
  const sorted = [...JOINT_BAPS.values()].sort((a, b) => chainDepth(a.joint, hanimParent) - chainDepth(b.joint, hanimParent));
  for (const baps of sorted) {
    if (present.has(baps.joint)) {
      driverOf(baps.joint).own = baps;
      continue;
    }
    if (DROP_WHEN_MISSING.test(baps.joint)) {
      dropped.push(baps.joint);
      continue;
    }
    if (FOLD_INTO_CHILDREN.test(baps.joint)) {
      const children = (Object.keys(HANIM_JOINTS) as HAnimJointName[]).filter((k) => HANIM_JOINTS[k].parent === baps.joint && present.has(k));
      if (children.length) {
        for (const c of children) driverOf(c).before.push(baps);
        folded.push(baps.joint);
        continue;
      }
    }
    const at = upTheChain(HANIM_JOINTS[baps.joint].parent, hanimParent, (j) => present.has(j as HAnimJointName));
    if (at) {
      driverOf(at as HAnimJointName).after.push(baps);
      folded.push(baps.joint);
    } else dropped.push(baps.joint);
  }
  return { drivers: [...drivers.values()], folded, dropped };
}

/** True when any of the joint's BAP columns is non-zero in row. */
export function drivesRow(row: ArrayLike<number>, baps: JointBaps): boolean {
  const { x, y, z } = baps.column;
  return (x >= 0 && row[x] !== 0) || (y >= 0 && row[y] !== 0) || (z >= 0 && row[z] !== 0);
}

/** The rotation of one driver for a BAP row (masked values only, BAP id i at row[i − 1]). */
export function driverRotation(row: ArrayLike<number>, d: JointDriver): Readonly<Quat> {
  let q: Readonly<Quat> = d.own && drivesRow(row, d.own) ? jointRotation(row, 0, d.own) : IDENTITY;
  for (const m of d.after) if (drivesRow(row, m)) q = mul(q, jointRotation(row, 0, m));
  for (const m of d.before) if (drivesRow(row, m)) q = mul(jointRotation(row, 0, m), q);
  return q;
}

/** A FAP that turns a joint (eyeballs, head): local rotation value · 1e-5 rad about axis. */
export interface FapJoint {
  /** FAP column (id − 1). */
  column: number;
  joint: string;
  axis: Vec3;
}

/** Multiplies the FAP joint rotations of one face row (FAP id i at row[i − 1]) into q, after it. */
export function withFapRotation(q: Readonly<Quat>, row: ArrayLike<number>, mask: ArrayLike<number>, fapJoints: readonly FapJoint[]): Readonly<Quat> {
  let out = q;
  for (const fj of fapJoints) {
    if (!mask[fj.column]) continue;
    const v = row[fj.column] ?? 0;
    if (v !== 0) out = mul(out, axisAngle(fj.axis, v * 1e-5));
  }
  return out;
}
