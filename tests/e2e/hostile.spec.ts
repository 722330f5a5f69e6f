import { expect, test, type Page } from '@playwright/test';
import { stubViteClient } from './warm-up.ts';

// Issue 16: a hostile dictionary must not run script — not when its gloss is typed, not after a
// reload, not in a fresh tab opening #text=<gloss> — and the page's Content-Security-Policy is
// never violated (a blocked inline handler would be a violation: markup reached the page).

declare global {
  interface Window {
    __xss?: number;
    __csp: string[];
  }
}

const HOSTILE_SPML = `<?xml version="1.0" encoding="UTF-8"?>
<spml root="http://example.org" type="sgn" puddle="66">
  <term><![CDATA[Hostile <img src=x onerror="window.__xss=1"> puddle]]></term>
  <entry id="1"><term><![CDATA[M518x529S14c20481x471S27106503x489<img src=x onerror="window.__xss=2">]]></term><term>evil</term></entry>
  <entry id="2"><term>M518x529S14c20481x471&lt;svg onload="window.__xss=3"&gt;</term><term>evil</term></entry>
  <entry id="3"><term><![CDATA[M518x529S14c20481x471"><img src=x onerror="window.__xss=4">]]></term><term>evil</term></entry>
  <entry id="4"><term>M518x529S14c20481x471S27106503x489</term><term>zorbfriend</term>
    <text><![CDATA[<img src=x onerror="window.__xss=5">]]></text></entry>
</spml>`;

/** What a dictionary imported before terms were checked holds: the raw term as the entry's FSW. */
const OLD_RAW_ENTRY = { id: '9', glosses: ['oldevil'], fsw: 'M518x529S14c20481x471<img src=x onerror="window.__xss=6">' };

async function open(page: Page, path: string) {
  const dialogs: string[] = [];
  page.on('dialog', (d) => {
    dialogs.push(d.message());
    void d.dismiss();
  });
  await stubViteClient(page);
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI} ${e.sample}`));
  });
  await page.goto(path);
  await page.waitForFunction(() => document.body.dataset.clip !== undefined, undefined, { timeout: 30_000 });
  return dialogs;
}

async function typeWords(page: Page, words: string) {
  const before = await page.evaluate(() => document.body.dataset.clip);
  await page.getByLabel('Words to sign').fill(words);
  await page.waitForFunction((b) => document.body.dataset.clip !== b, before, { timeout: 30_000 });
}

async function expectNoScriptRan(page: Page, dialogs: string[]) {
  // give an image error or an SVG load event time to fire
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => window.__xss)).toBeUndefined();
  expect(await page.evaluate(() => window.__csp)).toEqual([]);
  expect(dialogs).toEqual([]);
  expect(await page.locator('#app img, #terms svg [onload], #signs svg [onload]').count()).toBe(0);
}

test('a hostile SPML import runs no script: typed, reloaded, and opened as #text=<gloss> in a fresh tab', async ({ page, context }) => {
  let dialogs = await open(page, '/');
  await page.locator('#import-file').setInputFiles({ name: 'hostile.spml', mimeType: 'application/xml', buffer: Buffer.from(HOSTILE_SPML) });
  await expect(page.locator('#import-status')).toContainText('Imported 1 entries');
  // Seed an entry as an import made before the fix stored it (raw term text as FSW).
  await page.evaluate(async (entry) => {
    const db = await new Promise<IDBDatabase>((resolve, reject) => {
      const r = indexedDB.open('signwriting-dictionaries', 1);
      r.onsuccess = () => resolve(r.result);
      r.onerror = () => reject(r.error);
    });
    const tx = db.transaction(['dictionaries', 'pages'], 'readwrite');
    tx.objectStore('dictionaries').put({ id: 'old-import', name: 'Old import', language: 'ase', entryCount: 1, importedAt: 1, ready: true });
    tx.objectStore('pages').put({ dictionaryId: 'old-import', page: 0, entries: [entry] });
    await new Promise((resolve) => (tx.oncomplete = resolve));
    db.close();
  }, OLD_RAW_ENTRY);

  await typeWords(page, 'evil zorbfriend oldevil');
  await expect(page.locator('#terms .term')).toHaveCount(3);
  // the valid entry is offered, drawn from its sign; the refused terms give no candidate
  await expect(page.locator('#terms .candidate .gloss').filter({ hasText: "zorbfriend" })).toHaveCount(1);
  await expectNoScriptRan(page, dialogs);

  dialogs = await open(page, '/');
  await expect(page.getByLabel('Words to sign')).toHaveValue('evil zorbfriend oldevil');
  await expect(page.locator('#terms .term')).toHaveCount(3);
  await expectNoScriptRan(page, dialogs);

  const fresh = await context.newPage();
  const freshDialogs = await open(fresh, '/#text=evil%20zorbfriend%20oldevil');
  await expect(fresh.locator('#terms .term')).toHaveCount(3);
  await expect(fresh.locator('#signs li svg').first()).toBeVisible();
  await expectNoScriptRan(fresh, freshDialogs);
});

test('the page loads, reads and plays under its Content-Security-Policy without a violation', async ({ page }) => {
  const dialogs = await open(page, '/#fsw=M518x529S14c20481x471S27106503x489');
  await expect(page.locator('#signs li svg text.sym-line').first()).toBeVisible();
  const csp = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
  expect(csp).toContain("script-src 'self'");
  // JS eval stays forbidden; 'wasm-unsafe-eval' allows only compiling WebAssembly (three's meshopt
  // decoder of the compact avatars), so the check is on whole source tokens.
  const scriptSources = /script-src ([^;]*)/.exec(csp)?.[1]?.split(/\s+/) ?? [];
  expect(scriptSources).not.toContain("'unsafe-eval'");
  expect(scriptSources.filter((s) => s !== "'self'" && s !== "'wasm-unsafe-eval'")).toEqual([]);
  expect(csp).not.toContain('unsafe-inline');
  await page.getByRole('button', { name: 'Play' }).click();
  await expectNoScriptRan(page, dialogs);
});

test('a long text survives a reload: the link never holds a stale short text, storage keeps all of it', async ({ page }) => {
  await open(page, '/#text=hello');
  for (const words of [Array.from({ length: 2000 }, (_, i) => `word${i}`).join(' '), 'καλημέρα '.repeat(300).trim()]) {
    await page.getByLabel('Words to sign').fill('short text');
    expect(await page.evaluate(() => location.hash)).toBe('#text=short%20text');
    await page.getByLabel('Words to sign').fill(words);
    // too long for a link: the link is cleared rather than left saying "short text"
    expect(await page.evaluate(() => location.hash)).toBe('');
    await page.reload();
    await expect(page.getByLabel('Words to sign')).toHaveValue(words);
  }
});

test('a lost WebGL context is said, and once restored the avatar is drawn again without a replay or an edit', async ({ page }) => {
  const dialogs = await open(page, '/#fsw=M518x529S14c20481x471S27106503x489');
  await page.waitForFunction(() => document.body.dataset.webgl === 'on' && window.__app.jointPosition('r_wrist') !== null, undefined, { timeout: 30_000 });
  /** Pixels of the view that differ from its top-left corner (the background), sampled on a grid. */
  const drawn = () =>
    page.evaluate(() => {
      const view = document.getElementById('view') as HTMLCanvasElement;
      const copy = document.createElement('canvas');
      copy.width = 64;
      copy.height = 64;
      const ctx = copy.getContext('2d')!;
      ctx.drawImage(view, 0, 0, 64, 64);
      const data = ctx.getImageData(0, 0, 64, 64).data;
      let differ = 0;
      for (let i = 0; i < data.length; i += 4) if (Math.abs(data[i]! - data[0]!) + Math.abs(data[i + 1]! - data[1]!) + Math.abs(data[i + 2]! - data[2]!) > 30) differ++;
      return differ;
    });
  await expect.poll(drawn).toBeGreaterThan(50);
  await page.evaluate(() => {
    const gl = (document.getElementById('view') as HTMLCanvasElement).getContext('webgl2');
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl!.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect(page.getByRole('alert')).toContainText('The 3D view was lost');
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect(page.getByRole('alert')).toBeHidden();
  await page.waitForFunction(() => document.body.dataset.webglContext === 'restored');
  await expect.poll(drawn).toBeGreaterThan(50);
  await page.screenshot({ path: 'test-results/screens/context-restored.png' });
  await expectNoScriptRan(page, dialogs);
});

test('a text with 1,500 problems lists 199 of them and one "… and N more" that counts the rest', async ({ page }) => {
  await open(page, '/#fsw=M518x529S14c20481x471');
  await page.getByLabel('Notation').fill(' x'.repeat(1500));
  await expect(page.locator('#diagnostics li')).toHaveCount(200);
  await expect(page.locator('#diagnostics li').last()).toHaveText('… and 1301 more problems (only the first 199 are listed)');
  await expect(page.getByRole('status')).toHaveText('0 signs read, 1500 problems');
});
