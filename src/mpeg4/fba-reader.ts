import type { Diagnostic } from '../diagnostic.ts';
import { lineAt, report, tokenAt } from './fba-diagnostics.ts';
import { blankHeader, readHeader, type FbaHeader } from './fba-header.ts';
import type { FbaLayout } from './fba-layout.ts';
import { nextLine, nextToken, textCursor, tokenBit, tokenInt, tokenText, type TextCursor } from './fba-text.ts';

/**
 * Receives each frame as it is read. `mask[i]` is the frame's mask bit of parameter i (id i+1);
 * `ok[i]` is 1 where all its tokens parsed, and they are then at `values[layout.offsets[i]…]`.
 * The arrays are scratch, reused for every frame.
 */
export type FbaFrameSink = (frame: number, mask: Uint8Array, ok: Uint8Array, values: Int32Array) => void;

/** Largest 32-bit integer: the range of BAP/FAP values. */
const INT32_MAX = 2147483647;

/**
 * Reads a .bap/.fap text: header, then mask line and value line per frame. Never throws on text;
 * every problem becomes a located diagnostic and reading goes on with the next line.
 *
 * @example
 * const layout = fbaLayout({ kind: 'FAP', version: '2.1', versions: { '2.1': null }, maskLengths: [3], widths: [4, 6, 1] });
 * const seen: number[] = [];
 * readFba('2.1 a.fap 25 1\n0 0 1\n0 5\n', layout, (frame, mask, ok, values) => seen.push(values[10] ?? 0));
 * // → { header: { version: '2.1', name: 'a.fap', frameRate: 25, frameCount: 1, at: … }, frames: 1, diagnostics: [] }
 * seen;  // [5]
 */
export function readFba(
  text: string,
  layout: FbaLayout,
  sink: FbaFrameSink,
): { header: FbaHeader; frames: number; diagnostics: Diagnostic[] } {
  const diagnostics: Diagnostic[] = [];
  const c = textCursor(text);
  const params = layout.widths.length;
  const mask = new Uint8Array(params);
  const ok = new Uint8Array(params);
  const values = new Int32Array(layout.valueTokens);
  let have = nextLine(c);
  if (!have) {
    report(diagnostics, 'fba.missing-header', 'empty file: no header line (version name frameRate frameCount)', { line: 1, column: 1, offset: 0 });
    return { header: blankHeader(layout), frames: 0, diagnostics };
  }
  const { header, consumed } = readHeader(c, layout, diagnostics);
  if (consumed) have = nextLine(c);
  let frames = 0;
  for (; have; have = nextLine(c)) {
    readMask(c, layout, mask, diagnostics);
    // Primitives, not a position object: nothing is allocated per frame unless there is a problem.
    const maskLine = c.line;
    const maskColumn = c.start - c.lineStart + 1;
    const maskOffset = c.start;
    if (!nextLine(c)) {
      report(diagnostics, 'fba.missing-values', `mask line of frame ${frames} has no value line`, { line: maskLine, column: maskColumn, offset: maskOffset });
      break;
    }
    readValues(c, layout, frames, mask, ok, values, diagnostics);
    sink(frames, mask, ok, values);
    frames++;
  }
  if (header.frameCount !== null && header.at && header.frameCount !== frames) {
    report(diagnostics, 'fba.frame-count', `header declares ${header.frameCount} frame(s), the file has ${frames}`, header.at);
  }
  return { header, frames, diagnostics };
}

function readMask(c: TextCursor, layout: FbaLayout, mask: Uint8Array, diagnostics: Diagnostic[]): void {
  let count = 0;
  while (nextToken(c)) {
    const bit = tokenBit(c);
    if (bit < 0) report(diagnostics, 'fba.mask-token', `mask token '${tokenText(c)}' is not 0 or 1: read as 0`, tokenAt(c));
    if (count < mask.length) mask[count] = bit > 0 ? 1 : 0;
    count++;
  }
  mask.fill(0, Math.min(count, mask.length));
  if (!layout.maskLengths.includes(count)) {
    const expected = layout.maskLengths.join(' or ');
    report(diagnostics, 'fba.mask-length', `${layout.kind} mask has ${count} token(s), expected ${expected}`, lineAt(c));
  }
}

function readValues(
  c: TextCursor,
  layout: FbaLayout,
  frame: number,
  mask: Uint8Array,
  ok: Uint8Array,
  values: Int32Array,
  diagnostics: Diagnostic[],
): void {
  nextToken(c);
  const number = tokenInt(c);
  if (number !== frame) report(diagnostics, 'fba.frame-number', `frame number '${tokenText(c)}', expected ${frame}`, tokenAt(c));
  let expected = 1;
  let found = 1;
  for (let i = 0; i < mask.length; i++) {
    ok[i] = mask[i] ?? 0;
    if (!mask[i]) continue;
    const width = layout.widths[i] ?? 1;
    const offset = layout.offsets[i] ?? 0;
    expected += width;
    for (let k = 0; k < width; k++) {
      if (!nextToken(c)) {
        ok[i] = 0;
        continue;
      }
      found++;
      const value = readInt(c, diagnostics);
      if (Number.isNaN(value)) ok[i] = 0;
      else values[offset + k] = value;
      const limit = layout.limits?.[offset + k];
      if (limit && (value < limit[0] || value > limit[1])) {
        report(diagnostics, 'fba.value-range', `${layout.kind} ${i + 1} value ${value} is outside ${limit[0]}–${limit[1]}`, tokenAt(c));
      }
    }
  }
  while (nextToken(c)) found++;
  if (found !== expected) {
    report(diagnostics, 'fba.value-count', `value line of frame ${frame} has ${found} token(s), its mask asks for ${expected} (frame number + values)`, lineAt(c));
  }
}

/** The current token as an integer; a finite decimal is rounded with a warning; NaN (reported) otherwise. */
function readInt(c: TextCursor, diagnostics: Diagnostic[]): number {
  const value = tokenInt(c);
  if (!Number.isNaN(value)) return value;
  const text = tokenText(c);
  const number = Number(text);
  if (Number.isFinite(number) && Math.abs(number) <= INT32_MAX) {
    const rounded = Math.round(number);
    report(diagnostics, 'fba.not-integer', `value '${text}' is not an integer: rounded to ${rounded}`, tokenAt(c), 'warning');
    return rounded;
  }
  report(diagnostics, 'fba.not-integer', `value '${text}' is not a 32-bit integer: the parameter keeps its last value`, tokenAt(c));
  return NaN;
}
