// Keeping what the user typed, without the page: storage and the link after each change, and the
// "not kept" status said once while storage refuses.
import { describe, expect, it } from 'vitest';
import { keptInput } from '../../../src/app/kept-input.ts';
import { LINK_MAX, NOT_KEPT, makeStore } from '../../../src/app/link.ts';

function setup() {
  const map = new Map<string, string>();
  /** Which keys storage refuses (all, or only a large value's, as a full storage does). */
  let refuse = (_key: string) => false;
  const store = makeStore(() => ({ getItem: (k) => map.get(k) ?? null, setItem: (k, v) => { if (refuse(k)) throw new Error('QuotaExceededError'); map.set(k, v); } }));
  const boxes = { words: { value: 'hello' }, notation: { value: 'M518x529' } };
  const links: (string | null)[] = [];
  const said: string[] = [];
  const kept = keptInput(store, boxes, (hash) => links.push(hash), (text) => said.push(text));
  return { map, boxes, links, said, kept, refuse: (on: boolean | string) => (refuse = (k) => (typeof on === 'string' ? k.endsWith(on) : on)) };
}

describe('keptInput', () => {
  it('stores the source and both boxes, and links the source chosen', () => {
    const t = setup();
    t.kept.keep('words');
    expect(t.map.get('signwriting-avatar:source')).toBe('words');
    expect(t.map.get('signwriting-avatar:words')).toBe('hello');
    expect(t.map.get('signwriting-avatar:notation')).toBe('M518x529');
    t.kept.keep('notation');
    expect(t.links).toEqual(['#text=hello', '#fsw=M518x529']);
  });

  it('drops the link (null) for a text too long for one', () => {
    const t = setup();
    t.boxes.words.value = 'a'.repeat(LINK_MAX);
    t.kept.keep('words');
    expect(t.links).toEqual([null]);
  });

  it('says once that the text is not kept while storage refuses, and again after it kept one', () => {
    const t = setup();
    t.refuse(true);
    t.kept.keep('words');
    t.kept.keep('words');
    expect(t.kept.notKept).toBe(true);
    expect(t.said).toEqual([NOT_KEPT]);
    t.refuse(false);
    t.kept.keep('words');
    expect(t.kept.notKept).toBe(false);
    t.refuse(true);
    t.kept.keep('words');
    expect(t.said).toEqual([NOT_KEPT, NOT_KEPT]);
  });

  it('is not kept when only the notation is refused (a long text in a full storage)', () => {
    const t = setup();
    t.refuse(':notation');
    t.kept.keep('notation');
    expect(t.kept.notKept).toBe(true);
    expect(t.map.get('signwriting-avatar:source')).toBe('notation');
  });
});
