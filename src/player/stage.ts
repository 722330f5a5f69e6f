// The three.js stage: renderer, lights, camera with orbit/zoom/pan and presets, and the avatar.
// It renders on demand (a pose or camera change marks it dirty) and never while the tab is hidden.
import { Box3, Color, DirectionalLight, HemisphereLight, PerspectiveCamera, Raycaster, Scene, SRGBColorSpace, Vector2, Vector3, WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Avatar } from '../avatar/binding.ts';

export type CameraPreset = 'front' | 'side' | 'hands' | 'face';

const BACKGROUND = 0xdfe4ea;
/** Metres of view kept above the head: with the thumb on the forehead (ASL "father") the fingertips
 * of an open hand stand 9 cm (ada) to 11 cm (ben) above the top of the head. */
const ABOVE_HEAD = 0.12;
// Scratch objects: per-frame code allocates nothing.
const pointer = new Vector2();
const raycaster = new Raycaster();
const b = new Vector3();
const projected = new Vector3();

/** Thrown by createStage when the browser gives no WebGL context (or ?nowebgl=1 asks to act so). */
export class NoWebGLError extends Error {}

export interface Stage {
  readonly canvas: HTMLCanvasElement;
  setAvatar(avatar: Avatar | null): void;
  preset(name: CameraPreset): void;
  /** Marks the picture stale; it is drawn at the next animation frame the tab is visible. */
  invalidate(): void;
  /** Draws now if stale and visible; returns whether it drew. Called from the app's frame loop. */
  renderIfNeeded(): boolean;
  /** Compiles the avatar's shaders with this stage's lights before it is shown (in parallel where
   * the browser has KHR_parallel_shader_compile), so its first draw does not wait for them. */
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
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  lightForSigning(scene);
  const camera = new PerspectiveCamera(30, 4 / 3, 0.01, 30);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.keys = { LEFT: 'ArrowLeft', UP: 'ArrowUp', RIGHT: 'ArrowRight', BOTTOM: 'ArrowDown' };
  controls.listenToKeyEvents(canvas); // arrow keys pan when the canvas has focus
  let dirty = true;
  controls.addEventListener('change', () => (dirty = true));
  let avatar: Avatar | null = null;
  let current: CameraPreset = 'front';

  const resize = () => {
    const w = canvas.clientWidth || canvas.width;
    const h = canvas.clientHeight || canvas.height;
    if (w === 0 || h === 0) return;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    dirty = true;
  };
  const observer = new ResizeObserver(resize);
  observer.observe(canvas);
  resize();

  /** Rest-pose landmarks the presets frame (metres, humanoid frame: +y up, the avatar faces +z),
   * taken once per avatar, so a preset picked mid-sign frames the same as at rest. */
  let rest: { top: number; waist: number; chest: number; elbows: number; shoulders: number; chin: number; face: number } | null = null;

  /** Puts the camera in front (or, `side`, to the signer's left) of the box x ∈ ±halfWidth,
   * y ∈ [low, high] at depth z, so that the box just fills the view at this aspect. */
  function frame(halfWidth: number, low: number, high: number, z: number, side = false) {
    camera.fov = 30;
    const half = Math.tan((camera.fov * Math.PI) / 360);
    const centreY = (low + high) / 2;
    const dist = Math.max((high - low) / 2 / half, halfWidth / (half * Math.max(camera.aspect, 0.3)));
    b.set(0, centreY, z);
    // Front: a little to the signer's left and 3 cm above the box's middle, so the hands in front of
    // the body overlap it less than seen straight on. Side: from the signer's left.
    if (side) camera.position.set(dist, centreY + 0.03, z);
    else camera.position.set(0.08 * dist, centreY + 0.03, z + dist);
  }

  function place(name: CameraPreset) {
    current = name;
    if (!avatar || !rest) return;
    const { top, waist, chest, elbows, shoulders, chin, face } = rest;
    if (name === 'face') {
      // The face as signers read it: from 5 cm under the chin (a hand at the chin or throat) to the
      // top of the head, ears in, seen from in front of the nose — the mouth ~4–5 cm wide is about a
      // fifth of the view's height.
      frame(0.11, chin - 0.05, top + 0.01, face);
    } else if (name === 'hands') {
      // Closer, on the hands: from the lower chest (12 cm under the sternum) up to above the head, so
      // that a sign made at the forehead, the eyes or the chin keeps the face, and the hand there, in
      // the picture; hands at the waist leave it at the bottom.
      frame(shoulders + 0.08, chest - 0.12, top + ABOVE_HEAD, 0.15);
    } else if (name === 'front') {
      // The signing space: from the top of the head to the waist, both elbows with room to move out
      // (a signer's elbows leave the sides by about 15 cm), so the hands are large.
      frame(elbows + 0.15, waist - 0.04, top + ABOVE_HEAD, 0.1);
    } else {
      // From the side the same heights; depth from behind the back to the hands' reach in front.
      frame(0.35, waist - 0.04, top + ABOVE_HEAD, 0.2, true);
    }
    controls.target.copy(b);
    camera.updateProjectionMatrix();
    controls.update();
    dirty = true;
  }

  return {
    canvas,
    setAvatar(next) {
      if (avatar) scene.remove(avatar.scene);
      avatar = next;
      rest = null;
      if (avatar) {
        // The skinned mesh moves far from its rest bounds while signing: never cull it.
        avatar.scene.traverse((o) => (o.frustumCulled = false));
        scene.add(avatar.scene);
        const at = (joint: string) => avatar!.jointPosition(joint);
        rest = {
          top: new Box3().setFromObject(avatar.scene, true).max.y, // the top of the head, hair included
          waist: at('navel')[1],
          chest: at('sternum')[1],
          elbows: Math.max(Math.abs(at('l_elbow')[0]), Math.abs(at('r_elbow')[0])),
          shoulders: Math.max(Math.abs(at('l_shoulder')[0]), Math.abs(at('r_shoulder')[0])),
          chin: at('chin')[1],
          face: at('nose_tip')[2] - 0.05,
        };
        place(current);
      }
      dirty = true;
    },
    preset: place,
    invalidate() {
      dirty = true;
    },
    renderIfNeeded() {
      if (!dirty || document.hidden || contextLost) return false;
      dirty = false;
      renderer.render(scene, camera);
      return true;
    },
    async compile(next) {
      if (!contextLost) await renderer.compileAsync(next.scene, camera, scene);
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
