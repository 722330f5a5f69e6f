// Words → terms → choices → the notation they write, without the page: the bundled ASE lexicon cuts
// the words into terms, the choices pick a sign, fingerspell or leave a term out, and what they write
// carries its glosses and letter holds only while the notation is exactly that text.
import { describe, expect, it } from 'vitest';
import { BUNDLED_ASE } from '../../../src/dictionary/bundled.ts';
import { Lexicon } from '../../../src/dictionary/lookup.ts';
import { parseFsw } from '../../../src/notation/fsw.ts';
import { chosenSigns } from '../../../src/app/words.ts';
import { storedChoices, writtenGlosses, writtenOptions, writtenWords } from '../../../src/app/written-words.ts';
import { letterHold } from '../../../src/app/terms-panel.ts';

const lexicon = new Lexicon([BUNDLED_ASE]);
const terms = (text: string) => lexicon.segment(text, { language: 'ase' });

describe('words → terms → choices → notation', () => {
  it('with no choice, each term takes its first entry; a term with none is spelled letter by letter', () => {
    const written = writtenWords(chosenSigns(terms('hello Al'), {}, 'ase'));
    expect(written.glosses).toEqual(['hello', 'A', 'L']);
    expect(written.roles).toEqual([undefined, 'letter', 'letter']);
    expect(written.holds[0]).toBeUndefined();
    expect(written.holds[1]).toBeGreaterThan(0);
    // The text is the chosen signs' FSW, one per sign, and reads back as that many signs.
    expect(parseFsw(written.text).signs).toHaveLength(3);
  });

  it('a term can be spelled instead, or left out', () => {
    expect(writtenWords(chosenSigns(terms('hello my'), { hello: { pick: 'spell' } }, 'ase')).glosses).toEqual(['H', 'E', 'L', 'L', 'O', 'my']);
    expect(writtenWords(chosenSigns(terms('hello my'), { hello: { include: false } }, 'ase')).glosses).toEqual(['my']);
  });

  it('letters are held as long as asked: 1 s holds longer than 0.2 s', () => {
    const hold = (seconds: number) => writtenWords(chosenSigns(terms('Al'), {}, 'ase', { seconds })).holds[0]!;
    expect(hold(1)).toBeGreaterThan(hold(0.2));
  });
});

describe('what the words wrote reaches only their own text', () => {
  const written = writtenWords([
    { fsw: 'M518x529S14c20481x471', gloss: 'hello' },
    { fsw: 'M508x515S1f720492x485', gloss: 'A', holdFrames: 12, role: 'letter' },
  ]);

  it('its glosses go with it, one per sign (the animate request gives them to the signs read)', () => {
    expect(writtenGlosses(written.text, written)).toEqual(['hello', 'A']);
  });

  it('an edited notation gets no gloss, hold or role', () => {
    const edited = `${written.text} M500x500`;
    expect(writtenGlosses(edited, written)).toBeUndefined();
    expect(writtenOptions(edited, written)).toEqual({});
    expect(writtenOptions(written.text, written)).toEqual({ holds: [undefined, 12], roles: [undefined, 'letter'] });
  });
});

describe('kept choices and the letter hold', () => {
  it('reads stored choices, and nothing from storage that is not an object of them', () => {
    expect(storedChoices('{"hello":{"pick":"spell"}}')).toEqual({ hello: { pick: 'spell' } });
    for (const bad of [null, '', 'null', '[1]', '"x"', '{', '7']) expect(storedChoices(bad)).toEqual({});
  });
  it('holds a letter 0–3 s, 0.4 s when the box says no number', () => {
    expect(letterHold('1.5')).toBe(1.5);
    expect(letterHold('9')).toBe(3);
    expect(letterHold('-1')).toBe(0);
    expect(letterHold('x')).toBe(0.4);
  });
});
