// The avatar profile (public/avatars/<name>.json) as plain data, and the skeleton synthesis aims
// with. Pure: no three.js, so synthesis in the Worker and in Node uses the same numbers as the scene.
import { HANIM_JOINTS, HANIM_SITES, type HAnimJointName, type HAnimSiteName } from '../../tables/hanim-joints.ts';
import { upTheChain, type Skeleton, type SkeletonJoint, type SkeletonSite, type SiteTwist } from '../kinematics/skeleton.ts';
import { sub, unit, type Vec3 } from '../kinematics/vec.ts';

export interface ProfileJoint {
  /** ISO/IEC 19774 name, or the rig's own name for helper joints (twist bones). */
  name: string;
  /** glTF node name. */
  node: string;
  /** H-Anim 1.1 name, null for helper joints that no BAP drives directly. */
  hanim11: string | null;
  parent: string | null;
  /** Centre in the default pose, humanoid frame, metres. */
  center: Vec3;
}

export interface ProfileSite {
  name: string;
  node: string;
  parent: string;
  position: Vec3;
  /** Outward unit surface normal in the default pose (the bundled avatars give one for every site). */
  normal?: Vec3;
}

/** A twist helper bone: `joint` lies on the bone from `parent` to `child` and takes a share of its twist. */
export interface ProfileTwist {
  joint: string;
  parent: string;
  child: string;
  /** At the parent when the child's BAPs are not listed (the upper arm): the share of the twist that
   * stays at the parent, the rest at the helper; else (the forearm) the helper's share of parent + child. */
  share: number;
  /** BAP names whose twist is shared. */
  bap?: string[];
}

/** One side of a FAP's morph calibration: morph name → weight per FAP unit (the first entry is used). */
export type ProfileFapSide = {
  morphs: Record<string, number>;
  /** How the build measured it: the vertex that moves most, and how far (m) at weight 1. */
  measured?: { vertex: number; displacementAtWeight1: number };
}[];

/** A FAP driven by morph targets (scripts/avatars/build_avatars.py measures them on the mesh). */
export interface ProfileFap {
  /** FAP id 1–68. */
  fap: number;
  name?: string;
  positive: ProfileFapSide;
  negative: ProfileFapSide;
}

/** A FAP driven by a joint rotation (eyeballs): `axis` in the humanoid frame, value × 1e-5 rad. */
export interface ProfileFapJoint {
  fap: number;
  /** The profile's joint name. */
  joint: string;
  axis: Vec3;
}

/**
 * An avatar profile (public/avatars/<name>.json, written by scripts/avatars/build.sh; or made from a
 * scene by src/avatar/retarget.ts). The fields the code reads are typed here; the build's notes
 * (units, measurement, credits text) are read by people, and stay in the file untyped.
 */
export interface AvatarProfile {
  name: string;
  glb: string;
  licence?: string;
  joints: ProfileJoint[];
  sites: ProfileSite[];
  palmNormalRest: { l: Vec3; r: Vec3 };
  twist?: ProfileTwist[];
  fapu: { ES0: number; IRISD0: number; ENS0: number; MNS0: number; MW0: number };
  /** FAPs the face morphs drive; absent on a profile without a face. */
  faps?: ProfileFap[];
  /** The morph targets the glTF carries (older profiles: absent, every unit of the table). */
  morphTargets?: { mesh?: string; names?: string[] };
  fapJoints?: ProfileFapJoint[];
  /** The bone naming scheme of a profile made from a scene (src/avatar/retarget.ts). */
  retargetedFrom?: string;
}

/**
 * The H-Anim skeleton of a profile: helper joints (twist bones) are folded into their H-Anim parent,
 * since they lie on the bone axis and only spread its twist over the skin.
 * Example: skeletonFromProfile(ada).joints[0] → { name: 'HumanoidRoot', parent: -1, center: [0, 0.875, 0.021] }
 */
export function skeletonFromProfile(profile: AvatarProfile): Skeleton {
  const byName = new Map(profile.joints.map((j) => [j.name, j]));
  const hanimAncestor = (name: string | null): string | null => upTheChain(name, (n) => byName.get(n)?.parent, (n) => Boolean(byName.get(n)?.hanim11));
  // Order parents before children by depth-first walk from the root.
  const children = new Map<string | null, ProfileJoint[]>();
  for (const j of profile.joints) {
    if (!j.hanim11 || !(j.hanim11 in HANIM_JOINTS)) continue;
    const parent = hanimAncestor(j.parent);
    children.set(parent, [...(children.get(parent) ?? []), j]);
  }
  const joints: SkeletonJoint[] = [];
  const index = new Map<string, number>();
  const visit = (parentName: string | null, parentIndex: number) => {
    for (const j of children.get(parentName) ?? []) {
      index.set(j.name, joints.length);
      joints.push({ name: j.hanim11 as HAnimJointName, parent: parentIndex, center: [...j.center] });
      visit(j.name, joints.length - 1);
    }
  };
  visit(null, -1);
  const sites: SkeletonSite[] = [];
  for (const s of profile.sites) {
    if (!(s.name in HANIM_SITES)) continue;
    const parent = index.get(hanimAncestor(s.parent) ?? '');
    if (parent === undefined) continue;
    const site: SkeletonSite = { name: s.name as HAnimSiteName, parent, position: [...s.position] };
    // Profiles measured from a scene (retarget.ts) carry no site normals: palms then take the palm normal.
    if (s.normal) site.normal = [...s.normal];
    else if (s.name === 'l_palm') site.normal = [...profile.palmNormalRest.l];
    else if (s.name === 'r_palm') site.normal = [...profile.palmNormalRest.r];
    const twist = siteTwist(profile, byName, s.parent, index);
    if (twist) site.twist = twist;
    sites.push(site);
  }
  return { joints, sites };
}

/**
 * The share of its joint's twist that the skin under a site takes, as the binding spreads it over
 * the twist helper bones (src/avatar/binding.ts shareTwist): a site on the joint J of a twist chain
 * gives back what the helper takes; a site on the helper H takes its share. Undefined elsewhere.
 */
function siteTwist(profile: AvatarProfile, byName: ReadonlyMap<string, ProfileJoint>, parent: string, index: ReadonlyMap<string, number>): SiteTwist | undefined {
  for (const t of profile.twist ?? []) {
    if (t.parent !== parent && t.joint !== parent) continue;
    const j = byName.get(t.parent);
    const h = byName.get(t.joint);
    const c = byName.get(t.child);
    if (!j || !h || !c) continue;
    const childTwist = (t.bap ?? []).some((b) => b.startsWith(`${c.hanim11}_`));
    const keep = childTwist ? 0 : t.share;
    const twist: SiteTwist = { axis: unit(sub(c.center, j.center)), undo: 1 - keep };
    if (t.joint === parent) {
      twist.helper = { center: [...h.center], axis: unit(sub(c.center, h.center)), share: childTwist ? t.share : 1 - t.share };
      const child = index.get(t.child);
      if (childTwist && child !== undefined) twist.helper.child = child;
    }
    return twist;
  }
  return undefined;
}
