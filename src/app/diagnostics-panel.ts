// The reading's report: the status line ("3 signs read, 1 problem") and the list of diagnostics,
// each a button that selects the place in the notation when it has an offset. Which diagnostics are
// listed and what the status says are plain functions (tests/unit/app/diagnostics-panel.test.ts).
// Messages may quote untrusted text: they reach the page as textContent only.
import { moreDiagnostic, type Diagnostic } from '../notation/index.ts';
import { NOT_KEPT } from './link.ts';

/** Diagnostics listed on the page; the rest are summed up in one closing "… and N more". */
export const SHOWN_DIAGNOSTICS = 200;

/** The first SHOWN_DIAGNOSTICS - 1 as they are, then one that counts the rest (their `more` included). */
export function shownDiagnostics(all: Diagnostic[], max = SHOWN_DIAGNOSTICS): Diagnostic[] {
  if (all.length <= max) return all;
  const hidden = all.slice(max - 1).reduce((n, d) => n + (d.more ?? 1), 0);
  return [...all.slice(0, max - 1), moreDiagnostic(hidden, max - 1)];
}

/** Example: readStatus(3, [error], false) → '3 signs read, 1 problem'. Errors count with their `more`. */
export function readStatus(signCount: number, diagnostics: Diagnostic[], notKept: boolean): string {
  const problems = diagnostics.reduce((n, d) => n + (d.severity === 'error' ? (d.more ?? 1) : 0), 0);
  return `${signCount} sign${signCount === 1 ? '' : 's'} read` + (problems ? `, ${problems} problem${problems === 1 ? '' : 's'}` : '') + (notKept ? `. ${NOT_KEPT}` : '');
}

/** Where a diagnostic points, as its list item starts: 'sign 2: line 3, column 1: '. */
export function diagnosticPlace(d: Diagnostic): string {
  return (d.sign !== undefined ? `sign ${d.sign + 1}: ` : '') + (d.line !== undefined ? `line ${d.line}, column ${d.column ?? 1}: ` : '');
}

/** Lists the diagnostics in `list`; one with an offset selects that character of `notation` on click. */
export function renderDiagnostics(list: HTMLUListElement, notation: HTMLTextAreaElement, all: Diagnostic[]): void {
  list.replaceChildren(
    ...shownDiagnostics(all).map((d) => {
      const item = list.ownerDocument.createElement('li');
      item.className = d.severity;
      const text = `${diagnosticPlace(d)}${d.message}`;
      if (d.offset !== undefined) {
        const offset = d.offset;
        const jump = list.ownerDocument.createElement('button');
        jump.type = 'button';
        jump.textContent = text;
        jump.addEventListener('click', () => {
          notation.focus();
          notation.setSelectionRange(offset, offset + 1);
        });
        item.append(jump);
      } else item.textContent = text;
      item.dataset.code = d.code;
      return item;
    }),
  );
}
