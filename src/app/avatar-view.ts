// The 3D view: the stage (three.js, loaded on first use) on the canvas, its camera buttons and
// click-to-replay, and the avatar shown on it, switched by name (the avatar picker, remembered).
// Both live in one `View` object the page's parts share; without WebGL the stage stays null and the
// rest of the page works.
import type { Avatar } from '../avatar/binding.ts';
import type { CameraPreset, Stage } from '../player/stage.ts';
import { avatarDrawn, firstView } from './first-view.ts';
import { avatarFile, avatarFiles } from './avatar-files.ts';
import type { Store } from './link.ts';

/** What the page shows in 3D. */
export interface View {
  stage: Stage | null;
  avatar: Avatar | null;
  /** The avatar being loaded, or shown once loaded; null when there is none. */
  ready: Promise<Avatar | null>;
}

export const emptyView = (): View => ({ stage: null, avatar: null, ready: Promise.resolve(null) });

/** Draws the stage now if anything changed (a new avatar, a new clip's first frame); true if it drew. */
export function drawNow(view: View): boolean {
  const drew = view.stage?.renderIfNeeded() ?? false;
  if (drew && view.avatar) avatarDrawn();
  return drew;
}

export interface StageElements {
  canvas: HTMLCanvasElement;
  /** The alert above the canvas (no WebGL, context lost). */
  noWebgl: HTMLElement;
  playerStatus: HTMLElement;
}

/** Makes view.stage on the canvas, or says why there is none and disables the 3D controls. */
export async function setupStage(view: View, el: StageElements, forceNoWebGL: boolean, replay: () => void): Promise<void> {
  const { createStage } = await import('../player/stage.ts');
  const { canvas, noWebgl: box } = el;
  try {
    view.stage = createStage(canvas, {
      forceNoWebGL,
      // An alert above the canvas while the context is lost (playback messages would overwrite a status).
      onContext: (state) => {
        document.body.dataset.webglContext = state;
        box.hidden = state === 'restored';
        box.textContent = state === 'lost' ? 'The 3D view was lost (the browser reset its graphics); it comes back by itself when the browser allows. The SignWriting and the timeline still work.' : '';
        if (state === 'restored') el.playerStatus.textContent = 'The 3D view is back.';
      },
    });
  } catch (error) {
    box.hidden = false;
    box.textContent = `The 3D avatar cannot be shown: this browser gives no WebGL (${error instanceof Error ? error.message : String(error)}). The SignWriting, the timeline and the curves still work.`;
    canvas.hidden = true;
    for (const control of document.querySelectorAll<HTMLButtonElement | HTMLSelectElement>('[data-camera], #avatar-choice')) control.disabled = true;
    document.body.dataset.webgl = 'off';
    return;
  }
  document.body.dataset.webgl = 'on';
  let down: { x: number; y: number } | null = null;
  canvas.addEventListener('pointerdown', (e) => (down = { x: e.clientX, y: e.clientY }));
  canvas.addEventListener('pointerup', (e) => {
    // A click, not the end of an orbit drag, on the avatar replays (the paper's TouchSensor).
    if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 5 && view.stage?.hitsAvatar(e.clientX, e.clientY)) {
      document.dispatchEvent(new CustomEvent('avatarclick'));
      replay();
    }
    down = null;
  });
  canvas.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      replay();
    }
  });
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-camera]'))
    button.addEventListener('click', () => {
      view.stage?.preset(button.dataset.camera as CameraPreset);
      for (const b of document.querySelectorAll('[data-camera]')) b.setAttribute('aria-pressed', String(b === button));
    });
  document.querySelector('[data-camera="front"]')?.setAttribute('aria-pressed', 'true');
}

/** Loads the avatar `name` onto the stage (view.avatar) and draws it at rest; null without a stage
 * or when it fails (the player status says why). `loading` is shown meanwhile. */
export async function loadAvatarNamed(view: View, name: string, loading: HTMLElement, playerStatus: HTMLElement): Promise<Avatar | null> {
  const stage = view.stage;
  if (!stage) return null;
  loading.hidden = false;
  try {
    const [{ loadAvatar, morphsLoaded }, files] = await Promise.all([import('../avatar/load.ts'), avatarFiles(name)]);
    // The face morphs (<name>.morphs.bin, 117 KB gzip) are fetched after the first draw, which needs
    // only the glb; until they are in, the face rests (the clip's FAP weights apply once they are).
    const next = await loadAvatar(files.glb, files.profile, { file: avatarFile, morphsAfter: firstView });
    // Shaders compile while the page stays responsive; a failure here is the first draw's to report.
    await stage.compile(next).catch(() => undefined);
    view.avatar = next;
    stage.setAvatar(next);
    drawNow(view); // the rest pose, before the dictionaries, fonts and curves arrive
    morphsLoaded(next).then(
      async () => {
        if (view.avatar !== next) return;
        await stage.compile(next).catch(() => undefined); // the morphing programs
        stage.invalidate();
        drawNow(view);
        document.body.dataset.avatarMorphs = name; // a test's sign that the face can move
      },
      (error) => (playerStatus.textContent = `The avatar's face could not be loaded (it stays still): ${error instanceof Error ? error.message : String(error)}`),
    );
    return next;
  } catch (error) {
    playerStatus.textContent = `The avatar could not be loaded: ${error instanceof Error ? error.message : String(error)}`;
    return null;
  } finally {
    loading.hidden = true;
  }
}

export interface AvatarPicker {
  /** Loads the picked avatar onto the stage (view.ready). */
  load(): Promise<Avatar | null>;
}

/** The avatar picker `select` (its pick kept in `store`); after the viewer picks another avatar and
 * it has loaded, `changed()` runs (its proportions change the IK: the page synthesizes again). */
export function avatarPicker(view: View, select: HTMLSelectElement, store: Store, loading: HTMLElement, playerStatus: HTMLElement, changed: () => void): AvatarPicker {
  select.value = store.get('avatar') ?? 'ada';
  // The avatar's files first: their download starts before three.js and the stage arrive.
  avatarFiles(select.value).catch(() => undefined); // a failure is shown when the avatar is loaded
  const load = () => (view.ready = loadAvatarNamed(view, select.value, loading, playerStatus));
  select.addEventListener('change', () => {
    store.set('avatar', select.value);
    void load().then(changed);
  });
  return { load };
}
