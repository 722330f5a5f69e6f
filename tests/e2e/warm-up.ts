// Shared by the app's browser specs: the first page load lets Vite optimize dependencies (it may
// reload the page once when it finds new ones), so each spec loads the app once before its tests;
// and the few page helpers every spec needs.
import type { Browser, BrowserContext, Page } from '@playwright/test';

const VITE_CLIENT_STUB = `export const createHotContext = () => ({ accept() {}, dispose() {}, prune() {}, on() {}, off() {}, send() {}, invalidate() {}, data: {} });
export const updateStyle = () => {}; export const removeStyle = () => {}; export const injectQuery = (u) => u;`;

/** Other work may edit src/ while the specs run; Vite's client would then reload the page midway, so
 * the pages get a client that does nothing. */
export async function stubViteClient(target: Page | BrowserContext): Promise<void> {
  await target.route('**/@vite/client', (route) => route.fulfill({ contentType: 'text/javascript', body: VITE_CLIENT_STUB }));
}

/** Pauses the page's (fake) clock a little ahead of its now; on a busy machine that moment may pass
 * before the call arrives, so it is asked again from the new now. */
export async function pauseClockSoon(page: Page, aheadMs = 2000): Promise<void> {
  for (let tries = 0; ; tries++) {
    try {
      await page.clock.pauseAt((await page.evaluate(() => Date.now())) + aheadMs);
      return;
    } catch (error) {
      if (tries === 3) throw error;
    }
  }
}

/** Waits until the app's clip stays the same for 1.5 s of real time: a change of avatar may be
 * followed by another synthesis, whose new clip would show frame 0 (the rest pose) after a seek. */
export async function settled(page: Page): Promise<void> {
  let id = await page.evaluate(() => document.body.dataset.clip);
  for (let tries = 0; tries < 20; tries++) {
    await page.waitForTimeout(1500);
    const now = await page.evaluate(() => document.body.dataset.clip);
    if (now === id) return;
    id = now;
  }
}

export async function warmUpApp(browser: Browser): Promise<void> {
  const page = await browser.newPage();
  await page.goto('/');
  await page.waitForFunction(() => document.body.dataset.clip !== undefined, null, { timeout: 60_000 });
  await page.waitForTimeout(500);
  await page.close();
}

/** On a paused clock: waits until the newest reading's clip is drawn, then runs one frame of the
 * page's clock — what follows a clip's first frame (the sign list, the curves, the timeline's
 * marks) waits for the page to render that frame (src/app/player.ts frameRendered). */
export async function clipShown(page: Page): Promise<void> {
  await page.waitForFunction(() => Number(document.body.dataset.clipDrawn ?? 0) >= Number(document.body.dataset.reading ?? 1), null, { timeout: 30_000 });
  await page.clock.runFor(20);
}
