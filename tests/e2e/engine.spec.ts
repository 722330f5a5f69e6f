import { expect, test } from '@playwright/test';
import { SENTENCE } from '../fixtures/sentence.ts';


test.beforeEach(async ({ page }) => {
  await page.goto('/tests/e2e/harness/engine.html');
  await expect(page.getByRole('status')).toHaveText('ready');
});

test('synthesis runs in a module Web Worker and the clip arrives as typed arrays', async ({ page }) => {
  const r = await page.evaluate((text) => (window as any).engineHarness.animate(text), SENTENCE);
  expect(r.mode).toBe('worker');
  expect(r.signs).toBe(10);
  expect(r.spans).toBe(10);
  expect(r.isInt32).toBe(true);
  expect(r.bapLength).toBe(r.frames * 186);
  expect(r.errors).toBe(0);
});

test('without a Worker the same synthesis runs in-thread', async ({ page }) => {
  const r = await page.evaluate((text) => (window as any).engineHarness.animate(text, false), SENTENCE);
  expect(r.mode).toBe('in-thread');
  expect(r.signs).toBe(10);
});

test('a worker that cannot load falls back in-thread and answers the request in flight', async ({ page }) => {
  const r = await page.evaluate((text) => (window as any).engineHarness.brokenWorker(text), 'M520x540S15a00490x480S22a00500x520');
  expect(r.mode).toBe('in-thread');
  expect(r.frames).toBeGreaterThan(20);
});

test('after its first clip the Worker fits hand shapes in its idle time, and answers a request that comes meanwhile before the warm-up ends', async ({ page }) => {
  // HELLO, then — as soon as HELLO is answered, the warm-up just begun (~150 slices of 3 ms) — a text
  // with shapes HELLO does not use (S187, thumb on the little finger).
  const second = await page.evaluate(async () => {
    const client = '/src/engine/client.ts'; // served by the test server
    const { createEngine } = (await import(/* @vite-ignore */ client)) as typeof import('../../src/engine/client.ts');
    const engine = createEngine();
    await engine.run('animate', { text: 'M518x529S14c20481x471S27106503x489' });
    const answer = await engine.run('animate', { text: 'M520x540S15a00490x480S22a00500x520 M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468' });
    return { signs: answer.signs.length, at: performance.timeOrigin + performance.now() };
  });
  expect(second.signs).toBe(2);
  const worker = page.workers().at(-1)!;
  const warmUp = () => worker.evaluate(() => performance.getEntriesByName('engine warm-up').map((m) => ({ end: performance.timeOrigin + m.startTime + m.duration, slices: (m as PerformanceMeasure).detail.slices as number })));
  await expect.poll(async () => (await warmUp()).length, { timeout: 30_000 }).toBe(1);
  const [measure] = await warmUp();
  expect(measure!.slices).toBeGreaterThan(20);
  // Events in order (one clock, epoch ms): the second answer arrived before the warm-up ended.
  expect(second.at).toBeLessThan(measure!.end);
});
