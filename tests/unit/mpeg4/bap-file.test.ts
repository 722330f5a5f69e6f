import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createClip, decodeBap, encodeBap } from '../../../src/mpeg4/index.ts';
import { maskLine } from './masks.ts';

const codes = (text: string) => decodeBap(text).diagnostics.map((d) => [d.code, d.line, d.severity]);

describe('encodeBap', () => {
  it('writes the reference layout token for token', () => {
    const clip = createClip(2, 10);
    clip.bapMask[0] = 1; // BAP 1 sacroiliac_tilt
    clip.bapMask[31] = 1; // BAP 32 l_shoulder_flexion
    clip.bap.set([-5, 50000], 0);
    clip.bap[31] = 50000;
    clip.bap[186] = 7;
    clip.bap[186 + 31] = 100000;
    const mask = ['1', ...new Array<string>(30).fill('0'), '1', ...new Array<string>(154).fill('0')].join(' ');
    expect(encodeBap(clip, 'yes.bap')).toBe(`3.1 yes.bap 10 2\n${mask}\n0 -5 50000\n${mask}\n1 7 100000\n`);
  });

  it('names an unnamed clip and keeps the name one token', () => {
    expect(encodeBap(createClip(0, 25))).toBe('3.1 clip.bap 25 0\n');
    expect(encodeBap(createClip(0, 12.5), 'two words#x')).toBe('3.1 two_words_x 12.5 0\n');
  });

  it('writes 296-token masks only when the clip drives extension BAPs', () => {
    const clip = createClip(1, 25);
    clip.bapExt = new Int32Array(110);
    clip.bapExtMask = new Uint8Array(110);
    expect(encodeBap(clip).split('\n')[1]?.split(' ')).toHaveLength(186);
    clip.bapExtMask[109] = 1;
    clip.bapExt[109] = -3;
    const [, mask, values] = encodeBap(clip).split('\n');
    expect(mask).toBe(maskLine(296, [296]));
    expect(values).toBe('0 -3');
  });

  it('throws on a clip whose arrays do not match its frame count', () => {
    const clip = createClip(2, 25);
    clip.frameCount = 3;
    expect(() => encodeBap(clip)).toThrow(RangeError);
  });
});

describe('decodeBap', () => {
  it('reads per-frame masks: a BAP not sent keeps its last value', () => {
    const text = [
      '# written by hand',
      '3.1 two.bap 25 3   # trailing comment',
      maskLine(186, [1, 2]),
      '0 100 200',
      '',
      maskLine(186, [2]),
      '1 250',
      maskLine(186),
      '2',
    ].join('\n');
    const { value, diagnostics } = decodeBap(text);
    expect(diagnostics).toEqual([]);
    expect(value).toMatchObject({ version: '3.1', name: 'two.bap' });
    const { clip } = value;
    expect(clip.frameCount).toBe(3);
    expect(clip.frameRate).toBe(25);
    expect([...clip.bapMask.subarray(0, 3)]).toEqual([1, 1, 0]);
    expect([0, 1, 2].map((f) => [clip.bap[f * 186], clip.bap[f * 186 + 1]])).toEqual([[100, 200], [100, 250], [100, 250]]);
  });

  it('accepts CRLF line ends, tabs and comment-only lines between frames', () => {
    const text = `3.1\tcr.bap\t10\t1\r\n# mask follows\r\n${maskLine(186, [186])}\r\n\r\n0\t-42 # tilt\r\n`;
    const { value, diagnostics } = decodeBap(text);
    expect(diagnostics).toEqual([]);
    expect(value.clip.bap[185]).toBe(-42);
  });

  it('keeps extension BAPs 187–296 from 296-token masks in bapExt, and writes them back', () => {
    const text = `3.1 ext.bap 25 2\n${maskLine(296, [1, 187, 296])}\n0 5 6 7\n${maskLine(186, [1])}\n1 8\n`;
    const { value, diagnostics } = decodeBap(text);
    expect(diagnostics).toEqual([]);
    const { clip } = value;
    expect([clip.bap[0], clip.bap[186]]).toEqual([5, 8]);
    expect(clip.bapExtMask?.[0]).toBe(1);
    expect(clip.bapExtMask?.[109]).toBe(1);
    expect([clip.bapExt?.[0], clip.bapExt?.[109], clip.bapExt?.[110], clip.bapExt?.[219]]).toEqual([6, 7, 6, 7]);
    expect(encodeBap(clip, 'ext.bap')).toBe(`3.1 ext.bap 25 2\n${maskLine(296, [1, 187, 296])}\n0 5 6 7\n${maskLine(296, [1, 187, 296])}\n1 8 6 7\n`);
  });

  it('reads version 3.2 as written, with a warning about its angle unit', () => {
    const { value, diagnostics } = decodeBap(`3.2 v.bap 25 1\n${maskLine(186, [4])}\n0 314\n`);
    expect(value.version).toBe('3.2');
    expect(value.clip.bap[3]).toBe(314);
    expect(diagnostics).toMatchObject([{ code: 'fba.unconfirmed-unit', severity: 'warning', line: 1, column: 1 }]);
  });

  it('warns about an unknown version and reads it as 3.1', () => {
    expect(codes(`4.0 v.bap 25 1\n${maskLine(186)}\n0\n`)).toEqual([['fba.unknown-version', 1, 'warning']]);
  });

  it('locates malformed lines: tokens, counts, frame numbers, header count', () => {
    const text = [
      '3.1 bad.bap 10 3', // 1
      maskLine(186, [1, 2]), // 2
      '0 x 12.6', // 3: x is no integer (BAP 1 keeps 0), 12.6 rounds to 13
      maskLine(185, [1]), // 4: one token short
      '5 1 2', // 5: frame number 5, expected 1; 3 tokens for 2
      maskLine(186, [1]).replace(/^1/, '2'), // 6: mask token 2
    ].join('\n');
    const { value, diagnostics } = decodeBap(text);
    expect(diagnostics.map((d) => [d.code, d.line, d.column, d.severity])).toEqual([
      ['fba.not-integer', 3, 3, 'error'],
      ['fba.not-integer', 3, 5, 'warning'],
      ['fba.mask-length', 4, 1, 'error'],
      ['fba.frame-number', 5, 1, 'error'],
      ['fba.value-count', 5, 1, 'error'],
      ['fba.mask-token', 6, 1, 'error'],
      ['fba.missing-values', 6, 1, 'error'],
      ['fba.frame-count', 1, 1, 'error'],
    ]);
    expect(value.clip.frameCount).toBe(2);
    expect([value.clip.bap[0], value.clip.bap[1], value.clip.bap[186]]).toEqual([0, 13, 1]);
  });

  it('reports a value line too short for its mask', () => {
    expect(codes(`3.1 s.bap 10 1\n${maskLine(186, [1, 2, 3])}\n0 1 2\n`)).toEqual([['fba.value-count', 3, 'error']]);
  });

  it('reads a file without header, with a default frame rate', () => {
    const { value, diagnostics } = decodeBap(`${maskLine(186, [1])}\n0 9\n`);
    expect(diagnostics.map((d) => [d.code, d.line])).toEqual([['fba.missing-header', 1]]);
    expect(value.clip).toMatchObject({ frameCount: 1, frameRate: 25 });
    expect(value.clip.bap[0]).toBe(9);
  });

  it('locates a bad header field and an empty file', () => {
    expect(decodeBap('3.1 x.bap fast 0\n').diagnostics).toMatchObject([{ code: 'fba.bad-header', line: 1, column: 11 }]);
    expect(codes('')).toEqual([['fba.missing-header', 1, 'error']]);
    expect(codes('# nothing\n\n')).toEqual([['fba.missing-header', 1, 'error']]);
  });

  it('never throws on arbitrary text', () => {
    const piece = fc.constantFrom('3.1', '3.2', 'a.bap', '25', '2', '0', '1', '-7', '1.5', 'x', '#', ' ', '\t', '\n', '\r\n', maskLine(186, [1]), maskLine(296, [290]));
    fc.assert(
      fc.property(fc.array(fc.oneof(piece, fc.string()), { maxLength: 40 }), (parts) => {
        const { value, diagnostics } = decodeBap(parts.join(' '));
        expect(value.clip.bap).toHaveLength(value.clip.frameCount * 186);
        expect(Array.isArray(diagnostics)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
