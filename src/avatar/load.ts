// Loading an avatar from GLB bytes, in the browser or in Node (three.js's scene graph needs no
// renderer; textures are dropped in Node, where there is no image decoder).
//
// A glb may keep part of its data in other files (glTF buffers with a uri): the committed avatars keep
// their face morph targets in `<name>.morphs.bin` beside the glb (scripts/avatars/compress.mjs). The
// caller reads those files (LoadOptions.file); with LoadOptions.morphsAfter the avatar is bound and
// drawn at rest from the glb alone and its face attached when the file arrives.
import type { BufferAttribute, Mesh, Object3D } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { bindAvatar, type Avatar } from './binding.ts';
import { deferTargets, embedBuffers, externalUris, readGlb, withoutTextures, writeGlb, type DeferredTargets } from './glb.ts';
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

/** How to read the files a glb refers to, and when. */
export interface LoadOptions {
  /**
   * The bytes of a file the glb names by uri, relative to the glb (the committed avatars:
   * `<name>.morphs.bin`). Node: `(uri) => readFileSync(join(dir, uri))`; browser:
   * `(uri) => fetch(new URL(uri, glbUrl)).then((r) => r.arrayBuffer())`.
   */
  file?: (uri: string) => ArrayBuffer | Uint8Array | Promise<ArrayBuffer | Uint8Array>;
  /**
   * Bind without the morph targets kept in other files, ask `file` for them once this settles and
   * attach them when they arrive (morphsLoaded(avatar) says when; until then the face stays at rest
   * and FAPs move no morph). Without it loadAvatar resolves with every file read.
   */
  morphsAfter?: Promise<unknown>;
}

const asBytes = (b: ArrayBuffer | Uint8Array) => (b instanceof Uint8Array ? b : new Uint8Array(b));

/** The glb with every file it names read and embedded; the glb itself when it names none. */
async function withFiles(glb: ArrayBuffer | Uint8Array, file: LoadOptions['file']): Promise<ArrayBuffer | Uint8Array> {
  const uris = externalUris(readGlb(glb).json);
  if (!uris.length) return glb;
  if (!file) throw new Error(`the glb keeps part of its data in ${uris.join(', ')}: give LoadOptions.file to read it`);
  const bytes = await Promise.all(uris.map(async (uri) => asBytes(await file(uri))));
  return embedBuffers(glb, Object.fromEntries(uris.map((uri, i) => [uri, bytes[i]!])));
}

/** Parses GLB bytes into a three.js glTF result (the files it names read through options.file). */
export async function parseGlb(glb: ArrayBuffer | Uint8Array, options: Pick<LoadOptions, 'file'> = {}): Promise<GLTF> {
  return parseWhole(await withFiles(glb, options.file));
}

function parseWhole(glb: ArrayBuffer | Uint8Array): Promise<GLTF> {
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

/** The three.js mesh of each glTF primitive (mesh index, primitive index) in a loaded scene. */
function primitiveMesh(gltf: GLTF, d: DeferredTargets): Mesh {
  let found: Mesh | undefined;
  gltf.scene.traverse((o) => {
    const a = gltf.parser.associations.get(o) as { meshes?: number; primitives?: number } | undefined;
    if ((o as Mesh).isMesh && a?.meshes === d.mesh && a.primitives === d.primitive) found = o as Mesh;
  });
  if (!found) throw new Error(`glTF mesh ${d.mesh} primitive ${d.primitive} is not in the scene`);
  return found;
}

/**
 * Attaches the deferred morph targets, read from the whole glb, to the meshes of the scene loaded
 * without them, as three's GLTFLoader would have (relative targets; a target without an attribute
 * another target has takes the base attribute). Only the accessors are decoded: the scene is not
 * loaded again.
 */
async function attachTargets(gltf: GLTF, deferred: DeferredTargets[], whole: ArrayBuffer | Uint8Array): Promise<void> {
  const { json, bin } = readGlb(whole);
  json.scenes = [];
  delete json.scene;
  const accessors = (await parseWhole(writeGlb({ json, bin }))).parser;
  const attach = await Promise.all(
    deferred.map(async (d) => {
      const mesh = primitiveMesh(gltf, d);
      const g = mesh.geometry;
      const morph: Partial<Record<'position' | 'normal' | 'color', BufferAttribute[]>> = {};
      for (const [key, attr, base] of [['position', 'POSITION', g.attributes.position], ['normal', 'NORMAL', g.attributes.normal], ['color', 'COLOR_0', g.attributes.color]] as const) {
        if (!d.targets.some((t) => t[attr] !== undefined)) continue;
        morph[key] = await Promise.all(d.targets.map((t) => (t[attr] !== undefined ? (accessors.getDependency('accessor', t[attr]) as Promise<BufferAttribute>) : (base as BufferAttribute))));
      }
      return () => {
        Object.assign(g.morphAttributes, morph);
        g.morphTargetsRelative = true;
      };
    }),
  );
  // All meshes at once, between two frames.
  for (const f of attach) f();
}

/** Gives the meshes whose targets are deferred their names and weights, so the binding finds them. */
function nameTargets(gltf: GLTF, deferred: DeferredTargets[]): void {
  for (const d of deferred) {
    const mesh = primitiveMesh(gltf, d);
    mesh.morphTargetInfluences = d.weights.slice();
    mesh.morphTargetDictionary = Object.fromEntries(d.names.map((n, i) => [n, i]));
  }
}

const facesLoading = new WeakMap<Avatar, Promise<void>>();

/**
 * Resolves when the avatar's deferred morph targets are attached (at once for an avatar loaded
 * without LoadOptions.morphsAfter); rejects when their file could not be read. Draw again then.
 */
export function morphsLoaded(avatar: Avatar): Promise<void> {
  return facesLoading.get(avatar) ?? Promise.resolve();
}

/**
 * Loads an avatar from GLB bytes. Example (Node):
 *   const avatar = await loadAvatar(readFileSync('public/avatars/ada.glb'), adaProfile, { file: (uri) => readFileSync(`public/avatars/${uri}`) });
 *   avatar.applyFrame(clip, 0); avatar.jointPosition('r_index_distal_tip');
 * With `morphsAfter` the glb alone is enough to bind and draw; the face morphs follow (morphsLoaded).
 */
export async function loadAvatar(glb: ArrayBuffer | Uint8Array, profile?: AvatarProfile, options: LoadOptions = {}): Promise<Avatar> {
  const { file, morphsAfter } = options;
  const split = morphsAfter && file ? deferTargets(glb) : null;
  const gltf = await (split ? parseWhole(split.glb) : parseGlb(glb, options));
  if (split) nameTargets(gltf, split.deferred);
  // A VRM 1.0 file says which node is which bone (VRMC_vrm humanoid); trust that over names.
  const vrm = profile ? undefined : await vrmHumanBones(gltf.parser.json as { extensions?: Record<string, unknown> }, (i) => gltf.parser.getDependency('node', i) as Promise<Object3D>);
  const avatar = bindScene(gltf.scene, profile, gltf.scene.name || 'avatar', vrm);
  if (split && morphsAfter) {
    const face = morphsAfter.then(() => withFiles(glb, file)).then((whole) => attachTargets(gltf, split.deferred, whole));
    face.catch(() => undefined); // read by whoever asks morphsLoaded
    facesLoading.set(avatar, face);
  }
  return avatar;
}
