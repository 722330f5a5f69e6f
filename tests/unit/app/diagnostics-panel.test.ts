// The reading's status line and which diagnostics are listed, without the page.
import { describe, expect, it } from 'vitest';
import type { Diagnostic } from '../../../src/notation/index.ts';
import { diagnosticPlace, readStatus, shownDiagnostics } from '../../../src/app/diagnostics-panel.ts';
import { NOT_KEPT } from '../../../src/app/link.ts';

const error = (n: number, more?: number): Diagnostic => ({ severity: 'error', code: 'sign.malformed', message: `bad ${n}`, ...(more ? { more } : {}) });
const warning: Diagnostic = { severity: 'warning', code: 'sign.malformed', message: 'odd' };

describe('readStatus', () => {
  it('counts signs and errors (with their more), not warnings', () => {
    expect(readStatus(1, [], false)).toBe('1 sign read');
    expect(readStatus(3, [error(1), warning], false)).toBe('3 signs read, 1 problem');
    expect(readStatus(0, [error(1), error(2, 5)], false)).toBe('0 signs read, 6 problems');
  });
  it('says the text could not be kept while it cannot', () => {
    expect(readStatus(2, [], true)).toBe(`2 signs read. ${NOT_KEPT}`);
  });
});

describe('shownDiagnostics', () => {
  it('lists up to the limit as they are', () => {
    const all = [error(1), error(2), error(3)];
    expect(shownDiagnostics(all, 3)).toBe(all);
  });
  it('beyond it, keeps limit - 1 and sums the rest (their more included) in one closing entry', () => {
    const shown = shownDiagnostics([error(1), error(2), error(3), error(4, 10)], 3);
    expect(shown.slice(0, 2).map((d) => d.message)).toEqual(['bad 1', 'bad 2']);
    expect(shown).toHaveLength(3);
    expect(shown[2]).toMatchObject({ code: 'diagnostics.more', more: 11 });
    expect(readStatus(4, shown, false)).toBe('4 signs read, 13 problems');
  });
});

describe('diagnosticPlace', () => {
  it('names the sign (1-based) and the line and column', () => {
    expect(diagnosticPlace({ ...error(1), sign: 1, line: 3, column: 7 })).toBe('sign 2: line 3, column 7: ');
    expect(diagnosticPlace({ ...error(1), line: 3 })).toBe('line 3, column 1: ');
    expect(diagnosticPlace(error(1))).toBe('');
  });
});
