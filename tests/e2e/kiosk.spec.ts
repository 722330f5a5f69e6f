import { expect, test, type Page } from '@playwright/test';
import { clipShown, stubViteClient } from './warm-up.ts';

// Kiosk mode on a touch screen, portrait and landscape. Time is Playwright's clock: the idle timer
// (?idle=10 s here) and playback advance only by runFor.

declare global {
  interface Window {
    __csp: string[];
  }
}


async function open(page: Page) {
  await stubViteClient(page);
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
    localStorage.clear();
  });
  await page.clock.install();
  await page.goto('/?kiosk&idle=10');
  await expect(page.locator('html')).toHaveAttribute('data-kiosk', '');
  await expect(page.locator('body')).toHaveAttribute('data-webgl', 'on', { timeout: 30_000 });
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 3000);
}

/** Types into the words field (trusted key events, as a visitor's) and lets the app's 200 ms debounce pass. */
async function type(page: Page, text: string) {
  await page.locator('#words').tap();
  await page.keyboard.type(text);
  await page.clock.runFor(300);
}

for (const [width, height] of [
  [1080, 1920],
  [1920, 1080],
] as const) {
  test.describe(`${width}×${height} touch`, () => {
    test.use({ viewport: { width, height }, hasTouch: true });

    test('full-screen touch layout: large targets, a large avatar, nothing else', async ({ page }) => {
      await open(page);
      for (const hidden of ['header', '#notation', '#dictionary-list', '#plot', '[data-save="fsw"]', '#import-file']) await expect(page.locator(hidden).first()).toBeHidden();
      await type(page, 'tha');
      await expect(page.locator('#kiosk-suggestions .suggestion').first()).toBeVisible({ timeout: 10_000 });
      // Every visible button, select and the words field: at least 64 × 64 CSS px.
      const small = await page.$$eval('button, select, input', (els) =>
        els
          .filter((e) => (e as HTMLElement).offsetParent !== null && !(e instanceof HTMLInputElement && e.type === 'checkbox'))
          .map((e) => ({ id: e.id || e.textContent, r: e.getBoundingClientRect() }))
          .filter(({ r }) => r.width < 64 || r.height < 64)
          .map(({ id }) => id),
      );
      expect(small).toEqual([]);
      const view = await page.locator('#view').boundingBox();
      expect(view!.width * view!.height).toBeGreaterThan(0.25 * width * height); // the avatar is the screen
      expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(height); // no page scrolling
      await page.clock.runFor(600); // frames drawn into the resized view before the picture is taken
      await page.screenshot({ path: `test-results/kiosk-${width}x${height}.png` });
      expect(await page.evaluate(() => window.__csp)).toEqual([]);
    });

    test('suggestions while typing; a tap signs the suggested word', async ({ page }) => {
      await open(page);
      await type(page, 'tha');
      const suggestions = page.locator('#kiosk-suggestions .suggestion');
      await expect(suggestions.first()).toBeVisible({ timeout: 10_000 });
      await expect(suggestions).toContainText(['thanks', 'thank you']);
      await suggestions.filter({ hasText: 'thank you' }).tap();
      await expect(page.locator('#words')).toHaveValue('thank you ');
      await page.clock.runFor(300);
      await clipShown(page);
      await expect(page.locator('#signs li .gloss').first()).toHaveText('thank you', { timeout: 20_000 });
      await expect(suggestions).toHaveCount(0);
    });

    test('after the idle time the last visitor is cleared and the attract loop signs; a touch ends it', async ({ page }) => {
      test.setTimeout(120_000); // SwiftShader draws a 1 000 px avatar slowly while the clock runs
      await open(page);
      await type(page, 'my name');
      await page.locator('[data-camera="side"]').tap();
      await expect(page.locator('[data-camera="side"]')).toHaveAttribute('aria-pressed', 'true');
      await page.clock.runFor(9_000);
      await expect(page.locator('html')).not.toHaveAttribute('data-attract', ''); // not before the idle time
      await page.clock.runFor(1_500);
      await expect(page.locator('html')).toHaveAttribute('data-attract', '');
      await expect(page.locator('#kiosk-attract')).toBeVisible();
      await expect(page.locator('[data-camera="front"]')).toHaveAttribute('aria-pressed', 'true');
      await expect(page.locator('#words')).toHaveValue('hello');
      await page.clock.runFor(300);
      await clipShown(page);
      await expect(page.locator('#signs li .gloss').first()).toHaveText('hello', { timeout: 20_000 });
      // The greeting is signed, then the next one comes.
      await expect.poll(async () => {
        await page.clock.runFor(1000);
        return page.locator('#words').inputValue();
      }, { timeout: 80_000 }).toBe('welcome');
      await page.locator('#kiosk-attract').tap();
      await expect(page.locator('html')).not.toHaveAttribute('data-attract', '');
      await expect(page.locator('#words')).toHaveValue('');
      expect(await page.evaluate(() => localStorage.getItem('signwriting-avatar:words'))).toBe('');
    });

    test('no way to navigate out: no links away, no file dialogs, drops and back stay on the page', async ({ page }) => {
      await open(page);
      const away = await page.$$eval('a[href]', (links) => links.filter((a) => (a as HTMLElement).offsetParent !== null && !a.getAttribute('href')!.startsWith('#')).length);
      expect(away).toBe(0);
      expect(await page.$$eval('input[type="file"]', (inputs) => inputs.every((i) => (i as HTMLInputElement).disabled))).toBe(true);
      const prevented = await page.evaluate(() => {
        const drop = new DragEvent('drop', { bubbles: true, cancelable: true });
        document.body.dispatchEvent(drop);
        const a = document.createElement('a');
        a.href = 'https://example.org/';
        document.body.append(a);
        const click = new MouseEvent('click', { bubbles: true, cancelable: true });
        a.dispatchEvent(click);
        a.remove();
        return [drop.defaultPrevented, click.defaultPrevented];
      });
      expect(prevented).toEqual([true, true]);
      const url = page.url();
      await page.goBack().catch(() => undefined);
      await expect(page.locator('html')).toHaveAttribute('data-kiosk', '');
      expect(new URL(page.url()).search).toBe(new URL(url).search);
    });
  });
}
