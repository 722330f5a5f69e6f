// An FbaClip as a THREE.AnimationClip, for embedders who play animation through three's
// AnimationMixer instead of Avatar.applyFrame. The joint tracks are sampled from the binding itself
// (Avatar.applyFrame: BAPs → joint rotations, folding, twist sharing, FAP-driven eyes and head), so
// the mixer shows the pose the player shows; the morph tracks come from the profile's FAP → morph
// table (src/avatar/fap-morphs.ts), as the binding's do.
import {
  AnimationClip,
  InterpolateLinear,
  NumberKeyframeTrack,
  PropertyBinding,
  QuaternionKeyframeTrack,
  VectorKeyframeTrack,
  type InterpolationModes,
  type KeyframeTrack,
  type Mesh,
  type Object3D,
} from 'three';
import { BAPS } from '../../tables/bap.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Avatar } from './binding.ts';
import { fapMorphs, frameMorphWeightsInto } from './fap-morphs.ts';

/** Columns of the HumanoidRoot translations (BAPs 181–183, mm). */
const TRANSLATION_COLUMNS = BAPS.filter((b) => b.unit === 'mm').map((b) => b.id - 1);

export interface AnimationClipOptions {
  /** The clip's name (AnimationMixer.clipAction finds clips by it). Default 'fba'. */
  name?: string;
  /** Between frames: InterpolateLinear (default; slerp for rotations) or InterpolateDiscrete (the
   * player's behaviour: each frame held until the next). At frame times both give the binding's pose. */
  interpolation?: InterpolationModes;
}

/**
 * The clip as a THREE.AnimationClip for this avatar's scene: one QuaternionKeyframeTrack per bound
 * joint node, a VectorKeyframeTrack for the HumanoidRoot node's position when the clip moves it
 * (BAPs 181–183), and a NumberKeyframeTrack per morph target the FAP mapping moves on each mesh
 * that has it. Keys at frame / frameRate seconds, one per frame. Tracks name nodes by their name
 * when it is unique and valid for PropertyBinding, else by uuid (then they bind to this scene only).
 * Poses the avatar frame by frame to sample it and leaves it at rest. Example:
 *   const mixer = new AnimationMixer(avatar.scene);
 *   mixer.clipAction(fbaAnimationClip(avatar, clip)).play();
 */
export function fbaAnimationClip(avatar: Avatar, clip: FbaClip, options: AnimationClipOptions = {}): AnimationClip {
  const { scene, profile } = avatar;
  const interpolation = options.interpolation ?? InterpolateLinear;
  const ref = (o: Object3D) => (o.name && PropertyBinding.sanitizeNodeName(o.name) === o.name && scene.getObjectByName(o.name) === o ? o.name : o.uuid);
  const frames = clip.frameCount;
  const times = Float32Array.from({ length: frames }, (_, f) => f / clip.frameRate);

  // The joint nodes the binding writes (a node named twice is sampled once).
  const joints = new Map<Object3D, Float32Array>();
  for (const j of profile.joints) {
    const node = scene.getObjectByName(j.node);
    if (node && !joints.has(node)) joints.set(node, new Float32Array(frames * 4));
  }
  const rootJoint = profile.joints.find((j) => j.hanim11 === 'HumanoidRoot');
  const rootNode = rootJoint ? scene.getObjectByName(rootJoint.node) : undefined;
  const rootMoves = rootNode !== undefined && TRANSLATION_COLUMNS.some((c) => clip.bapMask[c]);
  const rootPositions = new Float32Array(rootMoves ? frames * 3 : 0);

  for (let f = 0; f < frames; f++) {
    avatar.applyFrame(clip, f);
    for (const [node, values] of joints) node.quaternion.toArray(values, f * 4);
    if (rootMoves) rootNode!.position.toArray(rootPositions, f * 3);
  }
  avatar.reset();

  const tracks: KeyframeTrack[] = [];
  for (const [node, values] of joints) tracks.push(new QuaternionKeyframeTrack(`${ref(node)}.quaternion`, times, values, interpolation));
  if (rootMoves) tracks.push(new VectorKeyframeTrack(`${ref(rootNode!)}.position`, times, rootPositions, interpolation));

  const table = fapMorphs(profile);
  const slots = table.names.length;
  const weights = new Float32Array(frames * slots);
  for (let f = 0; f < frames; f++) frameMorphWeightsInto(table, clip, f, weights.subarray(f * slots, (f + 1) * slots));
  scene.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || !mesh.morphTargetDictionary || !mesh.morphTargetInfluences) return;
    table.names.forEach((name, slot) => {
      if (mesh.morphTargetDictionary![name] === undefined) return;
      const values = Float32Array.from({ length: frames }, (_, f) => weights[f * slots + slot]!);
      tracks.push(new NumberKeyframeTrack(`${ref(mesh)}.morphTargetInfluences[${name}]`, times, values, interpolation));
    });
  });
  return new AnimationClip(options.name ?? 'fba', -1, tracks);
}
