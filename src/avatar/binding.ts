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
//
// One part per job, composed by bindAvatar: bound-nodes.ts finds the nodes (the report's node half),
// bap-pose.ts does steps 1–3 and the root translation, eye-pose.ts the FAP-driven joints,
// morph-pose.ts the morph weights, node-writer.ts step 4 and the world matrices. Each is set up once
// per avatar; applyFrame allocates nothing.
import { Matrix4, Quaternion, Vector3, type Object3D } from 'three';
import { HANIM_SITES, type HAnimJointName } from '../../tables/hanim-joints.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import type { Vec3 } from '../kinematics/vec.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import { bindBaps } from './bap-pose.ts';
import { bindNodes } from './bound-nodes.ts';
import { bindEyes } from './eye-pose.ts';
import { bindMorphs } from './morph-pose.ts';
import { nodeWriter } from './node-writer.ts';
import { skeletonFromProfile, type AvatarProfile } from './profile.ts';

export { jointRotationInto, twistAngle } from './bap-pose.ts';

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

// Scratch objects for the measurements (jointPosition, palmNormal): they allocate only their result.
const qA = new Quaternion();
const qC = new Quaternion();
const vA = new Vector3();
const vB = new Vector3();
const mA = new Matrix4();
const mRootInv = new Matrix4();

/**
 * Binds a loaded humanoid scene. With a profile, its joint and site nodes are used as named; without
 * one, pass a profile synthesised by src/avatar/retarget.ts (profileFromScene).
 */
export function bindAvatar(scene: Object3D, profile: AvatarProfile, options: BindOptions = {}): Avatar {
  const scheme = options.scheme ?? 'profile';
  scene.updateMatrixWorld(true);
  const rootInv = new Matrix4().copy(scene.matrixWorld).invert();

  const bound = bindNodes(scene, profile, rootInv);
  const { nodes, byHanim, lookup } = bound;
  const baps = bindBaps(bound, profile, rootInv);
  const eyes = bindEyes(bound, profile);
  const morphs = bindMorphs(scene, profile);
  const writer = nodeWriter(scene, nodes);

  const palmSites = { l: lookup.get('l_palm'), r: lookup.get('r_palm') };
  const wristNodes = { l: byHanim.get('l_wrist'), r: byHanim.get('r_wrist') };
  const palmRest = profile.palmNormalRest;

  function reset(): void {
    writer.reset();
    morphs.reset();
  }

  function applyFrame(clip: FbaClip, frame: number): void {
    if (!(frame >= 0 && frame < clip.frameCount)) throw new RangeError(`frame ${frame} of ${clip.frameCount}`);
    const row = baps.row(clip, frame);
    for (const b of nodes) b.w.identity();
    baps.rotate(row);
    eyes.apply(clip, frame);
    baps.shareTwists();
    writer.write();
    if (baps.translateRoot(clip, row)) writer.moved[baps.rootIndex!] = 1;
    morphs.apply(clip, frame);
    writer.update();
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
    report: { missingJoints: bound.missingJoints, missingSites: bound.missingSites, missingMorphs: morphs.missing, missingFapJoints: eyes.missing, folded: baps.folded, dropped: baps.dropped, unmappedBones: bound.unmappedBones },
  };
}

/** Names jointPosition accepts on every avatar: H-Anim sites. */
export const SITE_NAMES = Object.keys(HANIM_SITES);
