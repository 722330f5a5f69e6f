// The page's kept text without the page: which input a link or storage starts it on, the link it
// writes, and storage that refuses (full or disabled) — before, only app.spec.ts reached these.
import { describe, expect, it } from 'vitest';
import { LINK_MAX, linkFor, makeStore, readLink, startingInput } from '../../../src/app/link.ts';

/** A Storage over a Map; `refuse` makes setItem throw as a full or disabled one does. */
function memory(entries: Record<string, string> = {}, refuse = false) {
  const map = new Map(Object.entries(entries).map(([k, v]) => [`signwriting-avatar:${k}`, v]));
  return { getItem: (k: string) => map.get(k) ?? null, setItem: (k: string, v: string) => { if (refuse) throw new Error('QuotaExceededError'); map.set(k, v); }, map };
}

describe('readLink', () => {
  it('reads #text= as words and #fsw= as notation, decoded', () => {
    expect(readLink('#text=hello%20my%20name')).toEqual({ source: 'words', text: 'hello my name' });
    expect(readLink('#fsw=M518x529S14c20481x471')).toEqual({ source: 'notation', text: 'M518x529S14c20481x471' });
  });
  it('prefers #text= when a hash carries both, and gives null for neither', () => {
    expect(readLink('#fsw=M500x500&text=hi')).toEqual({ source: 'words', text: 'hi' });
    expect(readLink('')).toBeNull();
    expect(readLink('#other=1')).toBeNull();
  });
});

describe('linkFor', () => {
  it('writes the chosen input, and reading it back gives that input', () => {
    const words = linkFor('words', 'ça & va?', 'M500x500');
    expect(words).toBe('#text=%C3%A7a%20%26%20va%3F');
    expect(readLink(words!)).toEqual({ source: 'words', text: 'ça & va?' });
    expect(readLink(linkFor('notation', 'x', 'M518x529S14c20481x471')!)).toEqual({ source: 'notation', text: 'M518x529S14c20481x471' });
  });
  it('gives no link for a text longer than LINK_MAX once encoded, and one at the limit', () => {
    const fits = 'a'.repeat(LINK_MAX - '#text='.length);
    expect(linkFor('words', fits, '')).toBe(`#text=${fits}`);
    expect(linkFor('words', `${fits}a`, '')).toBeNull();
    // Greek letters take 6 characters each encoded: 330 fit, 340 do not.
    expect(linkFor('words', 'α'.repeat(330), '')).not.toBeNull();
    expect(linkFor('words', 'α'.repeat(340), '')).toBeNull();
  });
});

describe('startingInput', () => {
  it('a link wins over what was stored', () => {
    const store = makeStore(() => memory({ source: 'notation', words: 'stored words', notation: 'M500x500' }));
    expect(startingInput('#text=hi', store)).toEqual({ source: 'words', words: 'hi' });
    expect(startingInput('#fsw=M510x510', store)).toEqual({ source: 'notation', words: 'stored words', notation: 'M510x510' });
  });
  it('without a link, what was stored; with nothing stored, the greeting in words', () => {
    expect(startingInput('', makeStore(() => memory({ source: 'notation', notation: 'M500x500' })))).toEqual({ source: 'notation', words: '', notation: 'M500x500' });
    expect(startingInput('', makeStore(() => memory()))).toEqual({ source: 'words', words: 'hello my name', notation: 'M518x529S14c20481x471S27106503x489' });
  });
});

describe('makeStore', () => {
  it('keeps values under the page prefix', () => {
    const storage = memory();
    const store = makeStore(() => storage);
    expect(store.set('words', 'hi')).toBe(true);
    expect(storage.map.get('signwriting-avatar:words')).toBe('hi');
    expect(store.get('words')).toBe('hi');
    expect(store.get('notation')).toBeNull();
  });
  it('says false when storage refuses, and reads nothing when storage itself throws', () => {
    expect(makeStore(() => memory({}, true)).set('words', 'hi')).toBe(false);
    const disabled = makeStore(() => {
      throw new Error('SecurityError');
    });
    expect(disabled.get('words')).toBeNull();
    expect(disabled.set('words', 'hi')).toBe(false);
  });
});
