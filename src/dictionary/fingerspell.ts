import type { Diagnostic } from '../diagnostic.ts';
import { normalizeKey } from './normalize.ts';

/** A manual alphabet: the sign of each letter (and digit, where the language has them). */
export interface Alphabet {
  /** ISO 639-3 sign language code, e.g. 'ase'. */
  language: string;
  /** Normalized character (see normalizeKey: lower case, no accents) → FSW. */
  letters: ReadonlyMap<string, string>;
}

/** How long each letter is held. Deaf viewers often ask for longer holds than a hearing default. */
export type Hold = { seconds: number } | { frames: number };

export interface FingerspellOptions {
  /** Per-letter hold; default 0.4 s. */
  hold?: Hold;
  /** Frames per second used to turn seconds into frames and back; default 25 (the MPEG-4 BAP rate). */
  frameRate?: number;
}

export interface SpelledLetter {
  /** The character as typed. */
  char: string;
  fsw: string;
  holdSeconds: number;
  holdFrames: number;
  /** Offset of the character in the word. */
  offset: number;
}

export interface Fingerspelling {
  letters: SpelledLetter[];
  diagnostics: Diagnostic[];
}

const DEFAULT_HOLD_SECONDS = 0.4;
const DEFAULT_FRAME_RATE = 25;

/** Spells a word letter by letter with the alphabet of the chosen language. Characters the alphabet
 * lacks (a digit in an alphabet without digits, a letter of another script) are skipped with a
 * warning, never thrown; spaces and hyphens are skipped silently.
 * @example fingerspell('Ab', ase, { hold: { seconds: 0.5 } }).letters.map((l) => [l.char, l.holdFrames])
 * // → [['A', 13], ['b', 13]]   (0.5 s at 25 fps, rounded)
 * @example fingerspell('a7', gss).diagnostics[0]?.code // → 'fingerspell.unknown-character' */
export function fingerspell(word: string, alphabet: Alphabet, options: FingerspellOptions = {}): Fingerspelling {
  const frameRate = options.frameRate ?? DEFAULT_FRAME_RATE;
  const hold = options.hold ?? { seconds: DEFAULT_HOLD_SECONDS };
  const holdFrames = 'frames' in hold ? Math.max(1, Math.round(hold.frames)) : Math.max(1, Math.round(hold.seconds * frameRate));
  const holdSeconds = 'frames' in hold ? holdFrames / frameRate : hold.seconds;
  const letters: SpelledLetter[] = [];
  const diagnostics: Diagnostic[] = [];
  let offset = 0;
  for (const char of word) {
    const key = normalizeKey(char);
    const fsw = alphabet.letters.get(key);
    if (fsw !== undefined) letters.push({ char, fsw, holdSeconds, holdFrames, offset });
    else if (key.length > 0 || !/[\s\-_]/u.test(char))
      diagnostics.push({
        severity: 'warning',
        code: 'fingerspell.unknown-character',
        message: `'${char}' has no sign in the ${alphabet.language} manual alphabet; skipped`,
        offset,
      });
    offset += char.length;
  }
  return { letters, diagnostics };
}
