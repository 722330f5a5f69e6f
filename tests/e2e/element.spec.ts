import { readdirSync, readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { expect, test, type Page } from '@playwright/test';
import { createRequire } from 'node:module';
import { decodeBap } from '../../src/mpeg4/bap-file.ts';
import { stubViteClient } from './warm-up.ts';

// <signing-avatar> on the example dictionary page, loaded as a dictionary site would: the built
// dist/element/signing-avatar.js from one script tag, under the app's strict CSP. Time is
// Playwright's clock (rAF and performance.now), so playback advances only by runFor().

interface Logged {
  id: string;
  type: string;
  detail: Record<string, unknown> | null;
}
declare global {
  interface Window {
    __log: Logged[];
    __csp: string[];
    __contexts: number;
  }
}

test.use({ viewport: { width: 1280, height: 1000 } });

const EVENTS = ['load', 'ready', 'play', 'pause', 'sign-change', 'finished', 'error'];

test.beforeAll(() => {
  // The page loads the built element, so build it from the sources under test (≈ 10 s).
  execFileSync('npx', ['vite', 'build', '--config', 'vite.element.config.ts', '--logLevel', 'error'], { stdio: 'inherit' });
});

// Node's ES loader refuses the package's folder import ('…/core/convert'), so its CommonJS build is
// required; the types are the package's own.
const { fsw2swu } = createRequire(import.meta.url)('@sutton-signwriting/core/convert') as typeof import('@sutton-signwriting/core/convert');


async function open(page: Page, query = '') {
  await stubViteClient(page);
  await page.addInitScript((types) => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
    window.__log = [];
    // Capture on the document sees every element's events (they do not bubble, as model-viewer's).
    for (const type of types)
      document.addEventListener(
        type,
        (e) => {
          const el = e.target as HTMLElement;
          if (el.localName !== 'signing-avatar') return;
          const id = el.id || String([...document.querySelectorAll<HTMLElement>('signing-avatar')].indexOf(el));
          window.__log.push({ id, type, detail: ((e as CustomEvent).detail as Record<string, unknown>) ?? null });
        },
        true,
      );
    // Every WebGL context the page makes is counted.
    window.__contexts = 0;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      if (/webgl/.test(kind)) window.__contexts++;
      return (getContext as (...a: unknown[]) => unknown).call(this, kind, ...rest);
    } as typeof getContext;
  }, EVENTS);
  await page.clock.install();
  await page.goto(`/examples/dictionary.html${query}`);
  await page.waitForFunction(() => customElements.get('signing-avatar') !== undefined);
  // From here the page's time moves only by runFor (the avatar, worker and IntersectionObserver do not wait on it).
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
}

const log = (page: Page, id: string) => page.evaluate((id) => window.__log.filter((l) => l.id === id), id);
const types = (page: Page, id: string) => log(page, id).then((l) => l.map((e) => e.type));

/** Advances the page's clock in steps (each lets the engine's answers and frames come in). */
async function run(page: Page, ms: number, step = 100) {
  for (let t = 0; t < ms; t += step) await page.clock.runFor(step);
}

async function until(page: Page, id: string, type: string, count = 1) {
  await expect.poll(async () => (await types(page, id)).filter((t) => t === type).length, { timeout: 30_000 }).toBeGreaterThanOrEqual(count);
}

/** Puts a new element first on the page (in view), with these attributes. */
const add = (page: Page, id: string, attributes: Record<string, string>) =>
  page.evaluate(
    ({ id, attributes }) => {
      const el = document.createElement('signing-avatar');
      el.id = id;
      for (const [name, value] of Object.entries(attributes)) el.setAttribute(name, value);
      document.body.prepend(el);
    },
    { id, attributes },
  );

/** Plays an element from the start to past its end and returns the glosses of its sign-change events. */
async function playThrough(page: Page, id: string): Promise<string[]> {
  const el = page.locator(`#${id}`);
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.seek(0), e.play()));
  await run(page, (await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration)) * 1000 + 500);
  await until(page, id, 'finished');
  return (await log(page, id)).filter((l) => l.type === 'sign-change').map((l) => String(l.detail!.gloss));
}

/** The element's canvas as a PNG data URL, and the alpha at its centre (0 until first drawn). */
const picture = (page: Page, selector: string) =>
  page.$eval(selector, (el) => {
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    const alpha = canvas.getContext('2d')!.getImageData(canvas.width >> 1, canvas.height >> 1, 1, 1).data[3]!;
    return { url: canvas.toDataURL(), alpha };
  });

test.afterEach(async ({ page }) => {
  expect(await page.evaluate(() => window.__csp)).toEqual([]);
});

test('attributes drive the animation: fsw, text and rate change what is signed', async ({ page }) => {
  await open(page);
  await until(page, 'written', 'ready');
  const el = page.locator('#written');
  const first = await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => ({ duration: e.duration, fsw: e.fsw, paused: e.paused, open: e.shadowRoot !== null }));
  expect(first.open).toBe(true);
  expect(first.fsw).toBe('M546x519S2ff00482x483S15a20500x462S26500524x448');
  expect(first.paused).toBe(true); // no autoplay attribute: waits
  expect(first.duration).toBeGreaterThan(0.3);

  // Seeking moves the avatar: the picture at the start and in the middle differ.
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.seek(0));
  await run(page, 200);
  const start = await picture(page, '#written');
  expect(start.alpha).toBe(255);
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.seek(e.duration / 2));
  await run(page, 200);
  expect((await picture(page, '#written')).url).not.toBe(start.url);

  // A property writes its attribute; the new sign is synthesized and, after the first, played.
  // Both changes in one task make one synthesis (fsw would win over text while set).
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => {
    e.text = 'thank you';
    e.fsw = null;
  });
  expect(await el.getAttribute('text')).toBe('thank you');
  expect(await el.getAttribute('fsw')).toBeNull();
  await until(page, 'written', 'ready', 2);
  await until(page, 'written', 'play');
  await run(page, (await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration)) * 1000 + 500);
  const events = await log(page, 'written');
  const since = events.map((l) => l.type).lastIndexOf('ready');
  expect(events.slice(since).map((l) => (l.type === 'sign-change' ? l.detail!.gloss : l.type))).toEqual(['ready', 'play', 'thank you', 'finished']);

  // rate=2 plays the same clip in half the page time.
  const timeAt = async (rate: number) => {
    await el.evaluate((e: HTMLElementTagNameMap['signing-avatar'], r) => {
      e.rate = r;
      e.pause();
      e.seek(0);
      e.play();
    }, rate);
    await run(page, 100); // the first tick only starts the clock
    await run(page, 400);
    return el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.currentTime);
  };
  const slow = await timeAt(1);
  const fast = await timeAt(2);
  expect(await el.getAttribute('rate')).toBe('2');
  expect(fast).toBeGreaterThan(slow * 1.6);
});

test('events fire in order: load, ready, play, sign-change per sign, finished', async ({ page }) => {
  await open(page);
  await until(page, '1', 'ready'); // "thank you", one dictionary sign
  await page.locator('signing-avatar').nth(1).evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.play());
  await run(page, 100);
  const duration = await page.locator('signing-avatar').nth(1).evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  await run(page, duration * 1000 + 500);
  await until(page, '1', 'finished');
  const events = await log(page, '1');
  expect(events.map((e) => e.type)).toEqual(['load', 'ready', 'play', 'sign-change', 'finished']);
  expect(events[3]!.detail).toEqual({ index: 0, gloss: 'thank you' });

  // A fingerspelled name: one sign-change per letter, in order, then finished.
  const maria = page.locator('li[data-gloss="Maria"] signing-avatar');
  const id = await maria.evaluate((e) => String([...document.querySelectorAll<Element>('signing-avatar')].indexOf(e)));
  await maria.scrollIntoViewIfNeeded();
  await until(page, id, 'ready');
  await maria.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.play());
  const seconds = await maria.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  await run(page, seconds * 1000 + 500);
  await until(page, id, 'finished');
  const spelled = (await log(page, id)).filter((e) => e.type === 'sign-change').map((e) => e.detail!.gloss);
  expect(spelled).toEqual(['M', 'A', 'R', 'I', 'A']);
  expect((await types(page, id)).at(-1)).toBe('finished');
});

test('two elements play at once, from one avatar download, one worker and one WebGL context', async ({ page }) => {
  const glb: string[] = [];
  page.on('request', (r) => {
    if (/avatars\/\w+\.glb/.test(r.url())) glb.push(r.url());
  });
  const workers: string[] = [];
  page.on('worker', (w) => workers.push(w.url()));
  await open(page, '?n=50');
  await until(page, '1', 'ready');
  await until(page, '2', 'ready');
  const a = page.locator('signing-avatar').nth(1); // entry "thank you"
  const b = page.locator('signing-avatar').nth(2); // entry "please"
  const before = [await picture(page, 'li:nth-child(1) signing-avatar'), await picture(page, 'li:nth-child(2) signing-avatar')];
  await a.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.play());
  await b.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.play());
  await run(page, 100);
  await run(page, 500);
  const state = await page.$$eval('signing-avatar', (els) => els.slice(1, 3).map((e) => ({ playing: !(e as HTMLElementTagNameMap['signing-avatar']).paused, t: (e as HTMLElementTagNameMap['signing-avatar']).currentTime })));
  expect(state.map((s) => s.playing)).toEqual([true, true]);
  for (const s of state) expect(s.t).toBeGreaterThan(0.2);
  const after = [await picture(page, 'li:nth-child(1) signing-avatar'), await picture(page, 'li:nth-child(2) signing-avatar')];
  expect(after[0]!.url).not.toBe(before[0]!.url);
  expect(after[1]!.url).not.toBe(before[1]!.url);
  expect(after[0]!.url).not.toBe(after[1]!.url); // each shows its own sign

  expect(new Set(glb).size).toBe(1);
  expect(glb).toHaveLength(1);
  expect(workers.filter((w) => /worker/.test(w))).toHaveLength(1);
  expect(await page.evaluate(() => window.__contexts)).toBe(1);

  // Off-screen elements are not drawn: the last entry's canvas stays blank until scrolled to.
  const last = 'li:nth-child(50) signing-avatar';
  await until(page, '50', 'ready');
  await run(page, 300);
  expect((await picture(page, last)).alpha).toBe(0);
  await page.locator(last).scrollIntoViewIfNeeded();
  await run(page, 300);
  expect((await picture(page, last)).alpha).toBe(255);
});

test('a removed element frees what it held; the last one out releases the stage', async ({ page }) => {
  await open(page);
  await until(page, 'written', 'ready');
  const stats = () => page.evaluate(() => (customElements.get('signing-avatar') as unknown as { stats(): { elements: number; stage: boolean } }).stats());
  const count = await page.locator('signing-avatar').count();
  expect((await stats()).elements).toBe(count);
  const written = page.locator('#written');
  await written.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.play());
  await run(page, 200);
  await written.evaluate((e) => e.remove());
  const before = (await log(page, 'written')).length;
  await run(page, 3000);
  expect((await log(page, 'written')).length).toBe(before); // no event from a removed element
  expect((await stats()).elements).toBe(count - 1);
  await page.$$eval('signing-avatar', (els) => els.forEach((e) => e.remove()));
  expect(await stats()).toMatchObject({ elements: 0, stage: false });
  // The page lives on: a new element signs again.
  await page.evaluate(() => {
    const el = document.createElement('signing-avatar');
    el.id = 'again';
    el.setAttribute('text', 'yes');
    el.setAttribute('autoplay', '');
    document.body.prepend(el);
  });
  await until(page, 'again', 'play');
  // The new stage draws once the IntersectionObserver (real time, not the page's clock) reports the
  // element in view: on a busy machine that can take longer than 300 ms of page time.
  await expect
    .poll(async () => {
      await run(page, 100);
      return (await picture(page, '#again')).alpha;
    }, { timeout: 30_000 })
    .toBe(255);
});

test('a bad fsw gives an error event with a code; the page and the element live on', async ({ page }) => {
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await open(page);
  await until(page, 'written', 'ready');
  await page.locator('#written').evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.fsw = 'M518x529S9zz00481x471<img src=x onerror=alert(1)>'));
  await until(page, 'written', 'error');
  const error = (await log(page, 'written')).find((l) => l.type === 'error')!;
  expect(error.detail!.code).toMatch(/^[a-z][\w.-]+$/);
  expect(String(error.detail!.message).length).toBeGreaterThan(0);
  expect(Array.isArray(error.detail!.diagnostics)).toBe(true);
  expect(await page.locator('img').count()).toBe(0);
  // Another element still plays, and this one takes a good sign again.
  await page.locator('#written').evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.fsw = 'M518x529S14c20481x471S27106503x489'));
  await until(page, 'written', 'ready', 2);
  await until(page, 'written', 'play');
  expect(pageErrors).toEqual([]);
});

test('swml-src: the SWML file signs are played with their glosses; a missing or broken file gives an error', async ({ page }) => {
  await open(page);
  // Two hand-written signs, "wave" and "head" (the dev server serves the repo, the page is /examples/).
  await add(page, 'swml', { 'swml-src': '../tests/fixtures/element/two-signs.swml' });
  await until(page, 'swml', 'ready');
  const ready = (await log(page, 'swml')).find((l) => l.type === 'ready')!;
  expect(ready.detail!.signs).toBe(2);
  expect(await page.locator('#swml').evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.swmlSrc)).toBe('../tests/fixtures/element/two-signs.swml');
  expect(await playThrough(page, 'swml')).toEqual(['wave', 'head']);

  // A file that is not there: error 'source' naming the HTTP status. (The dev server answers unknown
  // paths with its index page, so the 404 a static host gives is made here.)
  await page.route('**/no-such-file.swml', (route) => route.fulfill({ status: 404, body: 'not found' }));
  await add(page, 'missing', { 'swml-src': '../tests/fixtures/element/no-such-file.swml' });
  await until(page, 'missing', 'error');
  const missing = (await log(page, 'missing')).find((l) => l.type === 'error')!;
  expect(missing.detail!.code).toBe('source');
  expect(String(missing.detail!.message)).toContain('404');
  expect((await types(page, 'missing')).filter((t) => t === 'ready')).toEqual([]);

  // A file that is not SWML: the reader's own error code and located diagnostics.
  await page.route('**/broken.swml', (route) => route.fulfill({ contentType: 'application/xml', body: '<swml dialect="S" version="1.1"><sign><symbol x="1">' }));
  await add(page, 'broken', { 'swml-src': 'broken.swml' });
  await until(page, 'broken', 'error');
  const broken = (await log(page, 'broken')).find((l) => l.type === 'error')!;
  expect(broken.detail!.code).toMatch(/^[a-z][\w.-]+$/);
  expect(broken.detail!.code).not.toBe('source');
  expect((broken.detail!.diagnostics as unknown[]).length).toBeGreaterThan(0);
});

test('avatar="ben" and avatar-src load that avatar, each shown as itself', async ({ page }) => {
  const glb: string[] = [];
  page.on('request', (r) => {
    if (/\.glb$|avatars\/\w+\.json$/.test(r.url())) glb.push(new URL(r.url()).pathname);
  });
  await open(page);
  await until(page, 'written', 'ready');
  const fsw = 'M546x519S2ff00482x483S15a20500x462S26500524x448';
  const shot = async (id: string) => {
    await page.locator(`#${id}`).evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.seek(0));
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await run(page, 300);
    return picture(page, `#${id}`);
  };
  const ada = await shot('written');

  await add(page, 'ben', { fsw, avatar: 'ben' });
  await until(page, 'ben', 'ready');
  expect((await log(page, 'ben')).find((l) => l.type === 'load')!.detail).toEqual({ avatar: 'ben' });
  expect(glb).toContain('/dist/element/avatars/ben.glb');
  expect(glb).toContain('/dist/element/avatars/ben.json');
  const ben = await shot('ben');
  expect(ben.alpha).toBe(255);
  expect(ben.url).not.toBe(ada.url);

  // avatar-src: the site's own copy of the file (the dev server's public/avatars/ben.glb), no profile.
  await add(page, 'own', { fsw, 'avatar-src': '/avatars/ben.glb' });
  await until(page, 'own', 'ready');
  expect((await log(page, 'own')).find((l) => l.type === 'load')!.detail).toEqual({ avatar: '/avatars/ben.glb' });
  expect(glb).toContain('/avatars/ben.glb');
  const own = await shot('own');
  expect(own.alpha).toBe(255);
  expect(own.url).not.toBe(ada.url);
  // ada, ben with its profile, ben from avatar-src: three downloads, each once.
  expect(glb.filter((p) => p.endsWith('.glb')).sort()).toEqual(['/avatars/ben.glb', '/dist/element/avatars/ada.glb', '/dist/element/avatars/ben.glb']);

  // A missing avatar-src gives error 'avatar', and no ready.
  await add(page, 'nobody', { fsw, 'avatar-src': '/avatars/nobody.glb' });
  await until(page, 'nobody', 'error');
  expect((await log(page, 'nobody')).map((l) => [l.type, l.detail!.code])).toEqual([['error', 'avatar']]);
});

test('export(format): the BAP file decodes to the clip frames, VRML and glTF have their headers', async ({ page }) => {
  await open(page);
  await until(page, 'written', 'ready');
  const el = page.locator('#written');
  const files = await el.evaluate(async (e: HTMLElementTagNameMap['signing-avatar']) => {
    const bap = await e.export('bap');
    const vrml = await e.export('vrml');
    const gltf = new Uint8Array(await (await e.export('gltf')).arrayBuffer());
    const bad = await e.export('nope' as 'bap').then(
      () => 'resolved',
      (error: Error) => error.message,
    );
    return { duration: e.duration, bap: { name: bap.name, type: bap.type, text: await bap.text() }, vrml: await vrml.text(), gltfMagic: String.fromCharCode(...gltf.slice(0, 4)), bad };
  });
  expect(files.bap.name).toMatch(/\.bap$/);
  const { value, diagnostics } = decodeBap(files.bap.text);
  expect(diagnostics).toEqual([]);
  expect(value.clip.frameCount / value.clip.frameRate).toBeCloseTo(files.duration, 6);
  expect(value.clip.frameCount).toBeGreaterThan(1);
  // The arm moves: some driven BAP changes between the first and the middle frame.
  const mid = value.clip.frameCount >> 1;
  const moved = [...value.clip.bapMask].some((m, i) => m && value.clip.bap[i] !== value.clip.bap[mid * 186 + i]);
  expect(moved).toBe(true);
  expect(files.vrml.startsWith('#VRML V2.0 utf8')).toBe(true);
  const cycle = Number(/cycleInterval ([\d.]+)/.exec(files.vrml)![1]);
  expect(cycle).toBeCloseTo((value.clip.frameCount - 1) / value.clip.frameRate, 5);
  expect(files.gltfMagic).toBe('glTF');
  expect(files.bad).toMatch(/unknown export format/);

  // Before a clip exists, export rejects instead of writing an empty file.
  await add(page, 'empty', {});
  const early = await page.locator('#empty').evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.export('bap').then(() => 'resolved', (error: Error) => error.message));
  expect(early).toMatch(/nothing to export/);
});

test('lang: gss fingerspells a Greek word with the Greek alphabet; ase cannot', async ({ page }) => {
  await open(page);
  await add(page, 'greek', { text: 'ναι', lang: 'gss' });
  await until(page, 'greek', 'ready');
  expect(await playThrough(page, 'greek')).toEqual(['Ν', 'Α', 'Ι']);
  // The same word in ASL has no letters to spell it with: an error, not a silent ASL sign.
  await page.locator('#greek').evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.lang = 'ase'));
  await until(page, 'greek', 'error');
  expect((await log(page, 'greek')).filter((l) => l.type === 'ready')).toHaveLength(1);
});

test('loop repeats without finishing; controls shows a play button that plays and pauses', async ({ page }) => {
  await open(page);
  await until(page, 'written', 'ready');
  const el = page.locator('#written');
  const button = () => el.evaluate((e) => { const b = e.shadowRoot!.querySelector('button')!; return { hidden: b.hidden, text: b.textContent }; });
  expect(await button()).toEqual({ hidden: false, text: 'Play' }); // the page's controls attribute
  await el.evaluate((e) => e.shadowRoot!.querySelector('button')!.click());
  await run(page, 200);
  expect(await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.paused)).toBe(false);
  expect(await button()).toEqual({ hidden: false, text: 'Pause' });
  await el.evaluate((e) => e.shadowRoot!.querySelector('button')!.click());
  expect((await types(page, 'written')).filter((t) => t !== 'sign-change')).toEqual(['load', 'ready', 'play', 'pause']);
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.controls = false));
  expect(await button()).toMatchObject({ hidden: true });

  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => ((e.loop = true), e.seek(0), e.play()));
  const duration = await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  await run(page, duration * 2500);
  expect(await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.paused)).toBe(false);
  expect(await types(page, 'written')).not.toContain('finished');
  // Each pass enters the sign again.
  expect((await types(page, 'written')).filter((t) => t === 'sign-change').length).toBeGreaterThanOrEqual(3);
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.loop = false));
  await run(page, duration * 1000 + 500);
  await until(page, 'written', 'finished');
});

test('swu: the same sign written in SWU is played, and the property mirrors the attribute', async ({ page }) => {
  await open(page);
  const fsw = 'M518x529S14c20481x471S27106503x489';
  const swu = fsw2swu(fsw);
  await add(page, 'swu', { swu });
  await until(page, 'swu', 'ready');
  expect((await log(page, 'swu')).find((l) => l.type === 'ready')!.detail!.signs).toBe(1);
  const el = page.locator('#swu');
  expect(await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.swu)).toBe(swu);
  expect(await playThrough(page, 'swu')).toHaveLength(1);
  // The SWU reads as the FSW sign it was converted from: the same clip length.
  await add(page, 'fsw', { fsw });
  await until(page, 'fsw', 'ready');
  const seconds = (id: string) => page.locator(`#${id}`).evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  expect(await seconds('swu')).toBeCloseTo(await seconds('fsw'), 6);
  // The property writes the attribute back.
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.swu = null));
  expect(await el.getAttribute('swu')).toBeNull();
});

test('text: a word only in a dictionary this site imported into IndexedDB is signed from it; a word in neither is fingerspelled', async ({ page }) => {
  // The site's dictionary, imported by the project's own store into the page origin's IndexedDB
  // (from the dictionary harness page, which the dev server serves on the same origin).
  await page.goto('/tests/e2e/harness/dictionary.html?db=element-unused');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  const fsw = 'M518x529S14c20481x471S27106503x489';
  const spml = `<?xml version="1.0" encoding="UTF-8"?>\n<spml type="sgn" puddle="99"><term><![CDATA[Fish words]]></term>\n<entry id="1"><term>${fsw}</term><term><![CDATA[zebrafish]]></term></entry>\n</spml>\n`;
  const imported = await page.evaluate(
    async ({ url, spml }) => {
      const { DictionaryStore } = (await import(url)) as typeof import('../../src/dictionary/store.ts');
      return (await (await DictionaryStore.open()).import(spml, { language: 'ase' })).status;
    },
    { url: '/src/dictionary/store.ts', spml },
  );
  expect(imported).toBe('imported');

  await open(page);
  await add(page, 'zebrafish', { text: 'zebrafish' });
  await until(page, 'zebrafish', 'ready');
  expect((await log(page, 'zebrafish')).find((l) => l.type === 'ready')!.detail!.signs).toBe(1);
  expect(await playThrough(page, 'zebrafish')).toEqual(['zebrafish']);
  // It is the imported sign: the same clip as that FSW written out.
  await add(page, 'written-out', { fsw });
  await until(page, 'written-out', 'ready');
  const seconds = (id: string) => page.locator(`#${id}`).evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  expect(await seconds('zebrafish')).toBeCloseTo(await seconds('written-out'), 6);

  // In neither the bundled lexicon nor the imported one: spelled letter by letter.
  await add(page, 'kiwi', { text: 'kiwi' });
  await until(page, 'kiwi', 'ready');
  expect(await playThrough(page, 'kiwi')).toEqual(['K', 'I', 'W', 'I']);
});

/** The pronouncing dictionary's file beside the built element (dist/element/assets/), by its content. */
function pronouncingFile(): string {
  const dir = 'dist/element/assets';
  const name = readdirSync(dir).find((f) => f.endsWith('.js') && readFileSync(`${dir}/${f}`, 'utf8').includes('"hello": "HH AH0 L OW1"'));
  if (!name) throw new Error(`no pronouncing dictionary in ${dir}`);
  return name;
}

/**
 * How far the mouth moves over the element's clip: at every frame of it (25 a second; seek, then a
 * draw), the largest sum of the avatar's jaw, mouth and tongue morph weights as drawn. The avatar is the
 * element's own three.js binding (a private field: no page API shows morph weights); the page's
 * other elements are not playing, so none draws between the seek and the reading.
 */
async function mouthMotion(page: Page, id: string): Promise<number> {
  const el = page.locator(`#${id}`);
  const duration = await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.duration);
  let most = 0;
  for (let f = 0; f < Math.round(duration * 25); f++) {
    await el.evaluate((e: HTMLElementTagNameMap['signing-avatar'], t) => e.seek(t), f / 25);
    await run(page, 100);
    const sum = await el.evaluate((e) => {
      const avatar = (e as unknown as { loadedAvatar: { scene: { traverse(f: (o: { morphTargetDictionary?: Record<string, number>; morphTargetInfluences?: number[] }) => void): void } } }).loadedAvatar;
      let s = 0;
      avatar.scene.traverse((o) => {
        for (const [name, i] of Object.entries(o.morphTargetDictionary ?? {})) if (/^(jaw|mouth|tongue)/.test(name)) s += Math.abs(o.morphTargetInfluences?.[i] ?? 0);
      });
      return s;
    });
    most = Math.max(most, sum);
  }
  return most;
}

test('mouthing: off for ASL by default (the mouth still, the pronouncing dictionary not fetched); "on" mouths the gloss; lang="gss" mouths by default and "off" stops it', async ({ page }) => {
  test.setTimeout(120_000);
  const dictionary = pronouncingFile();
  const fetched: string[] = [];
  page.on('request', (r) => {
    if (r.url().endsWith(`/${dictionary}`)) fetched.push(r.url());
  });
  await open(page);
  // "my": a flat hand on the chest, with no face symbol, so only mouthing can move the mouth.
  await add(page, 'mouthed', { text: 'my' });
  await until(page, 'mouthed', 'ready');
  const el = page.locator('#mouthed');
  expect(await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.mouthing)).toBe(false);
  const still = await mouthMotion(page, 'mouthed');
  expect(fetched).toEqual([]);
  // The property writes the attribute; the gloss is mouthed ("my": M AY → p_b_m, then the open A:).
  await el.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => (e.mouthing = true));
  expect(await el.getAttribute('mouthing')).toBe('on');
  await until(page, 'mouthed', 'ready', 2);
  const mouthed = await mouthMotion(page, 'mouthed');
  expect(fetched.length).toBe(1);

  // Greek Sign Language mouths unless told not to; Greek words need no dictionary (rules).
  const spml = '<spml><entry id="1"><term>M518x530S15a00494x500S20500484x492</term><term>ναι</term></entry></spml>';
  await add(page, 'greek', { lang: 'gss', 'swml-src': `data:application/xml,${encodeURIComponent(spml)}` });
  await until(page, 'greek', 'ready');
  const greek = page.locator('#greek');
  expect(await greek.evaluate((e: HTMLElementTagNameMap['signing-avatar']) => e.mouthing)).toBe(true);
  const greekMouthed = await mouthMotion(page, 'greek');
  await greek.evaluate((e) => e.setAttribute('mouthing', 'off'));
  await until(page, 'greek', 'ready', 2);
  const greekStill = await mouthMotion(page, 'greek');
  console.log(`mouth morph weight (largest sum over the clip): ASL default ${still.toFixed(3)}, mouthing on ${mouthed.toFixed(3)}; GSL default ${greekMouthed.toFixed(3)}, mouthing off ${greekStill.toFixed(3)}`);
  expect(still).toBe(0);
  expect(greekStill).toBe(0);
  expect(mouthed).toBeGreaterThan(0.2);
  expect(greekMouthed).toBeGreaterThan(0.2);
  expect(fetched.length).toBe(1); // once per page
});
