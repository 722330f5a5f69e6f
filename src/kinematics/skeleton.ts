// An avatar's joint layout in the H-Anim default pose, as plain data, and forward kinematics over
// it. Synthesis aims hands with it; the avatar binding builds one from the glTF so the same numbers
// describe what the avatar will do.
import type { HAnimJointName, HAnimSiteName } from '../../tables/hanim-joints.ts';
import { axisAngle, conjugate, mul, mulInto, rotate, rotateInto, IDENTITY, type Quat } from './quat.ts';
import { add, sub, type Vec3 } from './vec.ts';

export interface SkeletonJoint {
  /** H-Anim 1.1 name (the one BAP names use). */
  name: HAnimJointName;
  /** Index of the parent joint in `joints`, −1 for the root. Parents come before children. */
  parent: number;
  /** Joint centre in the default pose, humanoid frame, metres. */
  center: Vec3;
}

export interface SkeletonSite {
  name: HAnimSiteName;
  /** Index of the joint the site moves with. */
  parent: number;
  /** Position in the default pose, humanoid frame, metres. */
  position: Vec3;
  /** Outward unit surface normal in the default pose (contacts stand off along it); palms: the palm normal. */
  normal?: Vec3;
  /** Skin that takes only part of its joint's twist (an avatar with twist bones, profile.twist). */
  twist?: SiteTwist;
}

/**
 * How the avatar spreads a joint J's twist over a helper bone H between J and its child C, for a site
 * riding on J or on H (src/avatar/binding.ts shareTwist does the same to the bones): with θJ the
 * twist of J's local rotation about the rest axis J→C, skin on J turns back by `undo`·θJ; skin on H
 * then turns forward by φ = `share`·(θJ + θC) about H→C, θC the twist of C's local rotation about
 * H→C when C's twist is shared too (the forearm: pronation at the wrist turns the mid-forearm skin).
 */
export interface SiteTwist {
  /** Rest-frame unit axis J→C. */
  axis: Vec3;
  /** Fraction of J's twist the skin at J gives back (0…1). */
  undo: number;
  /** For skin on the helper bone H. */
  helper?: { center: Vec3; axis: Vec3; share: number; child?: number };
}

export interface Skeleton {
  joints: SkeletonJoint[];
  sites: SkeletonSite[];
}

/** World rotations and positions of every joint for given local rotations (index-aligned). */
export interface Pose {
  rotation: Quat[];
  position: Vec3[];
}

/** Index of a joint by H-Anim 1.1 name, −1 when the skeleton lacks it. */
export function jointIndex(skeleton: Skeleton, name: HAnimJointName): number {
  return skeleton.joints.findIndex((j) => j.name === name);
}

/**
 * Forward kinematics: H-Anim joint rotations are about axes aligned with the humanoid frame in the
 * default pose, so world rotation = parent world rotation · local rotation.
 */
export function forwardKinematics(skeleton: Skeleton, local: readonly (Readonly<Quat> | undefined)[], only?: readonly number[]): Pose {
  const n = skeleton.joints.length;
  return forwardKinematicsInto({ rotation: new Array(n), position: new Array(n) }, skeleton, local, only);
}

/**
 * forwardKinematics written into the arrays of `out` (index-aligned; an entry it lacks is made
 * once), for a caller that poses the body on every frame and reads the pose only until the next.
 * `only` (from ancestry()): just those joints are written, the rest left as they are.
 */
export function forwardKinematicsInto(out: Pose, skeleton: Skeleton, local: readonly (Readonly<Quat> | undefined)[], only?: readonly number[]): Pose {
  const { rotation, position } = out;
  const count = only ? only.length : skeleton.joints.length;
  for (let k = 0; k < count; k++) {
    const i = only ? only[k]! : k;
    const joint = skeleton.joints[i]!;
    const q = local[i] ?? IDENTITY;
    const c = joint.center;
    const r = (rotation[i] ??= [0, 0, 0, 1]);
    const at = (position[i] ??= [0, 0, 0]);
    if (joint.parent < 0) {
      r[0] = q[0];
      r[1] = q[1];
      r[2] = q[2];
      r[3] = q[3];
      at[0] = c[0];
      at[1] = c[1];
      at[2] = c[2];
      continue;
    }
    const parentCenter = skeleton.joints[joint.parent]!.center;
    const parentRotation = rotation[joint.parent]!;
    const from = position[joint.parent]!;
    // parent position + parent rotation · (centre − parent centre), in place.
    at[0] = c[0] - parentCenter[0];
    at[1] = c[1] - parentCenter[1];
    at[2] = c[2] - parentCenter[2];
    rotateInto(at, parentRotation, at);
    at[0] += from[0];
    at[1] += from[1];
    at[2] += from[2];
    mulInto(r, parentRotation, q);
  }
  return out;
}

/** A named joint's parent (an H-Anim table's, a profile's), null or undefined above the root. */
export type ParentOf = (name: string) => string | null | undefined;

/** The first of `start` and its ancestors, nearest first, that `test` accepts; null when none does.
 * Joints by name (a ParentOf; '' is no name) or by skeleton index (jointParent).
 * Example: upTheChain('l_index3', hanimParent, (j) => present.has(j)) → the nearest present joint */
export function upTheChain<K extends string | number>(start: K | null | undefined, parentOf: (joint: K) => K | null | undefined, test: (joint: K) => boolean): K | null {
  for (let at = start; at !== null && at !== undefined && at !== ''; at = parentOf(at)) if (test(at)) return at;
  return null;
}

/** How many joints `name` and its ancestors are (the root: 1). */
export function chainDepth(name: string | null | undefined, parentOf: ParentOf): number {
  let d = 0;
  for (let at = name; at; at = parentOf(at)) d++;
  return d;
}

/** A skeleton index as upTheChain walks it: undefined for the −1 above the root. */
const joint = (index: number): number | undefined => (index < 0 ? undefined : index);

/** A skeleton's parent relation by index, for upTheChain. */
export const jointParent =
  (skeleton: Skeleton) =>
  (index: number): number | undefined =>
    joint(skeleton.joints[index]!.parent);

/** Whether joint `index` lies below `ancestor` (a joint is not below itself). */
export function isBelow(skeleton: Skeleton, index: number, ancestor: number): boolean {
  const parentOf = jointParent(skeleton);
  return upTheChain(parentOf(index), parentOf, (i) => i === ancestor) !== null;
}

/** The given joints and all their ancestors, parents first: what forwardKinematics(…, only) needs
 * to place them. Example: ancestry(skeleton, [r_shoulder]) → [HumanoidRoot, vl5, …, r_shoulder] */
export function ancestry(skeleton: Skeleton, joints: readonly number[]): number[] {
  const all = new Set<number>();
  const collect = (i: number) => {
    // A walk ends where an earlier one has collected the rest of the chain.
    if (all.has(i)) return true;
    all.add(i);
    return false;
  };
  for (const j of joints) upTheChain(joint(j), jointParent(skeleton), collect);
  // Parents come before children in `joints`, so index order is parent-first.
  return [...all].sort((a, b) => a - b);
}

/** Twist angle of q about unit axis a (swing–twist, q = swing · twist), in (−π, π]. */
export function twistAngle(q: Readonly<Quat>, a: Readonly<Vec3>): number {
  let d = q[0] * a[0] + q[1] * a[1] + q[2] * a[2];
  let w = q[3];
  if (w < 0) {
    d = -d;
    w = -w;
  }
  return 2 * Math.atan2(d, w);
}

/** Where a site is in a pose, and how its skin is turned (world rotation of the surface it rides on). */
export function siteFrame(skeleton: Skeleton, pose: Pose, site: SkeletonSite): { position: Vec3; rotation: Quat } {
  const j = site.parent;
  const joint = skeleton.joints[j]!;
  const world = pose.rotation[j]!;
  const t = site.twist;
  if (!t) return { position: add(pose.position[j]!, rotate(world, sub(site.position, joint.center))), rotation: world };
  const thetaJ = twistAngle(localRotation(pose, j, joint.parent), t.axis);
  const skinJ = mul(world, axisAngle(t.axis, -t.undo * thetaJ));
  if (!t.helper) return { position: add(pose.position[j]!, rotate(skinJ, sub(site.position, joint.center))), rotation: skinJ };
  const h = t.helper;
  const thetaC = h.child === undefined ? 0 : twistAngle(localRotation(pose, h.child, j), h.axis);
  const skinH = mul(skinJ, axisAngle(h.axis, h.share * (thetaJ + thetaC)));
  const at = add(pose.position[j]!, rotate(skinJ, sub(h.center, joint.center)));
  return { position: add(at, rotate(skinH, sub(site.position, h.center))), rotation: skinH };
}

/** Joint i's rotation relative to its parent in a pose. */
const localRotation = (pose: Pose, i: number, parent: number) => (parent < 0 ? pose.rotation[i]! : mul(conjugate(pose.rotation[parent]!), pose.rotation[i]!));

/** Where a site is in a pose. */
export function sitePosition(skeleton: Skeleton, pose: Pose, site: SkeletonSite): Vec3 {
  return siteFrame(skeleton, pose, site).position;
}
