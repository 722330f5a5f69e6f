import type { Diagnostic } from '../diagnostic.ts';

// Limits on what one read may cost, so that any input, of any size, is read or refused in time and
// memory proportional to a limit rather than to the input.

/** Most symbols one sign may hold. The largest sign in the SignPuddle ASL dictionary (sgn4.spml,
 * 12,208 entries) has 41; synthesis costs 20 frames per hand symbol, so 16,000 symbols in one sign
 * meant 320,004 frames. Symbols past the limit are reported and left out. */
export const MAX_SYMBOLS_PER_SIGN = 128;

/** Longest FSW or SWU text in characters (UTF-16 code units): 2.7× the whole ASL dictionary written
 * as one FSW text (~740,000 characters). Longer texts are refused with one diagnostic. */
export const MAX_TEXT_LENGTH = 2_000_000;

/** The diagnostic for a text over MAX_TEXT_LENGTH. */
export function tooLong(length: number): Diagnostic {
  return { severity: 'error', code: 'text.too-large', message: `text has ${length} characters; the limit is ${MAX_TEXT_LENGTH}`, offset: 0, line: 1, column: 1 };
}
