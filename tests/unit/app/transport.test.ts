// What the player's controls say, and where the timeline marks go, without the page.
import { describe, expect, it } from 'vitest';
import { markPlacement, playbackStatus, timeText, timelineValueText } from '../../../src/app/transport.ts';

describe('transport words', () => {
  it('the time label gives seconds at the clip rate and the 1-based frame', () => {
    expect(timeText(50, 100, 25)).toBe('2.00 s · frame 51/100');
    expect(timeText(0, 0, 25)).toBe('0.00 s · frame 1/0');
    expect(timeText(30, 61, 30)).toBe('1.00 s · frame 31/61');
  });
  it('while playing, the time label gives tenths of a second: it changes 10 times a second, not with every frame', () => {
    expect(timeText(50, 100, 25, true)).toBe('2.0 s');
    // 2 s at 25 frames/s: 0.0 … 2.0 s, 20 changes in 50 frames.
    const shown = Array.from({ length: 50 }, (_, f) => timeText(f, 100, 25, true));
    expect(shown.filter((t, f) => f > 0 && t !== shown[f - 1]).length).toBe(20);
  });
  it('the timeline names the sign only when the frame falls in one', () => {
    expect(timelineValueText(9, 40, 1, 'NAME')).toBe('frame 10 of 40, sign 2: NAME');
    expect(timelineValueText(9, 40, -1, '')).toBe('frame 10 of 40');
  });
  it('while playing, the timeline says the sign, not the frame: its value changes with the sign', () => {
    expect(timelineValueText(9, 40, 1, 'NAME', true)).toBe('playing, sign 2: NAME');
    expect(timelineValueText(12, 40, 1, 'NAME', true)).toBe('playing, sign 2: NAME');
    expect(timelineValueText(9, 40, -1, '', true)).toBe('playing');
  });
  it('the player status on play, pause and end', () => {
    expect(playbackStatus('play', 3)).toBe('Playing.');
    expect(playbackStatus('pause', 3)).toBe('Paused at frame 4.');
    expect(playbackStatus('ended', 3)).toBe('Finished.');
  });
});

describe('markPlacement', () => {
  it('places a span in % of the timeline, whose last frame is frameCount - 1', () => {
    // 101 frames: frame 100 is at 100 %; a span 20..30 (end exclusive) is 9 frames wide from 20 %.
    expect(markPlacement({ start: 20, end: 30 }, 101)).toEqual({ left: 20, width: 9 });
  });
  it('gives a one-frame span (and a one-frame clip) a width of one frame, not zero or NaN', () => {
    expect(markPlacement({ start: 10, end: 11 }, 101)).toEqual({ left: 10, width: 1 });
    expect(markPlacement({ start: 0, end: 1 }, 1)).toEqual({ left: 0, width: 100 });
  });
});
