// What every <signing-avatar> on a page shares: one engine Worker, one download of each avatar, one
// WebGL context (a single three.js stage, drawn into each element's own 2D canvas in turn), one
// dictionary lookup, one animation-frame loop and one IntersectionObserver. Elements scrolled out of
// view are not drawn; the stage and the loop exist only while an element does.
import { createEngine, type Engine } from '../engine/client.ts';
import type { Avatar } from '../avatar/binding.ts';
import { loadAvatar } from '../avatar/load.ts';
import type { AvatarProfile } from '../avatar/profile.ts';
import { createStage, type Stage } from '../player/stage.ts';
import type { Lexicon } from '../dictionary/lookup.ts';
import { openLexicon } from './lexicon.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Playback } from '../player/playback.ts';
// The CMU Pronouncing Dictionary as a file of its own beside the element (dist/element/assets/): the
// element is built as one module (no code splitting), so a dynamic import of the package would put
// its 4.7 MB into every page's script; this way it is fetched only when a mouthed gloss needs it.
import pronouncingUrl from 'cmu-pronouncing-dictionary?url';

/** One element's share of the loop: what it shows and where it is drawn. */
export interface View {
  readonly host: HTMLElement;
  readonly target: CanvasRenderingContext2D;
  readonly playback: Playback;
  avatar: Avatar | null;
  clip: FbaClip | null;
  /** On screen (IntersectionObserver): only these are drawn. */
  visible: boolean;
  /** The frame or the size changed since it was last drawn. */
  dirty: boolean;
}

/** The shared picture: 4:3, 480×360 CSS px (times the device pixel ratio, at most 2); each element
 * shows it scaled to fit its own canvas. */
const STAGE_WIDTH = 480;
const STAGE_HEIGHT = 360;

/** Counts the example page and the tests read: what the page holds right now. */
export interface HubStats {
  elements: number;
  /** Elements drawn since the stats were last read. */
  drawn: number;
  stage: boolean;
  avatars: number;
}

class Hub {
  readonly engine: Engine = createEngine();
  private readonly views = new Set<View>();
  private readonly byHost = new Map<Element, View>();
  private readonly avatars = new Map<string, Promise<Avatar>>();
  private stage: Stage | null = null;
  private stageError: Error | null = null;
  private shown: Avatar | null = null;
  private frameRequest = 0;
  private drawn = 0;
  private lexicon: Promise<Lexicon> | undefined;
  private english: Promise<Readonly<Record<string, string>>> | undefined;
  private readonly observer = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      const view = this.byHost.get(entry.target);
      if (!view) continue;
      view.visible = entry.isIntersecting;
      if (view.visible) view.dirty = true;
    }
  });

  add(view: View): void {
    this.views.add(view);
    this.byHost.set(view.host, view);
    this.observer.observe(view.host);
    this.frameRequest ||= requestAnimationFrame(this.tick);
  }

  /** Forgets the element; the last one out takes the stage (and its WebGL context) and the loop with it. */
  remove(view: View): void {
    this.views.delete(view);
    this.byHost.delete(view.host);
    this.observer.unobserve(view.host);
    view.clip = null;
    if (this.views.size > 0) return;
    cancelAnimationFrame(this.frameRequest);
    this.frameRequest = 0;
    this.stage?.dispose();
    this.stage = null;
    this.shown = null;
  }

  /** The avatar at a URL, downloaded once per page however many elements show it. A failed
   * download is forgotten, so a later element may try again. */
  avatar(glbUrl: string, profileUrl: string | null): Promise<Avatar> {
    const key = `${glbUrl} ${profileUrl ?? ''}`;
    let loading = this.avatars.get(key);
    if (!loading) {
      // A file the glb names (our avatars' face morphs, <name>.morphs.bin) is fetched beside it.
      const file = (uri: string) => fetchOk(new URL(uri, new URL(glbUrl, document.baseURI)).href).then((r) => r.arrayBuffer());
      loading = Promise.all([fetchOk(glbUrl).then((r) => r.arrayBuffer()), profileUrl ? fetchOk(profileUrl).then((r) => r.json() as Promise<AvatarProfile>) : undefined]).then(([glb, profile]) => loadAvatar(glb, profile, { file }));
      loading.catch(() => this.avatars.delete(key));
      this.avatars.set(key, loading);
    }
    return loading;
  }

  /** The bundled lexicon and the dictionaries this site imported (IndexedDB), read once per page. */
  dictionaries(): Promise<Lexicon> {
    this.lexicon ??= openLexicon();
    return this.lexicon;
  }

  /** English pronunciations (ARPAbet by lower-case word), fetched once per page when first asked;
   * a failed fetch is forgotten, so a later sign may try again. */
  pronunciations(): Promise<Readonly<Record<string, string>>> {
    if (!this.english) {
      this.english = (import(/* @vite-ignore */ new URL(pronouncingUrl, import.meta.url).href) as Promise<{ dictionary: Readonly<Record<string, string>> }>).then((m) => m.dictionary);
      this.english.catch(() => (this.english = undefined));
    }
    return this.english;
  }

  /** The stage, made at the first draw; null (with the reason in stageError) without WebGL. */
  private ensureStage(): Stage | null {
    if (this.stage || this.stageError) return this.stage;
    const canvas = document.createElement('canvas');
    canvas.width = STAGE_WIDTH;
    canvas.height = STAGE_HEIGHT;
    try {
      this.stage = createStage(canvas, { onContext: () => this.views.forEach((v) => (v.dirty = true)) });
    } catch (error) {
      this.stageError = error instanceof Error ? error : new Error(String(error));
      for (const v of this.views) v.host.dispatchEvent(new CustomEvent('error', { detail: { code: 'no-webgl', message: `No 3D view: ${this.stageError.message}`, diagnostics: [] } }));
    }
    return this.stage;
  }

  get webglError(): Error | null {
    return this.stageError;
  }

  stats(): HubStats {
    const drawn = this.drawn;
    this.drawn = 0;
    return { elements: this.views.size, drawn, stage: this.stage !== null, avatars: this.avatars.size };
  }

  private readonly tick = (now: number) => {
    this.frameRequest = requestAnimationFrame(this.tick);
    if (document.hidden) {
      for (const v of this.views) v.playback.resync();
      return;
    }
    // Playback runs for every element (its events fire off-screen too); drawing only for those seen.
    for (const v of this.views) v.playback.tick(now);
    for (const v of this.views) if (v.visible && v.dirty && v.avatar && v.clip) this.draw(v);
  };

  /** Draws the element's current frame now, outside the loop: a new clip's first frame as it
   * arrives rather than at the next animation frame (up to 16 ms later). The view is clean after,
   * so the loop draws it again only when its frame changes. Not while hidden or off screen. */
  drawNow(view: View): void {
    if (document.hidden || !view.visible || !this.views.has(view)) return;
    this.draw(view);
  }

  private draw(view: View): void {
    const stage = this.ensureStage();
    if (!stage || !view.avatar || !view.clip) return;
    if (this.shown !== view.avatar) {
      view.avatar.reset(); // the stage frames the avatar at rest
      stage.setAvatar(view.avatar);
      this.shown = view.avatar;
    }
    // applyFrame sets every joint (the undriven at rest): no pose of the last element lingers.
    view.avatar.applyFrame(view.clip, view.playback.frame);
    stage.follow(view.clip, view.playback.frame); // the camera follows the signs (player/framing.ts)
    stage.invalidate();
    if (!stage.renderIfNeeded()) return;
    const target = view.target;
    const canvas = target.canvas;
    const pixels = Math.min(window.devicePixelRatio || 1, 2);
    const w = Math.round(view.host.clientWidth * pixels);
    const h = Math.round((canvas.clientHeight || view.host.clientHeight) * pixels);
    if (w === 0 || h === 0) return;
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    // Fit the 4:3 picture inside the element's canvas, centred (letterboxed in the stage's colour).
    const scale = Math.min(w / stage.canvas.width, h / stage.canvas.height);
    const dw = stage.canvas.width * scale;
    const dh = stage.canvas.height * scale;
    target.fillStyle = '#dfe4ea';
    target.fillRect(0, 0, w, h);
    target.drawImage(stage.canvas, (w - dw) / 2, (h - dh) / 2, dw, dh);
    view.dirty = false;
    this.drawn++;
  }
}

async function fetchOk(url: string): Promise<Response> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response;
}

let hub: Hub | undefined;

/** The page's one hub, made by the first element. */
export function sharedHub(): Hub {
  hub ??= new Hub();
  return hub;
}
