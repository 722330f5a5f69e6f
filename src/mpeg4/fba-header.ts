import type { Diagnostic } from '../diagnostic.ts';
import { lineAt, report, tokenAt, type FbaPosition } from './fba-diagnostics.ts';
import type { FbaLayout } from './fba-layout.ts';
import { nextToken, rewindLine, tokenBit, tokenInt, tokenText, type TextCursor } from './fba-text.ts';

/** Frame rate assumed when a file has no usable header, frames per second. */
export const DEFAULT_FRAME_RATE = 25;

/** The first line of a .bap/.fap file: `version name frameRate frameCount`. */
export interface FbaHeader {
  version: string;
  name: string;
  frameRate: number;
  /** Declared frame count; null when the header is missing or its count unreadable. */
  frameCount: number | null;
  /** Where the header is, for diagnostics about it; null when missing. */
  at: FbaPosition | null;
}

const VERSION = /^\d+\.\d+$/;

/**
 * The header assumed when a file has none: the layout's version, no name, the default frame rate.
 *
 * @example
 * const layout = fbaLayout({ kind: 'BAP', version: '3.1', versions: { '3.1': null }, maskLengths: [186], widths: [] });
 * blankHeader(layout);  // { version: '3.1', name: '', frameRate: 25, frameCount: null, at: null }
 */
export function blankHeader(layout: FbaLayout): FbaHeader {
  return { version: layout.version, name: '', frameRate: DEFAULT_FRAME_RATE, frameCount: null, at: null };
}

/**
 * Reads the header from the cursor's current line. When that line is a mask instead (no header), it
 * reports `missing-header`, rewinds the line and returns `consumed: false` so it is read as a mask.
 * Tokens between the version and the last two make up the name (names may contain spaces).
 *
 * @example
 * const layout = fbaLayout({ kind: 'BAP', version: '3.1', versions: { '3.1': null }, maskLengths: [186], widths: [] });
 * const c = textCursor('3.1 yes.bap 10 4'); nextLine(c);
 * readHeader(c, layout, []).header;
 * // { version: '3.1', name: 'yes.bap', frameRate: 10, frameCount: 4, at: { line: 1, column: 1, offset: 0 } }
 */
export function readHeader(
  c: TextCursor,
  layout: FbaLayout,
  diagnostics: Diagnostic[],
): { header: FbaHeader; consumed: boolean } {
  const header = blankHeader(layout);
  const tokens: { text: string; at: FbaPosition; int: number }[] = [];
  let bits = true;
  while (nextToken(c)) {
    bits &&= tokenBit(c) >= 0;
    tokens.push({ text: tokenText(c), at: tokenAt(c), int: tokenInt(c) });
  }
  if (bits && layout.maskLengths.includes(tokens.length)) {
    report(diagnostics, 'fba.missing-header', `no header line (version name frameRate frameCount) before the first ${layout.kind} mask`, lineAt(c));
    rewindLine(c);
    return { header, consumed: false };
  }
  header.at = lineAt(c);
  const [version, rate, count] = [tokens[0], tokens[tokens.length - 2], tokens[tokens.length - 1]];
  if (tokens.length < 3 || !version || !rate || !count) {
    report(diagnostics, 'fba.bad-header', `header needs 'version name frameRate frameCount', found ${tokens.length} token(s)`, header.at);
    return { header, consumed: true };
  }
  if (VERSION.test(version.text)) {
    header.version = version.text;
    const remark = layout.versions[version.text];
    if (remark === undefined) report(diagnostics, 'fba.unknown-version', `unknown ${layout.kind} version ${version.text}: read as ${layout.version}`, version.at);
    else if (remark !== null) report(diagnostics, 'fba.unconfirmed-unit', remark, version.at);
  } else {
    report(diagnostics, 'fba.bad-header', `version '${version.text}' is not a number like ${layout.version}`, version.at);
  }
  header.name = tokens.slice(1, -2).map((t) => t.text).join(' ');
  const frameRate = Number(rate.text);
  if (frameRate > 0 && Number.isFinite(frameRate)) header.frameRate = frameRate;
  else report(diagnostics, 'fba.bad-header', `frame rate '${rate.text}' is not a positive number: ${DEFAULT_FRAME_RATE} assumed`, rate.at);
  if (count.int >= 0) header.frameCount = count.int;
  else report(diagnostics, 'fba.bad-header', `frame count '${count.text}' is not a non-negative integer`, count.at);
  return { header, consumed: true };
}
