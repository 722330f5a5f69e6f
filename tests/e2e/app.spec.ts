import { expect, test, type Page } from '@playwright/test';
import { warmUpApp, stubViteClient } from './warm-up.ts';

// The app end to end. Time is Playwright's fake clock: playback advances from performance.now()
// in requestAnimationFrame, so runFor() plays the clip as fast as SwiftShader can draw it, and
// durations are measured in the page's own (fake) milliseconds — events, not sleeps.

interface Logged {
  type: string;
  t: number;
  frame?: number;
  sign?: number;
}
declare global {
  interface Window {
    __events: Logged[];
    __cspViolations: string[];
  }
}

test.use({ viewport: { width: 1280, height: 1000 } });

// Vite's client is stubbed out (stubViteClient): the pages here load no module that needs it (CSS
// comes from a <link>).

async function open(page: Page, path = '/', { clock = true } = {}) {
  await stubViteClient(page);
  await page.addInitScript(() => {
    // Every app test also checks the page's Content-Security-Policy: any violation fails it (afterEach).
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
    window.__events = [];
    for (const type of ['clipready', 'play', 'pause', 'ended', 'avatarclick'])
      document.addEventListener(type, (e) => window.__events.push({ type, t: performance.now(), ...((e as CustomEvent).detail ?? {}) }));
    // 'frame' comes every frame: only the changes of sign are kept, as 'sign'.
    let last = -2;
    document.addEventListener('frame', (e) => {
      const { sign, frame } = (e as CustomEvent<{ sign: number; frame: number }>).detail;
      if (sign !== last) window.__events.push({ type: 'sign', t: performance.now(), sign, frame });
      last = sign;
    });
  });
  if (clock) await page.clock.install();
  await page.goto(path);
  await clipReady(page);
}

/** Waits (real time: the worker answers) for a clip synthesized after the given count of clips. */
async function clipReady(page: Page, after = 0) {
  await expect.poll(() => page.evaluate(() => window.__events.filter((e) => e.type === 'clipready').length), { timeout: 30_000 }).toBeGreaterThan(after);
  await page.waitForFunction(() => document.body.dataset.webgl === 'off' || window.__app.jointPosition('r_wrist') !== null);
}

const clips = (page: Page) => page.evaluate(() => window.__events.filter((e) => e.type === 'clipready').length);

/** Replays the clip from the start on a paused clock and runs the clock until 'ended'; returns
 * the page-clock milliseconds from 'play' to 'ended'. */
const paused = new WeakSet<Page>();
async function pause(page: Page) {
  if (paused.has(page)) return;
  paused.add(page);
  // The page's (fake) now, not the test's: the two drift apart.
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 2000);
}

async function playToEnd(page: Page): Promise<number> {
  await pause(page);
  await page.evaluate(() => (window.__events = []));
  await page.getByRole('button', { name: 'Replay' }).click();
  for (let i = 0; i < 400; i++) {
    await page.clock.runFor(100);
    if (await page.evaluate(() => window.__events.some((e) => e.type === 'ended'))) break;
  }
  const events = await page.evaluate(() => window.__events);
  const play = events.find((e) => e.type === 'play');
  const ended = events.find((e) => e.type === 'ended');
  expect(play, 'play event').toBeTruthy();
  expect(ended, 'ended event').toBeTruthy();
  return ended!.t - play!.t;
}

async function typeWords(page: Page, words: string) {
  const before = await clips(page);
  await page.getByLabel('Words to sign').fill(words);
  await page.clock.runFor(300); // the input is read 200 ms after the last keystroke
  await clipReady(page, before);
}

// The first page load lets Vite optimize dependencies (it reloads the page once if it finds new ones).
test.afterEach(async ({ page }) => {
  if (!page.isClosed()) expect(await page.evaluate(() => window.__cspViolations ?? [])).toEqual([]);
});

test.beforeAll(({ browser }) => warmUpApp(browser));

test('"hello my name": entries are chosen, the clip plays to its end with each sign highlighted', async ({ page }) => {
  await open(page, '/#text=hi');
  await typeWords(page, 'hello my name');
  const terms = page.locator('#terms .term');
  await expect(terms).toHaveCount(3);
  await expect(terms.locator('legend')).toHaveText(['hello', 'my', 'name']);
  // Each word has a dictionary entry; the first is chosen and shown as SignWriting + gloss.
  for (const [i, gloss] of ['hello', 'my', 'name'].entries()) {
    const chosen = terms.nth(i).locator('.candidate.checked');
    await expect(chosen.locator('.gloss')).toHaveText(gloss);
    await expect(chosen.locator('svg')).toBeVisible();
  }
  await expect(page.locator('#signs li')).toHaveCount(3);
  await expect(page.locator('#signs .gloss')).toHaveText(['hello', 'my', 'name']);
  const frameCount = await page.evaluate(() => window.__app.state.frameCount);
  expect(frameCount).toBeGreaterThan(20);

  const ms = await playToEnd(page);
  expect(ms).toBeGreaterThan(((frameCount - 1) / 25) * 1000 * 0.9);
  expect(await page.evaluate(() => window.__app.state)).toMatchObject({ frame: frameCount - 1, playing: false });
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
  // While it played, the signs were performed in order (the highlight follows the 'frame' events).
  const performed = await page.evaluate(() => window.__events.filter((e) => e.type === 'sign').map((e) => e.sign));
  expect(performed.filter((s) => s !== -1)).toEqual([0, 1, 2]);
  // In the middle of the first sign, its SignWriting is highlighted.
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
  await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(Math.floor((span.start + span.end) / 2)));
  await expect(page.locator('#signs li.current .gloss')).toHaveText('hello');
  await page.clock.runFor(100);
  await page.screenshot({ path: 'test-results/screens/app-hello-playing.png' });
});

test('a word can be fingerspelled or left out, and the choice survives a reload', async ({ page }) => {
  await open(page, '/#text=hello%20Zoe');
  const zoe = page.locator('#terms .term').nth(1);
  await expect(zoe.locator('.candidate.checked .gloss')).toHaveText('no entry: fingerspelled');
  await expect(page.locator('#signs .gloss')).toHaveText(['hello', 'Z', 'O', 'E']);
  const before = await clips(page);
  await page.locator('#terms .term').nth(0).getByLabel('include').uncheck();
  await clipReady(page, before);
  await expect(page.locator('#signs .gloss')).toHaveText(['Z', 'O', 'E']);
  await page.reload();
  await clipReady(page);
  await expect(page.getByLabel('Words to sign')).toHaveValue('hello Zoe');
  await expect(page.locator('#terms .term').nth(0).getByLabel('include')).not.toBeChecked();
  await expect(page.locator('#signs .gloss')).toHaveText(['Z', 'O', 'E']);
});

test('the viewer sets how long each fingerspelled letter is held', async ({ page }) => {
  await open(page, '/#text=Zoe');
  const spans = () => page.evaluate(() => window.__app.playback.clip!.spans.map((s) => s.end - s.start));
  const gaps = () => page.evaluate(() => { const s = window.__app.playback.clip!.spans; return s.slice(1).map((x, i) => x.start - s[i]!.end); });
  const before = await gaps();
  const count = await clips(page);
  await page.getByLabel('Hold each spelled letter (s)').fill('1.2');
  await page.getByLabel('Hold each spelled letter (s)').press('Enter');
  await page.getByLabel('Hold each spelled letter (s)').blur();
  await clipReady(page, count);
  const after = await gaps();
  expect(await spans()).toHaveLength(3);
  // 0.4 s → 1.2 s at 25 frames per second: 20 frames more between letters.
  after.forEach((g, i) => expect(g - before[i]!).toBe(20));
  await page.reload();
  await clipReady(page);
  await expect(page.getByLabel('Hold each spelled letter (s)')).toHaveValue('1.2');
});

test('the timeline scrubs: frame, sign and the avatar pose follow', async ({ page }) => {
  await open(page, '/#text=hello%20my%20name');
  await pause(page);
  const timeline = page.getByRole('slider', { name: 'Timeline (frame)' });
  await timeline.fill('0');
  const rest = await page.evaluate(() => window.__app.jointPosition('r_wrist'));
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
  const middle = Math.floor((span.start + span.end) / 2);
  await timeline.fill(String(middle));
  expect(await page.evaluate(() => window.__app.state)).toMatchObject({ frame: middle, sign: 0, playing: false });
  const posed = await page.evaluate(() => window.__app.jointPosition('r_wrist'));
  const moved = Math.hypot(...posed!.map((v, i) => v - rest![i]!));
  expect(moved).toBeGreaterThan(0.1); // metres: the hand is up at the head for 'hello'
  await expect(page.locator('#signs li.current .gloss')).toHaveText('hello');
  // Keyboard: the slider and the step buttons move one frame.
  await timeline.press('ArrowRight');
  expect(await page.evaluate(() => window.__app.state.frame)).toBe(middle + 1);
  await page.getByRole('button', { name: 'Previous frame' }).click();
  await page.getByRole('button', { name: 'Previous frame' }).click();
  expect(await page.evaluate(() => window.__app.state.frame)).toBe(middle - 1);
  await page.clock.runFor(100);
  await page.screenshot({ path: 'test-results/screens/app-scrubbed.png' });
});

test('speed changes playback time: 2× ends in about half the time of 1×', async ({ page }) => {
  await open(page, '/#text=hello%20my%20name');
  const normal = await playToEnd(page);
  await page.getByLabel('Speed').selectOption('2');
  const fast = await playToEnd(page);
  console.log(`1×: ${normal.toFixed(0)} ms, 2×: ${fast.toFixed(0)} ms`);
  expect(fast / normal).toBeGreaterThan(0.42);
  expect(fast / normal).toBeLessThan(0.58);
});

test('clicking the avatar replays; clicking beside it does not', async ({ page }) => {
  await open(page, '/#text=hello');
  await playToEnd(page);
  const canvas = page.locator('#view');
  const box = (await canvas.boundingBox())!;
  await page.evaluate(() => (window.__events = []));
  await page.mouse.click(box.x + box.width * 0.05, box.y + box.height * 0.1);
  await page.clock.runFor(100);
  expect(await page.evaluate(() => window.__events.map((e) => e.type))).toEqual([]);
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.45); // the chest
  await page.clock.runFor(100);
  const types = await page.evaluate(() => window.__events.map((e) => e.type));
  expect(types).toContain('avatarclick');
  expect(types).toContain('play');
  expect(await page.evaluate(() => window.__app.state.playing)).toBe(true);
  expect(await page.evaluate(() => window.__app.state.frame)).toBeLessThan(10);
  // The keyboard way: Enter on the focused view replays too.
  await playToEnd(page);
  await page.evaluate(() => (window.__events = []));
  await canvas.focus();
  await page.keyboard.press('Enter');
  expect(await page.evaluate(() => window.__events.map((e) => e.type))).toContain('play');
});

test('camera presets and the other avatar frame the signer', async ({ page }) => {
  await open(page, '/#text=hello%20my%20name');
  await pause(page);
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[2]!);
  await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(Math.floor((span.start + span.end) / 2)));
  await page.getByRole('button', { name: 'Hands' }).click();
  await page.clock.runFor(100);
  await page.locator('.stage').screenshot({ path: 'test-results/screens/app-camera-hands.png' });
  await page.getByRole('button', { name: 'Side' }).click();
  await page.clock.runFor(100);
  await page.locator('.stage').screenshot({ path: 'test-results/screens/app-camera-side.png' });
  const before = await clips(page);
  await page.getByRole('combobox', { name: 'Avatar' }).selectOption('ben');
  await clipReady(page, before);
  await page.getByRole('button', { name: 'Front' }).click();
  await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(Math.floor((span.start + span.end) / 2)));
  await page.clock.runFor(100);
  await page.locator('.stage').screenshot({ path: 'test-results/screens/app-ben-front.png' });
});

test('an invalid FSW shows its diagnostic at its place; the valid rest is still signed', async ({ page }) => {
  await open(page);
  const before = await clips(page);
  await page.getByLabel('Notation').fill('M518x529S14c20481x471S20537503x489');
  await page.clock.runFor(300);
  await clipReady(page, before);
  await expect(page.locator('#signs li')).toHaveCount(1);
  const problem = page.locator('#diagnostics li.error').first();
  await expect(problem).toBeVisible();
  await problem.getByRole('button').click();
  const caret = await page.getByLabel('Notation').evaluate((el) => (el as HTMLTextAreaElement).selectionStart);
  expect(caret).toBeGreaterThan(15);
  expect(decodeURIComponent(new URL(page.url()).hash)).toContain('#fsw=M518x529S14c20481x471S20537503x489');
  await page.screenshot({ path: 'test-results/screens/app-invalid-fsw.png' });
});

test('what the user typed survives a reload, and a #fsw link restores and plays', async ({ page }) => {
  await open(page);
  await typeWords(page, 'thank you');
  await page.reload();
  await clipReady(page);
  await expect(page.getByLabel('Words to sign')).toHaveValue('thank you');
  expect(decodeURIComponent(new URL(page.url()).hash)).toBe('#text=thank you');
  const fsw = 'M518x529S14c20481x471S27106503x489';
  await page.goto(`/#fsw=${fsw}`);
  await page.reload();
  await clipReady(page);
  await expect(page.getByLabel('Notation')).toHaveValue(fsw);
  expect(await page.evaluate(() => window.__events.map((e) => e.type))).toContain('play');
});

test('without WebGL a clear message, and the SignWriting still shown', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (/webgl/i.test(type)) return null;
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await open(page, '/#text=hello%20my%20name');
  await expect(page.getByRole('alert')).toContainText('no WebGL');
  await expect(page.locator('#view')).toBeHidden();
  await expect(page.locator('#signs li svg')).toHaveCount(3);
  await page.screenshot({ path: 'test-results/screens/app-no-webgl.png' });
});

test('saving: FSW and SWML downloads hold the signs', async ({ page }) => {
  await open(page, '/#text=hello%20my');
  const [fswFile] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'FSW', exact: true }).click()]);
  const fswText = await (await fswFile.createReadStream()).toArray();
  expect(Buffer.concat(fswText).toString()).toMatch(/^M\d{3}x\d{3}S2ff00.* M\d{3}x\d{3}S15a00/);
  const [swmlFile] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'SWML' }).click()]);
  const swml = Buffer.concat(await (await swmlFile.createReadStream()).toArray()).toString();
  expect(swml).toContain('<swml dialect="S" version="1.1">');
  expect(swml).toContain('<gloss>hello</gloss>');
  expect(swml).toMatch(/<symbol x="\d+" y="\d+">\d{2}-\d{2}-\d{3}-\d{2}-\d{2}-\d{2}<\/symbol>/);
  const [png] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'PNG' }).click()]);
  expect(png.suggestedFilename()).toMatch(/\.png$/);
});

test('a 500-word text keeps the page responsive while it synthesizes (longest main-thread task)', async ({ page }) => {
  // Real time here: the point is how long real main-thread tasks take.
  await open(page, '/#text=hi', { clock: false });
  const words = ['hello', 'my', 'name', 'thank', 'you', 'help', 'Maria', 'good', 'morning', 'please'];
  const text = Array.from({ length: 500 }, (_, i) => words[i % words.length]).join(' ');
  await page.evaluate(() => {
    (window as unknown as { __longest: number }).__longest = 0;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) ((window as unknown as { __tasks: number[][] }).__tasks ??= []).push([Math.round(e.startTime), Math.round(e.duration)]), (window as unknown as { __longest: number }).__longest = Math.max((window as unknown as { __longest: number }).__longest, e.duration);
    }).observe({ type: 'longtask', buffered: false });
  });
  await page.evaluate(() => (window.__app.stats.longestDraw = 0));
  const before = await clips(page);
  const started = Date.now();
  await page.getByLabel('Words to sign').fill(text);
  await clipReady(page, before);
  await page.waitForTimeout(3000); // the start of playback and the last sign pictures
  const elapsed = Date.now() - started;
  const longest = await page.evaluate(() => (window as unknown as { __longest: number }).__longest);
  const frameCount = await page.evaluate(() => window.__app.state.frameCount);
  const draw = await page.evaluate(() => window.__app.stats.longestDraw);
  const tasks = await page.evaluate(() => (window as unknown as { __tasks: number[][] }).__tasks);
  console.log(`500 words: ${frameCount} frames ready in ${elapsed} ms; longest main-thread task ${longest.toFixed(0)} ms (longest avatar draw ${draw.toFixed(0)} ms); tasks ${JSON.stringify(tasks)}`);
  // Script work is cut into short slices; what remains is the browser's style/layout of hundreds
  // of sign pictures (software rendering here). A regression guard, not the goal:
  expect(longest).toBeLessThan(1000);
});

test('a dictionary file is imported in the language the user names, searched, and removed', async ({ page }) => {
  await open(page, '/#text=hi');
  const swml = '<swml dialect="S" version="1.1"><sign lane="M"><gloss>kalimera</gloss><symbol x="481" y="471">01-05-001-01-03-01</symbol><symbol x="503" y="489">02-05-001-01-01-01</symbol></sign></swml>';
  await page.getByLabel('Sign language of the file to import').selectOption('gss');
  await page.locator('#import-file').setInputFiles({ name: 'greek.swml', mimeType: 'application/xml', buffer: Buffer.from(swml) });
  await expect(page.locator('#import-status')).toContainText('Imported 1 entries from greek.swml (Greek Sign Language)');
  await expect(page.locator('#dictionary-list li')).toHaveCount(2);
  await page.getByLabel('Sign language', { exact: true }).selectOption('gss');
  await typeWords(page, 'kalimera');
  await expect(page.locator('#terms .candidate.checked .gloss')).toHaveText('kalimera');
  await page.getByRole('button', { name: 'Remove greek.swml' }).click();
  await expect(page.locator('#dictionary-list li')).toHaveCount(1);
});
