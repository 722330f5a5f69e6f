// <signing-avatar>: a sign (FSW, SWU, an SWML file, or words looked up in the dictionaries) signed by
// the 3D avatar, for online dictionaries to embed. Conventions after model-viewer: kebab-case
// attributes mirrored by camelCase properties, short lowercase events with a small detail, an open
// shadow root, nothing drawn off-screen, and no service worker registered (that is the app's choice).
//   <signing-avatar fsw="M518x529S14c20481x471S27106503x489" autoplay controls></signing-avatar>
// Attributes: fsw · swu · swml-src · text (words, looked up in lang's dictionaries) · lang (ISO 639-3,
// default ase) · avatar (ada, ben) · avatar-src · autoplay · loop · rate · controls · mouthing ("on"
// or "off": speak the glosses silently on the lips; absent, the sign language's default — on for
// Greek Sign Language, lang="gss", off for ASL; the English pronouncing dictionary is fetched only then).
// Events, in order: load (avatar ready) · ready (clip made) · play · sign-change {index, gloss} … ·
// finished; pause; error {code, message, diagnostics}.
import { Playback, type PlaybackDetail } from '../player/playback.ts';
import type { Diagnostic } from '../diagnostic.ts';
import type { Sign } from '../notation/types.ts';
import { chosenSigns } from '../app/words.ts';
import { signPicture } from '../app/sign-picture.ts';
import { loadSignWritingFonts } from '../app/fonts.ts';
import { avatarData, type AvatarData } from '../export/avatar-data.ts';
import { FILE_FORMATS, type FileFormatName } from '../export/formats.ts';
import { exportName } from '../export/pose.ts';
import type { Avatar } from '../avatar/binding.ts';
import { animateNotation, EngineRestarted, type MouthingFor } from '../engine/client.ts';
import { sharedHub, type View } from './hub.ts';
import { mouthingFor } from '../app/mouthing.ts';
import { MOUTHING_BY_DEFAULT } from '../interpret/mouthing.ts';
import { ELEMENT_CSS } from './styles.ts';

/** The avatars shipped beside the element (dist/element/avatars/), or the site's own in development. */
const AVATAR_BASE = import.meta.env.DEV ? new URL(`${import.meta.env.BASE_URL}avatars/`, location.href) : new URL('./avatars/', import.meta.url);
const AVATARS = ['ada', 'ben'] as const;
/** Playback rate limits (times the clip's 25 frames/s). */
const RATE_MIN = 0.1;
const RATE_MAX = 4;
/** SWML files larger than this many bytes are refused before reading (a dictionary page's sign is a few kB). */
const SWML_MAX_BYTES = 2_000_000;

const SOURCES = ['fsw', 'swu', 'swml-src', 'text', 'lang'] as const;
const OBSERVED = [...SOURCES, 'avatar', 'avatar-src', 'autoplay', 'loop', 'rate', 'controls', 'mouthing'] as const;

let sheet: CSSStyleSheet | undefined;
const meshData = new WeakMap<Avatar, AvatarData>();

export interface SigningAvatarErrorDetail {
  code: string;
  message: string;
  diagnostics: Diagnostic[];
}

/** What a source attribute gave: the notation to read and animate, with glosses, letter holds and
 * roles when it came from words (one per chosen entry or letter, in order). */
interface Source {
  text: string;
  glosses?: (string | undefined)[];
  holds?: (number | undefined)[];
  roles?: ('letter' | undefined)[];
}

export class SigningAvatar extends HTMLElement {
  static get observedAttributes(): readonly string[] {
    return OBSERVED;
  }

  /** What every element on the page shares right now (for pages and tests that watch the cost). */
  static stats() {
    return sharedHub().stats();
  }

  private readonly canvas: HTMLCanvasElement;
  private readonly writing: HTMLDivElement;
  private readonly button: HTMLButtonElement;
  private readonly events = new EventTarget();
  private readonly playback: Playback;
  private view: View | null = null;
  private signs: Sign[] = [];
  private loadedAvatar: Avatar | null = null;
  private avatarKey = '';
  private generation = 0;
  private scheduled = false;
  private lastSign = -1;
  /** The frame shown last (-1 before a clip's first), to find the spans a tick stepped over. */
  private lastFrame = -1;
  /** The first clip waits for autoplay; any later change of the sign plays the new one. */
  private shownOnce = false;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    // A constructed sheet, not a <style> element: a page whose CSP forbids inline styles keeps them.
    sheet ??= makeSheet();
    root.adoptedStyleSheets = [sheet];
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('part', 'canvas');
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', 'Signing avatar');
    this.writing = document.createElement('div');
    this.writing.setAttribute('part', 'signwriting');
    this.writing.setAttribute('aria-hidden', 'true');
    this.button = document.createElement('button');
    this.button.type = 'button';
    this.button.setAttribute('part', 'play-button');
    this.button.textContent = 'Play';
    this.button.hidden = true;
    this.button.addEventListener('click', () => (this.playback.playing ? this.pause() : this.play()));
    this.canvas.addEventListener('click', () => (this.playback.playing ? this.pause() : this.play()));
    root.append(this.canvas, this.writing, this.button);
    this.playback = new Playback(this.events, () => {
      if (this.view) this.view.dirty = true;
    });
    this.events.addEventListener('play', (e) => this.relay('play', e));
    this.events.addEventListener('pause', (e) => this.relay('pause', e));
    this.events.addEventListener('ended', (e) => this.relay('finished', e));
    this.events.addEventListener('frame', (e) => this.onFrame((e as CustomEvent<PlaybackDetail>).detail));
  }

  // ---- attributes mirrored by properties (lang is HTMLElement's own) ------------------------------
  get fsw(): string | null { return this.getAttribute('fsw'); }
  set fsw(v: string | null) { this.setOrRemove('fsw', v); }
  get swu(): string | null { return this.getAttribute('swu'); }
  set swu(v: string | null) { this.setOrRemove('swu', v); }
  get swmlSrc(): string | null { return this.getAttribute('swml-src'); }
  set swmlSrc(v: string | null) { this.setOrRemove('swml-src', v); }
  get text(): string | null { return this.getAttribute('text'); }
  set text(v: string | null) { this.setOrRemove('text', v); }
  get avatar(): string { return this.getAttribute('avatar') ?? 'ada'; }
  set avatar(v: string | null) { this.setOrRemove('avatar', v); }
  get avatarSrc(): string | null { return this.getAttribute('avatar-src'); }
  set avatarSrc(v: string | null) { this.setOrRemove('avatar-src', v); }
  get autoplay(): boolean { return this.hasAttribute('autoplay'); }
  set autoplay(v: boolean) { this.toggleAttribute('autoplay', Boolean(v)); }
  get loop(): boolean { return this.hasAttribute('loop'); }
  set loop(v: boolean) { this.toggleAttribute('loop', Boolean(v)); }
  get controls(): boolean { return this.hasAttribute('controls'); }
  set controls(v: boolean) { this.toggleAttribute('controls', Boolean(v)); }
  /** Speed, 1 = the clip's own rate; attribute values outside 0.1–4 or not numbers are clamped or 1. */
  get rate(): number {
    const v = Number(this.getAttribute('rate') ?? 1);
    return Number.isFinite(v) && v > 0 ? Math.min(RATE_MAX, Math.max(RATE_MIN, v)) : 1;
  }
  set rate(v: number) { this.setAttribute('rate', String(v)); }

  /** Whether the glosses are mouthed: attribute "on" or "off"; absent (or another value), the sign
   * language's default (src/interpret/mouthing.ts MOUTHING_BY_DEFAULT: Greek Sign Language). Setting
   * null removes the attribute. */
  get mouthing(): boolean {
    const v = this.getAttribute('mouthing');
    return v === 'on' ? true : v === 'off' ? false : MOUTHING_BY_DEFAULT.has(this.lang || 'ase');
  }
  set mouthing(v: boolean | null) { this.setOrRemove('mouthing', v === null || v === undefined ? null : v ? 'on' : 'off'); }

  // ---- read-only state -----------------------------------------------------------------------------
  get paused(): boolean { return !this.playback.playing; }
  /** Seconds. */
  get duration(): number { const c = this.playback.clip; return c ? c.frameCount / c.frameRate : 0; }
  /** Seconds from the start of the clip. */
  get currentTime(): number { const c = this.playback.clip; return c ? this.playback.frame / c.frameRate : 0; }
  /** Index of the sign being made, -1 between signs. */
  get currentSign(): number { return this.playback.sign; }

  // ---- methods -------------------------------------------------------------------------------------
  play(): void { this.playback.play(); }
  pause(): void { this.playback.pause(); }
  /** Shows the frame at a time (seconds, clamped to the clip); does not change playing. */
  seek(seconds: number): void {
    const c = this.playback.clip;
    if (c && Number.isFinite(seconds)) this.playback.seek(seconds * c.frameRate);
  }
  /** The animation as a file (vrml, bap, fap, gltf), made in the Worker. Rejects before a clip exists. */
  async export(format: FileFormatName): Promise<File> {
    const clip = this.playback.clip;
    const body = this.loadedAvatar;
    const f = FILE_FORMATS[format];
    if (!f) throw new Error(`unknown export format ${String(format)}`);
    if (!clip || !body) throw new Error('nothing to export yet: wait for the ready event');
    let data = meshData.get(body);
    if (!data) meshData.set(body, (data = avatarData(body))); // reads the rest pose; the next draw poses again
    if (this.view) this.view.dirty = true;
    const name = exportName(this.signs.map((s) => s.gloss), f.extension);
    const bytes = await sharedHub().engine.run('export', { format, clip, avatar: data, name });
    return new File([bytes as BlobPart], name, { type: f.mime });
  }

  // ---- lifecycle ---------------------------------------------------------------------------------
  connectedCallback(): void {
    const target = this.canvas.getContext('2d');
    if (!target) return this.fail('no-canvas', 'This browser gives no 2D canvas.', []);
    this.view = { host: this, target, playback: this.playback, avatar: this.loadedAvatar, clip: this.playback.clip, visible: false, dirty: true };
    sharedHub().add(this.view);
    this.applyOptions();
    this.schedule();
  }

  disconnectedCallback(): void {
    if (this.view) sharedHub().remove(this.view);
    this.view = null;
    this.generation++; // a synthesis in flight is dropped when it comes back
    this.playback.pause();
    this.playback.clip = null;
    this.avatarKey = '';
    this.loadedAvatar = null;
    this.signs = [];
    this.writing.replaceChildren();
  }

  attributeChangedCallback(name: string, before: string | null, after: string | null): void {
    if (before === after) return;
    if (name === 'loop' || name === 'rate' || name === 'controls') return this.applyOptions();
    if (name === 'autoplay') return;
    this.schedule();
  }

  private applyOptions(): void {
    this.playback.loop = this.loop;
    this.playback.speed = this.rate;
    this.button.hidden = !this.controls;
  }

  /** Attribute changes in one task make one synthesis. */
  private schedule(): void {
    if (this.scheduled || !this.isConnected) return;
    this.scheduled = true;
    queueMicrotask(() => {
      this.scheduled = false;
      void this.update();
    });
  }

  private async update(): Promise<void> {
    const mine = ++this.generation;
    const current = () => mine === this.generation && this.view !== null;
    const hub = sharedHub();
    const avatar = await this.ensureAvatar(current);
    if (!avatar || !current()) return;
    let source: Source | null;
    try {
      source = await this.readSource();
    } catch (error) {
      if (current() && !(error instanceof EngineRestarted)) this.fail('source', errorText(error), []);
      return;
    }
    if (!current() || source === null) return;
    let animated;
    try {
      const { text, glosses, holds, roles } = source;
      // Read and synthesized in one Worker request. Without the pronouncing dictionary (its fetch
      // failed) English words are left unmouthed, each with the synthesis's diagnostic; Greek ones
      // are still read by rule.
      const mouthing: MouthingFor = async (signs, r) => (this.mouthing ? mouthingFor(signs, r, () => hub.pronunciations()).catch(() => ({})) : undefined);
      animated = await animateNotation(hub.engine, { text, ...(glosses ? { glosses } : {}), options: { skeleton: avatar.skeleton, ...(holds ? { holds } : {}), ...(roles ? { roles } : {}) } }, mouthing, current);
    } catch (error) {
      if (current() && !(error instanceof EngineRestarted)) this.fail('synthesis', `The signs could not be animated: ${errorText(error)}`, []);
      return;
    }
    if (!current() || !this.view) return;
    const { signs, diagnostics, clip } = animated;
    const errors = diagnostics.filter((d) => d.severity === 'error');
    if (errors.length > 0) this.fail(errors[0]!.code, errors[0]!.message, diagnostics);
    if (signs.length === 0) {
      if (errors.length === 0) this.fail('no-sign', 'There is no sign to make in this notation or text.', diagnostics);
      this.playback.pause();
      return;
    }
    if (!current() || !this.view) return; // an error listener may have changed or removed the element
    this.signs = signs;
    this.view.clip = clip;
    this.view.dirty = true;
    this.lastSign = -1;
    this.lastFrame = -1;
    this.playback.load(clip, false);
    const glosses = this.signs.map((s) => s.gloss ?? '').filter(Boolean);
    this.canvas.setAttribute('aria-label', `Signing avatar${glosses.length ? `: ${glosses.join(', ')}` : ''}`);
    this.dispatchEvent(new CustomEvent('ready', { detail: { duration: this.duration, signs: this.signs.length, diagnostics: [...diagnostics, ...clip.diagnostics] } }));
    if (this.autoplay || this.shownOnce) this.play();
    this.shownOnce = true;
    // The first frame now, not at the next animation frame (the loop draws it again only once the
    // frame changes). A ready listener may have given the element another clip or taken it away.
    if (current() && this.view) hub.drawNow(this.view);
  }

  /** Loads the avatar the attributes name (once per page per avatar); fires `load` when it changed. */
  private async ensureAvatar(current: () => boolean): Promise<Avatar | null> {
    const src = this.avatarSrc;
    const name = AVATARS.includes(this.avatar as (typeof AVATARS)[number]) ? this.avatar : 'ada';
    const glb = src ? new URL(src, document.baseURI).href : new URL(`${name}.glb`, AVATAR_BASE).href;
    const profile = src ? null : new URL(`${name}.json`, AVATAR_BASE).href;
    if (glb === this.avatarKey && this.loadedAvatar) return this.loadedAvatar;
    let avatar: Avatar;
    try {
      avatar = await sharedHub().avatar(glb, profile);
    } catch (error) {
      if (current()) this.fail('avatar', `The avatar could not be loaded: ${errorText(error)}`, []);
      return null;
    }
    if (!current() || !this.view) return null;
    this.avatarKey = glb;
    this.loadedAvatar = avatar;
    this.view.avatar = avatar;
    this.view.dirty = true;
    this.dispatchEvent(new CustomEvent('load', { detail: { avatar: src ?? name } }));
    return avatar;
  }

  /** The notation the attributes ask for, first of fsw, swu, swml-src, text; null when none is set. */
  private async readSource(): Promise<Source | null> {
    const notation = this.fsw ?? this.swu;
    if (notation !== null) return { text: notation };
    const swml = this.swmlSrc;
    if (swml !== null) {
      const response = await fetch(new URL(swml, document.baseURI));
      if (!response.ok) throw new Error(`${swml}: HTTP ${response.status}`);
      const text = await response.text();
      if (text.length > SWML_MAX_BYTES) throw new Error(`${swml} is larger than ${SWML_MAX_BYTES} bytes`);
      return { text };
    }
    const words = this.text;
    if (words === null) return null;
    const language = this.lang || 'ase';
    const lexicon = await sharedHub().dictionaries();
    const chosen = chosenSigns(lexicon.segment(words, { language }), {}, language);
    // The glosses go with the signs when every entry was read as one (the animate handler checks).
    return { text: chosen.map((c) => c.fsw).join(' '), glosses: chosen.map((c) => c.gloss), holds: chosen.map((c) => c.holdFrames), roles: chosen.map((c) => c.role) };
  }

  /** Fires sign-change for each sign entered. A slow device's tick can step over a short span (a
   * fingerspelled letter is made in a few frames): while playing, every span that began since the
   * last frame shown is reported, in order; a seek reports only the sign it lands in. */
  private onFrame(detail: PlaybackDetail): void {
    const from = this.lastFrame;
    this.lastFrame = detail.frame;
    const entered: number[] = [];
    if (this.playback.playing && detail.frame > from) for (const s of this.playback.clip?.spans ?? []) if (s.start > from && s.start <= detail.frame) entered.push(s.sign);
    if (entered.at(-1) !== detail.sign && detail.sign >= 0 && detail.sign !== this.lastSign) entered.push(detail.sign);
    if (detail.sign !== this.lastSign) void this.showWriting(detail.sign);
    this.lastSign = detail.sign;
    for (const index of entered) this.dispatchEvent(new CustomEvent('sign-change', { detail: { index, gloss: this.signs[index]?.gloss ?? '' } }));
  }

  /** The SignWriting of the sign being made, drawn node by node (never markup from the text). */
  private async showWriting(index: number): Promise<void> {
    const sign = this.signs[index];
    if (!sign) return this.writing.replaceChildren();
    await loadSignWritingFonts().catch(() => undefined);
    if (this.lastSign === index) this.writing.replaceChildren(signPicture(sign));
  }

  private relay(type: string, event: Event): void {
    this.button.textContent = this.playback.playing ? 'Pause' : 'Play';
    this.button.setAttribute('aria-pressed', String(this.playback.playing));
    this.dispatchEvent(new CustomEvent(type, { detail: (event as CustomEvent<PlaybackDetail>).detail }));
  }

  private fail(code: string, message: string, diagnostics: Diagnostic[]): void {
    this.dispatchEvent(new CustomEvent<SigningAvatarErrorDetail>('error', { detail: { code, message, diagnostics } }));
  }

  private setOrRemove(name: string, value: string | null): void {
    if (value === null || value === undefined) this.removeAttribute(name);
    else this.setAttribute(name, String(value));
  }
}

function makeSheet(): CSSStyleSheet {
  const s = new CSSStyleSheet();
  s.replaceSync(ELEMENT_CSS);
  return s;
}

const errorText = (error: unknown) => (error instanceof Error ? error.message : String(error));

declare global {
  interface HTMLElementTagNameMap {
    'signing-avatar': SigningAvatar;
  }
}

if (!customElements.get('signing-avatar')) customElements.define('signing-avatar', SigningAvatar);
