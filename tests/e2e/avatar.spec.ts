import { expect, test, type Page } from '@playwright/test';

// The avatars rendered by three.js in Chromium (WebGL through SwiftShader): neutral full body and
// close-ups of handshapes made by setting finger BAPs directly. Screenshots go to test-results/screens/.

async function open(page: Page, avatar: string): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`/tests/e2e/harness/avatar.html?avatar=${avatar}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1' || document.body.dataset.error !== undefined, null, { timeout: 45_000 });
  expect(await page.evaluate(() => document.body.dataset.error ?? null)).toBeNull();
  expect(errors).toEqual([]);
}

const canvas = (page: Page) => page.locator('#view');

for (const avatar of ['ada', 'ben']) {
  test(`${avatar}: WebGL renders the avatar in the neutral pose`, async ({ page }) => {
    await open(page, avatar);
    const covered = await page.evaluate(() => window.avatarHarness.coverage());
    expect(covered).toBeGreaterThan(0.05); // the body covers a good part of the frame
    expect(covered).toBeLessThan(0.9);
    await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-neutral.png` });
    await page.evaluate(() => window.avatarHarness.view('face', 720, 720));
    await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-face.png` });
    // the head from the side, three-quarters and behind: hairline, ears, neck, the hair behind the head
    for (const v of ['head-side', 'head-three', 'head-back'] as const) {
      await page.evaluate((view) => window.avatarHarness.view(view, 720, 720), v);
      await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-${v}.png` });
    }
  });

  test(`${avatar}: handshapes close up`, async ({ page }) => {
    await open(page, avatar);
    await page.evaluate(() => window.avatarHarness.view('hand-r', 720, 720));
    for (const shape of ['flat', 'fist', 'claw', 'index', 'circle', 'pronated', 'supinated']) {
      await page.evaluate((s) => window.avatarHarness.shape(s), shape);
      expect(await page.evaluate(() => window.avatarHarness.coverage())).toBeGreaterThan(0.05);
      await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-hand-${shape}.png` });
    }
    await page.evaluate(() => window.avatarHarness.view('hand-l', 720, 720));
    await page.evaluate(() => window.avatarHarness.shape('fist-l'));
    await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-hand-fist-left.png` });
    // The raised arm, full body, for context.
    await page.evaluate(() => window.avatarHarness.view('full', 720, 960));
    await page.evaluate(() => window.avatarHarness.shape('index'));
    await canvas(page).screenshot({ path: `test-results/screens/avatar-${avatar}-arm-raised.png` });
  });
}

// The stage (src/player/stage.ts fewerPrograms): meshes that differ only in having vertex colors or
// not share a shader program, so the first draw links one program per side (ada's and ben's hair and
// lashes are double-sided) and the face morphs add one per side more; each frame switches program
// as often. Without the sharing: 3 at the first draw, 6 with the morphs.
for (const avatar of ['ada', 'ben']) {
  test(`${avatar}: the app's stage links 2 programs for the first draw, 4 with the face morphs`, async ({ page }) => {
    await page.addInitScript((name) => {
      localStorage.setItem('signwriting-avatar:avatar', name);
      const seen = ((window as unknown as { __programs: { linked: number; atFirstDraw: number; used: number; renders: number } }).__programs = { linked: 0, atFirstDraw: -1, used: 0, renders: 0 });
      const gl = WebGL2RenderingContext.prototype;
      const link = gl.linkProgram;
      const use = gl.useProgram;
      const clear = gl.clear;
      gl.linkProgram = function (program) {
        seen.linked++;
        return link.call(this, program);
      };
      gl.useProgram = function (program) {
        seen.used++;
        return use.call(this, program);
      };
      // Each renderer.render clears the canvas first (three's autoClear): one clear, one drawn picture.
      gl.clear = function (mask) {
        seen.renders++;
        return clear.call(this, mask);
      };
      new PerformanceObserver((list) => {
        if (list.getEntries().some((e) => e.name === 'avatar-first-draw')) seen.atFirstDraw = seen.linked;
      }).observe({ entryTypes: ['mark'] });
    }, avatar);
    await page.goto('/');
    await page.waitForFunction(() => document.body.dataset.avatarMorphs !== undefined, null, { timeout: 60_000 });
    const programs = await page.evaluate(async () => {
      const seen = (window as unknown as { __programs: { linked: number; atFirstDraw: number; used: number; renders: number } }).__programs;
      const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      await frame();
      const before = { used: seen.used, renders: seen.renders };
      document.querySelector<HTMLButtonElement>('[data-camera="face"]')!.click(); // one more draw, the face morphs in
      await frame();
      // Per drawn picture: a clip arriving meanwhile may draw one more.
      const renders = seen.renders - before.renders;
      return { atFirstDraw: seen.atFirstDraw, linked: seen.linked, drew: renders > 0, perFrame: (seen.used - before.used) / renders };
    });
    expect(programs).toEqual({ atFirstDraw: 2, linked: 4, drew: true, perFrame: 4 });
  });
}

// The stage before the first avatar draw (src/player/stage.ts): the page's thread and Chromium's GPU
// process are busy making the context and linking the avatar's programs, and each picture the page
// shows meanwhile is one more frame to composite. The empty stage is not drawn (the canvas stays
// clear over the stage's background, the same colour), and the drawing buffer is sized once for the
// canvas's size (the ResizeObserver's first call, with the size just set, resets it no more).
interface StageSeen {
  clears: number;
  widths: number[];
  atFirstDraw: { clears: number; widths: number[] } | null;
}
test("the app's stage draws nothing before the avatar and sizes the canvas's drawing buffer once", async ({ page }) => {
  await page.addInitScript(() => {
    const seen: StageSeen = { clears: 0, widths: [], atFirstDraw: null };
    (window as unknown as { __stage: StageSeen }).__stage = seen;
    const clear = WebGL2RenderingContext.prototype.clear;
    WebGL2RenderingContext.prototype.clear = function (mask) {
      if ((this.canvas as HTMLCanvasElement).id === 'view') seen.clears++; // one per renderer.render (three's autoClear)
      return clear.call(this, mask);
    };
    const width = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, 'width')!;
    Object.defineProperty(HTMLCanvasElement.prototype, 'width', {
      ...width,
      set(this: HTMLCanvasElement, value: number) {
        if (this.id === 'view') seen.widths.push(value); // each set resets the drawing buffer
        width.set!.call(this, value);
      },
    });
    const mark = performance.mark.bind(performance);
    performance.mark = (name: string, options?: PerformanceMarkOptions) => {
      if (name === 'avatar-first-draw') seen.atFirstDraw ??= { clears: seen.clears, widths: [...seen.widths] };
      return mark(name, options);
    };
  });
  await page.goto('/');
  await page.waitForFunction(() => document.body.dataset.avatarDrawn !== undefined, null, { timeout: 60_000 });
  const { atFirstDraw, size } = await page.evaluate(() => ({ atFirstDraw: (window as unknown as { __stage: StageSeen }).__stage.atFirstDraw!, size: document.querySelector<HTMLCanvasElement>('#view')!.width }));
  expect(atFirstDraw.clears, 'pictures drawn up to the first avatar draw (its own included)').toBe(1);
  expect(atFirstDraw.widths.filter((w) => w === size), `the drawing buffer sized to ${size} px (sets: ${atFirstDraw.widths.join(', ')})`).toHaveLength(1);
});
