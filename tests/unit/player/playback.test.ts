import { describe, expect, it } from 'vitest';
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../../../src/mpeg4/clip.ts';
import { Playback } from '../../../src/player/playback.ts';

/** A still clip of `frameCount` frames at 25 frames/s (the pose does not matter to Playback). */
function clip(frameCount: number): FbaClip {
  return {
    frameRate: 25,
    frameCount,
    bap: new Int32Array(frameCount * BAP_COUNT),
    bapMask: new Uint8Array(BAP_COUNT),
    fap: new Int32Array(frameCount * FAP_COUNT),
    fapMask: new Uint8Array(FAP_COUNT),
    spans: [{ sign: 0, start: 0, end: frameCount }],
    diagnostics: [],
  };
}

/** Plays `c` ticking at 60 Hz until it ends; returns the frames handed to onFrame, in order. */
function playAt60(c: FbaClip, setUp: (p: Playback) => void = () => undefined): { shown: number[]; ticks: number; playback: Playback } {
  const shown: number[] = [];
  const playback = new Playback(new EventTarget(), (f) => shown.push(f));
  playback.load(c, false);
  setUp(playback);
  shown.length = 0;
  playback.play();
  let ticks = 0;
  for (let now = 0; playback.playing && ticks < 10_000; now += 1000 / 60, ticks++) playback.tick(now);
  return { shown, ticks, playback };
}

describe('Playback poses each frame once', () => {
  it('a 25 frames/s clip on a 60 Hz display: every frame shown once, in order, the held ticks pose nothing', () => {
    const { shown, ticks } = playAt60(clip(50));
    // 49 frame steps at 25/s take 1.96 s: about 118 ticks, of which 49 bring a new frame.
    expect(ticks).toBeGreaterThan(110);
    expect(shown).toEqual(Array.from({ length: 49 }, (_, k) => k + 1));
  });

  it('looping wraps to the start and shows the frames again, still once per new frame', () => {
    const { shown, playback } = playAt60(clip(10), (p) => (p.loop = true));
    expect(playback.playing).toBe(true); // looping never ends: the tick cap stopped it
    for (let k = 1; k < shown.length; k++) expect(shown[k]).not.toBe(shown[k - 1]);
    expect(shown.filter((f) => f === 0).length).toBeGreaterThan(10);
  });

  it('seek and load pose even the frame already shown (a new clip or avatar at the same frame)', () => {
    const shown: number[] = [];
    const playback = new Playback(new EventTarget(), (f) => shown.push(f));
    playback.load(clip(20), false);
    playback.seek(0);
    playback.load(clip(30), true);
    expect(shown).toEqual([0, 0, 0]);
  });

  it('frame events: one per new frame while playing, and the ended event at the last frame', () => {
    const target = new EventTarget();
    const events: string[] = [];
    for (const type of ['frame', 'ended']) target.addEventListener(type, (e) => events.push(`${type} ${(e as CustomEvent<{ frame: number }>).detail.frame}`));
    const playback = new Playback(target, () => undefined);
    playback.load(clip(4), false);
    events.length = 0;
    playback.play();
    for (let now = 0; playback.playing; now += 1000 / 60) playback.tick(now);
    expect(events).toEqual(['frame 1', 'frame 2', 'frame 3', 'ended 3']);
  });
});
