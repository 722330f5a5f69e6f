// The sign list's model without the page: what each item says, the names of signs on the timeline,
// when the highlight moves, the curves picked for a new clip and the signs' file name.
import { describe, expect, it } from 'vitest';
import { parseFsw } from '../../../src/notation/fsw.ts';
import { Highlight, glossOf, signEntry } from '../../../src/app/sign-list.ts';
import { picks } from '../../../src/app/plot-panel.ts';
import { baseName } from '../../../src/app/sign-saving.ts';

const [hello, other] = parseFsw('M518x529S14c20481x471S27106503x489 M508x515S1f720492x485').signs;

describe('sign list items and names', () => {
  it('an item carries its FSW, and its gloss as the label (the FSW when it has none)', () => {
    expect(signEntry(hello!)).toEqual({ fsw: 'M518x529S14c20481x471S27106503x489', label: 'M518x529S14c20481x471S27106503x489' });
    expect(signEntry({ ...other!, gloss: '<b>A</b>' })).toEqual({ fsw: 'M508x515S1f720492x485', label: '<b>A</b>' });
  });
  it('a sign is named by its gloss, else by its place; nothing past the end', () => {
    const signs = [{ ...hello!, gloss: 'hello' }, other!];
    expect(glossOf(signs, 0)).toBe('hello');
    expect(glossOf(signs, 1)).toBe('sign 2');
    expect(glossOf(signs, 2)).toBe('');
    expect(glossOf(signs, -1)).toBe('');
  });
});

describe('Highlight', () => {
  it('moves only when the sign changes, and to none (-1)', () => {
    const h = new Highlight();
    expect(h.moveTo(-1)).toBe(false); // nothing highlighted at first
    expect([h.moveTo(0), h.moveTo(0), h.moveTo(1), h.moveTo(-1), h.moveTo(-1)]).toEqual([true, false, true, true, false]);
  });
  it('after a new clip the same sign highlights again (the list may be new)', () => {
    const h = new Highlight();
    h.moveTo(0);
    h.forget();
    expect(h.moveTo(0)).toBe(true);
    h.forget();
    expect(h.moveTo(-1)).toBe(true);
  });
});

describe('curves picked for a new clip', () => {
  const options = [
    { id: 'bap:1', label: 'BAP 1 sacroiliac_tilt' },
    { id: 'bap:19', label: 'BAP 19 r_elbow_flexion' },
    { id: 'bap:31', label: 'BAP 31 r_shoulder_flexion' },
  ];
  it('keeps the picks the clip still drives', () => {
    expect(picks(options, new Set(['bap:1', 'bap:99']))).toEqual(['bap:1']);
  });
  it('with none of them, the right elbow and shoulder', () => {
    expect(picks(options, new Set())).toEqual(['bap:19', 'bap:31']);
    expect(picks(options, new Set(['bap:99']))).toEqual(['bap:19', 'bap:31']);
    expect(picks(options.slice(0, 1), new Set())).toEqual([]);
  });
});

describe('baseName', () => {
  it('joins up to four glosses, keeps letters of any script, replaces the rest', () => {
    expect(baseName([{ gloss: 'hello' }, { gloss: 'my name' }])).toBe('hello-my_name');
    expect(baseName([{ gloss: 'Γεια' }, {}, { gloss: 'a' }, { gloss: 'b' }, { gloss: 'c' }, { gloss: 'd' }])).toBe('Γεια-a-b-c');
    expect(baseName([{}, {}])).toBe('signs');
    expect(baseName([{ gloss: '../x' }])).toBe('_x');
  });
});
