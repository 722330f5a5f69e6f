// What the word choices wrote into the notation box, sign by sign: the notation text, and for each
// sign its gloss (FSW has none), how long a fingerspelled letter is held and its role. The reading
// of the box gets these only while the box still holds exactly that text: once the user edits the
// notation, its signs are the user's and carry no word's gloss. Plain data and functions
// (tests/unit/app/written-words.test.ts).
import type { Choice, ChosenSign } from './words.ts';

export interface WrittenWords {
  /** The notation the choices wrote: the chosen signs' FSW, separated by spaces. */
  text: string;
  glosses: string[];
  /** Frames a fingerspelled letter is held; undefined for a dictionary sign. */
  holds: (number | undefined)[];
  roles: ('letter' | undefined)[];
}

/** Nothing written yet: no text matches it but the empty one, which has no signs. */
export const NOTHING_WRITTEN: WrittenWords = { text: '', glosses: [], holds: [], roles: [] };

/** Example: writtenWords([{ fsw: 'M1', gloss: 'hello' }, { fsw: 'M2', gloss: 'A', holdFrames: 10, role: 'letter' }])
 * → { text: 'M1 M2', glosses: ['hello', 'A'], holds: [undefined, 10], roles: [undefined, 'letter'] } */
export function writtenWords(chosen: readonly ChosenSign[]): WrittenWords {
  return { text: chosen.map((c) => c.fsw).join(' '), glosses: chosen.map((c) => c.gloss), holds: chosen.map((c) => c.holdFrames), roles: chosen.map((c) => c.role) };
}

/** The words' glosses for the signs read from `text`, when `text` is what the words wrote; the
 * engine's animate request gives them to the signs (a gloss the notation itself carries wins). */
export function writtenGlosses(text: string, written: WrittenWords): string[] | undefined {
  return text === written.text ? written.glosses : undefined;
}

/** The synthesis options the words add while the box holds their text: letters held as long as the
 * viewer asked, at the spelling place; none once the notation was edited. */
export function writtenOptions(text: string, written: WrittenWords): { holds?: (number | undefined)[]; roles?: ('letter' | undefined)[] } {
  return text === written.text ? { holds: written.holds, roles: written.roles } : {};
}

/** The choices kept in storage (JSON by term); anything that is not such an object gives none. */
export function storedChoices(json: string | null): Record<string, Choice> {
  try {
    const value: unknown = JSON.parse(json ?? '{}');
    return value !== null && typeof value === 'object' && !Array.isArray(value) ? (value as Record<string, Choice>) : {};
  } catch {
    return {};
  }
}
