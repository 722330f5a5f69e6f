// The static site: words or notation in, chosen signs drawn in SignWriting, synthesized in the
// Worker and signed by the avatar. This script only composes the page's parts, each with one job
// and its own state (docs/architecture.md, "The binding and the page, in parts"). What the user
// typed is kept in localStorage and in the URL (#text=… for words, #fsw=… for notation) so it
// survives reloads and can be shared (link.ts, kept-input.ts).
import { createEngine } from '../engine/client.ts';
import { loadSignWritingFonts } from './fonts.ts';
import { setupMouthing } from './mouthing.ts';
import { firstView, noAvatar } from './first-view.ts';
import { later } from './later.ts';
import { makeStore, readLink, startingInput } from './link.ts';
import { readStatus, renderDiagnostics } from './diagnostics-panel.ts';
import { avatarPicker, emptyView, setupStage } from './avatar-view.ts';
import { installTestHook } from './test-hook.ts';
import { keptInput } from './kept-input.ts';
import { clipStatus, createSession } from './session.ts';
import { setupTerms } from './terms-panel.ts';
import { glossOf, signList } from './sign-list.ts';
import { plotPanel } from './plot-panel.ts';
import { setupPlayer } from './player.ts';
import { setupSignSaving } from './sign-saving.ts';
import { setupAnimationSaving } from './animation-saving.ts';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
/** What tests wait for: body[data-reading], [data-parsed], [data-clip], [data-clip-drawn] (request numbers). */
const marks = document.body.dataset;
const playerStatus = $<HTMLParagraphElement>('player-status');
const say = (text: string) => void ($('status').textContent = text);
const canvas = $<HTMLCanvasElement>('view');
const letterHold = $<HTMLInputElement>('letter-hold');
const language = $<HTMLSelectElement>('language');
const boxes = { words: $<HTMLInputElement>('words'), notation: $<HTMLTextAreaElement>('notation') };
const store = makeStore(() => localStorage);
/** The SignWriting fonts and the sign-picture maker, fetched once the avatar is drawn. */
const writing = firstView.then(() => Promise.all([loadSignWritingFonts(), later.pictures()])).then(([, pictures]) => pictures);

// Input from a link (#text=… or #fsw=…): at start it wins over what was stored.
const start = startingInput(location.hash, store);
boxes.words.value = start.words;
if (start.notation !== undefined) boxes.notation.value = start.notation;

const view = emptyView();
const signs = signList($('signs'));
const plots = plotPanel({ canvas: $('plot'), params: $('plot-params'), legend: $('plot-legend'), playhead: $('plot-playhead') }, () => playback.frame);
const player = setupPlayer(
  document,
  { play: $('play'), replay: $('replay'), stepBack: $('step-back'), stepForward: $('step-forward'), loop: $('loop'), speed: $('speed'), timeline: $('timeline'), marks: $('timeline-marks'), time: $('time'), playerStatus },
  view,
  (sign) => glossOf(session.signs, sign),
  (frame, sign, playing) => {
    signs.show(sign, playing);
    plots.playhead(frame);
  },
);
const { playback } = player;
const kept = keptInput(store, boxes, (hash) => history.replaceState(null, '', hash ?? location.pathname + location.search), say);
const session = createSession(
  {
    ...boxes,
    keep: (source) => kept.keep(source),
    readWords: (fromUser) => terms.update(fromUser),
    avatar: () => view.ready,
    mouthing: (list, roles) => mouthing.options(list, roles),
    reading: (request) => (marks.reading = String(request)), // when a change is taken up (tests tell debounced from not)
    async showReading(parsed, request, current) {
      const { signPicture } = await writing; // the pictures wait for the fonts; the avatar does not
      if (!current()) return;
      const drawn = signs.render(parsed.signs, signPicture, current);
      renderDiagnostics($('diagnostics'), boxes.notation, parsed.diagnostics);
      say(readStatus(parsed.signs.length, parsed.diagnostics, kept.notKept));
      marks.parsed = String(request);
      document.dispatchEvent(new CustomEvent('parsed', { detail: { signs: parsed.signs.length, diagnostics: parsed.diagnostics.length } }));
      await drawn;
    },
    showClip(clip, list, ms, request) {
      signs.forget();
      marks.clip = String(request);
      playerStatus.textContent = clipStatus(list.length, clip, ms);
      if (player.load(clip, list.length > 0)) marks.clipDrawn = String(request);
    },
    frameRendered: () => player.frameRendered(),
    showClipDetails(clip) {
      player.showMarks(clip);
      void plots.showClip(clip);
    },
    status: say,
    playerStatus: (text) => void (playerStatus.textContent = text),
  },
  (onRestart) => createEngine(undefined, { onRestart }),
  start.source,
);
const terms = setupTerms({ words: boxes.words, language, letterHold, terms: $('terms') }, store, writing, session);
const mouthing = setupMouthing(letterHold.parentElement ?? letterHold, store, () => terms.language(), () => void session.resynthesize());

// Only typing waits (session.ts): a link followed on this page, or a script setting location.hash,
// is signed at once.
window.addEventListener('hashchange', () => session.followed(readLink(location.hash)));
boxes.words.addEventListener('input', () => session.wordsTyped());
boxes.notation.addEventListener('input', () => session.notationTyped());
$<HTMLInputElement>('open-file').addEventListener('change', (event) => void (event.target as HTMLInputElement).files?.[0]?.text().then((text) => session.opened(text)));
language.addEventListener('change', () => {
  store.set('language', language.value);
  mouthing.show();
  void terms.update(true);
});
setupSignSaving(document, () => session.signs, say);
setupAnimationSaving(document, { panel: $('export-progress'), bar: $('export-bar'), text: $('export-text'), save: $('export-save'), cancel: $('export-cancel') }, { clip: () => playback.clip, glosses: () => session.signs.map((s) => s.gloss), view, canvas, playback, engine: () => session.engine(), say });
const avatars = avatarPicker(view, $('avatar-choice'), store, $('loading'), playerStatus, () => void session.resynthesize());
installTestHook(playback, player.stats, view, () => session.source);

// The avatar first; then, once it is drawn (or cannot be), the rest of the page (first-view.ts).
void (async () => {
  void import('../avatar/load.ts'); // fetched beside three.js, not after it
  await setupStage(view, { canvas, noWebgl: $('no-webgl'), playerStatus }, new URLSearchParams(location.search).get('nowebgl') === '1', () => playback.replay());
  if (!(await avatars.load())) noAvatar();
  await firstView;
  // The Worker starts now and makes the avatar's rig (arm chains, landmarks: ~90 ms) before the
  // first signs come: synthesizing no sign does only that.
  const avatar = await view.ready;
  session.engine().run('synthesize', { signs: [], options: avatar ? { skeleton: avatar.skeleton } : {} }).catch(() => undefined);
  // The offline kiosk's precache (19 MB) downloads after the first view, not beside it.
  void import('./pwa.ts');
  if (session.source === 'notation') void session.read();
  await terms.loadDictionaries();
})();
