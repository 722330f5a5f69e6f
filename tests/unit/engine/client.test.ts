import { afterEach, describe, expect, it, vi } from 'vitest';
import { animateNotation, createEngine, EngineCancelled, EngineDisposed, EngineRestarted, type MouthingFor } from '../../../src/engine/client.ts';
import { handle, handlers, type Request } from '../../../src/engine/handlers.ts';
import { mouthingFor } from '../../../src/app/mouthing.ts';
import { tinyAvatar, tinyClip } from '../export/tiny.ts';

/** A stand-in Worker: answers through the real handlers unless told to stay silent (a worker
 * killed from outside sends nothing, ever) or to fail. */
class FakeWorker {
  onmessage: ((e: MessageEvent) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  terminated = false;
  /** Ids of the requests posted to this worker, and their ops. */
  received: number[] = [];
  ops: string[] = [];
  constructor(public behaviour: 'answer' | 'silent') {}
  postMessage(request: Request) {
    this.received.push(request.id);
    this.ops.push(request.op);
    if (this.terminated || this.behaviour === 'silent') return;
    queueMicrotask(() => {
      // As worker.ts does: progress messages, then the answer.
      const response = handle(request, (progress) => this.onmessage?.({ data: { id: request.id, progress } } as MessageEvent));
      this.onmessage?.({ data: response } as MessageEvent);
    });
  }
  fail(message: string) {
    this.onerror?.({ message, preventDefault() {} } as ErrorEvent);
  }
  terminate() {
    this.terminated = true;
  }
}

function engineWith(behaviours: ('answer' | 'silent')[], deadlineMs = 1000) {
  const workers: FakeWorker[] = [];
  const restarts: string[] = [];
  const engine = createEngine(
    () => {
      const w = new FakeWorker(behaviours[workers.length] ?? 'answer');
      workers.push(w);
      return w as unknown as Worker;
    },
    { deadlineMs, onRestart: (m) => restarts.push(m) },
  );
  return { engine, workers, restarts };
}

afterEach(() => vi.useRealTimers());

describe('engine client: a dead worker is replaced, never left pending', () => {
  it('a worker killed from outside: requests fail at the deadline, a new worker answers the next', async () => {
    vi.useFakeTimers();
    const { engine, workers, restarts } = engineWith(['answer', 'silent']);
    expect((await engine.run('parse', 'M518x529S14c20481x471')).signs).toHaveLength(1);
    workers[0]!.behaviour = 'silent'; // terminated by the browser: no event, no answer
    const lost = engine.run('parse', 'M518x529S14c20481x471');
    const failed = expect(lost).rejects.toBeInstanceOf(EngineRestarted);
    await vi.advanceTimersByTimeAsync(999);
    expect(workers).toHaveLength(1);
    await vi.advanceTimersByTimeAsync(2);
    await failed;
    expect(workers[0]!.terminated).toBe(true);
    expect(restarts).toEqual(['The engine stopped because it did not answer for 1 s; it was started again.']);
    expect(engine.restarts).toBe(1);
    workers[1]!.behaviour = 'answer';
    expect((await engine.run('parse', 'M518x529S14c20481x471')).signs).toHaveLength(1);
    expect(engine.mode).toBe('worker');
  });

  it('a worker that crashes after answering: the request in flight fails with a message, the next is served', async () => {
    const { engine, workers, restarts } = engineWith(['answer']);
    await engine.run('parse', 'M518x529');
    workers[0]!.behaviour = 'silent';
    const lost = engine.run('parse', 'M518x529');
    workers[0]!.fail('out of memory');
    await expect(lost).rejects.toThrow('The engine stopped because it failed (out of memory); it was started again.');
    expect(restarts).toHaveLength(1);
    expect((await engine.run('parse', 'M518x529')).signs).toHaveLength(1);
    expect(workers).toHaveLength(2);
  });

  it('a worker that fails before it ever answered gives way to in-thread work for the request in flight', async () => {
    const { engine, workers, restarts } = engineWith(['silent']);
    const inFlight = engine.run('parse', 'M518x529');
    workers[0]!.fail('script failed to load');
    expect((await inFlight).signs).toHaveLength(1);
    expect(engine.mode).toBe('in-thread');
    expect(restarts).toEqual([]);
  });

  it('an error reply rejects that request only, with the handler message', async () => {
    const { engine } = engineWith(['answer']);
    await expect(engine.run('synthesize', null as never)).rejects.toThrow();
    expect((await engine.run('parse', 'M518x529')).signs).toHaveLength(1);
  });
});

describe('engine client: export progress and cancellation', () => {
  const exportInput = () => ({ format: 'bvh' as const, clip: tinyClip(), avatar: tinyAvatar(), name: 'x.bvh' });

  it('progress messages reach onProgress, growing to 1 before the answer', async () => {
    const { engine } = engineWith(['answer']);
    const seen: number[] = [];
    const bvh = await engine.run('export', exportInput(), { onProgress: (f) => seen.push(f) });
    expect(typeof bvh === 'string' && bvh.startsWith('HIERARCHY')).toBe(true);
    expect(seen.length).toBeGreaterThan(1);
    expect(seen.at(-1)).toBe(1);
    for (let i = 1; i < seen.length; i++) expect(seen[i]!).toBeGreaterThan(seen[i - 1]!);
  });

  it('cancelling rejects with EngineCancelled, ends the busy worker, and re-sends the other requests to a new one', async () => {
    const { engine, workers, restarts } = engineWith(['silent', 'answer']); // the first is busy with a long export
    const controller = new AbortController();
    const cancelled = engine.run('export', exportInput(), { signal: controller.signal });
    const waiting = engine.run('parse', 'M518x529S14c20481x471');
    controller.abort();
    await expect(cancelled).rejects.toBeInstanceOf(EngineCancelled);
    await expect(cancelled).rejects.toThrow('cancelled');
    expect(workers[0]!.terminated).toBe(true);
    expect((await waiting).signs).toHaveLength(1);
    expect(workers).toHaveLength(2);
    expect(workers[1]!.received).toHaveLength(1); // only the parse: the cancelled export is not re-sent
    expect(restarts).toEqual([]); // a cancel is not a crash: no message for the user
    expect(engine.restarts).toBe(0);
    expect(typeof (await engine.run('export', exportInput()))).toBe('string'); // the next export works
  });

  it('a signal already aborted rejects at once and posts nothing', async () => {
    const { engine, workers } = engineWith(['answer']);
    await expect(engine.run('parse', 'M518x529', { signal: AbortSignal.abort() })).rejects.toBeInstanceOf(EngineCancelled);
    expect(workers[0]!.received).toEqual([]);
  });
});

describe('engine client: dispose settles every request', () => {
  it('requests waiting on the worker reject with EngineDisposed; later runs reject too and post nothing', async () => {
    const { engine, workers, restarts } = engineWith(['silent']);
    const parse = engine.run('parse', 'M518x529S14c20481x471');
    const controller = new AbortController();
    const other = engine.run('parse', 'M518x529', { signal: controller.signal });
    engine.dispose();
    await expect(parse).rejects.toBeInstanceOf(EngineDisposed);
    await expect(other).rejects.toThrow('disposed');
    controller.abort(); // after dispose an abort finds nothing to cancel: the request stays disposed
    expect(workers[0]!.terminated).toBe(true);
    await expect(engine.run('parse', 'M518x529')).rejects.toBeInstanceOf(EngineDisposed);
    expect(workers).toHaveLength(1); // no worker started again, nothing sent
    expect(workers[0]!.received).toHaveLength(2);
    expect(restarts).toEqual([]);
  });

  it('in-thread (no Worker), a request queued before dispose rejects instead of answering', async () => {
    const engine = createEngine(() => {
      throw new Error('no Worker here');
    });
    expect(engine.mode).toBe('in-thread');
    const queued = engine.run('parse', 'M518x529S14c20481x471');
    engine.dispose();
    await expect(queued).rejects.toBeInstanceOf(EngineDisposed);
  });
});

describe('animateNotation: notation to signs and clip in one request', () => {
  const HELLO = 'M518x529S14c20481x471S27106503x489';
  const TWO = `${HELLO} M546x519S2ff00482x483S15a20500x462S26500524x448`;

  it('one animate request, answered with the signs, the reading diagnostics and the same clip as parse then synthesize', async () => {
    const { engine, workers } = engineWith(['answer']);
    const result = await animateNotation(engine, { text: TWO });
    expect(workers[0]!.ops).toEqual(['animate']);
    const parsed = handlers.parse(TWO);
    expect(result.signs).toEqual(parsed.signs);
    expect(result.diagnostics).toEqual(parsed.diagnostics);
    expect([...result.clip.bap]).toEqual([...handlers.synthesize({ signs: parsed.signs }).bap]);
    // The page's timeline gets the request as a measure; only the latest per op is kept.
    await animateNotation(engine, { text: HELLO });
    const measures = performance.getEntriesByName('engine animate', 'measure') as PerformanceMeasure[];
    expect(measures).toHaveLength(1);
    expect(measures[0]!.duration).toBeGreaterThanOrEqual(0);
  });

  /** The pages' mouthing: off, or on with an English dictionary of these words (fetched only when asked). */
  const mouthingWith = (on: boolean, english: Record<string, string>) => {
    const fetched: number[] = [];
    const asked: number[] = [];
    const mouthing: MouthingFor = async (signs, roles) => {
      asked.push(signs.length);
      return on ? mouthingFor(signs, roles, async () => (fetched.push(1), english)) : undefined;
    };
    return { mouthing, fetched, asked };
  };

  it('mouthing off: one request, no viseme track; Greek glosses mouthed by rule in the same one request', async () => {
    const off = engineWith(['answer']);
    const m = mouthingWith(false, {});
    const silent = await animateNotation(off.engine, { text: HELLO, glosses: ['ναι'] }, m.mouthing);
    expect(off.workers[0]!.ops).toEqual(['animate']);
    expect(silent.clip.visemes).toBeUndefined();
    expect(m.asked).toEqual([0]); // asked only whether it is on

    const greek = engineWith(['answer']);
    const g = mouthingWith(true, {});
    const spoken = await animateNotation(greek.engine, { text: HELLO, glosses: ['ναι'] }, g.mouthing);
    expect(greek.workers[0]!.ops).toEqual(['animate']);
    expect(spoken.signs[0]!.gloss).toBe('ναι');
    expect(spoken.clip.visemes).toBeDefined();
    expect(g.fetched).toEqual([]); // no dictionary for Greek
  });

  it('mouthing English glosses: their pronunciations are fetched after the reading and a second request mouths them (the one case of two)', async () => {
    const { engine, workers } = engineWith(['answer']);
    const m = mouthingWith(true, { hello: 'HH AH0 L OW1' });
    const result = await animateNotation(engine, { text: HELLO, glosses: ['hello'] }, m.mouthing);
    expect(workers[0]!.ops).toEqual(['animate', 'synthesize']);
    expect(m.fetched).toEqual([1]);
    expect(result.clip.visemes).toBeDefined();
    expect(result.clip.diagnostics.filter((d) => d.code === 'mouthing.unknown-word')).toEqual([]);
    // A request that went stale meanwhile makes no second one.
    const stale = engineWith(['answer']);
    let current = true;
    const lost = animateNotation(stale.engine, { text: HELLO, glosses: ['hello'] }, async (signs, roles) => {
      if (signs.length > 0) current = false; // a newer edit came while the words were looked up
      return m.mouthing(signs, roles);
    }, () => current);
    await lost;
    expect(stale.workers[0]!.ops).toEqual(['animate']);
  });

  it('dispose rejects a notation request in flight with EngineDisposed', async () => {
    const { engine } = engineWith(['silent']);
    const pending = animateNotation(engine, { text: HELLO });
    await Promise.resolve();
    engine.dispose();
    await expect(pending).rejects.toBeInstanceOf(EngineDisposed);
  });
});
