// The player: the Playback of the clip shown, its controls (transport.ts), and the page's one loop
// that steps playback and draws. Each frame poses the avatar, lets the Front camera follow the signs
// (player/framing.ts), and tells the page the frame and the sign in it (`onFrame`: the sign list,
// the curves' playhead). The loop's position comes from performance.now(), so a test's clock drives
// it; rAF does not run in a hidden tab, and the stage skips drawing while hidden.
import type { FbaClip } from '../mpeg4/clip.ts';
import { Playback } from '../player/playback.ts';
import { drawNow, type View } from './avatar-view.ts';
import { avatarDrawn } from './first-view.ts';
import { yieldToPage } from './chunks.ts';
import { FrameStats } from './frame-stats.ts';
import type { PageStats } from './test-hook.ts';
import { setupTransport, type TransportElements } from './transport.ts';

export interface Player {
  playback: Playback;
  /** Measured by the loop so tests and benches can tell drawing cost from the rest (ms). */
  stats: PageStats;
  /** Shows a new clip from its first frame (playing it when `play`); true if that frame was drawn now.
   * Only what that frame needs: the timeline's marks come with showMarks. */
  load(clip: FbaClip, play: boolean): boolean;
  /** The timeline's marks of the clip (after its first frame is on screen). */
  showMarks(clip: FbaClip): void;
  /** Resolves once the page has rendered its next frame (what was drawn is on screen): the next
   * animation frame's callback posts a message, which runs after that frame's style, layout and
   * paint; or after FRAME_WAIT_MS without one (a hidden page renders none). */
  frameRendered(): Promise<void>;
}

/** ms frameRendered waits for a frame at most: a hidden page, or one the browser throttles, renders
 * none, and what waits for it (the sign list, the status line a screen reader is told) still comes. */
export const FRAME_WAIT_MS = 250;

/** `glossOf(sign)` names the signs on the timeline; `onFrame` runs after each frame is posed. */
export function setupPlayer(doc: Document, el: TransportElements, view: View, glossOf: (sign: number) => string, onFrame: (frame: number, sign: number, playing: boolean) => void): Player {
  const stats: PageStats = { longestDraw: 0, frames: new FrameStats() };
  const playback = new Playback(doc, (frame) => {
    const { clip } = playback;
    const { avatar, stage } = view;
    if (clip && avatar) {
      avatar.applyFrame(clip, frame);
      stage?.follow(clip, frame);
      stage?.invalidate();
    }
    transport.showFrame();
    onFrame(frame, playback.sign, playback.playing);
  });
  const transport = setupTransport(doc, el, playback, glossOf);

  doc.addEventListener('visibilitychange', () => {
    if (!doc.hidden) view.stage?.invalidate();
  });
  /** Waiting for the next frame to be rendered (frameRendered). */
  let rendered: (() => void)[] = [];
  function loop() {
    requestAnimationFrame(loop);
    if (rendered.length > 0) {
      const waiting = rendered;
      rendered = [];
      void yieldToPage().then(() => waiting.forEach((resolve) => resolve()));
    }
    if (doc.hidden) return playback.resync();
    const now = performance.now();
    playback.tick(now);
    const posed = performance.now();
    if (view.stage?.renderIfNeeded()) {
      const end = performance.now();
      stats.longestDraw = Math.max(stats.longestDraw, end - now);
      stats.frames.record(posed - now, end - posed);
      if (view.avatar) avatarDrawn();
    }
  }
  requestAnimationFrame(loop);

  return {
    playback,
    stats,
    load(clip, play) {
      view.avatar?.reset();
      transport.renderTimeline(clip);
      playback.load(clip, play);
      transport.updatePlayButton();
      // The new clip's first frame, without waiting for the next animation frame.
      return drawNow(view);
    },
    showMarks: (clip) => transport.renderMarks(clip),
    frameRendered: () =>
      new Promise((resolve) => {
        rendered.push(resolve);
        setTimeout(resolve, FRAME_WAIT_MS);
      }),
  };
}
