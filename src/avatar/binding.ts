// The avatar binding: an MPEG-4 FBA frame (BAPs, FAPs) posed on a three.js humanoid scene, and
// measurements of the posed body (joint and site positions, palm normals) in the humanoid frame.
//
// How a frame becomes a pose (applyFrame):
// 1. BAP rotations per H-Anim joint, exactly as src/kinematics/bap-rotation.ts defines them
//    (JOINT_BAPS columns and signs, q = Rx·Rz·Ry, unmasked BAPs read as 0). The arithmetic is redone
//    here on three.js quaternions so a frame allocates nothing; tests check it equals jointRotation.
// 2. Joints the avatar lacks (src/kinematics/joint-drivers.ts): vertebrae and foot joints fold into the nearest present ancestor
//    (its rotation · theirs, in chain order: the bend happens one joint lower); metacarpals
//    (index0…pinky0) and the sacroiliac, whose ancestor would swing the whole hand or the whole torso,
//    fold into their present children instead (theirs · the child's); l_/r_metatarsal (toe flexion)
//    is dropped when no joint takes it. The profile's eyeball and head FAPs (fapJoints) multiply in
//    after the BAPs.
// 3. Twist bones (profile.twist): the twist of a joint about its bone axis is decomposed out
//    (swing–twist) and spread over the helper bone, so skin does not collapse; the child's rotation
//    is corrected so every H-Anim joint and the hand end up exactly where plain forward kinematics
//    (src/kinematics/skeleton.ts) puts them. See shareTwist below.
// 4. Each node's local rotation = restLocal · (restWorld⁻¹ · R · restWorld), R the joint's rotation in
//    the humanoid frame (identity rests on our avatars make this R itself).
// 5. HumanoidRoot translations (181–183, mm) move the root; FAPs drive morph weights per profile.faps
//    and profile.fapCombine.
import { Matrix3, Matrix4, Object3D, Quaternion, Vector3, type Mesh } from 'three';
import { BAPS, BAP_COMPOSITION, BAP_UNITS } from '../../tables/bap.ts';
import { HANIM_JOINTS, HANIM_SITES, type HAnimJointName } from '../../tables/hanim-joints.ts';
import type { JointBaps } from '../kinematics/bap-rotation.ts';
import { drivesRow, jointDrivers } from '../kinematics/joint-drivers.ts';
import { chainDepth, type Skeleton } from '../kinematics/skeleton.ts';
import type { Vec3 } from '../kinematics/vec.ts';
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import { fapJoints, fapMorphs, frameMorphWeightsInto } from './fap-morphs.ts';
import { skeletonFromProfile, type AvatarProfile } from './profile.ts';

/** How the glTF names its bones: our H-Anim profile, or a retargeting map. */
export type NamingScheme = 'profile' | 'hanim' | 'vrm' | 'mixamo';

export interface Avatar {
  /** The avatar's root object (add it to a three.js scene). */
  readonly scene: Object3D;
  readonly profile: AvatarProfile;
  /** The H-Anim skeleton of the profile (twist bones folded), for pure forward kinematics. */
  readonly skeleton: Skeleton;
  readonly scheme: NamingScheme;
  /** Poses the avatar at one frame of a clip: masked BAPs and FAPs; everything else at rest. */
  applyFrame(clip: FbaClip, frame: number): void;
  /** Position of an H-Anim joint (1.1 or ISO 19774 name) or site, humanoid frame, metres. */
  jointPosition(name: string): Vec3;
  /** Unit vector out of the palm of the left or right hand. */
  palmNormal(side: 'l' | 'r'): Vec3;
  /** Back to the rest pose (the H-Anim default pose), neutral face. */
  reset(): void;
  /** What the profile names that the scene lacks, and how missing joints were made up for. */
  readonly report: BindingReport;
}

/**
 * A binding's gaps as data (three's PropertyBinding warns on the console for a track whose node is
 * missing; here code can read and show them). Nothing in it stops the avatar from playing: a missing
 * node is skipped, a missing joint's BAPs fold into a neighbour or are dropped.
 */
export interface BindingReport {
  /** Profile joints (ISO name or helper bone name) whose node the scene lacks. */
  missingJoints: { joint: string; node: string }[];
  /** Profile sites whose node the scene lacks (jointPosition throws for them). */
  missingSites: { site: string; node: string }[];
  /** Morph targets the profile's FAP, viseme and expression mapping moves that no mesh of the scene has. */
  missingMorphs: string[];
  /** FAP-driven joint rotations (profile.fapJoints) whose joint is not bound: those FAPs move nothing. */
  missingFapJoints: { fap: number; joint: string }[];
  /** H-Anim joints with BAPs the scene lacks, folded into a present neighbour (src/kinematics/joint-drivers.ts). */
  folded: HAnimJointName[];
  /** H-Anim joints with BAPs the scene lacks and no neighbour takes: their BAPs move nothing. */
  dropped: HAnimJointName[];
  /** Retargeting gaps: bones of the scene (three.js Bone nodes) that no profile joint or site binds. */
  unmappedBones: string[];
}

/** Options for {@link bindAvatar}. */
export interface BindOptions {
  scheme?: NamingScheme;
}

interface BoundNode {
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

interface JointDriver {
  target: number;
  own: JointBaps | null;
  /** Missing descendants folded in after the joint's own rotation, in chain order. */
  after: JointBaps[];
  /** Missing ancestors folded in before it. */
  before: JointBaps[];
}

interface TwistChain {
  j: number;
  h: number;
  c: number;
  aJC: Vector3;
  aHC: Vector3;
  /** Fraction of J's twist that stays at J. */
  keep: number;
  /** Fraction of the (J + C) twist the helper takes. */
  helper: number;
  childTwist: boolean;
}

interface MorphSlot {
  mesh: Mesh;
  /** influence index per morph slot (−1 where the mesh lacks the target) */
  index: Int32Array;
}

const STEP = BAP_UNITS.angle.step;
const AXIS_VECTORS = { x: new Vector3(1, 0, 0), y: new Vector3(0, 1, 0), z: new Vector3(0, 0, 1) } as const;
const ORDER = BAP_COMPOSITION.order;
const TRANSLATIONS = BAPS.filter((b) => b.unit === 'mm').map((b) => ({ column: b.id - 1, axis: AXIS_VECTORS[b.axis], sign: b.sign as number }));

// Scratch objects: one frame allocates nothing.
const ROW = new Int32Array(BAP_COUNT);
const qA = new Quaternion();
const qB = new Quaternion();
const qC = new Quaternion();
const vA = new Vector3();
const vB = new Vector3();
const mA = new Matrix4();
const mRootInv = new Matrix4();

/** Writes the rotation of one joint's BAPs (row as in jointRotation, offset 0) into out. */
export function jointRotationInto(row: ArrayLike<number>, baps: JointBaps, out: Quaternion): Quaternion {
  out.identity();
  for (const axis of ORDER) {
    const column = baps.column[axis];
    if (column < 0) continue;
    const value = row[column] ?? 0;
    if (value === 0) continue;
    qA.setFromAxisAngle(AXIS_VECTORS[axis], baps.sign[axis] * value * STEP);
    out.premultiply(qA);
  }
  return out;
}

/** Twist angle of q about unit axis a (swing–twist, q = swing · twist), in (−π, π]. */
export function twistAngle(q: Quaternion, a: Vector3): number {
  let d = q.x * a.x + q.y * a.y + q.z * a.z;
  let w = q.w;
  if (w < 0) {
    d = -d;
    w = -w;
  }
  return 2 * Math.atan2(d, w);
}

const ISO_TO_11 = new Map<string, HAnimJointName>(Object.entries(HANIM_JOINTS).map(([k, v]) => [v.iso, k as HAnimJointName]));

/**
 * Binds a loaded humanoid scene. With a profile, its joint and site nodes are used as named; without
 * one, pass a profile synthesised by src/avatar/retarget.ts (profileFromScene).
 */
export function bindAvatar(scene: Object3D, profile: AvatarProfile, options: BindOptions = {}): Avatar {
  const scheme = options.scheme ?? 'profile';
  scene.updateMatrixWorld(true);
  const rootInv = new Matrix4().copy(scene.matrixWorld).invert();

  const nodes: BoundNode[] = [];
  const nodeIndex = new Map<string, number>(); // profile joint name (iso / helper) → bound node
  const byHanim = new Map<HAnimJointName, number>();
  const lookup = new Map<string, Object3D>(); // measurement names → object
  const tmpPos = new Vector3();
  const tmpScale = new Vector3();

  const findNode = (name: string): Object3D | undefined => scene.getObjectByName(name);
  const missingJoints: BindingReport['missingJoints'] = [];
  const missingSites: BindingReport['missingSites'] = [];
  const missingFapJoints: BindingReport['missingFapJoints'] = [];
  const boundObjects = new Set<Object3D>();

  for (const joint of profile.joints) {
    const node = findNode(joint.node);
    if (!node) {
      missingJoints.push({ joint: joint.name, node: joint.node });
      continue;
    }
    boundObjects.add(node);
    const restLocal = node.quaternion.clone();
    mA.multiplyMatrices(rootInv, node.matrixWorld);
    const restWorld = new Quaternion();
    mA.decompose(tmpPos, restWorld, tmpScale);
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
    const node = findNode(site.node);
    if (node) {
      lookup.set(site.name, node);
      boundObjects.add(node);
    } else missingSites.push({ site: site.name, node: site.node });
  }

  // 1–2. Which BAP sets drive which bound node (src/kinematics/joint-drivers.ts).
  const shared = jointDrivers(new Set(byHanim.keys()));
  const { folded, dropped } = shared;
  const driverList: JointDriver[] = shared.drivers.map((d) => ({ target: byHanim.get(d.joint)!, own: d.own, after: d.after, before: d.before }));

  // FAP-driven joint rotations (eyeballs, head).
  const fapJointList: { column: number; target: number; axis: Vector3 }[] = [];
  for (const fj of fapJoints(profile)) {
    const h = ISO_TO_11.get(fj.joint) ?? (fj.joint in HANIM_JOINTS ? (fj.joint as HAnimJointName) : undefined);
    const target = h ? byHanim.get(h) : nodeIndex.get(fj.joint);
    if (target === undefined) {
      missingFapJoints.push({ fap: fj.column + 1, joint: fj.joint });
      continue;
    }
    fapJointList.push({ column: fj.column, target, axis: new Vector3(...fj.axis) });
  }

  // 3. Twist chains.
  const centerOf = new Map(profile.joints.map((j) => [j.name, new Vector3(...j.center)]));
  const chains: TwistChain[] = [];
  const twist = profile.twist ?? [];
  for (const t of twist) {
    const j = nodeIndex.get(t.parent);
    const h = nodeIndex.get(t.joint);
    const c = nodeIndex.get(t.child);
    const pj = centerOf.get(t.parent);
    const ph = centerOf.get(t.joint);
    const pc = centerOf.get(t.child);
    if (j === undefined || h === undefined || c === undefined || !pj || !ph || !pc) continue;
    const child11 = profile.joints.find((x) => x.name === t.child)?.hanim11 ?? t.child;
    const childTwist = (t.bap ?? []).some((b) => b.startsWith(`${child11}_`));
    chains.push({
      j,
      h,
      c,
      aJC: pc.clone().sub(pj).normalize(),
      aHC: pc.clone().sub(ph).normalize(),
      keep: childTwist ? 0 : t.share,
      helper: childTwist ? t.share : 1 - t.share,
      childTwist,
    });
  }
  const parentJoint = new Map(profile.joints.map((j) => [j.name, j.parent]));
  const jointDepth = (name: string) => chainDepth(name, (n) => parentJoint.get(n));
  const nameOfIndex = new Map([...nodeIndex].map(([k, v]) => [v, k]));
  chains.sort((a, b) => jointDepth(nameOfIndex.get(a.j)!) - jointDepth(nameOfIndex.get(b.j)!));

  // 5. Root translation.
  const rootIndex = byHanim.get('HumanoidRoot');
  const rootParentInv = new Matrix3();
  if (rootIndex !== undefined) {
    const parent = nodes[rootIndex]!.node.parent;
    if (parent) {
      mA.multiplyMatrices(rootInv, parent.matrixWorld);
      rootParentInv.setFromMatrix4(mA).invert();
    }
  }

  // FAP → morph targets (src/avatar/fap-morphs.ts).
  const morphTable = fapMorphs(profile);
  const morphNames = morphTable.names;
  const morphWeights = new Float64Array(morphNames.length);
  const morphMeshes: MorphSlot[] = [];
  scene.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || !mesh.morphTargetDictionary || !mesh.morphTargetInfluences) return;
    const index = new Int32Array(morphNames.length).fill(-1);
    let any = false;
    morphNames.forEach((n, i) => {
      const k = mesh.morphTargetDictionary![n];
      if (k !== undefined) {
        index[i] = k;
        any = true;
      }
    });
    if (any) morphMeshes.push({ mesh, index });
  });
  const missingMorphs = morphNames.filter((_, i) => !morphMeshes.some((m) => m.index[i]! >= 0));
  const unmappedBones: string[] = [];
  scene.traverse((o) => {
    if ((o as { isBone?: boolean }).isBone && !boundObjects.has(o)) unmappedBones.push(o.name);
  });

  const palmSites = { l: lookup.get('l_palm'), r: lookup.get('r_palm') };
  const wristNodes = { l: byHanim.get('l_wrist'), r: byHanim.get('r_wrist') };
  const palmRest = profile.palmNormalRest;

  // applyFrame updates the world matrices of the subtrees under the bound nodes that moved (in most
  // frames the arms, hands and face, not the legs, hair and meshes): the bound nodes parents first,
  // each with its nearest bound ancestor (−1: none).
  const depth = (o: Object3D) => {
    let d = 0;
    for (let p = o.parent; p; p = p.parent) d++;
    return d;
  };
  const topDown = nodes.map((_, i) => i).sort((a, b) => depth(nodes[a]!.node) - depth(nodes[b]!.node));
  const boundAt = new Map(nodes.map((b, i) => [b.node, i]));
  const boundParent = nodes.map((b) => {
    for (let p = b.node.parent; p && p !== scene; p = p.parent) {
      const i = boundAt.get(p);
      if (i !== undefined) return i;
    }
    return -1;
  });
  /** Per bound node: its local transform changed this frame; its world matrix is updated. */
  const moved = new Uint8Array(nodes.length);
  const updated = new Uint8Array(nodes.length);
  /** The avatar root's world matrix at the last update: when it moves, everything is updated. */
  const rootWorld = new Matrix4();

  function writeNodes(): void {
    for (let i = 0; i < nodes.length; i++) {
      const b = nodes[i]!;
      // Each write to an Object3D's quaternion recomputes its Euler `rotation` (three's onChange):
      // the product is made in scratch, and a node whose rotation is unchanged (most of the body
      // in most frames) is not written at all.
      const q = b.identityRest ? b.w : qC.copy(b.pre).multiply(b.w).multiply(b.restWorld);
      const to = b.node.quaternion;
      if (to.x !== q.x || to.y !== q.y || to.z !== q.z || to.w !== q.w) {
        to.copy(q);
        moved[i] = 1;
      }
    }
  }

  /** World matrices as scene.updateMatrixWorld(true) leaves them, redoing only the moved subtrees. */
  function updateMatrices(): void {
    scene.updateWorldMatrix(true, false);
    if (!scene.matrixWorld.equals(rootWorld)) {
      scene.updateMatrixWorld(true);
      rootWorld.copy(scene.matrixWorld);
    } else {
      for (const i of topDown) {
        const p = boundParent[i]!;
        updated[i] = p >= 0 ? updated[p]! : 0;
        if (moved[i] && !updated[i]) {
          nodes[i]!.node.updateMatrixWorld(true);
          updated[i] = 1;
        }
      }
    }
    moved.fill(0);
  }

  function reset(): void {
    for (const b of nodes) {
      b.w.identity();
      b.node.position.copy(b.restPosition);
      b.node.quaternion.copy(b.restLocal);
    }
    morphWeights.fill(0);
    for (const m of morphMeshes) m.mesh.morphTargetInfluences!.fill(0);
    scene.updateMatrixWorld(true);
    rootWorld.copy(scene.matrixWorld);
    moved.fill(0);
  }

  function applyFrame(clip: FbaClip, frame: number): void {
    if (!(frame >= 0 && frame < clip.frameCount)) throw new RangeError(`frame ${frame} of ${clip.frameCount}`);
    const base = frame * BAP_COUNT;
    for (let i = 0; i < BAP_COUNT; i++) ROW[i] = clip.bapMask[i] ? (clip.bap[base + i] ?? 0) : 0;
    for (const b of nodes) b.w.identity();

    for (const d of driverList) {
      const w = nodes[d.target]!.w;
      if (d.own && drivesRow(ROW, d.own)) jointRotationInto(ROW, d.own, w);
      for (const m of d.after) if (drivesRow(ROW, m)) w.multiply(jointRotationInto(ROW, m, qB));
      for (const m of d.before) if (drivesRow(ROW, m)) w.premultiply(jointRotationInto(ROW, m, qB));
    }

    const fbase = frame * FAP_COUNT;
    for (const fj of fapJointList) {
      if (!clip.fapMask[fj.column]) continue;
      const v = clip.fap[fbase + fj.column] ?? 0;
      if (v === 0) continue;
      nodes[fj.target]!.w.multiply(qB.setFromAxisAngle(fj.axis, v * 1e-5));
    }

    for (const ch of chains) shareTwist(ch);
    writeNodes();

    if (rootIndex !== undefined) {
      const root = nodes[rootIndex]!;
      vA.set(0, 0, 0);
      for (const t of TRANSLATIONS) {
        if (!clip.bapMask[t.column]) continue;
        const v = ROW[t.column]!;
        if (v !== 0) vA.addScaledVector(t.axis, t.sign * v * BAP_UNITS.mm.step);
      }
      vA.applyMatrix3(rootParentInv).add(root.restPosition);
      if (!root.node.position.equals(vA)) {
        root.node.position.copy(vA);
        moved[rootIndex] = 1;
      }
    }

    frameMorphWeightsInto(morphTable, clip, frame, morphWeights);
    for (const m of morphMeshes) {
      const inf = m.mesh.morphTargetInfluences!;
      for (let i = 0; i < m.index.length; i++) {
        const k = m.index[i]!;
        if (k >= 0) inf[k] = morphWeights[i]!;
      }
    }
    updateMatrices();
  }

  /**
   * Spreads twist over a helper bone H between joints J and C, keeping J·H·C = W_J·W_C and C's
   * position: θJ = twist of W_J about J→C, θC = twist of W_C about H→C (forearm only);
   * W_J ← W_J·R(aJC, −(1−keep)θJ); W_H = R(aHC, φ) with φ = helper·(θJ + θC);
   * W_C ← R(aHC, −φ)·R(aJC, (1−keep)θJ)·W_C. R(aJC, …) fixes C − J and R(aHC, …) fixes C − H, so C
   * stays put, and the products telescope, so the hand's orientation is exactly the unshared one.
   */
  function shareTwist(ch: TwistChain): void {
    const wJ = nodes[ch.j]!.w;
    const wH = nodes[ch.h]!.w;
    const wC = nodes[ch.c]!.w;
    const thetaJ = twistAngle(wJ, ch.aJC);
    const thetaC = ch.childTwist ? twistAngle(wC, ch.aHC) : 0;
    const moved = (1 - ch.keep) * thetaJ;
    const phi = ch.helper * (thetaJ + thetaC);
    if (moved === 0 && phi === 0) return;
    wJ.multiply(qB.setFromAxisAngle(ch.aJC, -moved));
    wH.setFromAxisAngle(ch.aHC, phi);
    qC.setFromAxisAngle(ch.aJC, moved);
    wC.premultiply(qC).premultiply(qB.setFromAxisAngle(ch.aHC, -phi));
  }

  function worldPosition(node: Object3D, out: Vector3): Vector3 {
    mRootInv.copy(scene.matrixWorld).invert();
    return out.setFromMatrixPosition(node.matrixWorld).applyMatrix4(mRootInv);
  }

  function jointPosition(name: string): Vec3 {
    const node = lookup.get(name) ?? lookup.get(name.replace(/^hanim_/, ''));
    if (!node) throw new Error(`avatar ${profile.name} has no joint or site ${name}`);
    worldPosition(node, vB);
    return [vB.x, vB.y, vB.z];
  }

  function palmNormal(side: 'l' | 'r'): Vec3 {
    const wi = wristNodes[side];
    const hand = wi !== undefined ? nodes[wi] : undefined;
    const node = hand?.node ?? palmSites[side];
    if (!node) throw new Error(`avatar ${profile.name} has no ${side} hand`);
    // Humanoid-frame rotation of the hand = world rotation · restWorld⁻¹ (relative to the avatar root).
    mA.multiplyMatrices(mRootInv.copy(scene.matrixWorld).invert(), node.matrixWorld);
    mA.decompose(vA, qA, vB);
    if (hand) qA.multiply(qC.copy(hand.restWorld).invert());
    const n = palmRest[side];
    vA.set(n[0], n[1], n[2]).applyQuaternion(qA).normalize();
    return [vA.x, vA.y, vA.z];
  }

  reset();
  const skeleton = skeletonFromProfile(profile);
  return {
    scene,
    profile,
    skeleton,
    scheme,
    applyFrame,
    jointPosition,
    palmNormal,
    reset,
    report: { missingJoints, missingSites, missingMorphs, missingFapJoints, folded, dropped, unmappedBones },
  };
}

/** Names jointPosition accepts on every avatar: H-Anim sites. */
export const SITE_NAMES = Object.keys(HANIM_SITES);
