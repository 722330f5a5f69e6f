import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { warmUpApp, stubViteClient } from './warm-up.ts';

// The SignWriting fonts on demand (src/app/fonts.ts, public/fonts/): the app fetches the WOFF2
// chunks of the symbols it shows and nothing else — no whole TTF — after the avatar is drawn, and
// the chunks draw the same pixels as the TTFs they were cut from.

const TTF_DIR = 'node_modules/@sutton-signwriting/font-ttf/font';

interface FontRequest {
  url: string;
  bytes: number;
}

/** What the browser said about fonts it could not use (OTS rejections, decode failures): none. */
let refused: string[] = [];
test.beforeEach(() => {
  refused = [];
});
test.afterEach(() => expect(refused).toEqual([]));

/** Opens the app and records every font file it fetches, with its body size. */
async function openRecording(page: Page, path: string): Promise<FontRequest[]> {
  await stubViteClient(page);
  const fonts: Promise<FontRequest>[] = [];
  page.on('response', (r) => {
    if (/\.(woff2|ttf|otf|woff)(\?|$)/.test(r.url())) fonts.push(r.body().then((b) => ({ url: r.url(), bytes: b.length })));
  });
  page.on('console', (m) => {
    if (/font|OTS/i.test(m.text())) refused.push(m.text());
  });
  await page.goto(path);
  // every sign picture on the page is shown: its chunks have arrived
  await page.waitForFunction(() => document.querySelectorAll('#signs li svg text').length > 0 && document.querySelector('svg[visibility="hidden"]') === null, null, { timeout: 60_000 });
  return Promise.all(fonts);
}

/** The Line and Fill characters of every sign picture on the page. */
const shownCharacters = (page: Page) =>
  page.evaluate(() => ({
    line: [...new Set([...document.querySelectorAll('svg text.sym-line')].map((t) => t.textContent ?? ''))],
    fill: [...new Set([...document.querySelectorAll('svg text.sym-fill')].map((t) => t.textContent ?? ''))],
  }));

test.beforeAll(({ browser }) => warmUpApp(browser));

test('#text=hello fetches only the chunks of the symbols shown, after the avatar is drawn, and no TTF', async ({ page }) => {
  const fetched = await openRecording(page, '/#text=hello');
  const chars = await shownCharacters(page);
  // The chunk files whose unicode-range holds a shown character (fonts.ts's own table).
  const expected = await page.evaluate(async (shown) => {
    const { chunkFaces } = (await import(/* @vite-ignore */ String('/src/app/fonts.ts'))) as typeof import('../../src/app/fonts.ts');
    const files = new Set<string>();
    for (const face of chunkFaces()) {
      const [lo, hi] = face.unicodeRange.slice(2).split('-').map((h) => parseInt(h, 16)) as [number, number];
      const chars = face.family.endsWith('Line') ? shown.line : shown.fill;
      if (chars.some((c) => c.codePointAt(0)! >= lo && c.codePointAt(0)! <= hi)) files.add(face.file);
    }
    return [...files].sort();
  }, chars);
  const names = fetched.map((f) => f.url.split('/').pop()!.split('?')[0]!).sort();
  const total = fetched.reduce((n, f) => n + f.bytes, 0);
  const full = ['SuttonSignWritingLine.ttf', 'SuttonSignWritingFill.ttf'].reduce((n, f) => n + readFileSync(`${TTF_DIR}/${f}`).length, 0);
  console.log(`#text=hello: ${chars.line.length} symbols shown, ${fetched.length} font requests, ${total} bytes (the two TTFs: ${full} bytes): ${fetched.map((f) => `${f.url.split('/').pop()} ${f.bytes}`).join(', ')}`);
  expect(names.filter((n) => !n.endsWith('.woff2'))).toEqual([]);
  expect(names).toEqual(expected); // each needed chunk once, no other
  expect(expected.length).toBeGreaterThan(0);
  await page.locator('#signs li').first().screenshot({ path: 'test-results/screens/fonts-hello-sign.png' });
  // The fonts wait for the avatar: no chunk was asked for before its first draw.
  const [drawn, firstFont] = await page.evaluate(() => [
    performance.getEntriesByName('avatar-first-draw')[0]?.startTime ?? NaN,
    Math.min(...performance.getEntriesByType('resource').filter((e) => e.name.includes('.woff2')).map((e) => e.startTime)),
  ]);
  expect(firstFont).toBeGreaterThanOrEqual(drawn);
});

test('a symbol drawn with its chunk is pixel-identical to the same symbol drawn with the whole TTF', async ({ page }) => {
  // The whole TTFs, under families of their own, from this origin (font-src 'self').
  await page.route('**/__whole-ttf/*.ttf', (route) => route.fulfill({ contentType: 'font/ttf', body: readFileSync(`${TTF_DIR}/${route.request().url().split('/').pop()}`) }));
  await openRecording(page, '/#text=hello');
  const chars = await shownCharacters(page);
  const result = await page.evaluate(async (shown) => {
    for (const [family, file] of [
      ['WholeLine', 'SuttonSignWritingLine.ttf'],
      ['WholeFill', 'SuttonSignWritingFill.ttf'],
    ]) document.fonts.add(await new FontFace(family!, `url(/__whole-ttf/${file})`).load());
    // As font-ttf draws a symbol: its fill in white, then its line in black, on the alphabetic
    // baseline (the glyphs hang below it), at 30 px and at 90 px (outline differences three times larger).
    const draw = (line: string, fill: string, lineFamily: string, fillFamily: string, px: number) => {
      const c = document.createElement('canvas');
      c.width = c.height = 4 * px;
      const ctx = c.getContext('2d', { willReadFrequently: true })!;
      ctx.fillStyle = '#888';
      ctx.fillRect(0, 0, c.width, c.height);
      ctx.font = `${px}px "${fillFamily}"`;
      ctx.fillStyle = '#fff';
      ctx.fillText(fill, px / 2, px / 2);
      ctx.font = `${px}px "${lineFamily}"`;
      ctx.fillStyle = '#000';
      ctx.fillText(line, px / 2, px / 2);
      return ctx.getImageData(0, 0, c.width, c.height).data;
    };
    const rows: { char: string; px: number; differing: number; inked: number; fallbackDiffers: boolean }[] = [];
    for (const [i, line] of shown.line.entries()) {
      const fill = String.fromCodePoint(line.codePointAt(0)! - 0xf0000 + 0x100000);
      if (!shown.fill.includes(fill)) throw new Error(`no fill for ${line.codePointAt(0)!.toString(16)} (sign ${i})`);
      for (const px of [30, 90]) {
        const chunked = draw(line, fill, 'SuttonSignWritingLine', 'SuttonSignWritingFill', px);
        const whole = draw(line, fill, 'WholeLine', 'WholeFill', px);
        const fallback = draw(line, fill, 'NoSuchFont', 'NoSuchFont', px);
        let differing = 0;
        let inked = 0;
        let fallbackDiffers = false;
        for (let p = 0; p < chunked.length; p++) {
          if (chunked[p] !== whole[p]) differing++;
          if (chunked[p] !== fallback[p]) fallbackDiffers = true;
          if (p % 4 === 0 && chunked[p] === 0) inked++;
        }
        rows.push({ char: line.codePointAt(0)!.toString(16), px, differing, inked, fallbackDiffers });
      }
    }
    return rows;
  }, chars);
  expect(result.length).toBeGreaterThan(0);
  // Every symbol really drew ink with the chunk, unlike the browser's fallback …
  expect(result.filter((r) => r.inked === 0 || !r.fallbackDiffers)).toEqual([]);
  // … and exactly the pixels of the whole font.
  expect(result.filter((r) => r.differing > 0)).toEqual([]);
});

test('the PNG export draws its signs with their chunks: the same pixels as with the whole TTFs', async ({ page }) => {
  await page.route('**/__whole-ttf/*.ttf', (route) => route.fulfill({ contentType: 'font/ttf', body: readFileSync(`${TTF_DIR}/${route.request().url().split('/').pop()}`) }));
  await openRecording(page, '/#text=hello');
  // A sign whose chunks no picture on the page has loaded, so toPng itself must load them.
  const fsw = 'M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468';
  const pixels = await page.evaluate(async (text) => {
    const { toPng } = (await import(/* @vite-ignore */ String('/src/app/export.ts'))) as typeof import('../../src/app/export.ts');
    const { parseFsw } = (await import(/* @vite-ignore */ String('/src/notation/index.ts'))) as typeof import('../../src/notation/index.ts');
    const { signGlyphsReady } = (await import(/* @vite-ignore */ String('/src/app/fonts.ts'))) as typeof import('../../src/app/fonts.ts');
    const signs = parseFsw(text).signs;
    const loadedBefore = signGlyphsReady(signs);
    const decode = async (blob: Blob) => {
      const bitmap = await createImageBitmap(blob);
      const c = document.createElement('canvas');
      c.width = bitmap.width;
      c.height = bitmap.height;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(bitmap, 0, 0);
      return [...ctx.getImageData(0, 0, c.width, c.height).data];
    };
    const chunked = await decode(await toPng(signs));
    // The same PNG with the whole fonts under the families font-ttf draws with: the chunk faces are
    // taken out of the page first.
    const faces = [...document.fonts].filter((f) => f.family.startsWith('SuttonSignWriting') || f.family.startsWith('"SuttonSignWriting'));
    for (const f of faces) document.fonts.delete(f);
    for (const [family, file] of [
      ['SuttonSignWritingLine', 'SuttonSignWritingLine.ttf'],
      ['SuttonSignWritingFill', 'SuttonSignWritingFill.ttf'],
    ]) document.fonts.add(await new FontFace(family!, `url(/__whole-ttf/${file})`).load());
    const whole = await decode(await toPng(signs));
    return { loadedBefore, length: chunked.length, differing: chunked.filter((v, i) => v !== whole[i]).length, inked: chunked.filter((v, i) => i % 4 === 0 && v < 128).length, sameSize: chunked.length === whole.length };
  }, fsw);
  expect(pixels.loadedBefore).toBe(false);
  expect(pixels.sameSize).toBe(true);
  expect(pixels.inked).toBeGreaterThan(50);
  expect(pixels.differing).toBe(0);
});
