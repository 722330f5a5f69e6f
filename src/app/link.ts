// What the user typed, kept in two places: localStorage (under KEY, so it survives reloads) and the
// page's link (#text=… for words, #fsw=… for notation, so it can be shared). Plain logic over a
// Storage and a hash string: tests/unit/app/link.test.ts runs it without a page.

/** Which input the signs come from: the words (through the dictionaries) or the notation itself. */
export type Source = 'words' | 'notation';

const KEY = 'signwriting-avatar:';

export interface Store {
  get(k: string): string | null;
  /** False when storage is full or disabled: the text then stays only on the page. */
  set(k: string, v: string): boolean;
}

/** The page's storage under its own prefix; `storage` is a getter because reading `localStorage`
 * itself throws where storage is disabled. */
export function makeStore(storage: () => Pick<Storage, 'getItem' | 'setItem'>): Store {
  return {
    get: (k) => {
      try {
        return storage().getItem(KEY + k);
      } catch {
        return null;
      }
    },
    set: (k, v) => {
      try {
        storage().setItem(KEY + k, v);
        return true;
      } catch {
        return false;
      }
    },
  };
}

/** Longest #text=/#fsw= link the page writes, in characters: a link carries a short text; a longer
 * one lives only in storage, and the link is cleared so that a stale one never wins over it on
 * reload (about 330 Greek letters, 6 characters each once encoded). */
export const LINK_MAX = 2000;

/** Example: readLink('#text=hello') → { source: 'words', text: 'hello' }; null when the hash carries
 * neither #text= nor #fsw= (#text= wins when it carries both). */
export function readLink(hash: string): { source: Source; text: string } | null {
  const fields = new URLSearchParams(hash.slice(1));
  const words = fields.get('text');
  if (words !== null) return { source: 'words', text: words };
  const fsw = fields.get('fsw');
  return fsw !== null ? { source: 'notation', text: fsw } : null;
}

/** The hash that carries the current input, or null when it is longer than LINK_MAX. */
export function linkFor(source: Source, words: string, notation: string): string | null {
  const hash = source === 'words' ? `#text=${encodeURIComponent(words)}` : `#fsw=${encodeURIComponent(notation)}`;
  return hash.length <= LINK_MAX ? hash : null;
}

/** Where the page starts: a link wins over what was stored; with neither, a greeting in words.
 * `notation` is undefined when a #text= link leaves the notation box as the page wrote it. */
export function startingInput(hash: string, store: Store): { source: Source; words: string; notation?: string } {
  const link = readLink(hash);
  if (link?.source === 'words') return { source: 'words', words: link.text };
  if (link) return { source: 'notation', words: store.get('words') ?? '', notation: link.text };
  const source = (store.get('source') as Source | null) ?? 'words';
  return { source, words: store.get('words') ?? (source === 'words' ? 'hello my name' : ''), notation: store.get('notation') ?? DEFAULT_NOTATION };
}
const DEFAULT_NOTATION = 'M518x529S14c20481x471S27106503x489';

/** The status line while the last text could not be stored (until one can be again). */
export const NOT_KEPT = 'This text is too large for this browser to keep: it is lost on reload unless you save it (Save as FSW or SWML).';
