// The "mouth the glosses" option of the page: one checkbox, remembered per sign language (on by
// default where the language mouths, src/interpret/mouthing.ts MOUTHING_BY_DEFAULT), and the English
// pronunciations the Worker needs (mouthingFor, shared with <signing-avatar>'s mouthing attribute).
// The CMU Pronouncing Dictionary (~4.7 MB of script) is imported only when mouthing is on and a gloss
// has Latin-script words, so the first load never carries it.
import { englishWords, MOUTHING_BY_DEFAULT, type MouthingOptions } from '../interpret/mouthing.ts';
import type { Sign } from '../notation/types.ts';

export interface MouthingControl {
  /** The synthesis option for these signs, or undefined when mouthing is off for the language. */
  options(signs: readonly Sign[], roles?: readonly (string | undefined)[]): Promise<MouthingOptions | undefined>;
  /** Shows the language's setting (call when the language changes). */
  show(): void;
}

interface Store {
  get(k: string): string | null;
  set(k: string, v: string): boolean;
}

let dictionary: Promise<Readonly<Record<string, string>>> | undefined;

/** The synthesis option that mouths these signs' glosses: the pronunciations of their Latin-script
 * words, looked up in the English dictionary `english` gives (asked only when there are such words;
 * Greek words need none, the synthesis reads them by rule). */
export async function mouthingFor(signs: readonly Sign[], roles: readonly (string | undefined)[] | undefined, english: () => Promise<Readonly<Record<string, string>>>): Promise<MouthingOptions> {
  const words = englishWords(signs, roles);
  if (words.length === 0) return {};
  const all = await english();
  const pronunciations: Record<string, string> = {};
  for (const w of words) if (Object.hasOwn(all, w)) pronunciations[w] = all[w]!;
  return { pronunciations };
}

/** Adds the checkbox after `after`; `onChange` runs when the viewer turns it on or off. */
export function setupMouthing(after: Element, store: Store, language: () => string, onChange: () => void): MouthingControl {
  const row = document.createElement('div');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.id = 'mouthing';
  const label = document.createElement('label');
  label.htmlFor = 'mouthing';
  label.textContent = 'Mouth the glosses';
  label.title = 'Speak each gloss silently on the avatar’s lips while it signs (on by default for Greek Sign Language)';
  row.append(box, label);
  after.after(row);
  const on = () => {
    const saved = store.get(`mouthing:${language()}`);
    return saved === null ? MOUTHING_BY_DEFAULT.has(language()) : saved === '1';
  };
  const show = () => {
    box.checked = on();
  };
  box.addEventListener('change', () => {
    store.set(`mouthing:${language()}`, box.checked ? '1' : '0');
    onChange();
  });
  show();
  return {
    show,
    async options(signs, roles) {
      show();
      if (!box.checked) return undefined;
      return mouthingFor(signs, roles, () => (dictionary ??= import('cmu-pronouncing-dictionary').then((m) => m.dictionary)));
    },
  };
}
