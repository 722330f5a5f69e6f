import { centredMax } from './box.ts';
import { Report } from './diagnostic.ts';
import { keyPrefixLength, keyProblem, splitKey } from './iswa.ts';
import { MAX_SYMBOLS_PER_SIGN, MAX_TEXT_LENGTH, tooLong } from './limits.ts';
import type { Lane, ParseResult, Sign, SignSymbol } from './types.ts';

/** FSW coordinates are three digits, but only 250–749 are in the sign space. */
export const COORD_MIN = 250;
export const COORD_MAX = 749;
const FIRST_PUNCTUATION = 0x387;

/** Reads an FSW text: signs with or without the `A…` sort prefix, lanes B/L/M/R, punctuation
 * written as a lone symbol, several signs separated by spaces. Never throws.
 * @example parseFsw('M518x529S14c20481x471 S38800464x496').signs
 *   // → [{ lane: 'M', max: [518, 529], symbols: [{ key: 'S14c20', base: 0x14c, fill: 2, rotation: 0, x: 481, y: 471 }] },
 *   //    { lane: 'M', max: [536, 504], symbols: [{ key: 'S38800', base: 0x388, fill: 0, rotation: 0, x: 464, y: 496 }] }] */
export function parseFsw(text: string): ParseResult {
  if (text.length > MAX_TEXT_LENGTH) return { signs: [], diagnostics: [tooLong(text.length)] };
  const report = new Report();
  const signs = readFsw(text, 0, text.length, report);
  return { signs, diagnostics: report.located(text) };
}

/** Reads the FSW in `source[from, to)` and reports at offsets into `source`, so that a caller
 * holding a larger document (an SPML term, an SWU transliteration) keeps its own positions.
 * @example readFsw('<term>M500x500</term>', 6, 14, report) // → [{ lane: 'M', max: [500, 500], symbols: [] }] */
export function readFsw(source: string, from: number, to: number, report: Report): Sign[] {
  return new FswScanner(source, from, to, report).text();
}

class FswScanner {
  private pos: number;

  constructor(
    private readonly src: string,
    from: number,
    private readonly end: number,
    private readonly report: Report,
  ) {
    this.pos = from;
  }

  text(): Sign[] {
    const signs: Sign[] = [];
    for (;;) {
      while (this.pos < this.end && isSpace(this.src.charCodeAt(this.pos))) this.pos++;
      if (this.pos >= this.end) return signs;
      const c = this.src[this.pos]!;
      const sign = c === 'A' || isLane(c) ? this.sign() : c === 'S' ? this.punctuation() : this.unexpected();
      if (sign) signs.push(sign);
      this.afterSign();
    }
  }

  private sign(): Sign | undefined {
    if (this.src[this.pos] === 'A') {
      this.pos++;
      while (this.src[this.pos] === 'S' && this.pos < this.end) {
        const at = this.pos;
        const key = this.key();
        if (key === undefined) return undefined;
        const problem = keyProblem(key);
        if (problem) this.report.error('symbol.invalid-key', `sort prefix symbol ${key}: ${problem}`, at);
      }
      if (!isLane(this.src[this.pos] ?? '') || this.pos >= this.end) {
        this.fail('a lane letter B, L, M or R after the sort prefix');
        return undefined;
      }
    }
    const lane = this.src[this.pos] as Lane;
    this.pos++;
    const boxAt = this.pos;
    const max = this.coord();
    if (!max) return undefined;
    if (!inRange(max[0]) || !inRange(max[1])) {
      this.report.error(
        'sign.box-range',
        `sign box corner ${max[0]}x${max[1]} is outside ${COORD_MIN}–${COORD_MAX}; clamped`,
        boxAt,
      );
      max[0] = clamp(max[0]);
      max[1] = clamp(max[1]);
    }
    const symbols: SignSymbol[] = [];
    let extra = 0;
    const extraAt = this.pos;
    while (this.pos < this.end && this.src[this.pos] === 'S') {
      const symbol = this.symbol();
      if (symbol === null) break;
      if (symbol && symbols.length < MAX_SYMBOLS_PER_SIGN) symbols.push(symbol);
      else if (symbol) extra++;
    }
    if (extra > 0) reportExtraSymbols(this.report, symbols.length + extra, extraAt);
    return { lane, max, symbols };
  }

  /** A lone spatial symbol: only punctuation (S387–S38b) may stand outside a sign box. */
  private punctuation(): Sign | undefined {
    const at = this.pos;
    const symbol = this.symbol();
    if (!symbol) return undefined;
    if (symbol.base < FIRST_PUNCTUATION) {
      this.report.error('sign.bare-symbol', `symbol ${symbol.key} outside a sign box; only punctuation S387–S38b may be`, at);
      return undefined;
    }
    // FSW centres a punctuation mark on 500,500, so its box corner mirrors its top-left corner.
    return { lane: 'M', max: centredMax([symbol]), symbols: [symbol] };
  }

  /** One spatial symbol `Sbbbfr` + `NNNxNNN`: undefined when it was read but is not valid (reported,
   * skipped), null when the text is broken here (reported, rest of the token skipped). */
  private symbol(): SignSymbol | undefined | null {
    const at = this.pos;
    const key = this.key();
    if (key === undefined) return null;
    const xy = this.coord();
    if (!xy) return null;
    const problem = keyProblem(key);
    if (problem) {
      this.report.error('symbol.invalid-key', `symbol ${key} is not an ISWA 2010 symbol: ${problem}`, at);
      return undefined;
    }
    const [x, y] = xy;
    if (!inRange(x) || !inRange(y)) {
      this.report.error('symbol.coordinate-range', `symbol ${key} at ${x}x${y} is outside ${COORD_MIN}–${COORD_MAX}`, at + 6);
      return undefined;
    }
    const { base, fill, rotation } = splitKey(key)!;
    return { key, base, fill, rotation, x, y };
  }

  /** `S` + base + fill + rotation, syntax only. */
  private key(): string | undefined {
    const key = this.src.slice(this.pos, Math.min(this.pos + 6, this.end));
    const i = keyPrefixLength(key);
    if (i < 6) {
      // the diagnostic points at the first offending character
      this.pos += i;
      this.fail('a symbol key like S14c20');
      return undefined;
    }
    this.pos += 6;
    return key;
  }

  /** `NNNxNNN`. */
  private coord(): [number, number] | undefined {
    const s = this.src;
    for (let i = 0; i < 7; i++) {
      const p = this.pos + i;
      const ok = p < this.end && (i === 3 ? s[p] === 'x' : isDigit(s.charCodeAt(p)));
      if (!ok) {
        this.pos = p;
        this.fail('a coordinate like 500x500');
        return undefined;
      }
    }
    const x = Number(s.slice(this.pos, this.pos + 3));
    const y = Number(s.slice(this.pos + 4, this.pos + 7));
    this.pos += 7;
    return [x, y];
  }

  /** Reports what was expected at `pos` (truncated when the text ends there) and skips the token. */
  private fail(expected: string): void {
    if (this.pos >= this.end) {
      this.report.error('sign.truncated', `text ends where ${expected} was expected`, this.end);
    } else {
      this.report.error('sign.malformed', `expected ${expected}, found '${this.src[this.pos]}'`, this.pos);
    }
    this.skipToken();
  }

  private unexpected(): undefined {
    this.report.error('sign.unexpected', `unexpected '${this.src[this.pos]}': a sign starts with A, B, L, M, R or S`, this.pos);
    this.skipToken();
    return undefined;
  }

  /** A sign ends at a space or where the next sign starts; a style string (`-C…`) is not read. */
  private afterSign(): void {
    if (this.pos >= this.end) return;
    const c = this.src[this.pos]!;
    if (isSpace(c.charCodeAt(0)) || c === 'A' || isLane(c) || c === 'S') return;
    if (c === '-') {
      this.report.warning('sign.style-ignored', 'style strings are not read', this.pos);
      this.skipToken();
      return;
    }
    this.unexpected();
  }

  private skipToken(): void {
    while (this.pos < this.end && !isSpace(this.src.charCodeAt(this.pos))) this.pos++;
  }
}

/** Reports a sign that held more than MAX_SYMBOLS_PER_SIGN symbols (the rest were left out). */
export function reportExtraSymbols(report: Report, count: number, offset: number): void {
  report.error('sign.too-many-symbols', `sign holds ${count} symbols; only the first ${MAX_SYMBOLS_PER_SIGN} are read`, offset);
}

function isLane(c: string): boolean {
  return c === 'B' || c === 'L' || c === 'M' || c === 'R';
}

function isSpace(code: number): boolean {
  return code === 32 || code === 9 || code === 10 || code === 13;
}

function isDigit(code: number): boolean {
  return code >= 48 && code <= 57;
}

function inRange(v: number): boolean {
  return v >= COORD_MIN && v <= COORD_MAX;
}

function clamp(v: number): number {
  return Math.min(COORD_MAX, Math.max(COORD_MIN, v));
}
