import { describe, expect, it } from 'vitest';
import { fingerspell } from '../../../src/dictionary/fingerspell.ts';
import { ALPHABETS } from '../../../src/dictionary/bundled.ts';
import { Lexicon } from '../../../src/dictionary/lookup.ts';
import { BUNDLED_ASE } from '../../../src/dictionary/bundled.ts';

const ase = ALPHABETS.get('ase')!;
const gss = ALPHABETS.get('gss')!;

describe('fingerspell', () => {
  it('spells a word letter by letter, case-insensitively', () => {
    const r = fingerspell('Ab', ase);
    expect(r.letters.map((l) => [l.char, l.fsw])).toEqual([
      ['A', ase.letters.get('a')],
      ['b', ase.letters.get('b')],
    ]);
    expect(r.diagnostics).toEqual([]);
  });
  it('spells digits with the ASL number hands', () => {
    expect(fingerspell('2026', ase).letters.map((l) => l.fsw)).toEqual(['2', '0', '2', '6'].map((d) => ase.letters.get(d)));
  });
  it('holds each letter for the time the user sets, in seconds or frames', () => {
    expect(fingerspell('ab', ase).letters.map((l) => [l.holdSeconds, l.holdFrames])).toEqual([[0.4, 10], [0.4, 10]]);
    expect(fingerspell('a', ase, { hold: { seconds: 1.2 } }).letters[0]).toMatchObject({ holdSeconds: 1.2, holdFrames: 30 });
    expect(fingerspell('a', ase, { hold: { frames: 15 }, frameRate: 30 }).letters[0]).toMatchObject({ holdSeconds: 0.5, holdFrames: 15 });
    expect(fingerspell('a', ase, { hold: { seconds: 0 } }).letters[0]?.holdFrames).toBe(1);
  });
  it('spells Greek with accents and final sigma folded', () => {
    const r = fingerspell('Άρης', gss);
    expect(r.letters.map((l) => l.fsw)).toEqual(['α', 'ρ', 'η', 'σ'].map((c) => gss.letters.get(c)));
    expect(r.diagnostics).toEqual([]);
  });
  it('skips characters the alphabet lacks with a located warning, and spaces and hyphens silently', () => {
    const r = fingerspell('a7-b ω', ase);
    expect(r.letters.map((l) => l.char)).toEqual(['a', '7', 'b']);
    expect(r.diagnostics.map((d) => [d.severity, d.code, d.offset])).toEqual([['warning', 'fingerspell.unknown-character', 5]]);
    expect(fingerspell('α7', gss).diagnostics.map((d) => [d.code, d.offset])).toEqual([['fingerspell.unknown-character', 1]]);
  });
  it('is the fallback for words without an entry', () => {
    const segments = new Lexicon([BUNDLED_ASE]).segment('hello my name is Zoe', { language: 'ase' });
    const spelled = segments.filter((s) => s.matches.length === 0).map((s) => fingerspell(s.text, ase).letters.map((l) => l.char).join(''));
    expect(segments.filter((s) => s.matches.length > 0).map((s) => s.text)).toEqual(['hello', 'my', 'name']);
    expect(spelled).toEqual(['is', 'Zoe']);
  });
});
