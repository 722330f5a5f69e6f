// The page's handle on the engine: requests go to a module Web Worker. A worker that cannot start
// (or fails before it ever answered) gives way to the same handlers in-thread, so the page keeps
// working, only less smoothly. A worker that dies later (crashed, killed, or silent past the
// deadline) is replaced by a new one; its requests in flight fail with an EngineRestarted error
// rather than staying pending forever, and onRestart tells the page.
// A request may report progress (exports) and be cancelled. Cancelling ends the Worker that runs it
// and starts a fresh one, re-sending the other requests in flight: the handlers are synchronous and
// stateless, so ending the Worker stops the work at once (even mid-loop) and loses nothing but the
// cancelled request; a cooperative exporter could only stop between batches, after a message it
// cannot read while it runs.
import type { Op, OpInput, OpOutput, ProgressMessage, Request, Response } from './handlers.ts';
import type { MouthingOptions } from '../interpret/mouthing.ts';
import type { Sign } from '../notation/types.ts';

/** The handlers in this thread, loaded only when no Worker serves: the page's first script carries
 * neither synthesis nor the exporters (they are in the Worker's). */
let local: Promise<typeof import('./handlers.ts')> | undefined;
const inThread = (request: Request, onProgress?: (fraction: number) => void) => (local ??= import('./handlers.ts')).then((m) => m.handle(request, onProgress));

export interface RunOptions {
  /** Told the fraction done, 0–1, as the worker reports it (exports report; other ops do not). */
  onProgress?: (fraction: number) => void;
  /** Aborting rejects the request with EngineCancelled and stops its work (see above). In-thread
   * (no Worker) a request runs to its end and its result is dropped. */
  signal?: AbortSignal;
}

export interface Engine {
  run<K extends Op>(op: K, input: OpInput<K>, options?: RunOptions): Promise<OpOutput<K>>;
  /** 'worker' while a Worker serves requests, 'in-thread' after a fallback. */
  readonly mode: 'worker' | 'in-thread';
  /** Workers started again after one died. */
  readonly restarts: number;
  /** Ends the Worker; requests still waiting, and any run() after, reject with EngineDisposed. */
  dispose(): void;
}

export interface EngineOptions {
  /** Milliseconds a worker may stay silent while requests wait before it is deemed dead. Every
   * request is bounded (symbols per sign, frames per clip): the longest take a few seconds. */
  deadlineMs?: number;
  /** Called with a sentence for the user after a dead worker was replaced. */
  onRestart?: (message: string) => void;
}

/** A request lost with a worker that died; the page may send it again. */
export class EngineRestarted extends Error {
  override name = 'EngineRestarted';
}

/** A request its caller cancelled (RunOptions.signal): not a failure to show. */
export class EngineCancelled extends Error {
  override name = 'EngineCancelled';
  constructor() {
    super('cancelled');
  }
}

/** A request the engine was disposed before answering (or sent after): nothing will answer it. */
export class EngineDisposed extends Error {
  override name = 'EngineDisposed';
  constructor() {
    super('The engine was disposed before it answered this request.');
  }
}

const DEFAULT_DEADLINE_MS = 60_000;

/** Example: `await createEngine().run('parse', 'M518x529S14c20481x471')` → { signs: [...], diagnostics: [] } */
export function createEngine(makeWorker: () => Worker = defaultWorker, options: EngineOptions = {}): Engine {
  const deadline = options.deadlineMs ?? DEFAULT_DEADLINE_MS;
  let worker: Worker | undefined;
  /** Whether the current worker has answered anything: a worker that fails before is not usable here. */
  let answered = false;
  let restarts = 0;
  let watchdog: ReturnType<typeof setTimeout> | undefined;
  let nextId = 1;
  let disposed = false;
  const pending = new Map<number, { resolve: (v: unknown) => void; reject: (e: Error) => void; op: Op; input: unknown; onProgress?: (fraction: number) => void; done: () => void; sent: number }>();

  const settle = (response: Response) => {
    const p = pending.get(response.id);
    if (!p) return;
    pending.delete(response.id);
    p.done();
    measure(p.op, p.sent, response.ms);
    if (response.ok) p.resolve(response.output);
    else p.reject(new Error(response.error));
  };

  /** (Re)arms the deadline while requests wait for the worker; disarms it when none do. */
  const arm = () => {
    clearTimeout(watchdog);
    watchdog = worker && pending.size > 0 ? setTimeout(() => died(`it did not answer for ${Math.round(deadline / 1000)} s`), deadline) : undefined;
  };

  const stop = () => {
    clearTimeout(watchdog);
    watchdog = undefined;
    if (worker) {
      worker.onmessage = null;
      worker.onerror = null;
      worker.terminate();
    }
    worker = undefined;
  };

  const start = () => {
    answered = false;
    try {
      const w = makeWorker();
      worker = w;
      w.onmessage = (event: MessageEvent<Response | ProgressMessage>) => {
        answered = true;
        const message = event.data;
        if ('progress' in message) pending.get(message.id)?.onProgress?.(message.progress);
        else settle(message);
        arm(); // a progress message shows the worker alive: the deadline counts from it
      };
      w.onerror = (event) => {
        event.preventDefault();
        if (answered) died(`it failed${event.message ? ` (${event.message})` : ''}`);
        else fallBack();
      };
    } catch {
      worker = undefined;
    }
  };

  /** The worker never worked: requests in flight are answered in-thread rather than lost. */
  const fallBack = () => {
    stop();
    for (const [id, p] of pending) void inThread({ id, op: p.op, input: p.input }, p.onProgress).then(settle);
  };

  /** A working worker died: its requests fail (running one in-thread could freeze the page the
   * same way), a new worker takes the later ones. */
  const died = (why: string) => {
    stop();
    const message = `The engine stopped because ${why}; it was started again.`;
    const lost = [...pending.values()];
    pending.clear();
    for (const p of lost) {
      p.done();
      p.reject(new EngineRestarted(message));
    }
    restarts++;
    start();
    options.onRestart?.(message);
  };

  /** Cancels one request; in a Worker, ends it and gives the others to a fresh one. */
  const cancel = (id: number) => {
    const p = pending.get(id);
    if (!p) return;
    pending.delete(id);
    p.done();
    p.reject(new EngineCancelled());
    if (!worker) return;
    stop();
    start();
    for (const [other, q] of pending) worker?.postMessage({ id: other, op: q.op, input: q.input });
    arm();
  };

  start();

  return {
    get mode() {
      return worker ? 'worker' : 'in-thread';
    },
    get restarts() {
      return restarts;
    },
    run<K extends Op>(op: K, input: OpInput<K>, runOptions: RunOptions = {}): Promise<OpOutput<K>> {
      const { signal, onProgress } = runOptions;
      const id = nextId++;
      return new Promise((resolve, reject) => {
        if (disposed) return reject(new EngineDisposed());
        if (signal?.aborted) return reject(new EngineCancelled());
        const onAbort = () => cancel(id);
        signal?.addEventListener('abort', onAbort, { once: true });
        const done = () => signal?.removeEventListener('abort', onAbort);
        pending.set(id, { resolve: resolve as (v: unknown) => void, reject, op, input, onProgress, done, sent: performance.now() });
        if (worker) {
          worker.postMessage({ id, op, input });
          if (pending.size === 1) arm();
        } else void inThread({ id, op, input }, onProgress).then((response) => pending.has(id) && settle(response));
      });
    },
    dispose() {
      disposed = true;
      stop();
      const unanswered = [...pending.values()];
      pending.clear();
      for (const p of unanswered) {
        p.done();
        p.reject(new EngineDisposed());
      }
    },
  };
}

/** The mouthing option for these signs (English pronunciations looked up for their glosses), or
 * undefined when mouthing is off. Asked with no signs it fetches nothing: {} when on. */
export type MouthingFor = (signs: readonly Sign[], roles: readonly ('letter' | undefined)[] | undefined) => Promise<MouthingOptions | undefined>;

/**
 * Notation text → its signs and clip in one Worker round trip ('animate'), for a new text. With
 * mouthing on, the first request mouths what needs no dictionary (Greek words, by rule); when the
 * glosses read have English words, their pronunciations are fetched and a second request
 * ('synthesize') mouths them — the one case of two round trips (mouthing turned on for English
 * glosses), skipped when `current()` turned false meanwhile.
 * Example: await animateNotation(engine, { text: 'M518x529S14c20481x471S27106503x489' }) → { signs: [1 sign], diagnostics: [], clip }
 */
export async function animateNotation(
  engine: Engine,
  request: { text: string; glosses?: readonly (string | undefined)[]; options?: Omit<NonNullable<OpInput<'animate'>['options']>, 'mouthing' | 'roles'> & { roles?: readonly ('letter' | undefined)[] } },
  mouthing?: MouthingFor,
  current: () => boolean = () => true,
): Promise<OpOutput<'animate'>> {
  const { text, glosses, options = {} } = request;
  const roles = options.roles;
  const byRule = await mouthing?.([], roles);
  const answer = await engine.run('animate', { text, ...(glosses ? { glosses } : {}), options: { ...options, ...(byRule ? { mouthing: byRule } : {}) } });
  if (!byRule || !mouthing || !current()) return answer;
  const full = await mouthing(answer.signs, roles);
  if (!full?.pronunciations || !current()) return answer;
  return { ...answer, clip: await engine.run('synthesize', { signs: answer.signs, options: { ...options, mouthing: full } }) };
}

/** Each answered request as a performance measure `engine <op>` in the caller's timeline, from the
 * request to its answer (ms), with `detail.worker` the ms its handler ran in the Worker (absent
 * in-thread): the rest is messaging, structured clone and the wait behind other requests.
 * bench/site.ts splits its latency rows by them. Only the latest per op is kept (a page that makes
 * thousands of requests keeps a few entries). */
function measure(op: Op, sent: number, workerMs: number | undefined): void {
  const name = `engine ${op}`;
  performance.clearMeasures(name);
  performance.measure(name, { start: sent, end: performance.now(), detail: { worker: workerMs } });
}

function defaultWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}
