// Loading an avatar from GLB bytes, in the browser or in Node (three.js's scene graph needs no
// renderer; textures are dropped in Node, where there is no image decoder).
import type { Object3D } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { bindAvatar, type Avatar } from './binding.ts';
import { withoutTextures } from './glb.ts';
import type { AvatarProfile } from './profile.ts';
import type { HAnimJointName } from '../../tables/hanim-joints.ts';
import { detectScheme, profileFromScene, vrmHumanBones } from './retarget.ts';

/**
 * A GLTFLoader that also reads EXT_meshopt_compression (the committed avatars are compressed at build
 * time, scripts/avatars/compress.mjs); KHR_mesh_quantization needs no decoder. Use it wherever a glb
 * is parsed, in the browser and in Node.
 */
export function gltfLoader(): GLTFLoader {
  return new GLTFLoader().setMeshoptDecoder(MeshoptDecoder);
}

/** Parses GLB bytes into a three.js glTF result. */
export function parseGlb(glb: ArrayBuffer | Uint8Array): Promise<GLTF> {
  const inBrowser = typeof document !== 'undefined';
  const bytes = inBrowser ? (glb instanceof Uint8Array ? glb : new Uint8Array(glb)) : withoutTextures(glb);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => gltfLoader().parse(buffer, '', resolve, reject));
}

/**
 * Binds a scene: with our profile by its node names; without one by a VRM 1.0 humanBones map when
 * given, else by the naming scheme detected (H-Anim, VRM 1.0, Mixamo). Throws when no scheme maps at
 * least 10 bones.
 */
export function bindScene(scene: Object3D, profile?: AvatarProfile, name = scene.name || 'avatar', vrmBones?: ReadonlyMap<HAnimJointName, Object3D>): Avatar {
  if (profile) return bindAvatar(scene, profile, { scheme: 'profile' });
  if (vrmBones && vrmBones.size >= 10) return bindAvatar(scene, profileFromScene(scene, 'vrm', name, vrmBones), { scheme: 'vrm' });
  const scheme = detectScheme(scene);
  if (!scheme) throw new Error('no H-Anim, VRM or Mixamo bone names found in the glTF');
  return bindAvatar(scene, profileFromScene(scene, scheme, name), { scheme });
}

/**
 * Loads an avatar from GLB bytes. Example (Node):
 *   const avatar = await loadAvatar(readFileSync('public/avatars/ada.glb'), adaProfile);
 *   avatar.applyFrame(clip, 0); avatar.jointPosition('r_index_distal_tip');
 */
export async function loadAvatar(glb: ArrayBuffer | Uint8Array, profile?: AvatarProfile): Promise<Avatar> {
  const gltf = await parseGlb(glb);
  // A VRM 1.0 file says which node is which bone (VRMC_vrm humanoid); trust that over names.
  const vrm = profile ? undefined : await vrmHumanBones(gltf.parser.json as { extensions?: Record<string, unknown> }, (i) => gltf.parser.getDependency('node', i) as Promise<Object3D>);
  return bindScene(gltf.scene, profile, gltf.scene.name || 'avatar', vrm);
}
