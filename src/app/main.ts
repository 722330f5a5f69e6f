// The static site: words or notation in, chosen signs drawn in SignWriting, synthesized in the
// Worker and signed by the avatar. What the user typed is kept in localStorage and in the URL
// (#text=… for words, #fsw=… for notation) so it survives reloads and can be shared.
import { createEngine, EngineRestarted, type Engine } from '../engine/client.ts';
import type { OpOutput } from '../engine/handlers.ts';
import { formatFsw, type Sign } from '../notation/index.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Avatar } from '../avatar/binding.ts';
import type { Segment } from '../dictionary/lookup.ts';
import { Playback } from '../player/playback.ts';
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
import { linkFor, makeStore, NOT_KEPT, readLink, startingInput, type Source } from './link.ts';
import { setupTransport } from './transport.ts';
import { readStatus, renderDiagnostics } from './diagnostics-panel.ts';
import { drawNow, loadAvatarNamed, setupStage, type View } from './avatar-view.ts';
import { installTestHook } from './test-hook.ts';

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
const store = makeStore(() => localStorage);

letterHoldInput.value = store.get('letter-hold') ?? letterHoldInput.value;

// ---- state: the page's one place for it (the parts below get what they need of it) -------------
const state: View & {
  source: Source;
  choices: Record<string, Choice>;
  signs: Sign[];
  clip: FbaClip | null;
  /** Glosses for the notation the word choices wrote, by sign index (FSW has no gloss). */
  wordGlosses: { text: string; glosses: string[]; holds: (number | undefined)[]; roles: ('letter' | undefined)[] };
  avatarReady: Promise<Avatar | null>;
  dictionaries: DictionariesPanel | undefined;
  /** The sign highlighted in the list; -2 after a new clip so the next frame highlights again. */
  shownSign: number;
  /** Set when the last text could not be stored: the status says so until it can. */
  notKept: boolean;
  /** The curves' code, once the first clip asked for it. */
  plots: Awaited<ReturnType<typeof later.plots>> | undefined;
  /** The word choices' code, once the dictionaries are there. */
  wordsPart: Awaited<ReturnType<typeof later.words>> | undefined;
  segments: Segment[];
} = {
  source: 'words',
  choices: storedChoices(),
  signs: [],
  clip: null,
  wordGlosses: { text: '', glosses: [], holds: [], roles: [] },
  stage: null,
  avatar: null,
  avatarReady: Promise.resolve(null),
  dictionaries: undefined,
  shownSign: -1,
  notKept: false,
  plots: undefined,
  wordsPart: undefined,
  segments: [],
};
function storedChoices(): Record<string, Choice> {
  try {
    return JSON.parse(store.get('choices') ?? '{}') as Record<string, Choice>;
  } catch {
    return {};
  }
}
/** Measured here so tests and benches can tell drawing cost from the rest (ms). */
const stats = { longestDraw: 0, frames: new FrameStats() };

const playback = new Playback(document, (frame) => {
  const { clip, avatar, stage } = state;
  if (clip && avatar) {
    avatar.applyFrame(clip, frame);
    stage?.follow(clip, frame); // the Front camera follows the signs (player/framing.ts)
    stage?.invalidate();
  }
  const sign = playback.sign;
  transport.showFrame(frame, clip, sign, sign >= 0 ? glossOf(sign) : '');
  if (sign !== state.shownSign) highlight(sign);
  state.plots?.drawPlayhead(plotCanvas, plotBase, clip?.frameCount ?? 0, frame);
});
const transport = setupTransport(
  document,
  { play: $('play'), replay: $('replay'), stepBack: $('step-back'), stepForward: $('step-forward'), loop: $('loop'), speed: $('speed'), timeline: $('timeline'), marks: $('timeline-marks'), time: $('time'), playerStatus },
  playback,
);

// ---- input from a link (#text=… or #fsw=…): at start it wins over what was stored --------------
{
  const start = startingInput(location.hash, store);
  state.source = start.source;
  wordsInput.value = start.words;
  if (start.notation !== undefined) notation.value = start.notation;
}

// ---- words → choices → notation ----------------------------------------------------------------
let termsGeneration = 0;
async function updateWords(fromUser: boolean) {
  const mine = ++termsGeneration;
  const language = languageSelect.value || 'ase';
  if (fromUser) {
    state.source = 'words';
    persist();
  }
  state.segments = state.dictionaries ? state.dictionaries.lexicon.segment(wordsInput.value, { language }) : [];
  const [words] = await Promise.all([later.words(), writing]);
  state.wordsPart = words;
  if (mine !== termsGeneration) return;
  const done = words.renderTerms(termsList, state.segments, state.choices, () => applyChoices(), () => mine === termsGeneration);
  if (state.source === 'words') applyChoices();
  await done;
}

function applyChoices() {
  state.source = 'words';
  if (!state.wordsPart) return; // the words are read once their code is there (updateWords)
  const chosen = state.wordsPart.chosenSigns(state.segments, state.choices, languageSelect.value || 'ase', { seconds: letterHold() });
  const text = chosen.map((c) => c.fsw).join(' ');
  state.wordGlosses = { text, glosses: chosen.map((c) => c.gloss), holds: chosen.map((c) => c.holdFrames), roles: chosen.map((c) => c.role) };
  notation.value = text;
  store.set('choices', JSON.stringify(state.choices));
  persist();
  void read();
}

function persist() {
  const kept = [store.set('source', state.source), store.set('words', wordsInput.value), store.set('notation', notation.value)].every(Boolean);
  history.replaceState(null, '', linkFor(state.source, wordsInput.value, notation.value) ?? location.pathname + location.search);
  if (kept !== !state.notKept) {
    state.notKept = !kept;
    if (state.notKept) status.textContent = NOT_KEPT;
  }
}

let wordsTimer: ReturnType<typeof setTimeout> | undefined;
// Only typing waits (200 ms for words, 150 ms for notation, below): a link followed on this page, or
// a script setting location.hash, is signed at once.
window.addEventListener('hashchange', () => {
  const link = readLink(location.hash);
  if (!link) return;
  state.source = link.source;
  if (link.source === 'words') wordsInput.value = link.text;
  else notation.value = link.text;
  clearTimeout(wordsTimer);
  clearTimeout(notationTimer);
  if (state.source === 'words') return void updateWords(true);
  persist();
  void read();
});
wordsInput.addEventListener('input', () => {
  state.source = 'words';
  persist();
  clearTimeout(wordsTimer);
  wordsTimer = setTimeout(() => void updateWords(true), 200);
});
letterHoldInput.addEventListener('change', () => {
  store.set('letter-hold', String(letterHold()));
  if (state.source === 'words') applyChoices();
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
  state.source = 'notation';
  persist();
  clearTimeout(notationTimer);
  notationTimer = setTimeout(() => void read(), 150);
});
$<HTMLInputElement>('open-file').addEventListener('change', async (event) => {
  const file = (event.target as HTMLInputElement).files?.[0];
  if (!file) return;
  notation.value = await file.text();
  state.source = 'notation';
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
  const signs = (state.signs = parsed.signs);
  const { wordGlosses } = state;
  if (text === wordGlosses.text) signs.forEach((s, i) => (s.gloss ??= wordGlosses.glosses[i]));
  // The avatar starts on the signs at once; their pictures wait for the SignWriting fonts.
  const synthesized = synthesize(mine);
  const { signPicture } = await writing;
  if (mine !== generation) return;
  const drawn = renderSigns(signs, signPicture, () => mine === generation);
  renderDiagnostics(diagnosticsList, notation, parsed.diagnostics);
  status.textContent = readStatus(signs.length, parsed.diagnostics, state.notKept);
  document.body.dataset.parsed = String(mine);
  document.dispatchEvent(new CustomEvent('parsed', { detail: { signs: signs.length, diagnostics: parsed.diagnostics.length } }));
  await synthesized;
  await drawn;
}

async function synthesize(mine: number) {
  const a = await state.avatarReady;
  if (mine !== generation) return;
  const { signs, wordGlosses } = state;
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
  const clip = (state.clip = next);
  state.shownSign = -2;
  state.avatar?.reset();
  transport.renderTimeline(clip, glossOf);
  void renderPlotOptions();
  document.body.dataset.clip = String(mine);
  const seconds = clip.frameCount / clip.frameRate;
  const cut = clip.diagnostics.find((d) => d.code === 'synth.too-long');
  playerStatus.textContent = signs.length
    ? `${signs.length} sign${signs.length === 1 ? '' : 's'}, ${seconds.toFixed(1)} s (synthesized in ${Math.round(performance.now() - started)} ms).` + (cut ? ` Too long to sign at once: ${cut.message}.` : '')
    : 'Nothing to sign.';
  playback.load(clip, signs.length > 0);
  transport.updatePlayButton();
  // The new clip's first frame, without waiting for the next animation frame.
  if (drawNow(state)) document.body.dataset.clipDrawn = String(mine);
}

function glossOf(index: number): string {
  const s = state.signs[index];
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
  state.shownSign = sign;
  const item = sign >= 0 ? signsList.children[sign] : undefined;
  if (item) {
    item.classList.add('current');
    item.setAttribute('aria-current', 'step');
    if (playback.playing && signsList.scrollHeight > signsList.clientHeight) (item as HTMLElement).scrollIntoView({ block: 'nearest' });
  }
}

document.addEventListener('visibilitychange', () => {
  if (!document.hidden) state.stage?.invalidate();
});

// One loop drives playback and drawing; the position comes from performance.now() so a test's
// clock drives it. rAF does not run in a hidden tab, and the stage skips drawing while hidden.
function loop() {
  requestAnimationFrame(loop);
  if (document.hidden) return playback.resync();
  const now = performance.now();
  playback.tick(now);
  const posed = performance.now();
  if (state.stage?.renderIfNeeded()) {
    const end = performance.now();
    stats.longestDraw = Math.max(stats.longestDraw, end - now);
    stats.frames.record(posed - now, end - posed);
    if (state.avatar) avatarDrawn();
  }
}
requestAnimationFrame(loop);

// ---- avatars -----------------------------------------------------------------------------------
const avatarChoice = $<HTMLSelectElement>('avatar-choice');
avatarChoice.value = store.get('avatar') ?? 'ada';
// The avatar's files first: their download starts before three.js and the stage arrive.
avatarFiles(avatarChoice.value).catch(() => undefined); // a failure is shown when the avatar is loaded
avatarChoice.addEventListener('change', () => {
  store.set('avatar', avatarChoice.value);
  state.avatarReady = loadAvatarNamed(state, avatarChoice.value, $('loading'), playerStatus);
  // The new avatar's proportions change the IK: synthesize again.
  void state.avatarReady.then(() => synthesize(++generation));
});

// ---- saving ------------------------------------------------------------------------------------
const baseName = () => (state.signs.map((s) => s.gloss).filter(Boolean).slice(0, 4).join('-') || 'signs').replace(/[^\p{L}\p{N}-]+/gu, '_');
for (const button of document.querySelectorAll<HTMLButtonElement>('[data-save]'))
  button.addEventListener('click', async () => {
    const { signs } = state;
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
    const { clip: shown, avatar: body, stage } = state;
    if (!shown || !body) return void (status.textContent = 'No animation to save yet.');
    const glosses = state.signs.map((s) => s.gloss);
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
        // The face morphs arrive after the first draw (src/avatar/load.ts); the files carry them.
        await (await import('../avatar/load.ts')).morphsLoaded(body);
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
  const plots = (state.plots ??= await later.plots());
  const { clip } = state;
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
  const { plots, clip } = state;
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
installTestHook(playback, stats, state, () => state.source);

// The avatar first; then, once it is drawn (or cannot be), the rest of the page (first-view.ts).
void (async () => {
  void import('../avatar/load.ts'); // fetched beside three.js, not after it
  await setupStage(state, { canvas, noWebgl: $('no-webgl'), playerStatus }, params.get('nowebgl') === '1', () => playback.replay());
  state.avatarReady = loadAvatarNamed(state, avatarChoice.value, $('loading'), playerStatus);
  if (!(await state.avatarReady)) noAvatar();
  await firstView;
  // The Worker starts now and makes the avatar's rig (arm chains, landmarks: ~90 ms) before the
  // first signs come: synthesizing no sign does only that.
  const body = await state.avatarReady;
  engine().run('synthesize', { signs: [], options: body ? { skeleton: body.skeleton } : {} }).catch(() => undefined);
  // The offline kiosk's precache (19 MB) downloads after the first view, not beside it.
  void import('./pwa.ts');
  if (state.source === 'notation') void read();
  const { languageName, setupDictionaries } = await later.dictionaries();
  const refresh = () => {
    const { dictionaries } = state;
    if (!dictionaries) return;
    const current = languageSelect.value || store.get('language') || 'ase';
    languageSelect.replaceChildren(...dictionaries.languages().map((code) => new Option(languageName(code), code)));
    languageSelect.value = dictionaries.languages().includes(current) ? current : 'ase';
    void updateWords(false);
  };
  state.dictionaries = await setupDictionaries(refresh);
  refresh();
})();
