// Mouthing from the gloss: Greek by letter-to-sound rules, English through the CMU Pronouncing
// Dictionary, timed over the sign's frames, carried by the clip and its .fap file, shown on the face.
import { describe, expect, it } from 'vitest';
import { dictionary } from 'cmu-pronouncing-dictionary';
import { addMouthing, arpabetVisemes, englishWords, glossWords, greekVisemes, mouthingWindow, MOUTHING_BY_DEFAULT, VISEME_SECONDS } from '../../../src/interpret/mouthing.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { decodeFap, encodeFap } from '../../../src/mpeg4/fap-file.ts';
import { VISEMES, VISEME_STRIDE } from '../../../tables/fap.ts';
import { avatar, profileOf } from '../avatar/helpers.ts';
import { displacement, region } from '../avatar/face-helpers.ts';
import type { Sign } from '../../../src/notation/types.ts';

const V = Object.fromEntries(Object.entries(VISEMES).map(([k, v]) => [k, v.id])) as Record<keyof typeof VISEMES, number>;
// A one-handed sign (index finger at the chin, from the ASL dictionary's notation).
const FSW = 'M518x529S14c20481x471S27106503x489';
const signsWith = (...glosses: string[]): Sign[] => glosses.map((g) => ({ ...parseNotation(FSW).signs[0]!, gloss: g }));
const pron = (words: string[]) => Object.fromEntries(words.flatMap((w) => (dictionary[w] ? [[w, dictionary[w]!]] : [])));
/** The viseme select1 of each frame of a span. */
const select1 = (track: Int32Array, from: number, to: number) => Array.from({ length: to - from }, (_, i) => track[(from + i) * VISEME_STRIDE]!);
/** The distinct visemes in order of appearance. */
const runs = (xs: number[]) => xs.filter((x, i) => i === 0 || x !== xs[i - 1]);

describe('letter-to-sound and dictionary', () => {
  it('Greek: digraphs before letters, accents ignored, a diaeresis keeps vowels apart', () => {
    expect(greekVisemes('καλημέρα')).toEqual([V.k_g, V.a, V.n_l, V.i, V.p_b_m, V.e, V.r, V.a]);
    expect(greekVisemes('παιδί')).toEqual([V.p_b_m, V.e, V.th, V.i]); // αι = e
    expect(greekVisemes('ρολόι')).toEqual([V.r, V.o, V.n_l, V.o, V.i]);
    expect(greekVisemes('κοροϊδεύω')).toEqual([V.k_g, V.o, V.r, V.o, V.i, V.th, V.e, V.f_v, V.o]); // οϊ two vowels, ευ = ev
    expect(greekVisemes('ΟΥΡΑΝΟΣ')).toEqual([V.u, V.r, V.a, V.n_l, V.o, V.s_z]); // capitals, ου = u
    expect(greekVisemes('αβγ1')).toBeNull();
  });

  it('English: ARPAbet phones from the CMU dictionary, stress digits ignored, diphthongs as two visemes', () => {
    expect(dictionary.hello).toBe('HH AH0 L OW1');
    expect(arpabetVisemes(dictionary.hello!)).toEqual([V.a, V.n_l, V.o, V.u]);
    expect(arpabetVisemes(dictionary.mother!)).toEqual([V.p_b_m, V.a, V.th, V.r]);
    expect(arpabetVisemes('XX1')).toBeNull();
    expect(glossWords('THANK-YOU 2')).toEqual(['thank', 'you']);
    expect(englishWords(signsWith('HELLO', 'καλημέρα', 'hello-my'))).toEqual(['hello', 'my']);
  });

  it('on by default for Greek Sign Language, off for ASL', () => {
    expect(MOUTHING_BY_DEFAULT.has('gss')).toBe(true);
    expect(MOUTHING_BY_DEFAULT.has('ase')).toBe(false);
  });
});

describe('the viseme track in the clip', () => {
  it('no mouthing option: no viseme track', () => {
    const clip = synthesize(signsWith('hello'));
    expect(clip.visemes).toBeUndefined();
    expect(clip.fapMask[0]).toBe(0);
  });

  it("each sign's visemes in order over its window, none outside the windows, the last blending to none", () => {
    const signs = signsWith('καλημέρα', 'hello');
    const clip = synthesize(signs, { mouthing: { pronunciations: pron(englishWords(signs)) } });
    expect(clip.fapMask[0]).toBe(1);
    const track = clip.visemes!;
    const [wa, wb] = [mouthingWindow(clip, 0, 8), mouthingWindow(clip, 1, 4)];
    const [a, b] = [{ start: wa[0], end: wa[1] }, { start: wb[0], end: wb[1] }];
    // The windows start with their signs, do not overlap, and give each viseme its time.
    expect([a.start, b.start]).toEqual([clip.spans[0]!.start, clip.spans[1]!.start]);
    expect(a.end).toBeLessThanOrEqual(b.start);
    expect(a.end - a.start).toBeGreaterThanOrEqual(8 * VISEME_SECONDS * clip.frameRate);
    expect(b.end - b.start).toBeGreaterThanOrEqual(4 * VISEME_SECONDS * clip.frameRate);
    expect(runs(select1(track, a!.start, a!.end))).toEqual(greekVisemes('καλημέρα'));
    expect(runs(select1(track, b!.start, b!.end))).toEqual(arpabetVisemes(dictionary.hello!));
    expect(select1(track, 0, a!.start).every((s) => s === -1)).toBe(true);
    expect(select1(track, a!.end, b!.start).every((s) => s === -1)).toBe(true);
    expect(select1(track, b!.end, clip.frameCount).every((s) => s === -1)).toBe(true);
    // First frame holds the first viseme fully; the sign's last frame leans toward no viseme.
    expect([track[a!.start * 4 + 2], track[(a!.end - 1) * 4 + 1]]).toEqual([63, 0]);
    expect(track[(a!.end - 1) * 4 + 2]).toBeLessThan(32);
    expect(clip.diagnostics.filter((d) => d.code.startsWith('mouthing'))).toEqual([]);
  });

  it('a sign held still mouths its word over its hold: every viseme at least VISEME_SECONDS, within its share of the clip', () => {
    // ASL MY (the bundled lexicon's row): the flat hand touches the chest — a short sign, then its hold.
    const signs = [{ ...parseNotation('M518x530S15a00494x500S20500484x492').signs[0]!, gloss: 'my' }, signsWith('hello')[0]!];
    const clip = synthesize(signs, { mouthing: { pronunciations: pron(['my']) } });
    const visemes = arpabetVisemes(dictionary.my!)!;
    const span = clip.spans[0]!;
    const [start, end] = mouthingWindow(clip, 0, visemes.length);
    expect(start).toBe(span.start);
    expect(end - start).toBe(Math.ceil(visemes.length * VISEME_SECONDS * clip.frameRate));
    expect(end).toBeLessThanOrEqual((span.end + clip.spans[1]!.start) / 2);
    const track = select1(clip.visemes!, start, end);
    expect(runs(track)).toEqual(visemes);
    // Each viseme holds for at least two frames at 25 fps.
    for (const v of visemes) expect(track.filter((x) => x === v).length).toBeGreaterThanOrEqual(2);
    expect(select1(clip.visemes!, end, clip.spans[1]!.start).every((s) => s === -1)).toBe(true);
  });

  it('a word it cannot pronounce is left unmouthed with a warning; the others are mouthed', () => {
    const signs = signsWith('zzqx hello');
    const clip = synthesize(signs, { mouthing: { pronunciations: pron(englishWords(signs)) } });
    expect(clip.diagnostics.filter((d) => d.code === 'mouthing.unknown-word').map((d) => [d.sign, d.message])).toEqual([
      [0, '"zzqx" cannot be pronounced (not in the pronouncing dictionary); it is not mouthed'],
    ]);
    const [from, to] = mouthingWindow(clip, 0, arpabetVisemes(dictionary.hello!)!.length);
    expect(runs(select1(clip.visemes!, from, to))).toEqual(arpabetVisemes(dictionary.hello!));
    // A long gloss of unknown words: one warning for the sign, naming the first five.
    const long = synthesize(signsWith(Array.from({ length: 12 }, (_, i) => `qq${'x'.repeat(i + 1)}`).join(' ')), { mouthing: {} });
    expect(long.diagnostics.filter((d) => d.code === 'mouthing.unknown-word').map((d) => [d.sign, d.message])).toEqual([
      [0, '"qqx", "qqxx", "qqxxx", "qqxxxx", "qqxxxxx" and 7 more cannot be pronounced (no letter-to-sound rule, or not in the pronouncing dictionary); they are not mouthed'],
    ]);
    expect(long.visemes).toBeUndefined();
  });

  it('fingerspelled letters are not mouthed', () => {
    const signs = signsWith('A');
    const clip = synthesize(signs, { roles: ['letter'], mouthing: { pronunciations: pron(['a']) } });
    expect(clip.visemes).toBeUndefined();
  });

  it('the .fap file carries the viseme track and reads back the same', () => {
    const clip = synthesize(signsWith('καλημέρα'), { mouthing: {} });
    const back = decodeFap(encodeFap(clip, 'kalimera.fap'));
    expect(back.value.clip.fapMask[0]).toBe(1);
    expect(Array.from(back.value.clip.visemes!)).toEqual(Array.from(clip.visemes!));
  });

  it('the mouthed sign moves the lips of the posed avatar in its frames (ada)', async () => {
    const a = await avatar('ada');
    const clip = synthesize(signsWith('καλημέρα'), { mouthing: {} });
    const mouth = region(a, profileOf('ada').sites.find((s) => s.name === 'mouth')!.position, 0.035);
    const s = clip.spans[0]!;
    const during = Math.max(...Array.from({ length: s.end - s.start }, (_, i) => displacement(a, mouth, clip, s.start + i).max));
    const plain = synthesize(signsWith('καλημέρα'));
    const without = Math.max(...Array.from({ length: s.end - s.start }, (_, i) => displacement(a, mouth, plain, s.start + i).max));
    // The hand at the chin moves nothing of the lips; mouthing moves them by millimetres.
    expect(during - without).toBeGreaterThan(0.003);
  });

  it('addMouthing on a clip without spans leaves it as it was', () => {
    const clip = synthesize([]);
    addMouthing(clip, [], {});
    expect(clip.visemes).toBeUndefined();
  });
});
