// The SignWriting Line and Fill fonts, served by the app itself (font-ttf's cssAppend() falls back
// to a CDN, which a kiosk or an offline PWA cannot reach), split by symbol range into WOFF2 chunks at
// build time (scripts/fonts/split.py → public/fonts/, ranges in font-chunks.ts). Each chunk is a
// FontFace with its unicode-range, so the browser fetches only the chunks of the symbols drawn (a
// few kB each; the two whole TTFs were 10.5 MB).
import { fsw as ttf } from '@sutton-signwriting/font-ttf';
import type { Sign } from '../notation/types.ts';
import { FONT_CHUNKS } from './font-chunks.ts';

/** Family, chunk file prefix and first code point minus one (font-ttf: U+F0000 + id, U+100000 + id). */
const FACES = [
  ['SuttonSignWritingLine', 'line', 0xf0000],
  ['SuttonSignWritingFill', 'fill', 0x100000],
] as const;

/** public/fonts/ as served. */
const FONT_DIR = 'fonts/';

/** Symbols per ISWA base (6 fills × 16 rotations): a chunk's file is named by its first base. */
const PER_BASE = 96;

export interface ChunkFace {
  family: string;
  /** File name in public/fonts/, e.g. 'line-15a.woff2'. */
  file: string;
  /** CSS unicode-range, e.g. 'U+F3C61-F3D80'. */
  unicodeRange: string;
}

/** Every chunk of both fonts, as it is registered. Example: chunkFaces()[0] → { family: 'SuttonSignWritingLine', file: 'line-100.woff2', unicodeRange: 'U+F0001-F00C0' } */
export function chunkFaces(): ChunkFace[] {
  const hex = (n: number) => n.toString(16).toUpperCase();
  return FACES.flatMap(([family, prefix, offset]) =>
    FONT_CHUNKS.map(([first, last]) => ({
      family,
      file: `${prefix}-${(Math.floor((first - 1) / PER_BASE) + 0x100).toString(16)}.woff2`,
      unicodeRange: `U+${hex(offset + first)}-${hex(offset + last)}`,
    })),
  );
}

let registered = false;

/** Registers the chunked faces once. Fetches nothing: a face loads when text in its range is laid
 * out or asked for (loadSignGlyphs). Resolves at once — nothing waits for every font. The app calls
 * it once the avatar has been drawn (first-view.ts), so no chunk competes with the avatar. */
export function loadSignWritingFonts(): Promise<void> {
  if (!registered) {
    registered = true;
    // public/fonts/ lies under the page's base in the app (and any dev server), beside the script
    // in the element's build (base './', as its avatars). The folder is named through a constant:
    // Vite would take a literal new URL('./fonts/', import.meta.url) for an asset of this source
    // folder (it resolved it to fonts.ts itself).
    const base = import.meta.env.BASE_URL.startsWith('/') ? new URL(`${import.meta.env.BASE_URL}${FONT_DIR}`, location.href) : new URL(FONT_DIR, import.meta.url);
    for (const face of chunkFaces()) document.fonts.add(new FontFace(face.family, `url(${new URL(face.file, base).href}) format('woff2')`, { unicodeRange: face.unicodeRange }));
  }
  return Promise.resolve();
}

/** The Line and Fill characters the signs are drawn with. */
function glyphText(signs: readonly Sign[]): [line: string, fill: string] {
  let line = '';
  let fill = '';
  for (const sign of signs)
    for (const s of sign.symbols) {
      line += ttf.symbolLine(s.key);
      fill += ttf.symbolFill(s.key);
    }
  return [line, fill];
}

const fontOf = (family: string) => `30px "${family}"`;

/** True when the signs' glyphs can be drawn now (their chunks are loaded). */
export function signGlyphsReady(signs: readonly Sign[]): boolean {
  if (!registered) return false;
  const text = glyphText(signs);
  return FACES.every(([family], i) => document.fonts.check(fontOf(family), text[i]));
}

/** Loads the chunks of the signs' glyphs (registering the faces if need be); rejects when a chunk
 * cannot be fetched. Example: await loadSignGlyphs([sign]); a canvas fillText then draws its symbols. */
export async function loadSignGlyphs(signs: readonly Sign[]): Promise<void> {
  await loadSignWritingFonts();
  const text = glyphText(signs);
  await Promise.all(FACES.map(([family], i) => document.fonts.load(fontOf(family), text[i])));
}
