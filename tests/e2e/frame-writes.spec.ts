import { expect, test, type Page } from '@playwright/test';
import { pauseClockSoon, stubViteClient, warmUpApp } from './warm-up.ts';

// What the page writes per frame while a clip plays (issue 13: JS per frame). On Playwright's fake
// clock (the loop's position comes from performance.now(), so the count of frames is exact), every
// DOM change over 2 s of playing is recorded by a MutationObserver and every 2D canvas call is
// counted: the page writes only what a person sees or a screen reader is told changes — the time
// label to a tenth of a second, the timeline's spoken value and the sign highlight when the sign
// changes, the curves' playhead by a transform — and draws no curve again.

test.use({ viewport: { width: 1280, height: 1000 } });
test.beforeAll(({ browser }) => warmUpApp(browser));

interface Written {
  /** id of the element written (or of the text's parent element), else its tag and classes. */
  where: string;
  what: string;
}
declare global {
  interface Window {
    __writes: Written[];
    __canvasCalls: number;
    __shown: { frames: number; signs: number };
  }
}

async function open(page: Page) {
  await stubViteClient(page);
  await page.addInitScript(() => {
    window.__canvasCalls = 0;
    const proto = CanvasRenderingContext2D.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    for (const name of ['drawImage', 'fillRect', 'strokeRect', 'stroke', 'fill', 'fillText', 'clearRect']) {
      const original = proto[name]!;
      proto[name] = function (this: unknown, ...a: unknown[]) {
        window.__canvasCalls++;
        return original.apply(this, a);
      };
    }
    window.__shown = { frames: 0, signs: 0 };
    let sign = -2;
    document.addEventListener('frame', (e) => {
      const detail = (e as CustomEvent<{ sign: number }>).detail;
      window.__shown.frames++;
      if (detail.sign !== sign) window.__shown.signs++;
      sign = detail.sign;
    });
  });
  await page.clock.install();
  await page.goto('/#text=hello%20my%20name');
  await page.waitForFunction(() => window.__app?.state.frameCount > 0 && window.__app.jointPosition('r_wrist') !== null, null, { timeout: 30_000 });
  // The curves' code loads with the first clip: the playhead is there once it has.
  await expect(page.locator('#plot-playhead')).toBeAttached();
  await expect.poll(() => page.locator('#plot-params option').count()).toBeGreaterThan(0);
  await pauseClockSoon(page);
}

/** Plays from the start for `ms` of the page's clock; returns what was written meanwhile. */
async function playFor(page: Page, ms: number): Promise<{ writes: Written[]; canvasCalls: number; frames: number; signs: number }> {
  await page.getByRole('button', { name: 'Replay' }).click();
  await page.clock.runFor(20); // the first tick only starts the clock
  await page.evaluate(() => {
    window.__writes = [];
    window.__canvasCalls = 0;
    window.__shown = { frames: 0, signs: 0 };
    const name = (node: Node): string => {
      const el = node instanceof Element ? node : node.parentElement;
      if (!el) return node.nodeName;
      return el.id ? `#${el.id}` : `${el.tagName.toLowerCase()}${[...el.classList].map((c) => `.${c}`).join('')}${el.parentElement?.id ? ` in #${el.parentElement.id}` : ''}`;
    };
    new MutationObserver((records) => {
      for (const r of records) window.__writes.push({ where: name(r.target), what: r.type === 'attributes' ? `@${r.attributeName}` : r.type });
    }).observe(document.body, { subtree: true, attributes: true, childList: true, characterData: true });
  });
  await page.clock.runFor(ms);
  expect(await page.evaluate(() => window.__app.state.playing)).toBe(true);
  // The observer's records arrive as a microtask after each change: all are in by now.
  return page.evaluate(() => ({ writes: window.__writes, canvasCalls: window.__canvasCalls, ...window.__shown }));
}

const count = (writes: Written[], where: string, what: string) => writes.filter((w) => w.where === where && w.what === what).length;

test('while playing, the page is written only where what is seen or heard changes', async ({ page }) => {
  await open(page);
  await page.locator('#plot').scrollIntoViewIfNeeded(); // the playhead moves only on screen
  const { writes, canvasCalls, frames, signs } = await playFor(page, 2000);
  // 2 s at 25 frames/s: about 50 frames shown, and at least one change of sign.
  expect(frames).toBeGreaterThanOrEqual(45);
  expect(signs).toBeGreaterThanOrEqual(1);
  // The curves are not drawn again: the playhead is an element moved by a transform, once a frame.
  expect(canvasCalls).toBe(0);
  expect(count(writes, '#plot-playhead', '@style')).toBeGreaterThan(0);
  expect(count(writes, '#plot-playhead', '@style')).toBeLessThanOrEqual(frames);
  // The time label shows tenths of a second while playing: at most 10 writes a second (+1).
  const time = count(writes, '#time', 'characterData');
  console.log(`${frames} frames, ${signs} sign changes: ${writes.length} DOM writes (time label ${time}, playhead ${count(writes, '#plot-playhead', '@style')}, spoken value ${count(writes, '#timeline', '@aria-valuetext')}, highlight ${writes.filter((w) => /^li/.test(w.where)).length}), ${canvasCalls} canvas calls`);
  expect(time).toBeGreaterThanOrEqual(15);
  expect(time).toBeLessThanOrEqual(21);
  // The timeline's spoken value and the sign list change with the sign, not with the frame.
  expect(count(writes, '#timeline', '@aria-valuetext')).toBeLessThanOrEqual(signs);
  const highlight = writes.filter((w) => w.where === 'li in #signs' || w.where === 'li.current in #signs');
  expect(highlight.length).toBeLessThanOrEqual(4 * signs); // class and aria-current, off the old, on the new
  // Nothing else is written while playing.
  const expected = new Set(['#plot-playhead @style', '#time characterData', '#timeline @aria-valuetext']);
  const others = writes.filter((w) => !expected.has(`${w.where} ${w.what}`) && !highlight.includes(w));
  expect(others).toEqual([]);
});

test('the timeline, the time label and the playhead give the exact frame when paused, the sign while playing', async ({ page }) => {
  await open(page);
  await playFor(page, 1000);
  const timeline = page.getByRole('slider', { name: 'Timeline (frame)' });
  const playing = await page.evaluate(() => window.__app.state);
  await expect(timeline).toHaveAttribute('aria-valuetext', playing.sign >= 0 ? `playing, sign ${playing.sign + 1}: ${['hello', 'my', 'name'][playing.sign]}` : 'playing');
  await expect(page.locator('#time')).toHaveText(/^\d+\.\d s$/);
  // The shorter label while playing moves nothing: the timeline stays where it is when paused.
  const playingAt = (await timeline.boundingBox())!;
  // Sought while playing: it pauses there (the pause's own words must not put the old frame back).
  const sought = playing.frame + 5;
  await timeline.fill(String(sought));
  expect(await page.evaluate(() => window.__app.state)).toMatchObject({ frame: sought, playing: false });
  await page.getByRole('button', { name: 'Replay' }).click();
  await page.clock.runFor(500);
  await page.getByRole('button', { name: 'Pause' }).click();
  const { frame, frameCount, sign } = await page.evaluate(() => window.__app.state);
  expect(await timeline.boundingBox()).toEqual(playingAt);
  await expect(timeline).toHaveValue(String(frame));
  await expect(timeline).toHaveAttribute('aria-valuetext', `frame ${frame + 1} of ${frameCount}${sign >= 0 ? `, sign ${sign + 1}: ${['hello', 'my', 'name'][sign]}` : ''}`);
  await expect(page.locator('#time')).toHaveText(`${(frame / 25).toFixed(2)} s · frame ${frame + 1}/${frameCount}`);
  // A seek while paused: the exact frame at once.
  await timeline.fill('3');
  await expect(timeline).toHaveAttribute('aria-valuetext', 'frame 4 of ' + frameCount);
  await expect(page.locator('#time')).toHaveText(`0.12 s · frame 4/${frameCount}`);
  // The playhead stands where the canvas's curves put that frame: 48 px from the canvas's left of
  // 720, across its 664 px of curves (plots.ts), in the canvas's displayed width.
  await page.locator('#plot').scrollIntoViewIfNeeded();
  for (const at of [3, Math.floor(frameCount / 2), frameCount - 1]) {
    await timeline.fill(String(at));
    await expectPlayheadAt(page, at, frameCount);
  }
});

/** Waits for the playhead to stand at `frame`. Scrolled into view, it moves when the page's
 * IntersectionObserver reports (at a rendering step: seconds late on a loaded machine, hence the
 * long wait — no speed is asserted). */
async function expectPlayheadAt(page: Page, frame: number, frameCount: number) {
  await expect
    .poll(async () => {
      const [canvas, head] = await Promise.all([page.locator('#plot').boundingBox(), page.locator('#plot-playhead').boundingBox()]);
      expect(head!.width).toBeCloseTo((canvas!.width * 664) / 720, 0);
      return head!.x - (canvas!.x + (canvas!.width * (48 + (664 * frame) / (frameCount - 1))) / 720); // its left edge, moved
    }, { timeout: 30_000 })
    .toBeCloseTo(0, 0);
}

test('off screen the playhead is not moved; scrolled to, it stands at the frame shown', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.scrollTo(0, 0)); // the curves' panel is below the player here
  const { writes, frames } = await playFor(page, 1000);
  expect(frames).toBeGreaterThanOrEqual(20);
  expect(count(writes, '#plot-playhead', '@style')).toBe(0);
  await page.getByRole('button', { name: 'Pause' }).click();
  const { frame, frameCount } = await page.evaluate(() => window.__app.state);
  await page.locator('#plot').scrollIntoViewIfNeeded();
  await expectPlayheadAt(page, frame, frameCount);
});
