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
  }
}
