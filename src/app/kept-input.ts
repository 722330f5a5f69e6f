// Keeps what the user typed after each change: the source and both boxes in storage, and the link
// (#text=… or #fsw=…, link.ts) in the address bar. When storage refuses (full or disabled) the page
// says once that the text is not kept, and again only after it could be kept in between.
// tests/unit/app/kept-input.test.ts runs it over a fake storage.
import { linkFor, NOT_KEPT, type Source, type Store } from './link.ts';

export interface KeptInput {
  /** Stores the input for `source` and writes its link. */
  keep(source: Source): void;
  /** True while the last input could not be stored. */
  readonly notKept: boolean;
}

/** `showLink(null)` when the input is too long for a link: the page then drops its hash. */
export function keptInput(store: Store, boxes: { words: { value: string }; notation: { value: string } }, showLink: (hash: string | null) => void, say: (text: string) => void): KeptInput {
  let notKept = false;
  return {
    keep(source) {
      const kept = [store.set('source', source), store.set('words', boxes.words.value), store.set('notation', boxes.notation.value)].every(Boolean);
      showLink(linkFor(source, boxes.words.value, boxes.notation.value));
      if (kept === notKept) {
        notKept = !kept;
        if (notKept) say(NOT_KEPT);
      }
    },
    get notKept() {
      return notKept;
    },
  };
}
