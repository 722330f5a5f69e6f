// The static site: words or notation in, chosen signs drawn in SignWriting, synthesized in the
// Worker and signed by the avatar. What the user typed is kept in localStorage and in the URL
// (#text=… for words, #fsw=… for notation) so it survives reloads and can be shared.
import { createEngine, EngineRestarted, type Engine } from '../engine/client.ts';
import type { OpOutput } from '../engine/handlers.ts';
import { formatFsw, moreDiagnostic, type Diagnostic, type Sign } from '../notation/index.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Avatar } from '../avatar/binding.ts';
import type { Segment } from '../dictionary/lookup.ts';
import { Playback, type PlaybackDetail } from '../player/playback.ts';
import type { CameraPreset, Stage } from '../player/stage.ts';
import { loadSignWritingFonts } from './fonts.ts';
import type { Choice } from './words.ts';
import type { DictionariesPanel } from './dictionaries.ts';
import type { AnimationFormat } from './export.ts';
import type { AvatarData } from '../export/avatar-data.ts';
import { renderInChunks } from './chunks.ts';
import { setupMouthing } from './mouthing.ts';
import { avatarDrawn, firstView, noAvatar } from './first-view.ts';
import { avatarFiles } from './avatar-files.ts';
import { FrameStats } from './frame-stats.ts';
import { later } from './later.ts';

const KEY = 'signwriting-avatar:';
const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const notation = $<HTMLTextAreaElement>('notation');
const wordsInput = $<HTMLInputElement>('words');
const languageSelect = $<HTMLSelectElement>('language');
const letterHoldInput = $<HTMLInputElement>('letter-hold');
/** Seconds each fingerspelled letter is held (0–3). */
function letterHold(): number {
  const v = Number(letterHoldInput.value);
  return Number.isFinite(v) ? Math.min(3, Math.max(0, v)) : 0.4;
}
const status = $<HTMLParagraphElement>('status');
const playerStatus = $<HTMLParagraphElement>('player-status');
const diagnosticsList = $<HTMLUListElement>('diagnostics');
const signsList = $<HTMLOListElement>('signs');
const termsList = $<HTMLOListElement>('terms');
const timeline = $<HTMLInputElement>('timeline');
const marks = $<HTMLDivElement>('timeline-marks');
const playButton = $<HTMLButtonElement>('play');
const timeLabel = $<HTMLSpanElement>('time');
const canvas = $<HTMLCanvasElement>('view');
const plotCanvas = $<HTMLCanvasElement>('plot');
const plotParams = $<HTMLSelectElement>('plot-params');
const plotBase = document.createElement('canvas');
// A worker that died was started again; what the user typed stays, and is read once more — not a
// second time if the same text stops it again (a text that kills the worker would loop).
let restartedOn: string | undefined;
// The engine's Worker starts once the avatar is drawn (its 80 kB script would share the avatar's
// download), or at the first request if one comes before.
let started: Engine | undefined;
const engine = () => (started ??= createEngine(undefined, {
  onRestart: (message) => {
    if (restartedOn === notation.value) {
      status.textContent = `${message} It stopped again on this text, which is kept but not read again until it is edited.`;
      return;
    }
    restartedOn = notation.value;
    status.textContent = `${message} Your text is kept and read again.`;
    void read();
  },
}));
const errorText = (error: unknown) => (error instanceof Error ? error.message : String(error));
/** The SignWriting fonts and the sign-picture maker, fetched once the avatar is drawn. */
const writing = firstView.then(() => Promise.all([loadSignWritingFonts(), later.pictures()])).then(([, pictures]) => pictures);
const params = new URLSearchParams(location.search);

const store = {
  get: (k: string) => {
    try {
      return localStorage.getItem(KEY + k);
    } catch {
      return null;
    }
  },
  /** False when storage is full or disabled: the text then stays only on the page (persist says so). */
  set: (k: string, v: string): boolean => {
    try {
      localStorage.setItem(KEY + k, v);
      return true;
    } catch {
      return false;
    }
  },
};

/** Longest #text=/#fsw= link the page writes, in characters: a link carries a short text; a longer
 * one lives only in storage, and the link is cleared so that a stale one never wins over it on
 * reload (about 330 Greek letters, 6 characters each once encoded). */
const LINK_MAX = 2000;
/** Set when the last text could not be stored: the status says so until it can. */
let notKept = false;

letterHoldInput.value = store.get('letter-hold') ?? letterHoldInput.value;

// ---- state -------------------------------------------------------------------------------------
type Source = 'words' | 'notation';
let source: Source = 'words';
let choices: Record<string, Choice> = {};
try {
  choices = JSON.parse(store.get('choices') ?? '{}') as Record<string, Choice>;
} catch {
  choices = {};
}
let signs: Sign[] = [];
let clip: FbaClip | null = null;
/** Glosses for the notation the word choices wrote, by sign index (FSW has no gloss). */
let wordGlosses: { text: string; glosses: string[]; holds: (number | undefined)[]; roles: ('letter' | undefined)[] } = { text: '', glosses: [], holds: [], roles: [] };
let stage: Stage | null = null;
let avatar: Avatar | null = null;
let avatarReady: Promise<Avatar | null> = Promise.resolve(null);
let dictionaries: DictionariesPanel | undefined;
let shownSign = -1;
/** Measured here so tests and benches can tell drawing cost from the rest (ms). */
const stats = { longestDraw: 0, frames: new FrameStats() };
/** The curves' code, once the first clip asked for it. */
let plots: Awaited<ReturnType<typeof later.plots>> | undefined;
/** The word choices' code, once the dictionaries are there. */
let wordsPart: Awaited<ReturnType<typeof later.words>> | undefined;

const playback = new Playback(document, (frame) => {
  if (clip && avatar) {
    avatar.applyFrame(clip, frame);
    stage?.follow(clip, frame); // the Front camera follows the signs (player/framing.ts)
    stage?.invalidate();
  }
  timeline.value = String(frame);
  const count = clip?.frameCount ?? 0;
  const sign = playback.sign;
  const gloss = sign >= 0 ? glossOf(sign) : '';
  timeline.setAttribute('aria-valuetext', `frame ${frame + 1} of ${count}${gloss ? `, sign ${sign + 1}: ${gloss}` : ''}`);
  timeLabel.textContent = `${((frame / (clip?.frameRate ?? 25)) as number).toFixed(2)} s · frame ${frame + 1}/${count}`;
  if (sign !== shownSign) highlight(sign);
  plots?.drawPlayhead(plotCanvas, plotBase, count, frame);
});

// ---- input from a link (#text=… or #fsw=…): at start it wins over what was stored --------------
/** Takes the words or the notation the page's link carries; false when it carries neither. */
function followLink(): boolean {
  const hash = new URLSearchParams(location.hash.slice(1));
  const words = hash.get('text');
  const fswText = hash.get('fsw');
  if (words !== null) {
    source = 'words';
    wordsInput.value = words;
  } else if (fswText !== null) {
    source = 'notation';
    notation.value = fswText;
  } else return false;
  return true;
}
if (!followLink()) {
  source = (store.get('source') as Source | null) ?? 'words';
  wordsInput.value = store.get('words') ?? (source === 'words' ? 'hello my name' : '');
  notation.value = store.get('notation') ?? 'M518x529S14c20481x471S27106503x489';
} else if ((source as Source) === 'notation') wordsInput.value = store.get('words') ?? ''; // followLink set it

// ---- words → choices → notation ----------------------------------------------------------------
let termsGeneration = 0;
let segments: Segment[] = [];
async function updateWords(fromUser: boolean) {
  const mine = ++termsGeneration;
  const language = languageSelect.value || 'ase';
  if (fromUser) {
    source = 'words';
    persist();
  }
  segments = dictionaries ? dictionaries.lexicon.segment(wordsInput.value, { language }) : [];
  const [words] = await Promise.all([later.words(), writing]);
  wordsPart = words;
  if (mine !== termsGeneration) return;
  const done = words.renderTerms(termsList, segments, choices, () => applyChoices(), () => mine === termsGeneration);
  if (source === 'words') applyChoices();
  await done;
}

function applyChoices() {
  source = 'words';
  if (!wordsPart) return; // the words are read once their code is there (updateWords)
  const chosen = wordsPart.chosenSigns(segments, choices, languageSelect.value || 'ase', { seconds: letterHold() });
  const text = chosen.map((c) => c.fsw).join(' ');
  wordGlosses = { text, glosses: chosen.map((c) => c.gloss), holds: chosen.map((c) => c.holdFrames), roles: chosen.map((c) => c.role) };
  notation.value = text;
  store.set('choices', JSON.stringify(choices));
  persist();
  void read();
}

function persist() {
  const kept = [store.set('source', source), store.set('words', wordsInput.value), store.set('notation', notation.value)].every(Boolean);
  const hash = source === 'words' ? `#text=${encodeURIComponent(wordsInput.value)}` : `#fsw=${encodeURIComponent(notation.value)}`;
  history.replaceState(null, '', hash.length <= LINK_MAX ? hash : location.pathname + location.search);
  if (kept !== !notKept) {
    notKept = !kept;
    if (notKept) status.textContent = NOT_KEPT;
  }
}
const NOT_KEPT = 'This text is too large for this browser to keep: it is lost on reload unless you save it (Save as FSW or SWML).';

let wordsTimer: ReturnType<typeof setTimeout> | undefined;
// Only typing waits (200 ms for words, 150 ms for notation, below): a link followed on this page, or
// a script setting location.hash, is signed at once.
window.addEventListener('hashchange', () => {
  if (!followLink()) return;
  clearTimeout(wordsTimer);
  clearTimeout(notationTimer);
  if (source === 'words') return void updateWords(true);
  persist();
  void read();
});
wordsInput.addEventListener('input', () => {
  source = 'words';
  persist();
  clearTimeout(wordsTimer);
  wordsTimer = setTimeout(() => void updateWords(true), 200);
});
letterHoldInput.addEventListener('change', () => {
  store.set('letter-hold', String(letterHold()));
  if (source === 'words') applyChoices();
});

const mouthing = setupMouthing(letterHoldInput.parentElement ?? letterHoldInput, store, () => languageSelect.value || 'ase', () => void synthesize(++generation));

languageSelect.addEventListener('change', () => {
  store.set('language', languageSelect.value);
  mouthing.show();
  void updateWords(true);
});

// ---- notation → signs → clip -------------------------------------------------------------------
let notationTimer: ReturnType<typeof setTimeout> | undefined;
notation.addEventListener('input', () => {
  source = 'notation';
  persist();
  clearTimeout(notationTimer);
  notationTimer = setTimeout(() => void read(), 150);
});
$<HTMLInputElement>('open-file').addEventListener('change', async (event) => {
  const file = (event.target as HTMLInputElement).files?.[0];
  if (!file) return;
  notation.value = await file.text();
  source = 'notation';
  persist();
  void read();
});

let generation = 0;
async function read() {
  const text = notation.value;
  const mine = ++generation;
  document.body.dataset.reading = String(mine); // when a change is taken up (tests tell debounced from not)
  let parsed: OpOutput<'parse'>;
  try {
    parsed = await engine().run('parse', text);
  } catch (error) {
    // A restart says so itself (onRestart) and reads again; any other failure is shown here.
    if (mine === generation && !(error instanceof EngineRestarted)) status.textContent = `The text could not be read: ${errorText(error)}. It is kept; edit it to try again.`;
    return;
  }
  if (mine !== generation) return; // a newer edit has been read already
  signs = parsed.signs;
  if (text === wordGlosses.text) signs.forEach((s, i) => (s.gloss ??= wordGlosses.glosses[i]));
  // The avatar starts on the signs at once; their pictures wait for the SignWriting fonts.
  const synthesized = synthesize(mine);
  const { signPicture } = await writing;
  if (mine !== generation) return;
  const drawn = renderSigns(signs, signPicture, () => mine === generation);
  renderDiagnostics(parsed.diagnostics);
  const problems = parsed.diagnostics.reduce((n, d) => n + (d.severity === 'error' ? (d.more ?? 1) : 0), 0);
  status.textContent = `${signs.length} sign${signs.length === 1 ? '' : 's'} read` + (problems ? `, ${problems} problem${problems === 1 ? '' : 's'}` : '') + (notKept ? `. ${NOT_KEPT}` : '');
  document.body.dataset.parsed = String(mine);
  document.dispatchEvent(new CustomEvent('parsed', { detail: { signs: signs.length, diagnostics: parsed.diagnostics.length } }));
  await synthesized;
  await drawn;
}

async function synthesize(mine: number) {
  const a = await avatarReady;
  if (mine !== generation) return;
  const started = performance.now();
  // Fingerspelled letters (from the words) are held as long as the viewer asked.
  const holds = notation.value === wordGlosses.text ? wordGlosses.holds : undefined;
  const roles = notation.value === wordGlosses.text ? wordGlosses.roles : undefined;
  let next: FbaClip;
  try {
    const mouth = await mouthing.options(signs, roles);
    if (mine !== generation) return;
    next = await engine().run('synthesize', { signs, options: { ...(a ? { skeleton: a.skeleton } : {}), ...(holds ? { holds } : {}), ...(roles ? { roles } : {}), ...(mouth ? { mouthing: mouth } : {}) } });
  } catch (error) {
    if (mine === generation && !(error instanceof EngineRestarted)) playerStatus.textContent = `The signs could not be animated: ${errorText(error)}.`;
    return;
  }
  if (mine !== generation) return;
  clip = next;
  shownSign = -2;
  avatar?.reset();
  renderTimeline();
  void renderPlotOptions();
  document.body.dataset.clip = String(mine);
  const seconds = clip.frameCount / clip.frameRate;
  const cut = clip.diagnostics.find((d) => d.code === 'synth.too-long');
  playerStatus.textContent = signs.length
    ? `${signs.length} sign${signs.length === 1 ? '' : 's'}, ${seconds.toFixed(1)} s (synthesized in ${Math.round(performance.now() - started)} ms).` + (cut ? ` Too long to sign at once: ${cut.message}.` : '')
    : 'Nothing to sign.';
  playback.load(clip, signs.length > 0);
  updatePlayButton();
  // The new clip's first frame, without waiting for the next animation frame.
  if (drawNow()) document.body.dataset.clipDrawn = String(mine);
}

function glossOf(index: number): string {
  const s = signs[index];
  return s ? (s.gloss ?? `sign ${index + 1}`) : '';
}

function renderSigns(list: Sign[], signPicture: (sign: Sign) => SVGSVGElement, isCurrent: () => boolean): Promise<boolean> {
  return renderInChunks(
    signsList,
    list,
    (sign, index) => {
      const item = document.createElement('li');
      const fswText = formatFsw(sign);
      item.dataset.fsw = fswText;
      item.dataset.index = String(index);
      item.append(signPicture(sign));
      const gloss = document.createElement('div');
      gloss.className = 'gloss';
      gloss.textContent = sign.gloss ?? fswText; // glosses may come from untrusted files: text only
      item.append(gloss);
      return item;
    },
    isCurrent,
  );
}

function highlight(sign: number) {
  signsList.querySelector('li.current')?.classList.remove('current');
  signsList.querySelector('li[aria-current]')?.removeAttribute('aria-current');
  shownSign = sign;
  const item = sign >= 0 ? signsList.children[sign] : undefined;
  if (item) {
    item.classList.add('current');
    item.setAttribute('aria-current', 'step');
    if (playback.playing && signsList.scrollHeight > signsList.clientHeight) (item as HTMLElement).scrollIntoView({ block: 'nearest' });
  }
}

/** Diagnostics listed on the page; the rest are summed up in one closing "… and N more". */
const SHOWN_DIAGNOSTICS = 200;

function renderDiagnostics(all: Diagnostic[]) {
  let diagnostics = all;
  if (all.length > SHOWN_DIAGNOSTICS) {
    const hidden = all.slice(SHOWN_DIAGNOSTICS - 1).reduce((n, d) => n + (d.more ?? 1), 0);
    diagnostics = [...all.slice(0, SHOWN_DIAGNOSTICS - 1), moreDiagnostic(hidden, SHOWN_DIAGNOSTICS - 1)];
  }
  diagnosticsList.replaceChildren(
    ...diagnostics.map((d) => {
      const item = document.createElement('li');
      item.className = d.severity;
      const where = (d.sign !== undefined ? `sign ${d.sign + 1}: ` : '') + (d.line !== undefined ? `line ${d.line}, column ${d.column ?? 1}: ` : '');
      if (d.offset !== undefined) {
        const jump = document.createElement('button');
        jump.type = 'button';
        jump.textContent = `${where}${d.message}`;
        jump.addEventListener('click', () => {
          notation.focus();
          notation.setSelectionRange(d.offset!, d.offset! + 1);
        });
        item.append(jump);
      } else item.textContent = `${where}${d.message}`;
      item.dataset.code = d.code;
      return item;
    }),
  );
}

// ---- timeline, transport -----------------------------------------------------------------------
function renderTimeline() {
  const count = clip?.frameCount ?? 0;
  timeline.max = String(Math.max(0, count - 1));
  timeline.disabled = count === 0;
  const spans = clip?.spans ?? [];
  const last = Math.max(1, count - 1);
  marks.replaceChildren(
    ...spans.slice(0, 2000).map((s) => {
      const mark = document.createElement('span');
      mark.className = 'mark';
      mark.style.left = `${(s.start / last) * 100}%`;
      mark.style.width = `${(Math.max(1, s.end - 1 - s.start) / last) * 100}%`;
      mark.title = glossOf(s.sign);
      if (spans.length <= 30) mark.textContent = glossOf(s.sign);
      return mark;
    }),
  );
}

function updatePlayButton() {
  playButton.textContent = playback.playing ? 'Pause' : 'Play';
  playButton.setAttribute('aria-label', playback.playing ? 'Pause' : 'Play');
}

playButton.addEventListener('click', () => (playback.playing ? playback.pause() : playback.play()));
$('replay').addEventListener('click', () => playback.replay());
$('step-back').addEventListener('click', () => playback.step(-1));
$('step-forward').addEventListener('click', () => playback.step(1));
$<HTMLInputElement>('loop').addEventListener('change', (e) => (playback.loop = (e.target as HTMLInputElement).checked));
$<HTMLSelectElement>('speed').addEventListener('change', (e) => (playback.speed = Number((e.target as HTMLSelectElement).value)));
timeline.addEventListener('input', () => {
  playback.pause();
  playback.seek(Number(timeline.value));
});
for (const type of ['play', 'pause', 'ended'] as const)
  document.addEventListener(type, (e) => {
    updatePlayButton();
    const d = (e as CustomEvent<PlaybackDetail>).detail;
    playerStatus.textContent = type === 'play' ? 'Playing.' : type === 'pause' ? `Paused at frame ${d.frame + 1}.` : 'Finished.';
  });
document.addEventListener('visibilitychange', () => {
  if (!document.hidden) stage?.invalidate();
});

// One loop drives playback and drawing; the position comes from performance.now() so a test's
// clock drives it. rAF does not run in a hidden tab, and the stage skips drawing while hidden.
function loop() {
  requestAnimationFrame(loop);
  if (document.hidden) return playback.resync();
  const now = performance.now();
  playback.tick(now);
  const posed = performance.now();
  if (stage?.renderIfNeeded()) {
    const end = performance.now();
    stats.longestDraw = Math.max(stats.longestDraw, end - now);
    stats.frames.record(posed - now, end - posed);
    if (avatar) avatarDrawn();
  }
}
requestAnimationFrame(loop);

/** Draws the stage now if anything changed (a new avatar, a new clip's first frame); true if it drew. */
function drawNow(): boolean {
  const drew = stage?.renderIfNeeded() ?? false;
  if (drew && avatar) avatarDrawn();
  return drew;
}

// ---- stage and avatars -------------------------------------------------------------------------
async function setupStage() {
  const { createStage } = await import('../player/stage.ts');
  try {
    stage = createStage(canvas, {
      forceNoWebGL: params.get('nowebgl') === '1',
      // An alert above the canvas while the context is lost (playback messages would overwrite a status).
      onContext: (state) => {
        document.body.dataset.webglContext = state;
        const box = $<HTMLDivElement>('no-webgl');
        box.hidden = state === 'restored';
        box.textContent = state === 'lost' ? 'The 3D view was lost (the browser reset its graphics); it comes back by itself when the browser allows. The SignWriting and the timeline still work.' : '';
        if (state === 'restored') playerStatus.textContent = 'The 3D view is back.';
      },
    });
  } catch (error) {
    const box = $<HTMLDivElement>('no-webgl');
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
    if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) < 5 && stage?.hitsAvatar(e.clientX, e.clientY)) {
      document.dispatchEvent(new CustomEvent('avatarclick'));
      playback.replay();
    }
    down = null;
  });
  canvas.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      playback.replay();
    }
  });
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-camera]'))
    button.addEventListener('click', () => {
      stage?.preset(button.dataset.camera as CameraPreset);
      for (const b of document.querySelectorAll('[data-camera]')) b.setAttribute('aria-pressed', String(b === button));
    });
  document.querySelector('[data-camera="front"]')?.setAttribute('aria-pressed', 'true');
}

async function loadAvatarNamed(name: string): Promise<Avatar | null> {
  if (!stage) return null;
  const loading = $<HTMLParagraphElement>('loading');
  loading.hidden = false;
  try {
    const [{ loadAvatar }, files] = await Promise.all([import('../avatar/load.ts'), avatarFiles(name)]);
    const next = await loadAvatar(files.glb, files.profile);
    // Shaders compile while the page stays responsive; a failure here is the first draw's to report.
    await stage.compile(next).catch(() => undefined);
    avatar = next;
    stage.setAvatar(next);
    drawNow(); // the rest pose, before the dictionaries, fonts and curves arrive
    return next;
  } catch (error) {
    playerStatus.textContent = `The avatar could not be loaded: ${error instanceof Error ? error.message : String(error)}`;
    return null;
  } finally {
    loading.hidden = true;
  }
}

const avatarChoice = $<HTMLSelectElement>('avatar-choice');
avatarChoice.value = store.get('avatar') ?? 'ada';
// The avatar's files first: their download starts before three.js and the stage arrive.
avatarFiles(avatarChoice.value).catch(() => undefined); // a failure is shown when the avatar is loaded
avatarChoice.addEventListener('change', () => {
  store.set('avatar', avatarChoice.value);
  avatarReady = loadAvatarNamed(avatarChoice.value);
  // The new avatar's proportions change the IK: synthesize again.
  void avatarReady.then(() => synthesize(++generation));
});

// ---- saving ------------------------------------------------------------------------------------
const baseName = () => (signs.map((s) => s.gloss).filter(Boolean).slice(0, 4).join('-') || 'signs').replace(/[^\p{L}\p{N}-]+/gu, '_');
for (const button of document.querySelectorAll<HTMLButtonElement>('[data-save]'))
  button.addEventListener('click', async () => {
    if (signs.length === 0) return void (status.textContent = 'No sign to save.');
    const kind = button.dataset.save;
    const name = `${baseName()}.${kind}`;
    const { download, toFsw, toSwml, toSvg, toPng } = await later.exports();
    if (kind === 'fsw') download(name, toFsw(signs));
    else if (kind === 'swml') download(name, toSwml(signs), 'application/xml');
    else if (kind === 'svg') download(name, toSvg(signs), 'image/svg+xml');
    else download(name, await toPng(signs));
    status.textContent = `Saved ${name}.`;
  });

// Animation files are made in the Worker from the clip and the avatar's mesh data (read from the
// three.js scene once per avatar); video is recorded from the canvas while the clip plays once.
let exportsPanel: ReturnType<Awaited<ReturnType<typeof later.exports>>['animationExports']> | undefined;
const meshData = new WeakMap<Avatar, AvatarData>();
for (const button of document.querySelectorAll<HTMLButtonElement>('[data-export]'))
  button.addEventListener('click', async () => {
    const { animationExports, recordVideo, avatarData, checkClip, exportName, FILE_FORMATS } = await later.exports();
    exportsPanel ??= animationExports({ panel: $('export-progress'), bar: $<HTMLProgressElement>('export-bar'), text: $('export-text'), save: $<HTMLButtonElement>('export-save'), cancel: $<HTMLButtonElement>('export-cancel') });
    const panel = exportsPanel;
    const format = button.dataset.export as AnimationFormat;
    const shown = clip;
    const body = avatar;
    if (!shown || !body) return void (status.textContent = 'No animation to save yet.');
    const glosses = signs.map((s) => s.gloss);
    if (format === 'video') {
      // Filmed frame by frame at the player's current view; the player shows its frame again after.
      const shownFrame = playback.frame;
      const source = { canvas, frameRate: shown.frameRate, frameCount: shown.frameCount, showFrame: (f: number) => { body.applyFrame(shown, f); stage?.follow(shown, f); stage?.invalidate(); stage?.renderIfNeeded(); } };
      return void panel.run(exportName(glosses, 'webm'), 'video/webm', (progress, signal) => {
        checkClip(shown);
        playback.pause();
        return recordVideo(source, progress, signal).finally(() => playback.seek(shownFrame));
      });
    }
    const f = FILE_FORMATS[format];
    const name = exportName(glosses, f.extension);
    void panel.run(name, f.mime, async (progress, signal) => {
      let data = meshData.get(body);
      if (!data) {
        meshData.set(body, (data = avatarData(body))); // reads the rest pose: show the frame again
        body.applyFrame(shown, playback.frame);
        stage?.invalidate();
      }
      // Cancel ends the Worker's export at once (EngineCancelled, dropped by the panel).
      return engine().run('export', { format, clip: shown, avatar: data, name }, { onProgress: progress, signal });
    });
  });

// ---- plots -------------------------------------------------------------------------------------
async function renderPlotOptions() {
  plots ??= await later.plots();
  if (!clip) return;
  const previous = new Set([...plotParams.selectedOptions].map((o) => o.value));
  const options = plots.driven(clip);
  plotParams.replaceChildren(...options.map((o) => new Option(o.label, o.id, false, previous.has(o.id))));
  if (plotParams.selectedOptions.length === 0) {
    // Something to look at from the start: the right elbow and shoulder, when driven.
    for (const o of plotParams.options) if (/r_elbow_flexion|r_shoulder_flexion/.test(o.text)) o.selected = true;
  }
  redrawPlot();
}

function redrawPlot() {
  if (!plots) return;
  plotBase.width = plotCanvas.width;
  plotBase.height = plotCanvas.height;
  const series = plots.drawPlot(plotBase, clip, [...plotParams.selectedOptions].map((o) => o.value));
  plots.drawPlayhead(plotCanvas, plotBase, clip?.frameCount ?? 0, playback.frame);
  $<HTMLUListElement>('plot-legend').replaceChildren(
    ...series.map((s) => {
      const li = document.createElement('li');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = s.color;
      const option = [...plotParams.options].find((o) => o.value === s.id);
      li.append(swatch, `${option?.text ?? s.id} (${s.id.startsWith('bap') ? 'degrees' : 'FAPU'})`);
      return li;
    }),
  );
}
plotParams.addEventListener('change', redrawPlot);

// ---- start -------------------------------------------------------------------------------------
declare global {
  interface Window {
    __app: { readonly state: { frame: number; sign: number; playing: boolean; frameCount: number; speed: number; source: Source }; playback: Playback; stats: { longestDraw: number; frames: FrameStats }; jointPosition(name: string): number[] | null; project(name: string): [number, number] | null };
  }
}
window.__app = {
  get state() {
    return { frame: playback.frame, sign: playback.sign, playing: playback.playing, frameCount: playback.frameCount, speed: playback.speed, source };
  },
  playback,
  stats,
  jointPosition: (name) => (avatar ? [...avatar.jointPosition(name)] : null),
  // Where a joint or site is drawn in the view (CSS px from its top left): the camera tests frame by it.
  project: (name) => (avatar && stage ? stage.project(avatar.jointPosition(name)) : null),
};

// The avatar first; then, once it is drawn (or cannot be), the rest of the page (first-view.ts).
void (async () => {
  void import('../avatar/load.ts'); // fetched beside three.js, not after it
  await setupStage();
  avatarReady = loadAvatarNamed(avatarChoice.value);
  if (!(await avatarReady)) noAvatar();
  await firstView;
  // The Worker starts now and makes the avatar's rig (arm chains, landmarks: ~90 ms) before the
  // first signs come: synthesizing no sign does only that.
  const body = await avatarReady;
  engine().run('synthesize', { signs: [], options: body ? { skeleton: body.skeleton } : {} }).catch(() => undefined);
  // The offline kiosk's precache (19 MB) downloads after the first view, not beside it.
  void import('./pwa.ts');
  if (source === 'notation') void read();
  const { languageName, setupDictionaries } = await later.dictionaries();
  const refresh = () => {
    if (!dictionaries) return;
    const current = languageSelect.value || store.get('language') || 'ase';
    languageSelect.replaceChildren(...dictionaries.languages().map((code) => new Option(languageName(code), code)));
    languageSelect.value = dictionaries.languages().includes(current) ? current : 'ase';
    void updateWords(false);
  };
  dictionaries = await setupDictionaries(refresh);
  refresh();
})();
