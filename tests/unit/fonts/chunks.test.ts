// The WOFF2 chunks of public/fonts/ (scripts/fonts/split.py) against the two TTFs they come from:
// together they map every code point of each font's cmap exactly once, each to a chunk of the same
// family whose registered unicode-range (fonts.ts chunkFaces) holds it, and each chunk holds every
// code point of the font inside its range. The files are read as they ship: WOFF2's table stream is
// Brotli (node:zlib), its cmap is stored untransformed. No chunk has an empty glyf table, which
// the browser would refuse.
import { readdirSync, readFileSync } from 'node:fs';
import { brotliDecompressSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { chunkFaces } from '../../../src/app/fonts.ts';

const TTF_DIR = 'node_modules/@sutton-signwriting/font-ttf/font';
const CHUNK_DIR = 'public/fonts';

/** Code points of a cmap table (its format 12 subtable: the symbols are beyond the BMP). */
function cmapCodePoints(cmap: DataView): number[] {
  const count = cmap.getUint16(2);
  for (let i = 0; i < count; i++) {
    const offset = cmap.getUint32(4 + i * 8 + 4);
    if (cmap.getUint16(offset) !== 12) continue;
    const groups = cmap.getUint32(offset + 12);
    const points: number[] = [];
    for (let g = 0; g < groups; g++) {
      const start = cmap.getUint32(offset + 16 + g * 12);
      const end = cmap.getUint32(offset + 16 + g * 12 + 4);
      for (let cp = start; cp <= end; cp++) points.push(cp);
    }
    return points;
  }
  throw new Error('no format 12 cmap subtable');
}

function ttfCmap(bytes: Buffer): DataView {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  for (let i = 0; i < view.getUint16(4); i++) {
    const entry = 12 + i * 16;
    if (bytes.toString('latin1', entry, entry + 4) === 'cmap') return new DataView(bytes.buffer, bytes.byteOffset + view.getUint32(entry + 8), view.getUint32(entry + 12));
  }
  throw new Error('no cmap table');
}

/** WOFF2 2.0 §5: a table directory of known-tag indices and UIntBase128 lengths, then one Brotli
 * stream. Gives the cmap and how many glyphs have an outline (from the transformed glyf's contour
 * counts, §5.1: its 36-byte header, then one int16 per glyph). */
function woff2Tables(bytes: Buffer): { cmap: DataView; outlines: number } {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.toString('latin1', 0, 4) !== 'wOF2') throw new Error('not WOFF2');
  const tables = view.getUint16(12);
  const compressed = view.getUint32(20);
  let p = 48;
  const base128 = () => {
    let value = 0;
    for (;;) {
      const b = view.getUint8(p++);
      value = value * 128 + (b & 0x7f);
      if (!(b & 0x80)) return value;
    }
  };
  let at = 0;
  let cmap: [number, number] | undefined;
  let glyf: number | undefined;
  for (let i = 0; i < tables; i++) {
    const flags = view.getUint8(p++);
    const tag = flags & 0x3f;
    if (tag === 0x3f) p += 4;
    const version = flags >> 6;
    const length = base128();
    // glyf (10) and loca (11) are transformed at version 0, every other table at a non-zero one
    const transformed = tag === 10 || tag === 11 ? version === 0 : version !== 0;
    const stored = transformed ? base128() : length;
    if (tag === 0) cmap = [at, length];
    if (tag === 10 && transformed) glyf = at;
    at += stored;
  }
  if (!cmap) throw new Error('no cmap table');
  const stream = brotliDecompressSync(bytes.subarray(p, p + compressed));
  if (glyf === undefined) throw new Error('no transformed glyf table');
  const glyphs = new DataView(stream.buffer, stream.byteOffset + glyf);
  let outlines = 0;
  for (let g = 0; g < glyphs.getUint16(4); g++) if (glyphs.getInt16(36 + g * 2) !== 0) outlines++;
  return { cmap: new DataView(stream.buffer, stream.byteOffset + cmap[0], cmap[1]), outlines };
}

const range = (unicodeRange: string) => {
  const m = /^U\+([0-9A-F]+)-([0-9A-F]+)$/.exec(unicodeRange);
  if (!m) throw new Error(`unicode-range ${unicodeRange}`);
  return [parseInt(m[1]!, 16), parseInt(m[2]!, 16)] as const;
};

describe('SignWriting font chunks', () => {
  const faces = chunkFaces();

  it('are the files in public/fonts, one per registered face', () => {
    expect(readdirSync(CHUNK_DIR).filter((f) => f.endsWith('.woff2')).sort()).toEqual(faces.map((f) => f.file).sort());
  });

  for (const [family, ttf] of [
    ['SuttonSignWritingLine', 'SuttonSignWritingLine.ttf'],
    ['SuttonSignWritingFill', 'SuttonSignWritingFill.ttf'],
  ] as const)
    it(`${family}: every glyph of ${ttf} is in exactly one chunk, the one whose unicode-range holds it`, () => {
      const full = cmapCodePoints(ttfCmap(readFileSync(`${TTF_DIR}/${ttf}`)));
      const mine = faces.filter((f) => f.family === family);
      const seen = new Map<number, string>();
      const twice: string[] = [];
      const outside: string[] = [];
      const empty: string[] = [];
      for (const face of mine) {
        const [lo, hi] = range(face.unicodeRange);
        const { cmap, outlines } = woff2Tables(readFileSync(`${CHUNK_DIR}/${face.file}`));
        // the browser's sanitizer (OTS) refuses a font whose glyf table comes out empty
        if (outlines === 0) empty.push(face.file);
        const points = cmapCodePoints(cmap);
        for (const cp of points) {
          if (seen.has(cp)) twice.push(`U+${cp.toString(16)} in ${seen.get(cp)} and ${face.file}`);
          seen.set(cp, face.file);
          if (cp < lo || cp > hi) outside.push(`U+${cp.toString(16)} in ${face.file} (${face.unicodeRange})`);
        }
        // the chunk holds every glyph of the font in its range
        expect(points, face.file).toEqual(full.filter((cp) => cp >= lo && cp <= hi));
      }
      expect(empty).toEqual([]);
      expect(twice).toEqual([]);
      expect(outside).toEqual([]);
      expect([...seen.keys()].sort((a, b) => a - b)).toEqual(full);
      // the ranges of one family do not overlap: a code point is fetched from one chunk only
      const ranges = mine.map((f) => range(f.unicodeRange)).sort((a, b) => a[0] - b[0]);
      for (let i = 1; i < ranges.length; i++) expect(ranges[i]![0]).toBeGreaterThan(ranges[i - 1]![1]);
    });
});
