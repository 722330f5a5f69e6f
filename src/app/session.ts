// The page's text → signs → clip. Every change of the text (typed, a link followed, a file opened,
// the word choices) becomes a request: the engine reads the notation box, then synthesizes the signs
// for the avatar. Requests are numbered; a result that comes back after a newer request started is
// dropped, so the page never shows an older text's signs or clip. A new clip's first frame is drawn
// as soon as it arrives; what that frame does not need (the clip's curves and timeline marks, the
// signs' pictures and the diagnostics) follows once the page has rendered it, and only while that
// clip is still the one shown (its curves) or its text still the newest (its reading). Typing waits for a pause
// (WORDS_PAUSE_MS, NOTATION_PAUSE_MS); a link or a file is taken up at once. The engine's Worker is
// started on the first request, and a Worker that died is started again and the text read once more
// — not a second time if the same text stops it again (a text that kills the Worker would loop).
// No DOM here: the page's boxes and what it shows come in as SessionPage
// (tests/unit/app/session.test.ts drives it with a fake engine and fake timers).
import { animateNotation, EngineRestarted, type Engine } from '../engine/client.ts';
import type { OpInput, OpOutput } from '../engine/handlers.ts';
import type { MouthingOptions } from '../interpret/mouthing.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Sign } from '../notation/types.ts';
import type { Source } from './link.ts';
import { NOTHING_WRITTEN, writtenGlosses, writtenOptions, type WrittenWords } from './written-words.ts';

/** Milliseconds typing must pause before the words are looked up again. */
export const WORDS_PAUSE_MS = 200;
/** Milliseconds typing must pause before the notation is read again. */
export const NOTATION_PAUSE_MS = 150;

type SynthesisOptions = NonNullable<OpInput<'synthesize'>['options']>;

/** What the session needs of the page. */
export interface SessionPage {
  /** The two boxes the text is typed in (an input's `value`). */
  words: { value: string };
  notation: { value: string };
  /** Keeps the input for this source (storage and link, kept-input.ts). */
  keep(source: Source): void;
  /** Looks the words box up again (terms and choices); `fromUser` when the words were changed. */
  readWords(fromUser: boolean): unknown;
  /** The avatar the clip is made for, once loaded (its skeleton sets the IK); null without one. */
  avatar(): Promise<{ skeleton: NonNullable<SynthesisOptions['skeleton']> } | null>;
  /** The mouthing option for these signs, undefined when it is off. */
  mouthing(signs: readonly Sign[], roles: readonly ('letter' | undefined)[] | undefined): Promise<MouthingOptions | undefined>;
  /** Request `request` started reading the box. */
  reading(request: number): void;
  /** Shows what was read (signs, diagnostics); `current()` turns false once a newer request starts. */
  showReading(parsed: OpOutput<'parse'>, request: number, current: () => boolean): Promise<unknown>;
  /** Shows the new clip of these signs, made in `ms` milliseconds: its first frame drawn now, with
   * only what that frame needs. */
  showClip(clip: FbaClip, signs: readonly Sign[], ms: number, request: number): void;
  /** Resolves once the page has rendered its next frame: the clip just shown is on screen. */
  frameRendered(): Promise<unknown>;
  /** What the clip's first frame did not need (its curves, the timeline's marks), for the clip shown. */
  showClipDetails(clip: FbaClip, request: number): void;
  /** A sentence for the page's status line (reading) and the player's (animating). */
  status(text: string): void;
  playerStatus(text: string): void;
}

export interface Session {
  /** Where the signs come from now (the test hook reads it). */
  readonly source: Source;
  /** The signs of the last reading. */
  readonly signs: Sign[];
  /** The engine, started on first use (exports and the warm-up use it too). */
  engine(): Engine;
  /** The words box was typed in: looked up after a pause. */
  wordsTyped(): void;
  /** The notation box was typed in: read after a pause. */
  notationTyped(): void;
  /** A link (#text=… or #fsw=…) was followed on the page: taken up at once, pending typing dropped;
   * null (a hash that is neither) changes nothing. */
  followed(link: { source: Source; text: string } | null): void;
  /** A notation file was opened: read at once. */
  opened(text: string): void;
  /** The words were edited (kept as the source now), before they are looked up. */
  wordsEdited(): void;
  /** The word choices wrote this notation: read at once, with their glosses. */
  wrote(written: WrittenWords): void;
  /** Reads the notation box now (and synthesizes its signs). */
  read(): Promise<void>;
  /** Synthesizes the last signs again (the avatar or the mouthing changed). */
  resynthesize(): Promise<void>;
}

const errorText = (error: unknown) => (error instanceof Error ? error.message : String(error));

/** Example: clipStatus(2, { frameCount: 50, frameRate: 25, diagnostics: [] }, 80.4) → '2 signs, 2.0 s (synthesized in 80 ms).' */
export function clipStatus(signCount: number, clip: Pick<FbaClip, 'frameCount' | 'frameRate' | 'diagnostics'>, ms: number): string {
  if (signCount === 0) return 'Nothing to sign.';
  const cut = clip.diagnostics.find((d) => d.code === 'synth.too-long');
  const seconds = clip.frameCount / clip.frameRate;
  return `${signCount} sign${signCount === 1 ? '' : 's'}, ${seconds.toFixed(1)} s (synthesized in ${Math.round(ms)} ms).` + (cut ? ` Too long to sign at once: ${cut.message}.` : '');
}

/** `startEngine` makes the engine, told to call `onRestart` after its Worker was replaced. */
export function createSession(page: SessionPage, startEngine: (onRestart: (message: string) => void) => Engine, source: Source): Session {
  /** The newest request's number. */
  let request = 0;
  /** The newest request that reads the text, the one whose reading gave `signs`, and the request
   * whose clip is shown. */
  let reading = 0;
  let signsRead = 0;
  let shown = 0;
  let signs: Sign[] = [];
  let written = NOTHING_WRITTEN;
  let started: Engine | undefined;
  /** The text the Worker last died on. */
  let restartedOn: string | undefined;
  let wordsTimer: ReturnType<typeof setTimeout> | undefined;
  let notationTimer: ReturnType<typeof setTimeout> | undefined;

  const engine = () => (started ??= startEngine(restarted));
  const keepAs = (next: Source) => {
    source = next;
    page.keep(source);
  };

  function restarted(message: string) {
    if (restartedOn === page.notation.value) return page.status(`${message} It stopped again on this text, which is kept but not read again until it is edited.`);
    restartedOn = page.notation.value;
    page.status(`${message} Your text is kept and read again.`);
    void read();
  }

  /** A new text: read and synthesized in one Worker request (animateNotation; a second only to
   * mouth English glosses once their pronunciations are fetched), the clip shown first, then the
   * signs and diagnostics read. */
  async function read() {
    const text = page.notation.value;
    const mine = ++request;
    reading = mine;
    const current = () => mine === request;
    page.reading(mine);
    const avatar = await page.avatar();
    if (!current()) return;
    const from = performance.now();
    const words = writtenOptions(text, written);
    let answer: OpOutput<'animate'>;
    try {
      const glosses = writtenGlosses(text, written);
      answer = await animateNotation(engine(), { text, ...(glosses ? { glosses } : {}), options: { ...(avatar ? { skeleton: avatar.skeleton } : {}), ...words } }, (s, r) => page.mouthing(s, r), current);
    } catch (error) {
      // A restart says so itself (restarted) and reads again; any other failure is shown here.
      if (current() && !(error instanceof EngineRestarted)) page.status(`The text could not be read and animated: ${errorText(error)}. It is kept; edit it to try again.`);
      return;
    }
    if (!current()) return; // a newer edit has been read already
    signs = answer.signs;
    signsRead = mine;
    await show(answer.clip, performance.now() - from, mine);
    // The reading is this text's until another text is read (a resynthesis keeps the signs).
    const newestReading = () => mine === reading;
    if (newestReading()) await page.showReading(answer, mine, newestReading);
  }

  /** The clip of request `mine` on screen first, then its details once that frame is rendered
   * (unless another clip was shown meanwhile: its own details follow it). */
  async function show(clip: FbaClip, ms: number, mine: number) {
    shown = mine;
    page.showClip(clip, signs, ms, mine);
    await page.frameRendered();
    if (shown === mine) page.showClipDetails(clip, mine);
  }

  async function synthesize(mine: number) {
    const avatar = await page.avatar();
    if (mine !== request) return;
    const from = performance.now();
    const words = writtenOptions(page.notation.value, written);
    let clip: FbaClip;
    try {
      const mouthing = await page.mouthing(signs, words.roles);
      if (mine !== request) return;
      const options: SynthesisOptions = { ...(avatar ? { skeleton: avatar.skeleton } : {}), ...words, ...(mouthing ? { mouthing } : {}) };
      clip = await engine().run('synthesize', { signs, options });
    } catch (error) {
      if (mine === request && !(error instanceof EngineRestarted)) page.playerStatus(`The signs could not be animated: ${errorText(error)}.`);
      return;
    }
    if (mine !== request) return;
    await show(clip, performance.now() - from, mine);
  }

  return {
    get source() {
      return source;
    },
    get signs() {
      return signs;
    },
    engine,
    wordsTyped() {
      keepAs('words');
      clearTimeout(wordsTimer);
      wordsTimer = setTimeout(() => void page.readWords(true), WORDS_PAUSE_MS);
    },
    notationTyped() {
      keepAs('notation');
      clearTimeout(notationTimer);
      notationTimer = setTimeout(() => void read(), NOTATION_PAUSE_MS);
    },
    followed(link) {
      if (!link) return;
      source = link.source;
      if (link.source === 'words') page.words.value = link.text;
      else page.notation.value = link.text;
      clearTimeout(wordsTimer);
      clearTimeout(notationTimer);
      if (source === 'words') return void page.readWords(true);
      page.keep(source);
      void read();
    },
    opened(text) {
      page.notation.value = text;
      keepAs('notation');
      void read();
    },
    wordsEdited: () => keepAs('words'),
    wrote(next) {
      written = next;
      page.notation.value = next.text;
      keepAs('words');
      void read();
    },
    read,
    // While a text is still being read (or its reading failed), `signs` are an older text's: the
    // text is read again for the new avatar or mouthing instead of those signs resynthesized.
    resynthesize: () => (signsRead === reading ? synthesize(++request) : read()),
  };
}
