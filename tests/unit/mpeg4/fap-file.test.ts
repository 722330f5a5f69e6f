import { describe, expect, it } from 'vitest';
import { createClip, decodeFap, encodeFap } from '../../../src/mpeg4/index.ts';
import { maskLine } from './masks.ts';

describe('encodeFap', () => {
  it('writes the reference layout token for token, visemes and expressions as 4 and 6 values', () => {
    const clip = createClip(2, 25);
    clip.fapMask.set([1, 1, 1], 0); // FAP 1 viseme, FAP 2 expression, FAP 3 open_jaw
    clip.fapMask[67] = 1; // FAP 68 pull_r_ear
    clip.visemes = Int32Array.of(1, 10, 40, 0, -1, 0, 0, 0); // frame 1: no viseme
    clip.expressions = Int32Array.of(-1, 0, 0, 0, 0, 0, 1, 63, 6, 20, 0, 1); // frame 0: none
    clip.fap.set([0, 0, 300], 0);
    clip.fap[67] = -2;
    clip.fap[68 + 2] = 512;
    const rest = new Array<string>(64).fill('0').join(' ');
    expect(encodeFap(clip, 'joy.fap')).toBe(
      '2.1 joy.fap 25 2\n' +
        `1 0 1 ${rest} 1\n0 1 10 40 0 300 -2\n` +
        `0 1 1 ${rest} 1\n1 1 63 6 20 0 1 512 0\n`,
    );
  });

  it('sends no viseme when the clip has no viseme track', () => {
    const clip = createClip(1, 25);
    clip.fapMask[0] = 1;
    expect(encodeFap(clip)).toBe(`2.1 clip.fap 25 1\n${maskLine(68)}\n0\n`);
  });

  it('throws on a viseme track of the wrong length', () => {
    const clip = createClip(2, 25);
    clip.fapMask[0] = 1;
    clip.visemes = new Int32Array(4);
    expect(() => encodeFap(clip)).toThrow(RangeError);
  });
});

describe('decodeFap', () => {
  it('reads visemes and expressions only in the frames that send them', () => {
    const text = [
      '2.2 talk.fap 30 3',
      maskLine(68, [1, 3]),
      '0 5 7 63 0 120',
      maskLine(68, [2]),
      '1 3 40 0 0 1 0',
      maskLine(68, [1]),
      '2 14 0 0 1',
    ].join('\n');
    const { value, diagnostics } = decodeFap(text);
    expect(diagnostics).toEqual([]);
    const { clip } = value;
    expect(value.version).toBe('2.2');
    expect([...clip.fapMask.subarray(0, 4)]).toEqual([1, 1, 1, 0]);
    expect([...(clip.visemes ?? [])]).toEqual([5, 7, 63, 0, -1, 0, 0, 0, 14, 0, 0, 1]);
    expect([...(clip.expressions ?? [])]).toEqual([-1, 0, 0, 0, 0, 0, 3, 40, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0]);
    expect([0, 1, 2].map((f) => clip.fap[f * 68 + 2])).toEqual([120, 120, 120]);
  });

  it('accepts versions 2.0, 2.1 and 2.2 silently and leaves absent tracks undefined', () => {
    for (const version of ['2.0', '2.1', '2.2']) {
      const { value, diagnostics } = decodeFap(`${version} v.fap 25 1\n${maskLine(68, [48])}\n0 -1700\n`);
      expect(diagnostics).toEqual([]);
      expect(value.clip.fap[47]).toBe(-1700);
      expect(value.clip.visemes).toBeUndefined();
      expect(value.clip.expressions).toBeUndefined();
    }
  });

  it('reports a viseme with too few values and a 186-token mask, with line numbers', () => {
    const text = `2.1 bad.fap 25 2\n${maskLine(68, [1])}\n0 1 2 3\n${maskLine(186)}\n1\n`;
    expect(decodeFap(text).diagnostics.map((d) => [d.code, d.line])).toEqual([
      ['fba.value-count', 3],
      ['fba.mask-length', 4],
    ]);
    expect([...(decodeFap(text).value.clip.visemes ?? [])]).toEqual([-1, 0, 0, 0, -1, 0, 0, 0]);
  });

  it('reports frame numbers out of order and a header count that differs', () => {
    const text = `2.1 o.fap 25 3\n${maskLine(68)}\n1\n${maskLine(68)}\n0\n`;
    expect(decodeFap(text).diagnostics.map((d) => [d.code, d.line])).toEqual([
      ['fba.frame-number', 3],
      ['fba.frame-number', 5],
      ['fba.frame-count', 1],
    ]);
  });
});

describe('decodeFap value ranges', () => {
  it('warns about a viseme or expression field out of range, keeping the value', () => {
    const text = `2.1 r.fap 25 1\n${maskLine(68, [1, 2])}\n0 15 0 64 0 7 10 0 0 0 1\n`;
    const { value, diagnostics } = decodeFap(text);
    expect(diagnostics.map((d) => [d.code, d.line, d.column, d.severity])).toEqual([
      ['fba.value-range', 3, 3, 'warning'],
      ['fba.value-range', 3, 8, 'warning'],
      ['fba.value-range', 3, 13, 'warning'],
    ]);
    expect([...(value.clip.visemes ?? [])]).toEqual([15, 0, 64, 0]);
  });
});
