// The three.js stage: renderer, lights, camera with orbit/zoom/pan and presets, and the avatar.
// It renders on demand (a pose or camera change marks it dirty) and never while the tab is hidden.
import { Box3, Color, DirectionalLight, HemisphereLight, InterleavedBuffer, InterleavedBufferAttribute, Matrix4, PerspectiveCamera, Raycaster, Scene, SRGBColorSpace, Vector2, Vector3, WebGLRenderer, type BufferAttribute, type Material, type Mesh, type Object3D, type SkinnedMesh } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Avatar } from '../avatar/binding.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import { FollowPath, type PresetView } from './framing.ts';

export type CameraPreset = 'front' | 'side' | 'hands' | 'face';

const BACKGROUND = 0xdfe4ea;
/** Metres of view kept above the head: with the thumb on the forehead (ASL "father") the fingertips
 * of an open hand stand 9 cm (ada) to 11 cm (ben) above the top of the head. */
const ABOVE_HEAD = 0.12;
/** The Front picture is at most this many mouth widths tall at the mouth: the mouth is then 41.6 px
 * wide in a 640 px tall view (ada and ben) — over the 40 px (1/16 of the height) a viewer needs to
 * read it, with 4 % to spare for the camera's slight angle and the face's own movement. 15 would
 * give 42.4 px but cut the hands of 1 % more signs; 15.6, 40.8 px. Why it follows the signs: framing.ts. */
const MOUTH_WIDTHS = 15.3;
/** Metres of picture over the head in the Front view at rest (about 50 px of 640): the camera
 * follows a sign that reaches higher (framing.ts), so this is headroom, not room for the hands. From
 * 12 cm the camera moved (more than 2 cm) for 50 % of the dictionary's signs (ada; ben 33 %), from
 * 5 cm for 21 % (ben 13 %), from 2 cm for 16 % (ben 11 %) with the head at the very edge. */
const FRONT_HEADROOM = 0.05;
// Scratch objects: per-frame code allocates nothing.
const pointer = new Vector2();
const raycaster = new Raycaster();
const projected = new Vector3();

/** Thrown by createStage when the browser gives no WebGL context (or ?nowebgl=1 asks to act so). */
export class NoWebGLError extends Error {}

export interface Stage {
  readonly canvas: HTMLCanvasElement;
  setAvatar(avatar: Avatar | null): void;
  preset(name: CameraPreset): void;
  /** Tells the stage which frame of which clip the avatar shows: the Front view follows the signs
   * (src/player/framing.ts) until the viewer moves the camera; the other presets stay still. */
  follow(clip: FbaClip | null, frame: number): void;
  /** Marks the picture stale; it is drawn at the next animation frame the tab is visible. */
  invalidate(): void;
  /** Draws now if stale and visible; returns whether it drew. Called from the app's frame loop. */
  renderIfNeeded(): boolean;
  /** Compiles the avatar's shaders with this stage's lights before it is shown (in parallel where
   * the browser has KHR_parallel_shader_compile, else at once), so its first draw need not. */
  compile(avatar: Avatar): Promise<void>;
  /** True when the client point (CSS px) hits the avatar's mesh. */
  hitsAvatar(clientX: number, clientY: number): boolean;
  /** Where a point of the scene (metres) is drawn: CSS px from the canvas's top left corner. */
  project(point: readonly number[]): [number, number];
  dispose(): void;
}

export interface StageOptions {
  forceNoWebGL?: boolean;
  /** Told when the WebGL context is lost (GPU reset, too many contexts) and when it is back; the
   * stage draws again by itself once restored. */
  onContext?: (state: 'lost' | 'restored') => void;
}

/** Example: createStage(canvas).preset('front') — throws NoWebGLError without WebGL. */
export function createStage(canvas: HTMLCanvasElement, options: StageOptions = {}): Stage {
  let renderer: WebGLRenderer;
  try {
    if (options.forceNoWebGL) throw new Error('WebGL turned off by ?nowebgl=1');
    renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (error) {
    throw new NoWebGLError(error instanceof Error ? error.message : String(error));
  }
  // bench/site.ts reads this and the compile marks below: where the time before the first draw goes.
  performance.mark('stage:webgl');
  // three.js keeps the scene through a context loss and uploads it again after the restore;
  // preventDefault tells the browser a restore is wanted. Until then nothing can be drawn.
  let contextLost = false;
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault();
    contextLost = true;
    options.onContext?.('lost');
  });
  canvas.addEventListener('webglcontextrestored', () => {
    contextLost = false;
    dirty = true;
    options.onContext?.('restored');
  });
  renderer.outputColorSpace = SRGBColorSpace;
  // Opaque meshes drawn grouped by shader program, then in three's own order (material, depth):
  // each change of program uploads the camera, the lights and the material's uniforms again, and
  // three's order by material alone changed program at 11 of ada's 14 draws (now once per program: 6).
  renderer.setOpaqueSort((a, b) => a.groupOrder - b.groupOrder || a.renderOrder - b.renderOrder || programOf(a.material) - programOf(b.material) || a.material.id - b.material.id || a.z - b.z || a.id - b.id);
  const programOf = (material: Material) => (renderer.properties.get(material) as { currentProgram?: { id: number } }).currentProgram?.id ?? 0;
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  lightForSigning(scene);
  // World matrices are kept by their owners, not recomputed for the whole scene at each draw (three's
  // default): the lights stand still (updated here once), the camera is updated by the renderer (it
  // has no parent), and the avatar's binding brings its matrices up to date in applyFrame and reset,
  // redoing only the subtrees that moved (avatar/node-writer.ts) — three would recompose all 228
  // nodes of ada's scene each frame.
  scene.matrixWorldAutoUpdate = false;
  scene.updateMatrixWorld(true);
  const camera = new PerspectiveCamera(30, 4 / 3, 0.01, 30);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.keys = { LEFT: 'ArrowLeft', UP: 'ArrowUp', RIGHT: 'ArrowRight', BOTTOM: 'ArrowDown' };
  controls.listenToKeyEvents(canvas); // arrow keys pan when the canvas has focus
  let dirty = true;
  /** Whether anything was drawn yet (an avatar, or the empty stage after one). */
  let painted = false;
  controls.addEventListener('change', () => (dirty = true));
  let avatar: Avatar | null = null;
  let current: CameraPreset = 'front';

  /** The CSS size the renderer was last given. */
  const sized = { w: 0, h: 0 };
  const resize = () => {
    const w = canvas.clientWidth || canvas.width;
    const h = canvas.clientHeight || canvas.height;
    // The same size again (the ResizeObserver's first call, right after this one) would reset the
    // drawing buffer for nothing: a picture the page must composite again before the first draw.
    if (w === 0 || h === 0 || (w === sized.w && h === sized.h)) return;
    Object.assign(sized, { w, h });
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    dirty = true;
  };
  const observer = new ResizeObserver(resize);
  observer.observe(canvas);
  resize();

  let rest: RestLandmarks | null = null;
  /** The preset's camera as placed, and whether the Front view follows the signs from it. */
  let base: PresetView | null = null;
  let following = false;
  /** Where follow() last put the camera: anywhere else, the viewer has moved it. */
  const placed = new Vector3();
  /** The Front view's shifts over each clip shown (metres), for the avatar it was made on. */
  let shifts = new WeakMap<FbaClip, FollowPath>();

  function aim(view: PresetView, up = 0) {
    camera.fov = view.fov;
    camera.position.set(view.position[0], view.position[1] + up, view.position[2]);
    controls.target.set(view.target[0], view.target[1] + up, view.target[2]);
    camera.updateProjectionMatrix();
    controls.update();
    placed.copy(camera.position);
    dirty = true;
  }

  function place(name: CameraPreset) {
    current = name;
    if (!avatar || !rest) return;
    base = presetView(name, rest, camera.aspect);
    following = name === 'front';
    aim(base);
  }

  return {
    canvas,
    setAvatar(next) {
      if (avatar) scene.remove(avatar.scene);
      avatar = next;
      rest = null;
      shifts = new WeakMap();
      if (avatar) {
        // The skinned mesh moves far from its rest bounds while signing: never cull it.
        avatar.scene.traverse((o) => (o.frustumCulled = false));
        oneProgramPerMaterial(avatar.scene);
        fewerPrograms(avatar.scene); // after: a material's copy has no defaultAttributeValues
        scene.add(avatar.scene);
        avatar.scene.updateMatrixWorld(true); // now under this scene, which no longer does it per draw
        rest = restLandmarks(avatar);
        place(current);
      }
      dirty = true;
    },
    preset: place,
    follow(clip, frame) {
      if (!following || !avatar || !rest || !base) return;
      // The viewer turned, zoomed or panned (mouse, touch, keys): the camera stays where they put it.
      if (camera.position.distanceToSquared(placed) > 1e-10) return void (following = false);
      let up = 0;
      if (clip) {
        let path = shifts.get(clip);
        if (!path) {
          path = frontFollow(clip, avatar.skeleton, rest, base);
          shifts.set(clip, path);
        }
        up = path.at(frame);
      }
      if (Math.abs(camera.position.y - (base.position[1] + up)) > 1e-6) aim(base, up);
    },
    invalidate() {
      dirty = true;
    },
    renderIfNeeded() {
      // Before the first avatar there is nothing to draw: the canvas stays clear over the stage's
      // own background (app.css, the colour a draw would clear it to), and the page composites no
      // picture of an empty stage while the avatar's programs link.
      if (!dirty || document.hidden || contextLost || (!avatar && !painted)) return false;
      dirty = false;
      painted = true;
      renderer.render(scene, camera);
      return true;
    },
    compile(next) {
      if (contextLost) return Promise.resolve();
      performance.mark('stage:compile');
      const compiled = () => void performance.mark('stage:compiled');
      oneProgramPerMaterial(next.scene); // the materials it will be drawn with
      fewerPrograms(next.scene);
      // Without the extension compileAsync only polls the programs on timers: compile in order now.
      if (!renderer.extensions.has('KHR_parallel_shader_compile')) return Promise.resolve(renderer.compile(next.scene, camera, scene)).then(compiled);
      return renderer.compileAsync(next.scene, camera, scene).then(compiled);
    },
    hitsAvatar(clientX, clientY) {
      if (!avatar) return false;
      const rect = canvas.getBoundingClientRect();
      pointer.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
      raycaster.setFromCamera(pointer, camera);
      return raycaster.intersectObject(avatar.scene, true).length > 0;
    },
    project(point) {
      projected.set(point[0]!, point[1]!, point[2]!).project(camera);
      return [((projected.x + 1) / 2) * canvas.clientWidth, ((1 - projected.y) / 2) * canvas.clientHeight];
    },
    dispose() {
      observer.disconnect();
      controls.dispose();
      renderer.dispose();
    },
  };
}

/** The white three draws a mesh's vertex colors with where its geometry has none (a vertex
 * attribute's constant value when no buffer feeds it). */
const NO_VERTEX_COLOR = [1, 1, 1];

/**
 * Lets the meshes that differ only in whether they have vertex colors share one shader program:
 * three makes one program for the meshes with RGBA vertex colors (glTF COLOR_0: ada's skin and
 * eyes), one for those with none (clothes, teeth, brows…) and more per morph and side, and each
 * is linked before the first draw (SwiftShader here: tens of ms each) and switched to at every draw.
 * A mesh without vertex colors is drawn with vertex colors that are white (its material's
 * defaultAttributeValues: the attribute's constant value, 1 × the material's colour is the colour);
 * RGBA colors whose alpha is 1 everywhere are read as RGB (the same bytes, every 4th skipped). The
 * picture is the same to the bit; ada's first draw links 2 programs instead of 3, 4 instead of 6
 * once the face morphs are in (double-sided hair and lashes keep theirs). Idempotent.
 */
function fewerPrograms(root: Object3D): void {
  root.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || Array.isArray(mesh.material)) return;
    const geometry = mesh.geometry;
    const color = geometry.attributes.color;
    const material = mesh.material as Material & { vertexColors: boolean; defaultAttributeValues?: Record<string, number[]> };
    if (!color) {
      material.vertexColors = true;
      material.defaultAttributeValues = { ...material.defaultAttributeValues, color: NO_VERTEX_COLOR };
    } else if (color.itemSize === 4 && !(color instanceof InterleavedBufferAttribute) && material.vertexColors && opaqueEverywhere(color)) {
      geometry.setAttribute('color', new InterleavedBufferAttribute(new InterleavedBuffer(color.array, 4), 3, 0, color.normalized));
    }
  });
}

/** True when every alpha (4th component) of the colors is 1. */
function opaqueEverywhere(color: BufferAttribute): boolean {
  for (let i = 0; i < color.count; i++) if (color.getW(i) !== 1) return false;
  return true;
}

/** Gives each mesh a material no mesh of another shader variant shares. glTF files share a material
 * between primitives (ada's skin, hair and teeth are on the body without morph targets and on the
 * head with 58), and three keeps one program per material: drawing the two meshes in turn made it
 * look the program up again for each of them at every draw (parameters, cache key string) and upload
 * all its uniforms anew. A copy is the same material (same parameters and shader), so the picture
 * is the same. Idempotent: a material already used by one variant only is kept. */
function oneProgramPerMaterial(root: Object3D): void {
  /** Per material: the first variant seen using it, and the copies made for the others. */
  const owners = new Map<Material, { variant: string; copies: Map<string, Material> }>();
  root.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || Array.isArray(mesh.material)) return;
    const morphs = mesh.geometry.morphAttributes;
    const variant = `${(mesh as SkinnedMesh).isSkinnedMesh === true} ${morphs.position?.length ?? 0} ${morphs.normal?.length ?? 0} ${morphs.color?.length ?? 0}`;
    const material = mesh.material;
    const owner = owners.get(material);
    if (!owner) return void owners.set(material, { variant, copies: new Map() });
    if (owner.variant === variant) return;
    let copy = owner.copies.get(variant);
    if (!copy) owner.copies.set(variant, (copy = material.clone()));
    mesh.material = copy;
  });
}

/** Rest-pose landmarks the presets frame (metres, humanoid frame: +y up, the avatar faces +z),
 * taken once per avatar, so a preset picked mid-sign frames the same as at rest. */
export interface RestLandmarks {
  /** The top of the head, hair included. */
  top: number;
  waist: number;
  chest: number;
  /** The farther elbow's and shoulder's distance sideways from the midline. */
  elbows: number;
  shoulders: number;
  chin: number;
  /** Height of the forehead site (the middle of the forehead, over the eyebrows). */
  forehead: number;
  /** Depth of the face's plane (5 cm behind the nose tip). */
  face: number;
  /** The mouth at rest: the distance between its corner sites and their depth (m); absent on an
   * avatar without those sites. */
  mouth?: { width: number; z: number };
}

/** Reads the landmarks off an avatar in its rest pose. */
export function restLandmarks(avatar: Avatar): RestLandmarks {
  const at = (joint: string) => avatar.jointPosition(joint);
  return {
    top: restTop(avatar.scene),
    waist: at('navel')[1],
    chest: at('sternum')[1],
    elbows: Math.max(Math.abs(at('l_elbow')[0]), Math.abs(at('r_elbow')[0])),
    shoulders: Math.max(Math.abs(at('l_shoulder')[0]), Math.abs(at('r_shoulder')[0])),
    chin: at('chin')[1],
    forehead: at('forehead')[1],
    face: at('nose_tip')[2] - 0.05,
    ...mouthOf(avatar),
  };
}

/** Metres: at a pose within NEAR_BIND of the bind pose, a vertex is drawn within this of its bind
 * position (bone matrices off by 1e-6 per element move a point 2 m out by under 0.01 mm). */
const BIND_MARGIN = 1e-3;
const NEAR_BIND = 1e-6;

/** The highest point of the meshes as drawn (metres, scene frame): bit for bit what
 * Box3.setFromObject(root, true).max.y gives, at a fraction of its cost (it skins every vertex in
 * JavaScript: ~50 ms before the first draw here). At rest the skinning moves nothing (every bone
 * where the mesh was bound, no morph weighed in), so the top vertex is among those whose bind
 * position is within BIND_MARGIN of the highest bind position: only those are skinned, as three does.
 * Meshes away from their bind pose are skinned whole. */
function restTop(root: Object3D): number {
  root.updateMatrixWorld(true);
  let top = -Infinity;
  const atBind: { mesh: SkinnedMesh; y: Float64Array }[] = [];
  root.traverse((o) => {
    const mesh = o as SkinnedMesh;
    const position = mesh.isMesh ? mesh.geometry.attributes.position : undefined;
    if (!position) return;
    if (mesh.isSkinnedMesh && !mesh.morphTargetInfluences?.some((w) => w !== 0) && nearBind(mesh.skeleton)) {
      const e = mesh.matrixWorld.elements;
      const y = new Float64Array(position.count);
      for (let i = 0; i < y.length; i++) y[i] = e[1]! * position.getX(i) + e[5]! * position.getY(i) + e[9]! * position.getZ(i) + e[13]!;
      atBind.push({ mesh, y });
    } else top = Math.max(top, new Box3().expandByObject(mesh, true).max.y);
  });
  const bindTop = Math.max(...atBind.map(({ y }) => y.reduce((a, b) => Math.max(a, b), -Infinity)));
  for (const { mesh, y } of atBind)
    for (let i = 0; i < y.length; i++) if (y[i]! >= bindTop - BIND_MARGIN) top = Math.max(top, mesh.getVertexPosition(i, vertex).applyMatrix4(mesh.matrixWorld).y);
  return top;
}
const vertex = new Vector3();
const skinning = new Matrix4();

/** True when every bone is within NEAR_BIND of where the skeleton was bound (bone world · bone inverse ≈ I). */
function nearBind(skeleton: SkinnedMesh['skeleton']): boolean {
  return skeleton.bones.every((bone, i) => skinning.multiplyMatrices(bone.matrixWorld, skeleton.boneInverses[i]!).elements.every((v, k) => Math.abs(v - (k % 5 === 0 ? 1 : 0)) < NEAR_BIND));
}

function mouthOf(avatar: Avatar): { mouth?: { width: number; z: number } } {
  try {
    const l = avatar.jointPosition('l_mouth_corner');
    const r = avatar.jointPosition('r_mouth_corner');
    return { mouth: { width: Math.hypot(l[0] - r[0], l[1] - r[1], l[2] - r[2]), z: (l[2] + r[2]) / 2 } };
  } catch {
    return {}; // a foreign avatar without the mouth-corner sites
  }
}

const FOV = 30;

/** Puts the camera in front (or, `side`, to the signer's left) of the box x ∈ ±halfWidth,
 * y ∈ [low, high] at depth z, so that the box just fills the view at this aspect (width / height). */
export function frame(aspect: number, halfWidth: number, low: number, high: number, z: number, side = false): PresetView {
  const half = Math.tan((FOV * Math.PI) / 360);
  const centreY = (low + high) / 2;
  const dist = Math.max((high - low) / 2 / half, halfWidth / (half * Math.max(aspect, 0.3)));
  // Front: a little to the signer's left and 3 cm above the box's middle, so the hands in front of
  // the body overlap it less than seen straight on. Side: from the signer's left.
  const position: [number, number, number] = side ? [dist, centreY + 0.03, z] : [0.08 * dist, centreY + 0.03, z + dist];
  return { fov: FOV, position, target: [0, centreY, z] };
}

/** The Front view's vertical shifts over a clip (metres, FollowPath), keeping the face in
 * the picture, from the forehead (the eyebrows, which carry grammar) to the chin, at its depth. For
 * signs made low only the top of the hair may leave the picture: keeping it too would leave the
 * hands of some 14 % of signs cut instead of 3 % (ada; ben 7 % instead of 2 %; every 10th sign of
 * the dictionary, 15 mouth widths, scripts/hand-extents.ts). */
export function frontFollow(clip: FbaClip, skeleton: Skeleton, rest: RestLandmarks, view: PresetView): FollowPath {
  return new FollowPath(clip, skeleton, view, [0, rest.forehead, rest.face, 0, rest.chin, rest.face]);
}

/** The camera of a preset for an avatar's rest landmarks at a view's aspect (width / height). */
export function presetView(name: CameraPreset, rest: RestLandmarks, aspect: number): PresetView {
  const { top, waist, chest, elbows, shoulders, chin, face, mouth } = rest;
  if (name === 'face') {
    // The face as signers read it: from 5 cm under the chin (a hand at the chin or throat) to the
    // top of the head, ears in, seen from in front of the nose — the mouth ~4–5 cm wide is about a
    // fifth of the view's height.
    return frame(aspect, 0.11, chin - 0.05, top + 0.01, face);
  }
  if (name === 'hands') {
    // Closer, on the hands: from just under the sternum (2 cm) up to above the head, so that a sign
    // made at the forehead, the eyes or the chin keeps the face, and the hand there, in the picture
    // (0.56 m tall on ada, 0.55 m on ben: the hands a fifth larger than in Front); hands at the
    // stomach leave it at the bottom.
    return frame(aspect, shoulders + 0.08, chest - 0.02, top + ABOVE_HEAD, 0.15);
  }
  if (name === 'front') {
    // The signing space, both elbows with room to move out (a signer's elbows leave the sides by
    // about 15 cm), so the hands are large; from FRONT_HEADROOM over the head down towards the
    // waist, but never taller than MOUTH_WIDTHS mouths at the mouth's depth (ada 0.66 m, from 1.70 m
    // down to 1.04 m, the navel being at 1.00 m; ben 0.71 m, 1.86 → 1.15 m, navel 1.13 m), so the
    // mouth can be read. While signing, the camera follows the signs (framing.ts).
    const high = top + FRONT_HEADROOM;
    const low = mouth ? Math.max(waist - 0.04, high - MOUTH_WIDTHS * mouth.width) : waist - 0.04;
    return frame(aspect, elbows + 0.15, low, high, mouth?.z ?? 0.1);
  }
  // From the side the same heights; depth from behind the back to the hands' reach in front.
  return frame(aspect, 0.35, waist - 0.04, top + ABOVE_HEAD, 0.2, true);
}

export type { PresetView };

/** Sky/ground hemisphere for soft ambient, a warm key light from the upper right front and a weaker
 * fill from the left, so the hands read against the body. Shared by the app and the test harness. */
export function lightForSigning(scene: Scene): void {
  scene.add(new HemisphereLight(0xffffff, 0x6b6156, 1.6));
  const key = new DirectionalLight(0xfff4e8, 2.2);
  key.position.set(1.2, 2.5, 3);
  scene.add(key);
  const fill = new DirectionalLight(0xe8f0ff, 0.7);
  fill.position.set(-2, 1, 1);
  scene.add(fill);
}
