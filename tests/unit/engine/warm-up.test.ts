// The Worker's idle time (src/engine/warm-up.ts, worker.ts): after a request it fits the
// dictionary's hand shapes on that request's skeleton in slices posted as background tasks, so a
// later sign finds its shapes fitted; a request that comes meanwhile is answered at once, before the
// next slice, with the clip a cold Worker would make. Order and events, not timings.
import { beforeAll, describe, expect, it, vi } from 'vitest';
import type { Response } from '../../../src/engine/handlers.ts';
import { HANDSHAPE_ORDER } from '../../../tables/handshape-order.ts';

/** Every fit begun from scratch (hand-closure's fitSteps called: a shape not fitted yet). */
const fits: string[] = [];
vi.mock('../../../src/keyframes/hand-closure.ts', async (original) => {
  const real = await original<typeof import('../../../src/keyframes/hand-closure.ts')>();
  return { ...real, fitSteps: (...a: Parameters<typeof real.fitSteps>) => (fits.push(`${a[1].toString(16)}${a[2]}`), real.fitSteps(...a)) };
});
const { idleFitting, SLICE_MS } = await import('../../../src/engine/warm-up.ts');
const { fitSteps, fittedHandshape } = await import('../../../src/keyframes/hand-closure.ts');
const { latestSkeleton } = await import('../../../src/engine/handlers.ts');
const { synthesize } = await import('../../../src/keyframes/synthesize.ts');
const { parseNotation } = await import('../../../src/notation/index.ts');
const { DEFAULT_SKELETON } = await import('../../../src/kinematics/default-skeleton.ts');

const ORDER = HANDSHAPE_ORDER.map(([base, side]) => `${base.toString(16)}${side}`);

describe('idle fitting', () => {
  it('fits the shapes of tables/handshape-order.ts in its order, in slices that end once the clock passes SLICE_MS', () => {
    const skeleton = structuredClone(DEFAULT_SKELETON);
    let clock = 0;
    const queue: (() => void)[] = [];
    const idle = idleFitting((slice) => queue.push(slice), () => clock++);
    fits.length = 0;
    idle.after(skeleton);
    idle.after(skeleton); // a second request before the slice: still one slice waiting
    expect(queue).toHaveLength(1);
    let slices = 0;
    while (queue.length) {
      const start = clock;
      queue.shift()!();
      // The clock is read at the start and after each step: SLICE_MS steps, then the next slice.
      expect(clock - start).toBeLessThanOrEqual(SLICE_MS + 1);
      expect(queue.length).toBeLessThanOrEqual(1);
      slices++;
    }
    expect(slices).toBeGreaterThan(100);
    expect(fits).toEqual(ORDER);
    const measure = performance.getEntriesByName('engine warm-up')[0] as PerformanceMeasure;
    expect(measure.detail).toEqual({ slices });
    // All fitted: asking again fits nothing, and a request after it schedules nothing.
    fits.length = 0;
    for (const [base, side] of HANDSHAPE_ORDER) fittedHandshape(skeleton, base, side);
    expect(fits).toEqual([]);
    idle.after(skeleton);
    expect(queue).toHaveLength(0);
  });
});

describe('worker', () => {
  /** The Worker's global scope, faked: what it posts, and the background tasks it leaves. */
  const events: string[] = [];
  const answers: Response[] = [];
  const tasks: { run: () => void; priority: string }[] = [];
  const scope = {
    onmessage: null as ((event: { data: unknown }) => void) | null,
    postMessage: (message: Response) => {
      answers.push(message);
      events.push(`answer ${message.id}`);
    },
    scheduler: { postTask: (run: () => void, options: { priority: string }) => (tasks.push({ run, priority: options.priority }), Promise.resolve()) },
  };
  const request = (id: number, text: string) => {
    events.push(`request ${id}`);
    scope.onmessage!({ data: { id, op: 'animate', input: { text, options: { skeleton: structuredClone(DEFAULT_SKELETON) } } } });
  };
  /** One background task, on a clock that moves 1 ms per reading: a slice takes SLICE_MS steps. */
  let clock = 0;
  const slice = () => {
    events.push('slice');
    const now = vi.spyOn(performance, 'now').mockImplementation(() => clock++);
    tasks.shift()!.run();
    now.mockRestore();
  };
  const HELLO = 'M518x529S14c20481x471S27106503x489';
  // S187 (thumb on the little finger) on both hands: 44th and 62nd in the order.
  const RINGS = 'M520x540S15a00490x480S22a00500x520 M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468';
  const bapOf = (r: Response | undefined) => (r?.ok ? (r.output as { clip: { bap: Int32Array } }).clip.bap : undefined);

  beforeAll(async () => {
    vi.stubGlobal('self', scope);
    await import('../../../src/engine/worker.ts');
  });

  it('after the first clip, fits shapes in background tasks; a request in the middle of a fit is answered before the next slice, with the clip a cold Worker makes', () => {
    fits.length = 0;
    request(1, HELLO);
    expect(events).toEqual(['request 1', 'answer 1']);
    expect(tasks.map((t) => t.priority)).toEqual(['background']);
    // Slices until the ring shape's fit has begun (a slice of 3 steps ends inside it).
    while (!fits.includes('187r')) slice();
    events.length = 0;
    request(2, RINGS);
    expect(events).toEqual(['request 2', 'answer 2']); // no slice ran before the answer
    expect(bapOf(answers.at(-1))).toEqual(synthesize(parseNotation(RINGS).signs, { skeleton: structuredClone(DEFAULT_SKELETON) }).bap);
    expect(tasks.map((t) => t.priority)).toEqual(['background']); // and one slice waiting, as before
  });

  it('the warm-up goes on after a request and fits every shape of the order once, on the skeleton requests use', () => {
    while (tasks.length) slice();
    expect(fits).toEqual(ORDER);
    const skeleton = latestSkeleton()!;
    expect(HANDSHAPE_ORDER.filter(([base, side]) => !fitSteps(skeleton, base, side).next().done)).toEqual([]);
    // Shapes neither earlier request used (S203 fist, S1f7, S185), answered from what is fitted.
    fits.length = 0;
    request(3, 'M520x540S20300490x480S1f700470x480 M520x540S18500490x480S22a00500x520');
    expect(answers.at(-1)).toMatchObject({ id: 3, ok: true });
    expect(tasks).toHaveLength(0); // nothing left to fit on this skeleton
  });
});
