#!/usr/bin/env python3
"""Splits the SignWriting Line and Fill fonts into WOFF2 chunks by symbol range (npm run build:fonts).

Source: @sutton-signwriting/font-ttf's SuttonSignWritingLine.ttf and SuttonSignWritingFill.ttf
(node_modules). A symbol's 16-bit id (font-ttf's key2id, 1-based) is drawn by the Line font at
U+F0000 + id and by the Fill font at U+100000 + id; the ids of ISWA base B (0x100-0x38b) are
(B - 0x100) * 96 + 1 ... + 96 (6 fills x 16 rotations). A chunk is a run of whole bases inside one
ISWA category (hands, movement, dynamics, head, body, location, punctuation), closed once its Line
glyphs reach BUDGET bytes of outline data: a sign's few bases then pull a few small files, and both
fonts use the same id ranges so a symbol's line and fill arrive together.

Writes public/fonts/{line,fill}-<first base, hex>.woff2 (served as they are) and
src/app/font-chunks.ts (the ranges), replacing what was there. Needs fontTools and brotli (pip install fonttools brotli); the output is
committed, so building or testing the app needs no Python.
"""
from pathlib import Path
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = Path(__file__).resolve().parents[2]
FONTS = ROOT / 'node_modules/@sutton-signwriting/font-ttf/font'
OUT = ROOT / 'public/fonts'
TABLE = ROOT / 'src/app/font-chunks.ts'
FACES = (('line', 'SuttonSignWritingLine.ttf', 0xF0000), ('fill', 'SuttonSignWritingFill.ttf', 0x100000))
# ISWA 2010 categories by base (first, last), from @sutton-signwriting/core's symbol ranges.
CATEGORIES = ((0x100, 0x204), (0x205, 0x2F6), (0x2F7, 0x2FE), (0x2FF, 0x36C), (0x36D, 0x375), (0x376, 0x37E), (0x37F, 0x38B))
PER_BASE = 96
# Bytes of Line outline data (glyf) per chunk before it is closed: 16 kB is about one hand base,
# about 4 kB once WOFF2 compresses it.
BUDGET = int(sys.argv[1]) if len(sys.argv) > 1 else 16_000


def base_ids(base):
    first = (base - 0x100) * PER_BASE + 1
    return first, first + PER_BASE - 1


def outline_bytes(font, offset):
    """Glyf bytes per base of a font, from its loca offsets."""
    loca = font['loca']
    index = {name: i for i, name in enumerate(font.getGlyphOrder())}
    sizes = {}
    for cp, name in font.getBestCmap().items():
        base = (cp - offset - 1) // PER_BASE + 0x100
        i = index[name]
        sizes[base] = sizes.get(base, 0) + loca[i + 1] - loca[i]
    return sizes


def chunk_bases(sizes):
    """(first base, last base) runs inside each category, each closed at BUDGET bytes."""
    runs = []
    for first, last in CATEGORIES:
        start, total = first, 0
        for base in range(first, last + 1):
            total += sizes.get(base, 0)
            if total >= BUDGET or base == last:
                runs.append((start, base))
                start, total = base + 1, 0
    return runs


def main():
    fonts = {name: TTFont(FONTS / file) for name, file, _ in FACES}
    runs = chunk_bases(outline_bytes(fonts['line'], FACES[0][2]))
    OUT.mkdir(parents=True, exist_ok=True)
    for stale in OUT.glob('*.woff2'):
        stale.unlink()
    options = subset.Options()
    options.flavor = 'woff2'
    options.layout_features = ['*']
    options.name_IDs = ['*']
    options.notdef_outline = True  # the same .notdef as the full font
    totals = {}
    for name, file, offset in FACES:
        full = fonts[name]
        cmap = full.getBestCmap()
        loca = full['loca']
        index = {g: i for i, g in enumerate(full.getGlyphOrder())}
        outline = lambda g: loca[index[g] + 1] - loca[index[g]]
        # The browser's font sanitizer (OTS) rejects a font whose glyf table is empty, as a chunk of
        # fills that are all blank (a head's circle has none) would be: such a chunk also keeps the
        # font's smallest outline, mapped to no character, so it is never drawn.
        filler = min((g for g in full.getGlyphOrder() if outline(g) > 0), key=outline)
        for first, last in runs:
            lo, hi = base_ids(first)[0] + offset, base_ids(last)[1] + offset
            unicodes = [cp for cp in cmap if lo <= cp <= hi]
            blank = sum(outline(cmap[cp]) for cp in unicodes) + outline('.notdef') == 0
            # the full font's head box (the browser's font bounds) and date: same rendering, and the
            # same files from the same font
            font = TTFont(FONTS / file, recalcBBoxes=False, recalcTimestamp=False)
            subsetter = subset.Subsetter(options)
            subsetter.populate(unicodes=unicodes, glyphs=[filler] if blank else [])
            subsetter.subset(font)
            if blank:  # the filler keeps no character of its own
                for table in font['cmap'].tables:
                    table.cmap = {cp: g for cp, g in table.cmap.items() if lo <= cp <= hi}
            path = OUT / f'{name}-{first:03x}.woff2'
            font.flavor = 'woff2'
            font.save(path)
            totals[name] = totals.get(name, 0) + path.stat().st_size
    rows = '\n'.join(f'  [0x{base_ids(first)[0]:04x}, 0x{base_ids(last)[1]:04x}], // S{first:03x}-S{last:03x}' for first, last in runs)
    TABLE.write_text(
        '// Generated by scripts/fonts/split.py (npm run build:fonts) from @sutton-signwriting/font-ttf\'s\n'
        '// SuttonSignWritingLine.ttf and SuttonSignWritingFill.ttf: do not edit.\n'
        '// Row: [first, last] symbol id (font-ttf key2id, 1-based, inclusive) of one chunk. The chunk\n'
        '// public/fonts/line-<b>.woff2 holds the Line glyphs U+F0000 + id and fill-<b>.woff2 the Fill glyphs\n'
        '// U+100000 + id of those ids, <b> being the first ISWA base in hex, (first - 1) / 96 + 0x100.\n'
        'export const FONT_CHUNKS: readonly (readonly [first: number, last: number])[] = [\n'
        f'{rows}\n'
        '];\n'
    )
    print(f'{len(runs)} chunks per font; WOFF2 bytes: ' + ', '.join(f'{k} {v}' for k, v in totals.items()))


if __name__ == '__main__':
    main()
