// The page's text → animate (read and synthesize in one request) without the page: a fake engine that answers when the
// test says, fake timers for the typing pauses. Stale results are dropped, typing waits for a pause
// and a link does not, the words' glosses and letter holds reach only their own text, and a Worker
// that died reads the text again once.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { EngineRestarted, type Engine } from '../../../src/engine/client.ts';
import type { Sign } from '../../../src/notation/types.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import { clipStatus, createSession, NOTATION_PAUSE_MS, WORDS_PAUSE_MS, type SessionPage } from '../../../src/app/session.ts';
import { writtenWords } from '../../../src/app/written-words.ts';

interface Call {
  op: string;
  input: any;
  answer(value: unknown): void;
  fail(error: Error): void;
}

/** An engine whose every request waits until the test answers it. */
function fakeEngine() {
  const calls: Call[] = [];
  let onRestart: (message: string) => void = () => undefined;
  let starts = 0;
  const engine = {
    run: (op: string, input: unknown) =>
      new Promise((resolve, reject) => calls.push({ op, input, answer: resolve, fail: reject })),
  } as unknown as Engine;
  const start = (restart: (message: string) => void) => {
    starts++;
    onRestart = restart;
    return engine;
  };
  return { calls, start, restart: (m: string) => onRestart(m), starts: () => starts, of: (op: string) => calls.filter((c) => c.op === op) };
}

/** One sign for each space-separated word of the text, as the parse op gives. */
const parsed = (text: string) => ({ signs: text.split(' ').filter(Boolean).map((): Sign => ({ lane: 'M', max: [500, 500], symbols: [] })), diagnostics: [] });
const clip = (frameCount: number) => ({ frameCount, frameRate: 25, diagnostics: [] }) as unknown as FbaClip;
/** What the animate op gives: the reading and its clip. */
const animated = (text: string, frameCount: number) => ({ ...parsed(text), clip: clip(frameCount) });

/** The page's frames: frameRendered() waits until the test renders one (rendered()), unless `at
 * once`; each wait and each frame is logged. */
function fakeFrames(log: string[], atOnce = true) {
  let waiting: (() => void)[] = [];
  return {
    frameRendered: () =>
      new Promise<void>((resolve) => {
        log.push('waits for the frame');
        if (atOnce) resolve();
        else waiting.push(resolve);
      }),
    rendered() {
      log.push('frame rendered');
      const now = waiting;
      waiting = [];
      for (const resolve of now) resolve();
    },
  };
}

function fakePage(log: string[], frames = fakeFrames(log)): SessionPage {
  return {
    words: { value: '' },
    notation: { value: '' },
    keep: (source) => log.push(`keep ${source}`),
    readWords: (fromUser) => log.push(`words ${fromUser}`),
    avatar: async () => null,
    mouthing: async () => undefined,
    reading: (request) => log.push(`reading ${request}`),
    showReading: async (p, request) => log.push(`shown ${request}: ${p.signs.map((s) => s.gloss ?? '-').join(' ')}`),
    showClip: (c, signs, _ms, request) => log.push(`clip ${request}: ${c.frameCount} frames, ${signs.length} signs`),
    frameRendered: frames.frameRendered,
    showClipDetails: (c, request) => log.push(`details ${request}: ${c.frameCount} frames`),
    status: (text) => log.push(`status ${text}`),
    playerStatus: (text) => log.push(`player ${text}`),
  };
}

/** Lets the promises waiting on answers run. */
const settle = async () => {
  for (let i = 0; i < 20; i++) await Promise.resolve();
};

/** The notation box holds `text` and the session reads it; its request is made. */
const readText = async (session: ReturnType<typeof createSession>, text: string) => {
  page.notation.value = text;
  void session.read();
  await settle();
};

let log: string[];
let engine: ReturnType<typeof fakeEngine>;
let page: SessionPage;
beforeEach(() => {
  vi.useFakeTimers();
  log = [];
  engine = fakeEngine();
  page = fakePage(log);
});
afterEach(() => vi.useRealTimers());

describe('typing waits for a pause; a link does not', () => {
  it('reads the notation once, NOTATION_PAUSE_MS after the last key, with the last text', async () => {
    const session = createSession(page, engine.start, 'words');
    for (const text of ['M5', 'M51', 'M518']) {
      page.notation.value = text;
      session.notationTyped();
      vi.advanceTimersByTime(NOTATION_PAUSE_MS - 1);
    }
    await settle();
    expect(engine.calls).toHaveLength(0);
    expect(session.source).toBe('notation');
    vi.advanceTimersByTime(1);
    await settle();
    expect(engine.calls.map((c) => [c.op, c.input.text])).toEqual([['animate', 'M518']]);
    expect(log.filter((l) => l.startsWith('keep'))).toEqual(['keep notation', 'keep notation', 'keep notation']);
  });

  it('looks the words up once, WORDS_PAUSE_MS after the last key', () => {
    const session = createSession(page, engine.start, 'notation');
    session.wordsTyped();
    vi.advanceTimersByTime(WORDS_PAUSE_MS - 10);
    session.wordsTyped();
    vi.advanceTimersByTime(WORDS_PAUSE_MS - 1);
    expect(log).not.toContain('words true');
    vi.advanceTimersByTime(1);
    expect(log.filter((l) => l.startsWith('words'))).toEqual(['words true']);
    expect(session.source).toBe('words');
  });

  it('a #fsw= link is read at once, in one request, and the typing still pending is dropped', async () => {
    const session = createSession(page, engine.start, 'words');
    page.notation.value = 'M1';
    session.notationTyped();
    session.wordsTyped();
    session.followed({ source: 'notation', text: 'M518x529' });
    expect(page.notation.value).toBe('M518x529');
    await settle(); // no timer runs: only the avatar's promise is awaited
    expect(engine.calls.map((c) => [c.op, c.input.text])).toEqual([['animate', 'M518x529']]);
    engine.calls[0]!.answer(animated('M518x529', 20));
    await settle();
    expect(log.filter((l) => l.startsWith('clip') || l.startsWith('shown'))).toEqual(['clip 1: 20 frames, 1 signs', 'shown 1: -']);
    vi.advanceTimersByTime(1000);
    await settle();
    expect(engine.calls).toHaveLength(1);
    expect(log).not.toContain('words true');
  });

  it('a hash that is no link changes nothing, pending typing included', async () => {
    const session = createSession(page, engine.start, 'words');
    page.notation.value = 'M1';
    session.notationTyped();
    session.followed(null);
    expect(session.source).toBe('notation');
    vi.advanceTimersByTime(NOTATION_PAUSE_MS);
    await settle();
    expect(engine.calls.map((c) => c.input.text ?? c.input)).toEqual(['M1']);
  });

  it('a #text= link looks its words up at once, once', () => {
    const session = createSession(page, engine.start, 'notation');
    session.wordsTyped();
    session.followed({ source: 'words', text: 'hello' });
    expect(page.words.value).toBe('hello');
    expect(session.source).toBe('words');
    expect(log.filter((l) => l.startsWith('words'))).toEqual(['words true']);
    vi.advanceTimersByTime(1000);
    expect(log.filter((l) => l.startsWith('words'))).toEqual(['words true']);
  });

  it('an opened file is read at once as notation', async () => {
    const session = createSession(page, engine.start, 'words');
    session.opened('M518x529 M500x500');
    expect(session.source).toBe('notation');
    await settle();
    expect(engine.of('animate').map((c) => c.input.text)).toEqual(['M518x529 M500x500']);
  });
});

describe('stale results are dropped', () => {
  it('an older text that answers last shows nothing', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    await readText(session, 'B C');
    const [older, newer] = engine.of('animate');
    newer!.answer(animated('B C', 40));
    await settle();
    older!.answer(animated('A', 99));
    await settle();
    expect(log.filter((l) => l.startsWith('shown'))).toEqual(['shown 2: - -']);
    expect(log.filter((l) => l.startsWith('clip'))).toEqual(['clip 2: 40 frames, 2 signs']);
    expect(engine.of('synthesize')).toEqual([]);
    expect(session.signs).toHaveLength(2);
  });

  it('a text replaced before its request was sent (the avatar still loading) makes none', async () => {
    const session = createSession(page, engine.start, 'notation');
    page.notation.value = 'A';
    void session.read();
    await readText(session, 'B C');
    expect(engine.calls.map((c) => [c.op, c.input.text])).toEqual([['animate', 'B C']]);
  });

  it('a clip that answers after a newer request started is not shown', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    engine.of('animate')[0]!.answer(animated('A', 10));
    await settle();
    void session.resynthesize(); // the avatar changed: a newer request
    await settle();
    void session.resynthesize(); // and changed again
    await settle();
    const [first, second] = engine.of('synthesize');
    second!.answer(clip(30));
    await settle();
    first!.answer(clip(99));
    await settle();
    expect(log.filter((l) => l.startsWith('clip'))).toEqual(['clip 1: 10 frames, 1 signs', 'clip 3: 30 frames, 1 signs']);
  });

  it('the avatar changed while a text is read: that text is read again, not the older signs resynthesized', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    engine.of('animate')[0]!.answer(animated('A', 10));
    await settle();
    await readText(session, 'B C');
    void session.resynthesize(); // the avatar changed before B C's answer came
    await settle();
    expect(engine.calls.map((c) => [c.op, c.input.text])).toEqual([['animate', 'A'], ['animate', 'B C'], ['animate', 'B C']]);
    engine.of('animate')[1]!.answer(animated('B C', 99)); // for the avatar before: dropped
    engine.of('animate')[2]!.answer(animated('B C', 40));
    await settle();
    expect(log.filter((l) => l.startsWith('clip'))).toEqual(['clip 1: 10 frames, 1 signs', 'clip 3: 40 frames, 2 signs']);
    expect(session.signs).toHaveLength(2);
    void session.resynthesize(); // once read, a change of avatar resynthesizes the signs read
    await settle();
    expect(engine.of('synthesize').map((c) => c.input.signs.length)).toEqual([2]);
  });

  it('a failed reading is said, unless a newer one started or the Worker restarted', async () => {
    const session = createSession(page, engine.start, 'notation');
    void session.read();
    await settle();
    engine.of('animate')[0]!.fail(new Error('boom'));
    await settle();
    expect(log).toContain('status The text could not be read and animated: boom. It is kept; edit it to try again.');
    log.length = 0;
    void session.read();
    await settle();
    void session.read();
    await settle();
    engine.of('animate')[1]!.fail(new Error('old'));
    engine.of('animate')[2]!.fail(new EngineRestarted('lost'));
    await settle();
    expect(log.filter((l) => l.startsWith('status'))).toEqual([]);
  });
});

describe('the first frame first, then the rest', () => {
  let frames: ReturnType<typeof fakeFrames>;
  beforeEach(() => {
    frames = fakeFrames(log, false);
    page = fakePage(log, frames);
  });
  const shown = () => log.filter((l) => /^(clip|waits|frame|details|shown)/.test(l));

  it('a new clip is shown at once; its details and the reading only after the page rendered that frame', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A B');
    engine.of('animate')[0]!.answer(animated('A B', 40));
    await settle();
    expect(shown()).toEqual(['clip 1: 40 frames, 2 signs', 'waits for the frame']);
    frames.rendered();
    await settle();
    expect(shown()).toEqual(['clip 1: 40 frames, 2 signs', 'waits for the frame', 'frame rendered', 'details 1: 40 frames', 'shown 1: - -']);
  });

  it('a clip replaced before its frame was rendered gets no details, the newer one gets its own; a stale reading is not shown', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    await readText(session, 'B C');
    const [older, newer] = engine.of('animate');
    older!.answer(animated('A', 10)); // answered first, but a newer text is being read: dropped
    await settle();
    expect(shown()).toEqual([]);
    newer!.answer(animated('B C', 40));
    await settle();
    frames.rendered();
    await settle();
    expect(shown()).toEqual(['clip 2: 40 frames, 2 signs', 'waits for the frame', 'frame rendered', 'details 2: 40 frames', 'shown 2: - -']);
  });

  it('a newer clip shown while the older waits for its frame: the older gets no details, each clip only its own', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    engine.of('animate')[0]!.answer(animated('A', 10));
    await settle();
    void session.resynthesize(); // the avatar changed before the frame was rendered
    await settle();
    engine.of('synthesize')[0]!.answer(clip(30));
    await settle();
    frames.rendered();
    await settle();
    // The reading of the text is still shown: the resynthesis read no other text.
    expect(shown()).toEqual(['clip 1: 10 frames, 1 signs', 'waits for the frame', 'clip 2: 30 frames, 1 signs', 'waits for the frame', 'frame rendered', 'details 2: 30 frames', 'shown 1: -']);
  });

  it('a reading replaced by a newer text while its frame renders is not shown', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'A');
    engine.of('animate')[0]!.answer(animated('A', 10));
    await settle();
    await readText(session, 'B C');
    frames.rendered();
    await settle();
    // The clip shown is still A's: its details follow it; A's reading is not shown, B C's will be.
    expect(shown()).toEqual(['clip 1: 10 frames, 1 signs', 'waits for the frame', 'frame rendered', 'details 1: 10 frames']);
    engine.of('animate')[1]!.answer(animated('B C', 40));
    await settle();
    frames.rendered();
    await settle();
    expect(shown().slice(4)).toEqual(['clip 2: 40 frames, 2 signs', 'waits for the frame', 'frame rendered', 'details 2: 40 frames', 'shown 2: - -']);
  });
});

describe('the words the choices wrote', () => {
  const written = writtenWords([
    { fsw: 'M1', gloss: 'hello' },
    { fsw: 'M2', gloss: 'A', holdFrames: 10, role: 'letter' },
  ]);

  it('are read at once with their glosses, and synthesized with their holds and roles', async () => {
    const session = createSession(page, engine.start, 'notation');
    session.wrote(written);
    expect(session.source).toBe('words');
    expect(page.notation.value).toBe('M1 M2');
    await settle();
    expect(engine.calls.map((c) => [c.op, c.input])).toEqual([['animate', { text: 'M1 M2', glosses: ['hello', 'A'], options: { holds: [undefined, 10], roles: [undefined, 'letter'] } }]]);
  });

  it('no longer reach the notation once it was edited', async () => {
    const session = createSession(page, engine.start, 'words');
    session.wrote(written);
    await settle();
    page.notation.value = 'M1 M3';
    session.notationTyped();
    vi.advanceTimersByTime(NOTATION_PAUSE_MS);
    await settle();
    expect(engine.of('animate')[1]!.input).toEqual({ text: 'M1 M3', options: {} });
  });
});

describe('the engine', () => {
  it('starts on the first request, once', () => {
    const session = createSession(page, engine.start, 'notation');
    expect(engine.starts()).toBe(0);
    void session.read();
    void session.read();
    session.engine();
    expect(engine.starts()).toBe(1);
  });

  it('after a restart reads the text again, but not a second time on the same text', async () => {
    const session = createSession(page, engine.start, 'notation');
    await readText(session, 'M1');
    engine.restart('The engine stopped and was started again.');
    expect(log).toContain('status The engine stopped and was started again. Your text is kept and read again.');
    await settle();
    expect(engine.of('animate')).toHaveLength(2);
    engine.restart('The engine stopped and was started again.');
    expect(log).toContain('status The engine stopped and was started again. It stopped again on this text, which is kept but not read again until it is edited.');
    await settle();
    expect(engine.of('animate')).toHaveLength(2);
    page.notation.value = 'M2';
    engine.restart('Again.');
    await settle();
    expect(engine.of('animate')).toHaveLength(3);
  });
});

describe('clipStatus', () => {
  it('counts the signs and the seconds, and says when the clip was cut', () => {
    expect(clipStatus(2, clip(50), 80.4)).toBe('2 signs, 2.0 s (synthesized in 80 ms).');
    expect(clipStatus(1, clip(25), 12)).toBe('1 sign, 1.0 s (synthesized in 12 ms).');
    expect(clipStatus(0, clip(1), 3)).toBe('Nothing to sign.');
    const cut = { frameCount: 25, frameRate: 25, diagnostics: [{ severity: 'warning', code: 'synth.too-long', message: 'kept 600 of 700 signs' }] } as unknown as FbaClip;
    expect(clipStatus(600, cut, 5)).toBe('600 signs, 1.0 s (synthesized in 5 ms). Too long to sign at once: kept 600 of 700 signs.');
  });
});
