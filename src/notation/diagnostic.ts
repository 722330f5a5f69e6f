import type { Diagnostic, NotationDiagnosticCode } from '../diagnostic.ts';

/** Most diagnostics one read keeps: 50 MB of garbage would otherwise hold one message per token
 * (gigabytes). Past it, errors and warnings are only counted, and `located` ends the list with a
 * "… and N more" diagnostic. */
export const MAX_DIAGNOSTICS = 1000;

/** The list several reports (at different bases) share. */
interface Sink {
  list: Diagnostic[];
  /** Diagnostics past MAX_DIAGNOSTICS, counted, not kept. */
  dropped: number;
  /** Errors reported, kept or not. */
  errors: number;
}

/** Collects diagnostics with character offsets; line and column are added once at the end by
 * `located`, so readers that work on slices of a large document (SPML terms) stay cheap. */
export class Report {
  private readonly sink: Sink;

  /** @param base added to every offset, for text read out of a larger document. */
  constructor(
    sink?: Sink,
    private readonly base = 0,
  ) {
    this.sink = sink ?? { list: [], dropped: 0, errors: 0 };
  }

  /** The diagnostics kept so far (at most MAX_DIAGNOSTICS), without line and column. */
  get diagnostics(): readonly Diagnostic[] {
    return this.sink.list;
  }

  /** Errors reported so far, including those past the cap: a reader can tell whether a part of
   * its input read cleanly by comparing this before and after. */
  get errorCount(): number {
    return this.sink.errors;
  }

  error(code: NotationDiagnosticCode, message: string, offset: number): void {
    this.sink.errors++;
    this.push({ severity: 'error', code, message, offset: offset + this.base });
  }

  warning(code: NotationDiagnosticCode, message: string, offset: number): void {
    this.push({ severity: 'warning', code, message, offset: offset + this.base });
  }

  /** A report into the same list whose offsets count from `base`. */
  at(base: number): Report {
    return new Report(this.sink, this.base + base);
  }

  /** The diagnostics with line and column in `text`, ending with a `diagnostics.more` entry when
   * some were dropped at the cap. `offsetIn` maps an offset of the text read to one in `text`
   * (SWU is read as its FSW transliteration).
   * @example report.located('ab\ncd') // → [{ …, offset: 4, line: 2, column: 2 }] */
  located(text: string, offsetIn?: (offset: number) => number): Diagnostic[] {
    const list = offsetIn ? this.sink.list.map((d) => ({ ...d, offset: offsetIn(d.offset ?? 0) })) : this.sink.list;
    const out = locate(text, list);
    if (this.sink.dropped > 0) out.push(moreDiagnostic(this.sink.dropped));
    return out;
  }

  private push(d: Diagnostic): void {
    if (this.sink.list.length < MAX_DIAGNOSTICS) this.sink.list.push(d);
    else this.sink.dropped++;
  }
}

/** The closing "… and N more" of a list cut after `listed` diagnostics.
 * @example moreDiagnostic(5, 1000).message // → '… and 5 more problems (only the first 1000 are listed)' */
export function moreDiagnostic(dropped: number, listed = MAX_DIAGNOSTICS): Diagnostic {
  return { severity: 'error', code: 'diagnostics.more', message: `… and ${dropped} more problem${dropped === 1 ? '' : 's'} (only the first ${listed} are listed)`, more: dropped };
}

/** Adds 1-based line and column to every diagnostic that has an offset into `text`.
 * @example locate('ab\ncd', [{ severity: 'error', code: 'sign.malformed', message: 'm', offset: 4 }])
 *   // → [{ severity: 'error', code: 'sign.malformed', message: 'm', offset: 4, line: 2, column: 2 }] */
export function locate(text: string, diagnostics: readonly Diagnostic[]): Diagnostic[] {
  if (!diagnostics.some((d) => d.offset !== undefined)) return [...diagnostics];
  const starts = [0];
  for (let i = text.indexOf('\n'); i !== -1; i = text.indexOf('\n', i + 1)) starts.push(i + 1);
  return diagnostics.map((d) => {
    if (d.offset === undefined) return d;
    // binary search for the last line start <= offset
    let lo = 0;
    let hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= d.offset) lo = mid;
      else hi = mid - 1;
    }
    return { ...d, line: lo + 1, column: d.offset - starts[lo]! + 1 };
  });
}
