// Playback of an FBA clip against a clock: the position advances from requestAnimationFrame time
// (performance.now), scaled by speed, so a test's fake clock drives it exactly. Events are short
// lowercase names with a small detail, dispatched on the given target:
//   'clipready' { frameCount, signs }, 'play' / 'pause' / 'frame' / 'ended' { frame, sign }.
import type { FbaClip } from '../mpeg4/clip.ts';

export interface PlaybackDetail {
  frame: number;
  /** Index of the sign being performed at that frame, -1 in a transition or before/after signs. */
  sign: number;
}

/** The sign whose span holds the frame, else -1. Example: signAt([{ sign: 0, start: 9, end: 29 }], 10) → 0 */
export function signAt(spans: FbaClip['spans'], frame: number): number {
  for (const s of spans) if (frame >= s.start && frame < s.end) return s.sign;
  return -1;
}

export class Playback {
  clip: FbaClip | null = null;
  /** Current integer frame shown. */
  frame = 0;
  playing = false;
  loop = false;
  /** 0.25–2: multiplies the clip's frame rate. */
  speed = 1;
  /** Fractional position in frames. */
  private position = 0;
  /** Clock time (ms) of the last tick while playing; NaN until the first tick after play(). */
  private last = Number.NaN;

  constructor(
    private readonly target: EventTarget,
    /** Called whenever the shown frame changes (pose the avatar, redraw the playhead). */
    private readonly onFrame: (frame: number) => void,
  ) {}

  get sign(): number {
    return this.clip ? signAt(this.clip.spans, this.frame) : -1;
  }

  get frameCount(): number {
    return this.clip?.frameCount ?? 0;
  }

  /** Takes a new clip, shows its first frame; plays it when `play` is true. */
  load(clip: FbaClip, play: boolean): void {
    this.clip = clip;
    this.playing = false;
    this.seek(0);
    this.emit('clipready', { frameCount: clip.frameCount, signs: clip.spans.length });
    if (play) this.play();
  }

  play(): void {
    if (!this.clip || this.clip.frameCount === 0) return;
    if (this.frame >= this.clip.frameCount - 1) this.seek(0); // at the end: start over
    this.playing = true;
    this.last = Number.NaN;
    this.emit('play', this.detail());
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    this.emit('pause', this.detail());
  }

  /** From the start, playing (the avatar was clicked, or the clip changed). */
  replay(): void {
    this.playing = false;
    this.seek(0);
    this.play();
  }

  /** Shows a frame (clamped). Does not change playing. */
  seek(frame: number): void {
    const count = this.frameCount;
    const f = count === 0 ? 0 : Math.min(count - 1, Math.max(0, Math.round(frame)));
    this.position = f;
    this.last = Number.NaN;
    this.show(f);
  }

  /** Forgets the last tick time, so a pause in ticking (hidden tab) does not jump ahead. */
  resync(): void {
    this.last = Number.NaN;
  }

  step(delta: number): void {
    this.pause();
    this.seek(this.frame + delta);
  }

  /** Advances by the time since the last tick; `now` is the rAF timestamp or performance.now() in ms. */
  tick(now: number): void {
    if (!this.playing || !this.clip) return;
    if (Number.isNaN(this.last)) {
      this.last = now;
      return;
    }
    const elapsed = Math.max(0, now - this.last);
    this.last = now;
    const end = this.clip.frameCount - 1;
    this.position += (elapsed / 1000) * this.clip.frameRate * this.speed;
    if (this.position >= end) {
      if (this.loop && end > 0) {
        this.position %= end;
        this.advance(Math.floor(this.position));
        return;
      }
      this.position = end;
      this.advance(end);
      this.playing = false;
      this.emit('ended', this.detail());
      return;
    }
    this.advance(Math.floor(this.position));
  }

  /** A tick's frame: shown only when it is a new one. The display refreshes faster than the clip's
   * frame rate (60 against 25 frames/s: 3 ticks in 5 hold the frame), and a held frame is the same
   * pose, so the page need not pose nor draw it again. */
  private advance(frame: number): void {
    if (frame !== this.frame) this.show(frame);
  }

  /** Poses `frame` (onFrame) and tells it: always on a load or seek, which may bring a new clip or a
   * new avatar to the same frame number. */
  private show(frame: number): void {
    const changed = frame !== this.frame;
    this.frame = frame;
    this.onFrame(frame);
    if (changed || !this.playing) this.emit('frame', this.detail());
  }

  private detail(): PlaybackDetail {
    return { frame: this.frame, sign: this.sign };
  }

  private emit(type: string, detail: object): void {
    this.target.dispatchEvent(new CustomEvent(type, { detail }));
  }
}
