// Where the curves' playhead goes, without the page: its box is the curves' box of the canvas
// (plots.ts), and a frame only moves it across that box's own width.
import { describe, expect, it } from 'vitest';
import { playheadTransform } from '../../../src/app/plot-panel.ts';
import { plotArea } from '../../../src/app/plots.ts';

describe('the playhead', () => {
  it('moves across its own width (the curves’ box) from the first frame to the last', () => {
    expect(playheadTransform(0, 101)).toBe('translateX(0.000%)');
    expect(playheadTransform(25, 101)).toBe('translateX(25.000%)');
    expect(playheadTransform(100, 101)).toBe('translateX(100.000%)');
  });
  it('stays at the start for a clip of fewer than two frames (no NaN)', () => {
    expect(playheadTransform(0, 1)).toBe('translateX(0.000%)');
    expect(playheadTransform(0, 0)).toBe('translateX(0.000%)');
  });
  it('spans the box the curves are drawn in', () => {
    expect(plotArea(720, 200)).toEqual({ left: 48, right: 712, top: 8, bottom: 178 });
  });
});
