import { expect, test, type Page } from '@playwright/test';
import { warmUpApp, stubViteClient } from './warm-up.ts';

// Issue 13, as an order of events, never as wall time (the speed numbers are bench/site.ts's):
// the avatar is drawn before the page asks for what the first view does not need, and a change that
// is not typing (a link's #fsw=, the element's attribute) is taken up at once — with the page's clock
// paused, so no timer (no debounce) can be what lets it through — while typing still waits 150 ms.

const HELLO = 'M518x529S14c20481x471S27106503x489';
const TWO = 'M518x529S14c20481x471S27106503x489 M546x519S2ff00482x483S15a20500x462S26500524x448';
const THREE = `${TWO} M539x518S30007482x483S14c20516x468S20600491x471`;


test.use({ viewport: { width: 1280, height: 1000 } });

/** An init script: every request the page posts to the engine's Worker, by op, into window.__posted. */
function countWorkerRequests() {
  window.__posted = [];
  const post = Worker.prototype.postMessage as (this: Worker, message: unknown, ...rest: unknown[]) => void;
  Worker.prototype.postMessage = function (this: Worker, message: unknown, ...rest: unknown[]) {
    if (message && typeof (message as { op?: unknown }).op === 'string') window.__posted.push((message as { op: string }).op);
    return post.call(this, message, ...rest);
  } as typeof Worker.prototype.postMessage;
}
test.beforeAll(async ({ browser }) => warmUpApp(browser));

/** The page's requests and its first-draw mark, in page time (ms from navigation). */
const timeline = (page: Page) =>
  page.evaluate(() => ({
    drawn: performance.getEntriesByName('avatar-first-draw')[0]?.startTime ?? null,
    requests: (performance.getEntriesByType('resource') as PerformanceResourceTiming[]).map((r) => ({ path: new URL(r.name).pathname, start: r.startTime, by: r.initiatorType })),
  }));

test('the avatar is drawn first: its file is asked for with the page, fonts, dictionaries and curves only after the draw', async ({ page }) => {
  await stubViteClient(page);
  await page.goto('/#text=hello');
  // The words' clip needs the dictionary and the sign pictures the fonts: once it is there, all were asked for.
  await page.waitForFunction(() => document.body.dataset.clip !== undefined && document.querySelector('#signs li svg') !== null, null, { timeout: 30_000 });
  await expect.poll(() => page.evaluate(() => performance.getEntriesByType('resource').some((r) => /\/src\/app\/plots\.ts/.test(r.name))), { timeout: 10_000 }).toBe(true);
  const { drawn, requests } = await timeline(page);
  expect(drawn, 'performance.mark("avatar-first-draw")').not.toBeNull();
  const first = (pattern: RegExp, font = false) => requests.filter((r) => pattern.test(r.path) && (!font || r.by !== 'script')).sort((a, b) => a.start - b.start)[0];
  const later = {
    // The fonts themselves, not the development server's module of their URL (fonts.ts's `?url` import).
    fonts: /\.(ttf|woff2?)$/,
    'the dictionaries panel': /\/src\/app\/dictionaries\.ts$/,
    'the bundled dictionary': /\/src\/dictionary\/bundled\.ts$/,
    'the dictionary store': /\/src\/dictionary\/store\.ts$/,
    'the curves': /\/src\/app\/plots\.ts$/,
    'the service worker registration': /\/src\/app\/pwa\.ts$/,
  };
  for (const [what, pattern] of Object.entries(later)) {
    const request = first(pattern, what === 'fonts');
    expect(request, `${what} requested`).toBeDefined();
    expect(request!.start, `${what} asked for after the avatar was drawn`).toBeGreaterThan(drawn!);
  }
  // The preload serves the app's own fetch: one request for the avatar, made before three.js's stage
  // module was even asked for.
  const glb = requests.filter((r) => r.path === '/avatars/ada.glb');
  expect(glb, 'ada.glb fetched once (the preload was used)').toHaveLength(1);
  expect(glb[0]!.start).toBeLessThan(first(/\/src\/player\/stage\.ts$/)!.start);
  // The face morphs are a file of their own (public/avatars/ada.morphs.bin), fetched once, after the
  // draw: the glb the draw waits for holds no morph data (tests/unit/avatar/deferred-morphs.test.ts).
  const morphs = requests.filter((r) => r.path === '/avatars/ada.morphs.bin');
  expect(morphs, 'ada.morphs.bin fetched once').toHaveLength(1);
  expect(morphs[0]!.start, 'the face morphs asked for after the avatar was drawn').toBeGreaterThan(drawn!);
  await expect.poll(() => page.evaluate(() => document.body.dataset.avatarMorphs), { timeout: 10_000 }).toBe('ada');
  // The savers and exporters' page side is not loaded before one is asked for (the exporters
  // themselves are the Worker's: its module requests show in the page's timeline in development).
  expect(requests.filter((r) => r.path === '/src/app/export.ts')).toEqual([]);
});

test('a link’s #fsw= (location.hash set on the page) is signed at once in one Worker request, and the first frame drawn at once; typing waits for its 150 ms', async ({ page }) => {
  await stubViteClient(page);
  await page.addInitScript(countWorkerRequests);
  await page.clock.install();
  await page.goto(`/#fsw=${HELLO}`);
  await page.waitForFunction(() => document.body.dataset.clipDrawn !== undefined, null, { timeout: 30_000 });
  // From here no timer fires and no animation frame runs unless the test runs the clock.
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 5000);
  const state = () => page.evaluate(() => ({ reading: Number(document.body.dataset.reading), clip: Number(document.body.dataset.clip), drawn: Number(document.body.dataset.clipDrawn), frames: window.__app.state.frameCount }));
  const before = await state();
  const firstFrames = before.frames;

  // A link followed on the page: read, synthesized and its first frame drawn on the paused clock.
  await page.evaluate(() => window.__posted.splice(0));
  await page.evaluate((text) => (location.hash = `#fsw=${encodeURIComponent(text)}`), TWO);
  await expect.poll(() => state(), { timeout: 10_000 }).toMatchObject({ reading: before.reading + 1, clip: before.reading + 1, drawn: before.reading + 1 });
  expect(await page.evaluate(() => window.__posted.splice(0)), 'the Worker requests for the link').toEqual(['animate']);
  const two = await state();
  expect(two.frames).toBeGreaterThan(firstFrames);
  await expect(page.locator('#notation')).toHaveValue(TWO);

  // Typing the same kind of change: nothing is read before its debounce has run out on the clock.
  await page.locator('#notation').fill(THREE);
  await page.clock.runFor(149);
  expect((await state()).reading, 'not read 149 ms after the keystroke').toBe(two.reading);
  await page.clock.runFor(2);
  await expect.poll(() => state(), { timeout: 10_000 }).toMatchObject({ reading: two.reading + 1, clip: two.reading + 1, drawn: two.reading + 1 });
  expect((await state()).frames).toBeGreaterThan(two.frames);
});

/** An init script: in order, each first WebGL draw of a new clip (body[data-clip]) and each write of
 * what the first frame does not need — the sign list, the timeline's marks, the curves' picker,
 * legend and canvas, the diagnostics — into window.__order, with the clip shown then. */
function recordOrder() {
  window.__order = [];
  const log = (what: string) => window.__order.push({ what, clip: document.body.dataset.clip ?? '' });
  let drawnClip: string | undefined;
  for (const name of ['drawElements', 'drawArrays'] as const) {
    const draw = WebGL2RenderingContext.prototype[name] as (...a: unknown[]) => void;
    (WebGL2RenderingContext.prototype as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...a: unknown[]) {
      if (document.body.dataset.clip !== drawnClip) log('draw');
      drawnClip = document.body.dataset.clip;
      return draw.apply(this, a);
    };
  }
  const details = ['signs', 'timeline-marks', 'plot-params', 'plot-legend', 'diagnostics'];
  for (const method of ['replaceChildren', 'append'] as const) {
    const original = Element.prototype[method] as (...nodes: (Node | string)[]) => void;
    Element.prototype[method] = function (this: Element, ...nodes: (Node | string)[]) {
      if (details.includes(this.id)) log(this.id);
      return original.apply(this, nodes);
    };
  }
  const fillRect = CanvasRenderingContext2D.prototype.fillRect;
  CanvasRenderingContext2D.prototype.fillRect = function (this: CanvasRenderingContext2D, ...a: Parameters<typeof fillRect>) {
    if (this.canvas.id === 'plot') log('plot');
    return fillRect.apply(this, a);
  };
}

test('a new clip’s first frame is drawn before its pictures, marks and curves are rebuilt; they follow once that frame is rendered, and a stale answer is never shown', async ({ page }) => {
  await stubViteClient(page);
  await page.addInitScript(recordOrder);
  await page.addInitScript(countWorkerRequests);
  await page.clock.install();
  await page.goto(`/#fsw=${HELLO}`);
  await page.waitForFunction(() => document.body.dataset.parsed !== undefined && document.body.dataset.parsed === document.body.dataset.clipDrawn && document.querySelectorAll('#signs li svg').length === 1, null, { timeout: 30_000 });
  await expect.poll(() => page.locator('#plot-legend li').count(), { timeout: 10_000 }).toBeGreaterThan(0);
  // From here no animation frame runs unless the test runs the clock: the page renders no frame.
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 5000);
  const marks = () => page.evaluate(() => ({ ...document.body.dataset }));
  const before = await marks();
  const legend = await page.locator('#plot-legend').innerText();
  const page1 = await page.evaluate(() => ({ valuetext: document.getElementById('timeline')!.getAttribute('aria-valuetext') }));
  await page.evaluate(() => window.__order.splice(0));

  await page.evaluate((text) => (location.hash = `#fsw=${encodeURIComponent(text)}`), THREE);
  const next = String(Number(before.reading) + 1);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ clip: next, clipDrawn: next });
  // Drawn, and nothing else of the new clip yet: the list, the marks and the curves are the old ones.
  expect(await page.evaluate(() => window.__order.splice(0))).toEqual([{ what: 'draw', clip: next }]);
  await expect(page.locator('#signs li')).toHaveCount(1);
  await expect(page.locator('#timeline-marks .mark')).toHaveCount(1);
  expect(await page.locator('#plot-legend').innerText()).toBe(legend);
  expect((await marks()).parsed).toBe(before.parsed);
  // What the first frame needs is there: the timeline's range, its spoken value, the play button.
  const frameCount = await page.evaluate(() => window.__app.state.frameCount);
  await expect(page.locator('#timeline')).toHaveAttribute('max', String(frameCount - 1));
  expect(await page.locator('#timeline').getAttribute('aria-valuetext')).not.toBe(page1.valuetext);
  await expect(page.locator('#play')).toHaveText('Pause');

  // One frame rendered: then the rest, all of it.
  await page.clock.runFor(20);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ parsed: next });
  await expect(page.locator('#signs li svg')).toHaveCount(3);
  await expect(page.locator('#timeline-marks .mark')).toHaveCount(3);
  await expect(page.locator('#status')).toHaveText('3 signs read');
  const after = await page.evaluate(() => window.__order.splice(0));
  expect(new Set(after.map((o) => o.what))).toEqual(new Set(['timeline-marks', 'plot-params', 'plot-legend', 'plot', 'signs', 'diagnostics']));
  expect(after.every((o) => o.clip === next)).toBe(true);

  // Two links followed at once (two hashchange tasks in a row): the first one's answer comes after
  // the second was asked for and is dropped — never drawn, nor its list, marks or curves — the
  // second is shown whole.
  await page.evaluate(() => window.__posted.splice(0));
  await page.evaluate(([a, b]) => {
    location.hash = `#fsw=${encodeURIComponent(a)}`;
    location.hash = `#fsw=${encodeURIComponent(b)}`;
  }, [TWO, HELLO] as const);
  const last = String(Number(next) + 2);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ reading: last, clipDrawn: last });
  await page.clock.runFor(20);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ parsed: last });
  expect(await page.evaluate(() => window.__posted.splice(0))).toEqual(['animate', 'animate']);
  const stale = await page.evaluate(() => window.__order.splice(0));
  expect(stale.filter((o) => o.what === 'draw')).toEqual([{ what: 'draw', clip: last }]);
  expect(stale.every((o) => o.clip === last)).toBe(true);
  await expect(page.locator('#signs li svg')).toHaveCount(1);
  await expect(page.locator('#timeline-marks .mark')).toHaveCount(1);
});

test('a page that renders no frame (hidden, throttled) still gets the new clip’s list, marks and status 250 ms after its first frame is drawn', async ({ page }) => {
  await stubViteClient(page);
  await page.clock.install();
  await page.goto(`/#fsw=${HELLO}`);
  await page.waitForFunction(() => document.body.dataset.parsed !== undefined && document.body.dataset.parsed === document.body.dataset.clipDrawn, null, { timeout: 30_000 });
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 5000);
  // From here the page asks for animation frames in vain; the one already asked for runs now.
  await page.evaluate(() => (window.requestAnimationFrame = () => 0));
  await page.clock.runFor(20);
  const marks = () => page.evaluate(() => ({ ...document.body.dataset }));
  const before = await marks();
  await page.evaluate((text) => (location.hash = `#fsw=${encodeURIComponent(text)}`), THREE);
  const next = String(Number(before.reading) + 1);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ clip: next, clipDrawn: next });
  await page.clock.runFor(240);
  expect((await marks()).parsed).toBe(before.parsed);
  await expect(page.locator('#signs li')).toHaveCount(1);
  await page.clock.runFor(20);
  await expect.poll(() => marks(), { timeout: 10_000 }).toMatchObject({ parsed: next });
  await expect(page.locator('#signs li svg')).toHaveCount(3);
  await expect(page.locator('#timeline-marks .mark')).toHaveCount(3);
  await expect(page.locator('#status')).toHaveText('3 signs read');
});

test('<signing-avatar>: a changed fsw attribute, or the fsw property, makes the new clip in one Worker request and draws it with no timer or animation frame run', async ({ page }) => {
  await stubViteClient(page);
  // The element from its source, on a page of the dev server.
  await page.route('**/speed-element.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: `<!doctype html><meta charset="utf-8"><script type="module" src="/src/element/signing-avatar.ts"></script><signing-avatar id="a" fsw="${HELLO}" style="display:block;width:480px;height:360px"></signing-avatar>` }),
  );
  await page.addInitScript(() => {
    window.__ready = [];
    document.addEventListener('ready', (e) => window.__ready.push((e as CustomEvent<{ signs: number; duration: number }>).detail), true);
  });
  await page.addInitScript(countWorkerRequests);
  await page.clock.install();
  await page.goto('/speed-element.html');
  await expect.poll(() => page.evaluate(() => window.__ready.length), { timeout: 30_000 }).toBe(1);
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
  // From here no animation frame runs: a draw can only be the one made as the clip arrives.
  const drawn = () => page.evaluate(() => (customElements.get('signing-avatar') as unknown as { stats(): { drawn: number } }).stats().drawn);
  const posted = () => page.evaluate(() => window.__posted.splice(0));
  await drawn();
  await posted();

  await page.evaluate((text) => document.querySelector('signing-avatar')!.setAttribute('fsw', text), TWO);
  await expect.poll(() => page.evaluate(() => window.__ready.map((r) => r.signs)), { timeout: 10_000 }).toEqual([1, 2]);
  expect(await posted(), 'the Worker requests for the new attribute').toEqual(['animate']);
  expect(await drawn(), 'the new clip drawn, with no animation frame run').toBe(1);
  await page.evaluate((text) => (document.querySelector('signing-avatar')!.fsw = text), THREE);
  await expect.poll(() => page.evaluate(() => window.__ready.map((r) => r.signs)), { timeout: 10_000 }).toEqual([1, 2, 3]);
  expect(await posted(), 'the Worker requests for the new property').toEqual(['animate']);
  expect(await drawn(), 'the new clip drawn, with no animation frame run').toBe(1);
  // The clip the element holds is the new one, though the clock never ran.
  const durations = await page.evaluate(() => [window.__ready.map((r) => r.duration), document.querySelector('signing-avatar')!.duration] as const);
  expect(durations[1]).toBe(durations[0][2]);
  expect(durations[0][2]!).toBeGreaterThan(durations[0][1]!);
});

declare global {
  interface Window {
    __ready: { signs: number; duration: number }[];
    __posted: string[];
    __order: { what: string; clip: string }[];
  }
}
