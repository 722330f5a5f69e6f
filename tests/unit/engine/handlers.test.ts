import { describe, expect, it } from 'vitest';
import { handle, handlers, transferables } from '../../../src/engine/handlers.ts';

describe('engine handlers', () => {
  it('answers a parse request with the reader result', () => {
    const response = handle({ id: 7, op: 'parse', input: 'M518x529S14c20481x471' });
    expect(response.ok).toBe(true);
    if (response.ok) expect((response.output as { signs: unknown[] }).signs).toHaveLength(1);
    expect(response.id).toBe(7);
  });

  it('turns an exception into an error response instead of throwing', () => {
    const response = handle({ id: 1, op: 'nope' as 'parse', input: '' });
    expect(response).toMatchObject({ id: 1, ok: false });
  });

  it('finds typed-array buffers to transfer, once each', () => {
    const bap = new Int32Array(8);
    const mask = new Uint8Array(3);
    const found = transferables({ bap, mask, again: bap, nested: { fap: new Int32Array(2) }, n: 3 });
    expect(found).toHaveLength(3);
    expect(found).toContain(bap.buffer);
  });
});

describe('engine synthesis', () => {
  it('animates notation in one request and returns the clip with buffers to transfer', () => {
    const response = handle({ id: 2, op: 'animate', input: { text: 'M518x529S14c20481x471S27106503x489' } });
    expect(response.ok).toBe(true);
    if (!response.ok) return;
    const output = response.output as { signs: unknown[]; clip: { frameCount: number; bap: Int32Array } };
    expect(output.signs).toHaveLength(1);
    expect(output.clip.bap.length).toBe(output.clip.frameCount * 186);
    expect(transferables(output)).toContain(output.clip.bap.buffer);
  });

  it('gives the words\' glosses to the signs read when there is one per sign; a gloss the notation carries wins', () => {
    const two = 'M518x529S14c20481x471S27106503x489 M546x519S2ff00482x483S15a20500x462S26500524x448';
    expect(handlers.animate({ text: two, glosses: ['hello', 'think'] }).signs.map((s) => s.gloss)).toEqual(['hello', 'think']);
    // One gloss short (a chosen entry did not read as one sign): none are given, rather than shifted ones.
    expect(handlers.animate({ text: two, glosses: ['hello'] }).signs.map((s) => s.gloss)).toEqual([undefined, undefined]);
    const swml = '<swml dialect="S" version="1.1"><sign lane="M"><gloss>wave</gloss><symbol x="481" y="471">01-05-001-01-03-01</symbol></sign></swml>';
    expect(handlers.animate({ text: swml, glosses: ['hello'] }).signs[0]!.gloss).toBe('wave');
  });
});
