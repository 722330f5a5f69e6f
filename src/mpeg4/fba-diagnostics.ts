import { FBA_DIAGNOSTICS, type Diagnostic, type FbaDiagnosticCode } from '../diagnostic.ts';
import { tokenColumn, type TextCursor } from './fba-text.ts';

/** Where a diagnostic points: 1-based line and column, 0-based offset into the text. */
export interface FbaPosition {
  line: number;
  column: number;
  offset: number;
}

/**
 * The position of the cursor's current token.
 *
 * @example
 * const c = textCursor('a\n0 x'); nextLine(c); nextLine(c); nextToken(c); nextToken(c);
 * tokenAt(c);  // { line: 2, column: 3, offset: 4 }
 */
export function tokenAt(c: TextCursor): FbaPosition {
  return { line: c.line, column: tokenColumn(c), offset: c.tokStart };
}

/**
 * The position of the current line's first content character.
 *
 * @example
 * const c = textCursor('\n  1 0'); nextLine(c);
 * lineAt(c);  // { line: 2, column: 3, offset: 3 }
 */
export function lineAt(c: TextCursor): FbaPosition {
  return { line: c.line, column: c.start - c.lineStart + 1, offset: c.start };
}

/**
 * Adds a diagnostic with the code's severity (or `severity` when given).
 *
 * @example
 * const out: Diagnostic[] = [];
 * report(out, 'fba.frame-count', 'header says 4 frames, file has 3', { line: 1, column: 1, offset: 0 });
 * out[0];  // { severity: 'error', code: 'fba.frame-count', message: 'header says 4 frames, file has 3', line: 1, column: 1, offset: 0 }
 */
export function report(
  out: Diagnostic[],
  code: FbaDiagnosticCode,
  message: string,
  at: FbaPosition,
  severity: Diagnostic['severity'] = FBA_DIAGNOSTICS[code],
): void {
  out.push({ severity, code, message, line: at.line, column: at.column, offset: at.offset });
}
