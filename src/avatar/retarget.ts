// Binding a humanoid glTF that has no profile of ours: detect how it names its bones (H-Anim,
// VRM 1.0 humanoid, Mixamo), map them to H-Anim joints (tables/retarget-*.ts), bring the arms into
// the H-Anim default pose if the model stands in a T- or A-pose, and describe the result as an
// AvatarProfile (joint centres, sites, palm normals) measured from the scene itself. Bones whose
// rest rotation is not identity are handled by the binding's rest correction
// (local = restLocal · (restWorld⁻¹ · R · restWorld)).
import { Matrix4, Object3D, Quaternion, Vector3 } from 'three';
import { HANIM_JOINTS, HANIM_SITES, type HAnimJointName, type HAnimSiteName } from '../../tables/hanim-joints.ts';
import { MIXAMO_SITES, MIXAMO_TO_HANIM } from '../../tables/retarget-mixamo.ts';
import { VRM_TO_HANIM } from '../../tables/retarget-vrm.ts';
import type { Vec3 } from '../kinematics/vec.ts';
import type { NamingScheme } from './binding.ts';
import type { AvatarProfile, ProfileFapJoint, ProfileJoint, ProfileSite } from './profile.ts';

const ISO_TO_11 = new Map<string, HAnimJointName>(Object.entries(HANIM_JOINTS).map(([k, v]) => [v.iso, k as HAnimJointName]));

/** The bone name without a Mixamo prefix (`mixamorig:Hips`, `mixamorig1_Hips`, `mixamorigHips` → `Hips`). */
function stripMixamoPrefix(name: string): string {
  return name.replace(/^mixamorig\d*[:_]?/, '');
}

/** The H-Anim joint a bone name stands for under a naming scheme, if any. */
export function hanimJointOf(name: string, scheme: Exclude<NamingScheme, 'profile'>): HAnimJointName | null {
  if (scheme === 'hanim') {
    const n = name.replace(/^hanim_/, '');
    if (n in HANIM_JOINTS) return n as HAnimJointName;
    return ISO_TO_11.get(n) ?? null;
  }
  if (scheme === 'vrm') return (VRM_TO_HANIM as Record<string, HAnimJointName>)[name] ?? null;
  return (MIXAMO_TO_HANIM as Record<string, HAnimJointName>)[stripMixamoPrefix(name)] ?? null;
}

function siteOf(name: string, scheme: Exclude<NamingScheme, 'profile'>): HAnimSiteName | null {
  if (scheme === 'hanim') {
    const n = name.replace(/^hanim_/, '');
    return n in HANIM_SITES ? (n as HAnimSiteName) : null;
  }
  if (scheme === 'mixamo') return (MIXAMO_SITES as Record<string, HAnimSiteName>)[stripMixamoPrefix(name)] ?? null;
  return null;
}

/** The naming scheme most of a scene's node names follow; null when none maps at least 10 bones. */
/**
 * Bones a VRM 1.0 file names in its VRMC_vrm extension (humanoid.humanBones: VRM bone → node index),
 * resolved to scene objects by `nodeObject`. Empty when the file has no such extension.
 */
export async function vrmHumanBones(
  json: { extensions?: Record<string, unknown> },
  nodeObject: (index: number) => Promise<Object3D>,
): Promise<Map<HAnimJointName, Object3D>> {
  const out = new Map<HAnimJointName, Object3D>();
  const ext = json.extensions?.VRMC_vrm as { humanoid?: { humanBones?: Record<string, { node: number }> } } | undefined;
  for (const [bone, ref] of Object.entries(ext?.humanoid?.humanBones ?? {})) {
    const h = (VRM_TO_HANIM as Record<string, HAnimJointName>)[bone];
    if (h && typeof ref?.node === 'number') out.set(h, await nodeObject(ref.node));
  }
  return out;
}

export function detectScheme(scene: Object3D): Exclude<NamingScheme, 'profile'> | null {
  const counts = { hanim: new Set<string>(), vrm: new Set<string>(), mixamo: new Set<string>() };
  scene.traverse((o) => {
    for (const s of ['hanim', 'vrm', 'mixamo'] as const) {
      const j = hanimJointOf(o.name, s);
      if (j) counts[s].add(j);
    }
  });
  let best: Exclude<NamingScheme, 'profile'> | null = null;
  let n = 9;
  for (const s of ['hanim', 'vrm', 'mixamo'] as const) {
    if (counts[s].size > n) {
      best = s;
      n = counts[s].size;
    }
  }
  return best;
}

const _m = new Matrix4();
const _v = new Vector3();
const _w = new Vector3();
const _q2 = new Quaternion();

function positionIn(root: Object3D, node: Object3D, out = new Vector3()): Vector3 {
  _m.copy(root.matrixWorld).invert().multiply(node.matrixWorld);
  return out.setFromMatrixPosition(_m);
}

function worldRotationIn(root: Object3D, node: Object3D, out = new Quaternion()): Quaternion {
  _m.copy(root.matrixWorld).invert().multiply(node.matrixWorld);
  _m.decompose(_v, out, _w);
  return out;
}

/** Upper-arm direction of the H-Anim default pose (arms down, 5° away from the body). */
const ARM_DOWN = { l: new Vector3(Math.sin((5 * Math.PI) / 180), -Math.cos((5 * Math.PI) / 180), 0), r: new Vector3(-Math.sin((5 * Math.PI) / 180), -Math.cos((5 * Math.PI) / 180), 0) };

/**
 * Brings arms that stand out from the body (T-pose, A-pose) down into the H-Anim default pose, by the
 * shortest rotation of each shoulder bone. Arms already within 20° of the default stay as they are.
 */
export function lowerArms(root: Object3D, bones: Map<HAnimJointName, Object3D>): void {
  root.updateMatrixWorld(true);
  for (const side of ['l', 'r'] as const) {
    const shoulder = bones.get(`${side}_shoulder`);
    const elbow = bones.get(`${side}_elbow`);
    if (!shoulder || !elbow) continue;
    const dir = positionIn(root, elbow).sub(positionIn(root, shoulder)).normalize();
    if (dir.angleTo(ARM_DOWN[side]) < (20 * Math.PI) / 180) continue;
    const turn = new Quaternion().setFromUnitVectors(dir, ARM_DOWN[side]);
    // New world rotation = turn · restWorld; local = parentWorld⁻¹ · that.
    const world = worldRotationIn(root, shoulder, new Quaternion());
    const parentWorld = shoulder.parent ? worldRotationIn(root, shoulder.parent, _q2) : _q2.identity();
    shoulder.quaternion.copy(parentWorld.invert().multiply(turn.multiply(world)));
    root.updateMatrixWorld(true);
  }
}

const FINGERS = ['thumb', 'index', 'middle', 'ring', 'pinky'] as const;

/**
 * A profile for a scene without one: bones mapped by the scheme, joint centres and sites measured
 * in the scene (relative to root), palm normals by the same rule as our avatars' profiles
 * (left: (pinky MCP − wrist) × (index MCP − wrist), right: the opposite order). Fingertip sites are
 * an unmapped child of the distal bone (Mixamo's …4 end bones, our tip nodes), else extrapolated
 * along the distal bone; palms lie between wrist and middle MCP, 1.5 cm out along the palm normal.
 * Missing site nodes are added to the scene as empty children of their bone.
 */
export function profileFromScene(
  root: Object3D,
  scheme: Exclude<NamingScheme, 'profile'>,
  name = 'retargeted',
  explicit?: ReadonlyMap<HAnimJointName, Object3D>,
): AvatarProfile {
  const bones = new Map<HAnimJointName, Object3D>(explicit ?? []);
  const siteNodes = new Map<HAnimSiteName, Object3D>();
  root.traverse((o) => {
    if ((o as { isMesh?: boolean }).isMesh) return;
    const j = explicit ? null : hanimJointOf(o.name, scheme);
    if (j && !bones.has(j)) bones.set(j, o);
    const s = siteOf(o.name, scheme);
    if (s && !siteNodes.has(s)) siteNodes.set(s, o);
  });
  lowerArms(root, bones);
  root.updateMatrixWorld(true);
  const boneOf = new Map<Object3D, HAnimJointName>([...bones].map(([k, v]) => [v, k]));
  // Bones named by an explicit map may share names or have none: give them unique ones to bind by.
  const used = new Set<string>();
  root.traverse((o) => {
    if (!boneOf.has(o)) return;
    if (!o.name || used.has(o.name) || root.getObjectByName(o.name) !== o) o.name = `${o.name || 'bone'}__${HANIM_JOINTS[boneOf.get(o)!].iso}`;
    used.add(o.name);
  });
  const joints: ProfileJoint[] = [];
  root.traverse((o) => {
    const h = boneOf.get(o);
    if (!h) return;
    let parent: string | null = null;
    for (let p = o.parent; p && p !== root.parent; p = p.parent) {
      const ph = boneOf.get(p);
      if (ph) {
        parent = HANIM_JOINTS[ph].iso;
        break;
      }
    }
    const c = positionIn(root, o);
    joints.push({ name: HANIM_JOINTS[h].iso, node: o.name, hanim11: h, parent, center: [c.x, c.y, c.z] });
  });

  const pos = (j: HAnimJointName) => (bones.get(j) ? positionIn(root, bones.get(j)!) : null);
  const sites: ProfileSite[] = [];
  const addSite = (site: HAnimSiteName, parent: HAnimJointName, at: Vector3) => {
    const bone = bones.get(parent);
    if (!bone) return;
    let node = siteNodes.get(site);
    if (!node) {
      node = new Object3D();
      node.name = `${site}__site`;
      bone.add(node);
      root.updateMatrixWorld(true);
      _m.copy(bone.matrixWorld).invert().multiply(root.matrixWorld);
      node.position.copy(at).applyMatrix4(_m);
      node.updateMatrixWorld(true);
    }
    const p = positionIn(root, node);
    sites.push({ name: site, node: node.name, parent: HANIM_JOINTS[parent].iso, position: [p.x, p.y, p.z] });
  };

  const palmNormalRest: { l: Vec3; r: Vec3 } = { l: [-1, 0, 0], r: [1, 0, 0] };
  for (const side of ['l', 'r'] as const) {
    for (const f of FINGERS) {
      const distal = `${side}_${f}3` as HAnimJointName;
      const middle = `${side}_${f}2` as HAnimJointName;
      const site = `${side}_${f}_distal_tip` as HAnimSiteName;
      const bone = bones.get(distal);
      if (!bone) continue;
      let at: Vector3 | null = null;
      if (!siteNodes.has(site)) {
        const child = bone.children.find((c) => !boneOf.has(c) && !(c as { isMesh?: boolean }).isMesh);
        if (child) siteNodes.set(site, child);
        else {
          const d = pos(distal)!;
          const m = pos(middle);
          at = m ? d.clone().add(d.clone().sub(m).multiplyScalar(0.8)) : d.clone();
        }
      }
      addSite(site, distal, at ?? new Vector3());
    }
    const wrist = pos(`${side}_wrist`);
    const index = pos(`${side}_index1`);
    const pinky = pos(`${side}_pinky1`);
    const middle = pos(`${side}_middle1`) ?? index;
    if (wrist && index && pinky) {
      const a = pinky.clone().sub(wrist);
      const b = index.clone().sub(wrist);
      const n = side === 'l' ? a.cross(b) : b.cross(a);
      n.normalize();
      palmNormalRest[side] = [n.x, n.y, n.z];
      const palm = wrist.clone().lerp(middle!, 0.55).addScaledVector(n, 0.015);
      addSite(`${side}_palm`, `${side}_wrist`, palm);
    }
  }
  for (const [site, node] of siteNodes) {
    if (sites.some((s) => s.name === site)) continue;
    const parent = HANIM_SITES[site].parent;
    if (bones.has(parent)) {
      const p = positionIn(root, node);
      sites.push({ name: site, node: node.name, parent: HANIM_JOINTS[parent].iso, position: [p.x, p.y, p.z] });
    }
  }

  const le = pos('l_eyeball_joint');
  const re = pos('r_eyeball_joint');
  const es = le && re ? le.distanceTo(re) : 0;
  const fapJoints: ProfileFapJoint[] = [
    { fap: 23, joint: 'l_eyeball_joint', axis: [0, 1, 0] },
    { fap: 24, joint: 'r_eyeball_joint', axis: [0, 1, 0] },
    { fap: 25, joint: 'l_eyeball_joint', axis: [1, 0, 0] },
    { fap: 26, joint: 'r_eyeball_joint', axis: [1, 0, 0] },
    { fap: 48, joint: 'skullbase', axis: [1, 0, 0] },
    { fap: 49, joint: 'skullbase', axis: [0, 1, 0] },
    { fap: 50, joint: 'skullbase', axis: [0, 0, 1] },
  ];
  return {
    name,
    glb: '',
    joints,
    sites,
    palmNormalRest,
    fapu: { ES0: es, IRISD0: 0, ENS0: 0, MNS0: 0, MW0: 0 },
    faps: [],
    fapJoints,
    twist: [],
    retargetedFrom: scheme,
  };
}
