// The binding's node lookup: the scene's object for each profile joint and site, what each joint's
// rest is (for posing it in the humanoid frame), and what the profile names that the scene lacks
// (the binding report's node half). Runs once per avatar; nothing here is on the per-frame path.
import { Matrix4, Quaternion, Vector3, type Object3D } from 'three';
import { HANIM_JOINTS, type HAnimJointName } from '../../tables/hanim-joints.ts';
import type { AvatarProfile } from './profile.ts';

export interface BoundNode {
  node: Object3D;
  restPosition: Vector3;
  restLocal: Quaternion;
  /** restLocal · restWorld⁻¹ */
  pre: Quaternion;
  restWorld: Quaternion;
  /** The node's rotation in the humanoid frame for the current frame (identity = rest). */
  w: Quaternion;
  identityRest: boolean;
}

export interface BoundNodes {
  /** One per profile joint the scene has, in profile order. */
  nodes: BoundNode[];
  /** Profile joint name (ISO name or helper bone name) → index in nodes. */
  nodeIndex: Map<string, number>;
  /** H-Anim 1.1 joint name → index in nodes. */
  byHanim: Map<HAnimJointName, number>;
  /** Every name jointPosition answers (profile, H-Anim 1.1 and ISO joint names, sites) → object. */
  lookup: Map<string, Object3D>;
  missingJoints: { joint: string; node: string }[];
  missingSites: { site: string; node: string }[];
  /** Bones of the scene (three.js Bone nodes) that no profile joint or site binds. */
  unmappedBones: string[];
}

/** Finds the profile's joints and sites in `scene` (world matrices up to date); rootInv is the
 * inverse of the scene root's world matrix, so rests are in the humanoid frame. */
export function bindNodes(scene: Object3D, profile: AvatarProfile, rootInv: Matrix4): BoundNodes {
  const nodes: BoundNode[] = [];
  const nodeIndex = new Map<string, number>();
  const byHanim = new Map<HAnimJointName, number>();
  const lookup = new Map<string, Object3D>();
  const missingJoints: BoundNodes['missingJoints'] = [];
  const missingSites: BoundNodes['missingSites'] = [];
  const boundObjects = new Set<Object3D>();
  const world = new Matrix4();
  const tmpPos = new Vector3();
  const tmpScale = new Vector3();

  for (const joint of profile.joints) {
    const node = scene.getObjectByName(joint.node);
    if (!node) {
      missingJoints.push({ joint: joint.name, node: joint.node });
      continue;
    }
    boundObjects.add(node);
    const restLocal = node.quaternion.clone();
    world.multiplyMatrices(rootInv, node.matrixWorld);
    const restWorld = new Quaternion();
    world.decompose(tmpPos, restWorld, tmpScale);
    const pre = restLocal.clone().multiply(restWorld.clone().invert());
    const identityRest = Math.abs(restLocal.w) > 1 - 1e-12 && Math.abs(restWorld.w) > 1 - 1e-12;
    nodeIndex.set(joint.name, nodes.length);
    nodes.push({ node, restPosition: node.position.clone(), restLocal, pre, restWorld, w: new Quaternion(), identityRest });
    lookup.set(joint.name, node);
    if (joint.hanim11 && joint.hanim11 in HANIM_JOINTS) {
      byHanim.set(joint.hanim11 as HAnimJointName, nodes.length - 1);
      lookup.set(joint.hanim11, node);
      const iso = HANIM_JOINTS[joint.hanim11 as HAnimJointName].iso;
      lookup.set(iso, node);
    }
  }
  for (const site of profile.sites) {
    const node = scene.getObjectByName(site.node);
    if (node) {
      lookup.set(site.name, node);
      boundObjects.add(node);
    } else missingSites.push({ site: site.name, node: site.node });
  }
  const unmappedBones: string[] = [];
  scene.traverse((o) => {
    if ((o as { isBone?: boolean }).isBone && !boundObjects.has(o)) unmappedBones.push(o.name);
  });
  return { nodes, nodeIndex, byHanim, lookup, missingJoints, missingSites, unmappedBones };
}
