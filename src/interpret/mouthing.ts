// Mouthing: the gloss of each sign spoken silently as an MPEG-4 viseme track (FAP 1) over the sign's
// frames. Pure: the English pronunciations come in as plain data (the app looks the gloss words up in
// the CMU Pronouncing Dictionary, loaded only when mouthing is on); Greek words are read by the
// letter-to-sound rules of tables/greek-letter-to-sound.ts.
//
// Timing: a sign's visemes share its mouthing window evenly (mouthingWindow: the sign's frames, lengthened
// into its hold and then into the transition before it until each viseme has VISEME_SECONDS, never past
// the middle of the gap to a neighbouring sign). Within a viseme's share the mouth holds it for the first
// half and blends into the next viseme over the second half (viseme_select1 = this one, viseme_select2 =
// the next, viseme_blend from 63 down to 0); the last one blends into viseme 0 (no shape). Frames outside
// the windows send no viseme (viseme_select1 = −1).
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Diagnostic } from '../diagnostic.ts';
import type { Sign } from '../notation/types.ts';
import { VISEME_STRIDE } from '../../tables/fap.ts';
import { ARPABET_VISEMES } from '../../tables/visemes-arpabet.ts';
import { GREEK_PHONEMES, GREEK_SPELLING } from '../../tables/greek-letter-to-sound.ts';

export interface MouthingOptions {
  /** ARPAbet pronunciation per lower-case Latin-script word (e.g. { hello: 'HH AH0 L OW1' }); words
   * missing here are left unmouthed with a diagnostic. */
  pronunciations?: Readonly<Record<string, string>>;
}

/** Sign languages that mouth by default (ISO 639-3): Greek Sign Language. ASL ('ase') does not. */
export const MOUTHING_BY_DEFAULT: ReadonlySet<string> = new Set(['gss']);

const GREEK = /\p{Script=Greek}/u;
/** Words a sign's unpronounceable-word warning names at most. */
const MAX_NAMED = 5;
const LATIN = /^[\p{Script=Latin}']+$/u;

/** The words of a gloss, lower case: letters (and apostrophes) only; digits and marks split words.
 * Example: glossWords('HELLO-MY 2') → ['hello', 'my'] */
export function glossWords(gloss: string): string[] {
  return gloss.toLowerCase().split(/[^\p{L}']+/u).map((w) => w.replace(/^'+|'+$/g, '')).filter(Boolean);
}

/** Latin-script words of the signs' glosses that need a pronunciation (letters of fingerspelling
 * excluded), each once, in order. */
export function englishWords(signs: readonly Sign[], roles?: readonly (string | undefined)[]): string[] {
  const out = new Set<string>();
  signs.forEach((s, i) => {
    if (roles?.[i] === 'letter' || !s.gloss) return;
    for (const w of glossWords(s.gloss)) if (LATIN.test(w)) out.add(w);
  });
  return [...out];
}

const SPELLING = [...GREEK_SPELLING].sort((a, b) => b[0].length - a[0].length);
const DIAERESIS = '\u0308';
const ACUTE = '\u0301';
/** Stands before a letter that had a diaeresis, so it never ends a digraph. */
const APART = '|';

/** Greek word → visemes by the spelling rules; null when a letter has no rule. */
export function greekVisemes(word: string): number[] | null {
  // A diaeresis splits its vowel from the one before, and so does an accent on the first of two
  // vowels (ρολόι = ro-lo-i, not ro-li); then accents off (tonos, grave, circumflex, breathings).
  const letters = word
    .toLowerCase()
    .normalize('NFD')
    .replace(new RegExp(`(.)${DIAERESIS}`, 'gu'), `${APART}$1`)
    .replace(new RegExp(`([αεηου])${ACUTE}(?=[ιυ])`, 'gu'), `$1${APART}`)
    .replace(/\p{M}/gu, '');
  const out: number[] = [];
  for (let at = 0; at < letters.length; ) {
    if (letters[at] === APART) {
      at++;
      continue;
    }
    const rule = SPELLING.find(([g]) => letters.startsWith(g, at));
    if (!rule) return null;
    for (const p of rule[1]) out.push(...(GREEK_PHONEMES[p] ?? []));
    at += rule[0].length;
  }
  return out;
}

/** ARPAbet pronunciation → visemes; null when a phone is not ARPAbet. */
export function arpabetVisemes(pronunciation: string): number[] | null {
  const out: number[] = [];
  for (const phone of pronunciation.trim().split(/\s+/)) {
    const v = ARPABET_VISEMES[phone.replace(/[0-2]$/, '')];
    if (!v) return null;
    out.push(...v);
  }
  return out;
}

/** One word's visemes: Greek script by rule, Latin script from the pronunciations; null if neither. */
export function wordVisemes(word: string, options: MouthingOptions): number[] | null {
  if (GREEK.test(word)) return greekVisemes(word);
  const p = LATIN.test(word) ? options.pronunciations?.[word] : undefined;
  return p === undefined ? null : arpabetVisemes(p);
}

/** Seconds of the window each viseme gets at least: 10 visemes a second, about the rate of spoken
 * phones (12–15/s in conversation) slowed as mouthing with a sign is; at 25 fps, 2.5 frames a viseme.
 * Without it a sign held still (ASL MY: 2 frames of movement) would flash its word in 80 ms. */
export const VISEME_SECONDS = 0.1;

/**
 * The frames [start, end) over which span i mouths n visemes: the sign's own frames, lengthened to
 * n · VISEME_SECONDS — first forward into its hold, then back into the transition before it — but never
 * past the middle of the gap to the neighbouring sign's span (nor the clip's ends), so windows never overlap.
 * Example: 3 visemes at 25 fps need 8 frames; a span [10, 12) whose next sign starts at 40 → [10, 18).
 */
export function mouthingWindow(clip: Pick<FbaClip, 'spans' | 'frameCount' | 'frameRate'>, i: number, n: number): [number, number] {
  const spans = clip.spans;
  const span = spans[i]!;
  const lo = i === 0 ? 0 : Math.ceil((spans[i - 1]!.end + span.start) / 2);
  const hi = i === spans.length - 1 ? clip.frameCount : Math.floor((span.end + spans[i + 1]!.start) / 2);
  const need = Math.ceil(n * VISEME_SECONDS * clip.frameRate);
  const start = Math.max(lo, span.start);
  const end = Math.min(hi, Math.max(span.end, start + need));
  return [Math.max(lo, Math.min(start, end - need)), end];
}

/**
 * Writes the viseme track of the signs' glosses into the clip (clip.visemes, FAP 1 masked) over the
 * clip's sign spans. Words it cannot pronounce add a 'mouthing.unknown-word' warning and are skipped;
 * a sign whose gloss yields no viseme keeps a closed mouth. Signs with role 'letter' (fingerspelling)
 * are not mouthed.
 * Example: addMouthing(clip, [{ …, gloss: 'καλημέρα' }], {}) → clip.visemes over the sign's frames
 * [5 k_g, 10 a, 8 n_l, 12 i, 1 p_b_m, 11 e, 9 r, 10 a].
 */
export function addMouthing(clip: FbaClip, signs: readonly Sign[], options: MouthingOptions, roles?: readonly (string | undefined)[]): void {
  const F = clip.frameCount;
  const track = new Int32Array(F * VISEME_STRIDE);
  for (let f = 0; f < F; f++) track[f * VISEME_STRIDE] = -1;
  const diagnostics: Diagnostic[] = [];
  let any = false;
  clip.spans.forEach((span, i) => {
    const sign = signs[span.sign];
    if (!sign?.gloss || roles?.[span.sign] === 'letter') return;
    const visemes: number[] = [];
    const unknown: string[] = [];
    for (const w of glossWords(sign.gloss)) {
      const v = wordVisemes(w, options);
      if (v) visemes.push(...v);
      else unknown.push(w);
    }
    if (unknown.length === 1) {
      const w = unknown[0]!;
      diagnostics.push({ severity: 'warning', code: 'mouthing.unknown-word', sign: span.sign, message: `"${w}" cannot be pronounced (${GREEK.test(w) ? 'a letter has no rule' : 'not in the pronouncing dictionary'}); it is not mouthed` });
    } else if (unknown.length > 1) {
      // One warning per sign however long its gloss: the first few words are named.
      const named = unknown.slice(0, MAX_NAMED).map((w) => `"${w}"`).join(', ');
      const more = unknown.length > MAX_NAMED ? ` and ${unknown.length - MAX_NAMED} more` : '';
      diagnostics.push({ severity: 'warning', code: 'mouthing.unknown-word', sign: span.sign, message: `${named}${more} cannot be pronounced (no letter-to-sound rule, or not in the pronouncing dictionary); they are not mouthed` });
    }
    const [start, end] = mouthingWindow(clip, i, visemes.length);
    if (visemes.length === 0 || end <= start) return;
    any = true;
    const share = (end - start) / visemes.length;
    for (let f = start; f < end; f++) {
      const p = (f - start) / share;
      const k = Math.min(visemes.length - 1, Math.floor(p));
      const frac = p - k;
      const at = f * VISEME_STRIDE;
      track[at] = visemes[k]!;
      track[at + 1] = visemes[k + 1] ?? 0;
      track[at + 2] = Math.round(63 * Math.min(1, 2 - 2 * frac));
      track[at + 3] = 0;
    }
  });
  clip.diagnostics.push(...diagnostics);
  if (!any) return;
  clip.visemes = track;
  clip.fapMask[0] = 1;
}
