// Writes tables/glyph-sizes.ts: the width and height (FSW units) of the SignWriting glyphs the ASL
// dictionary uses, measured the way the Sutton SignWriting font module does it
// (@sutton-signwriting/font-ttf symbolSize: draw the Line font glyph on a canvas, find its ink box),
// in Debian Chromium. Hand shapes are measured at fill 0 for rotations 0–7 (fills do not change a
// hand's outline; mirrored rotations 8–f have the size of 0–7). Run by hand when the font changes:
//   node scripts/measure-glyphs.mjs
import { chromium } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const ttf = path.join(root, 'node_modules/@sutton-signwriting/font-ttf');
const spml = readFileSync(path.resolve(root, '../shared/data/sgn4.spml'), 'utf8');
const wanted = new Set();
for (const m of spml.matchAll(/S([1-3][0-9a-f]{2})([0-5])([0-9a-f])\d{3}x\d{3}/g)) {
  const base = parseInt(m[1], 16);
  wanted.add(base < 0x205 ? `${m[1]}0${(parseInt(m[3], 16) % 8).toString(16)}` : m[1] + m[2] + m[3]);
}
for (const b of ['2ff', '300']) for (let f = 0; f < 6; f++) for (let r = 0; r < 16; r++) wanted.add(b + f + r.toString(16));
const page = `<html><head><style>@font-face{font-family:'SuttonSignWritingLine';src:url('/font/SuttonSignWritingLine.ttf');}</style>
<script src="/index.min.js"></script></head><body><span style="font-family:SuttonSignWritingLine">&#xF0001;</span></body></html>`;
const server = http.createServer((q, s) => {
  if (q.url === '/') return s.end(page);
  try {
    s.end(readFileSync(path.join(ttf, q.url.replace(/^\//, ''))));
  } catch {
    s.statusCode = 404;
    s.end();
  }
}).listen(0, '127.0.0.1');
const port = await new Promise((r) => server.on('listening', () => r(server.address().port)));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium' });
try {
  const tab = await browser.newPage();
  await tab.goto(`http://127.0.0.1:${port}/`);
  await tab.waitForFunction(() => (globalThis.ssw.ttf.font.symbolSize(1)?.[0] ?? 0) > 0, null, { timeout: 30000 });
  const keys = [...wanted].sort();
  const sizes = await tab.evaluate((keys) => keys.map((k) => {
    const id = (parseInt(k.slice(0, 3), 16) - 0x100) * 96 + parseInt(k[3], 16) * 16 + parseInt(k[4], 16) + 1;
    const size = globalThis.ssw.ttf.font.symbolSize(id);
    // Keys the font has no glyph for (fills and rotations a base does not define) are left out.
    return size ? `${k}${size.map((v) => String(v).padStart(2, '0')).join('')}` : '';
  }).filter(Boolean), keys);
  const lines = [];
  for (let i = 0; i < sizes.length; i += 12) lines.push(`  '${sizes.slice(i, i + 12).join(' ')}',`);
  writeFileSync(path.join(root, 'tables/glyph-sizes.ts'), `/**
 * Glyph sizes of the SignWriting symbols: width and height in FSW units (1 unit = 1 px at the font's
 * 30 px size), for finding a symbol's centre from its top-left corner as FSW writes it.
 *
 * Source: measured by scripts/measure-glyphs.mjs with @sutton-signwriting/font-ttf symbolSize (the
 * Sutton SignWriting Line font drawn in Chromium) for every symbol key the SignPuddle ASL dictionary
 * uses, and every fill and rotation of the head (S2FF) and head rim (S300). Hand shapes (S100–S204)
 * at fill 0, rotations 0–7: fill does not change a hand's outline, rotations 8–f mirror 0–7.
 *
 * Row format: space-separated entries 'KKKKKWWHH' — the symbol key without its S (base, fill,
 * rotation in hex), then width and height, two decimal digits each. Units: FSW units.
 */
export const GLYPH_SIZES_PACKED: readonly string[] = [
${lines.join('\n')}
];
`);
  console.log(`tables/glyph-sizes.ts: ${sizes.length} glyphs`);
} finally {
  await browser.close();
  server.close();
}
