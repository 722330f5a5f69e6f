// Test page: loads one of our avatars with three.js, poses it from BAPs given by name (degrees;
// 181–183 in mm) and renders it, full body or close up on a hand. Driven by the URL
// (?avatar=ada&shape=fist&view=hand-r) or by window.avatarHarness from Playwright.
import { Box3, Color, PerspectiveCamera, Scene, SRGBColorSpace, Vector3, WebGLRenderer } from 'three';
import { lightForSigning } from '../../../src/player/stage.ts';
import { BAPS } from '../../../tables/bap.ts';
import { loadAvatar } from '../../../src/avatar/load.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { AvatarProfile } from '../../../src/avatar/profile.ts';
import { createClip } from '../../../src/mpeg4/create-clip.ts';

type Pose = Record<string, number>;
type View = 'full' | 'hand-r' | 'hand-l' | 'face' | 'head-side' | 'head-three' | 'head-back';

const fingers = (side: 'l' | 'r', f: string[], m1: number, m2: number, m3: number): Pose =>
  Object.fromEntries(f.flatMap((n) => [[`${side}_${n}1_flexion`, m1], [`${side}_${n}2_flexion`, m2], [`${side}_${n}3_flexion`, m3]]));

/** The arm raised so the right hand is in front of the chest, palm toward the avatar's left. */
const ARM_R: Pose = { r_shoulder_flexion: 35, r_shoulder_abduct: 10, r_elbow_flexion: 95 };
const ARM_L: Pose = { l_shoulder_flexion: 35, l_shoulder_abduct: 10, l_elbow_flexion: 95 };

/** Handshapes made by setting finger BAPs directly (right hand; degrees). */
export const SHAPES: Record<string, Pose> = {
  neutral: {},
  flat: { ...ARM_R, ...fingers('r', ['index', 'middle', 'ring', 'pinky'], -15, 0, 0), r_thumb1_flexion: 10 },
  fist: { ...ARM_R, ...fingers('r', ['index', 'middle', 'ring', 'pinky'], 85, 90, 60), r_thumb1_flexion: 50, r_thumb1_pivot: 10, r_thumb2_flexion: 20, r_thumb3_flexion: 20 },
  claw: { ...ARM_R, ...fingers('r', ['index', 'middle', 'ring', 'pinky'], 60, 70, 40), r_thumb1_flexion: 50, r_thumb1_pivot: 10, r_thumb2_flexion: 20, r_thumb3_flexion: 20 },
  index: { ...ARM_R, ...fingers('r', ['middle', 'ring', 'pinky'], 85, 90, 60), ...fingers('r', ['index'], -10, 0, 0), r_thumb1_flexion: 50, r_thumb1_pivot: 10, r_thumb2_flexion: 20, r_thumb3_flexion: 20 },
  circle: { ...ARM_R, r_index1_flexion: 20, r_index2_flexion: 50, r_index3_flexion: 20, r_thumb1_flexion: 20, ...fingers('r', ['middle', 'ring', 'pinky'], -5, 0, 0), r_middle1_pivot: 4, r_pinky1_pivot: -8, r_ring1_pivot: -3 },
  pronated: { ...ARM_R, r_elbow_twisting: 90, r_wrist_twisting: 40 },
  supinated: { ...ARM_R, r_elbow_twisting: -80 },
  'fist-l': { ...ARM_L, ...fingers('l', ['index', 'middle', 'ring', 'pinky'], 85, 90, 60), l_thumb1_flexion: 50, l_thumb1_pivot: 10, l_thumb2_flexion: 20, l_thumb3_flexion: 20 },
};

const BAP_ID = new Map(BAPS.map((b) => [b.name as string, b]));

const canvas = document.getElementById('view') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = SRGBColorSpace;
renderer.setPixelRatio(1);
const scene = new Scene();
const BACKGROUND = new Color(0xd9dde3);
scene.background = BACKGROUND;
lightForSigning(scene);
const camera = new PerspectiveCamera(30, canvas.width / canvas.height, 0.01, 20);

let avatar: Avatar | null = null;
let view: View = 'full';

function frame(): void {
  if (!avatar) return;
  const v = new Vector3();
  if (view === 'full') {
    const box = new Box3().setFromObject(avatar.scene, true);
    const centre = box.getCenter(new Vector3());
    const h = box.max.y - box.min.y;
    camera.fov = 30;
    camera.position.set(centre.x + 0.9, centre.y + 0.1, centre.z + (h / 2 / Math.tan((15 * Math.PI) / 180)) * 1.15);
    camera.lookAt(centre);
  } else if (view === 'face') {
    v.fromArray(avatar.jointPosition('nose_tip'));
    camera.fov = 20;
    camera.position.set(v.x + 0.1, v.y + 0.02, v.z + 0.7);
    camera.lookAt(v);
  } else if (view.startsWith('head-')) {
    // The head from her left side, three-quarters front-left and behind-left, 0.75 m away, aimed at the
    // middle of the head (between the sellion and the tragions): hairline, ears, neck and the hair behind.
    const c = new Vector3().fromArray(avatar.jointPosition('sellion')).add(new Vector3(0, -0.03, -0.08));
    const dir = { 'head-side': [1, 0, 0], 'head-three': [0.7, 0.05, 0.7], 'head-back': [0.4, 0.1, -0.9] }[view as 'head-side' | 'head-three' | 'head-back'];
    camera.fov = 24;
    camera.position.copy(c).addScaledVector(new Vector3(...(dir as [number, number, number])).normalize(), 0.75);
    camera.lookAt(c);
  } else {
    const side = view === 'hand-r' ? 'r' : 'l';
    const palm = new Vector3().fromArray(avatar.jointPosition(`${side}_palm`));
    const tip = new Vector3().fromArray(avatar.jointPosition(`${side}_middle_distal_tip`));
    const centre = palm.clone().lerp(tip, 0.3);
    const n = new Vector3().fromArray(avatar.palmNormal(side));
    // From in front of the avatar, a little to the palm side, so palm and fingers both show.
    const eye = centre.clone().add(new Vector3(0, 0.05, 0.42)).addScaledVector(n, 0.18);
    camera.fov = 26;
    camera.position.copy(eye);
    camera.lookAt(centre);
  }
  camera.aspect = canvas.width / canvas.height;
  camera.updateProjectionMatrix();
}

function render(): void {
  frame();
  renderer.render(scene, camera);
}

function applyPose(p: Pose): void {
  if (!avatar) throw new Error('no avatar');
  const clip = createClip(1, 25);
  for (const [name, value] of Object.entries(p)) {
    const bap = BAP_ID.get(name);
    if (!bap) throw new Error(`unknown BAP ${name}`);
    clip.bap[bap.id - 1] = bap.unit === 'mm' ? Math.round(value) : Math.round((value * Math.PI) / 180 / 1e-5);
    clip.bapMask[bap.id - 1] = 1;
  }
  avatar.reset();
  avatar.applyFrame(clip, 0);
  render();
}

async function load(name: string): Promise<void> {
  const [glb, profile] = await Promise.all([
    fetch(`/avatars/${name}.glb`).then((r) => r.arrayBuffer()),
    fetch(`/avatars/${name}.json`).then((r) => r.json() as Promise<AvatarProfile>),
  ]);
  if (avatar) scene.remove(avatar.scene);
  avatar = await loadAvatar(glb, profile, { file: (uri: string) => fetch(`/avatars/${uri}`).then((r) => r.arrayBuffer()) });
  avatar.scene.traverse((o) => {
    o.frustumCulled = false;
  });
  scene.add(avatar.scene);
  render();
}

/** Fraction of canvas pixels that differ from the background colour (0 = blank). */
function coverage(): number {
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const bg = BACKGROUND.clone().convertLinearToSRGB();
  const [br, bgG, bb] = [bg.r * 255, bg.g * 255, bg.b * 255];
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i]! - br) + Math.abs(px[i + 1]! - bgG) + Math.abs(px[i + 2]! - bb) > 24) n++;
  return n / (w * h);
}

function setView(v: View, width?: number, height?: number): void {
  view = v;
  if (width && height) renderer.setSize(width, height, false);
  render();
}

const params = new URLSearchParams(location.search);
const ready = (async () => {
  await load(params.get('avatar') ?? 'ada');
  const v = (params.get('view') as View | null) ?? 'full';
  if (v !== 'full') setView(v, 720, 720);
  applyPose(SHAPES[params.get('shape') ?? 'neutral'] ?? {});
  document.body.dataset.ready = '1';
})().catch((e: unknown) => {
  document.body.dataset.error = String(e);
  throw e;
});

declare global {
  interface Window {
    avatarHarness: {
      ready: Promise<void>;
      load: typeof load;
      pose: typeof applyPose;
      shape: (name: string) => void;
      view: typeof setView;
      coverage: typeof coverage;
      jointPosition: (name: string) => [number, number, number];
    };
  }
}
window.avatarHarness = {
  ready,
  load,
  pose: applyPose,
  shape: (name) => applyPose(SHAPES[name] ?? {}),
  view: setView,
  coverage,
  jointPosition: (name) => avatar!.jointPosition(name),
};
