// Words → terms → choices → notation: the words box is cut into terms by the dictionaries of the
// chosen language, each term's candidates are drawn for the user to pick (words.ts, loaded once the
// avatar is drawn), and the signs picked are written into the notation box (session.wrote).
// Choices are kept per term across edits and reloads; a newer lookup drops an older one's drawing.
// The pure steps (what the choices write, stored choices) are written-words.ts.
import type { Segment } from '../dictionary/lookup.ts';
import type { DictionariesPanel } from './dictionaries.ts';
import { later } from './later.ts';
import type { Store } from './link.ts';
import type { Session } from './session.ts';
import { storedChoices, writtenWords } from './written-words.ts';

export interface TermsElements {
  words: HTMLInputElement;
  language: HTMLSelectElement;
  /** Seconds each fingerspelled letter is held. */
  letterHold: HTMLInputElement;
  terms: HTMLOListElement;
}

export interface TermsPanel {
  /** Looks the words up again and draws their terms; `fromUser` when the user changed them. */
  update(fromUser: boolean): Promise<void>;
  /** Loads the dictionaries (bundled and imported), fills the language list and looks the words up. */
  loadDictionaries(): Promise<void>;
  /** The sign language of the words (ISO 639-3). */
  language(): string;
}

/** Example: letterHold('9') → 3; letterHold('x') → 0.4 (seconds, 0–3). */
export function letterHold(value: string): number {
  const v = Number(value);
  return Number.isFinite(v) ? Math.min(3, Math.max(0, v)) : 0.4;
}

/** `writing` resolves when sign pictures can be drawn (the SignWriting fonts). */
export function setupTerms(el: TermsElements, store: Store, writing: Promise<unknown>, session: Pick<Session, 'source' | 'wordsEdited' | 'wrote'>): TermsPanel {
  const choices = storedChoices(store.get('choices'));
  let segments: Segment[] = [];
  let dictionaries: DictionariesPanel | undefined;
  /** The word choices' code, once the dictionaries are there. */
  let words: Awaited<ReturnType<typeof later.words>> | undefined;
  /** The newest lookup's number. */
  let lookup = 0;
  const language = () => el.language.value || 'ase';
  el.letterHold.value = store.get('letter-hold') ?? el.letterHold.value;

  function apply() {
    if (!words) return; // the words are written once their code is there (update)
    const chosen = words.chosenSigns(segments, choices, language(), { seconds: letterHold(el.letterHold.value) });
    store.set('choices', JSON.stringify(choices));
    session.wrote(writtenWords(chosen));
  }

  async function update(fromUser: boolean) {
    const mine = ++lookup;
    if (fromUser) session.wordsEdited();
    segments = dictionaries ? dictionaries.lexicon.segment(el.words.value, { language: language() }) : [];
    const [part] = await Promise.all([later.words(), writing]);
    words = part;
    if (mine !== lookup) return;
    const done = part.renderTerms(el.terms, segments, choices, apply, () => mine === lookup);
    if (session.source === 'words') apply();
    await done;
  }

  el.letterHold.addEventListener('change', () => {
    store.set('letter-hold', String(letterHold(el.letterHold.value)));
    if (session.source === 'words') apply();
  });

  return {
    update,
    language,
    async loadDictionaries() {
      const { languageName, setupDictionaries } = await later.dictionaries();
      const refresh = () => {
        if (!dictionaries) return;
        const current = el.language.value || store.get('language') || 'ase';
        el.language.replaceChildren(...dictionaries.languages().map((code) => new Option(languageName(code), code)));
        el.language.value = dictionaries.languages().includes(current) ? current : 'ase';
        void update(false);
      };
      dictionaries = await setupDictionaries(refresh);
      refresh();
    },
  };
}
