// What the end-to-end tests and bench/site.ts read from the page (window.__app): the player's
// state, the Playback itself, the frame costs, and where a joint is in the scene and on screen.
// Installed once by main.ts; nothing on the page reads it.
import type { Playback } from '../player/playback.ts';
import type { FrameStats } from './frame-stats.ts';
import type { Source } from './link.ts';
import type { View } from './avatar-view.ts';

/** Frame costs measured by the page's loop so tests and benches can tell drawing from the rest (ms). */
export interface PageStats {
  longestDraw: number;
  frames: FrameStats;
}

export interface TestHook {
  readonly state: { frame: number; sign: number; playing: boolean; frameCount: number; speed: number; source: Source };
  playback: Playback;
  stats: PageStats;
  jointPosition(name: string): number[] | null;
  project(name: string): [number, number] | null;
}

declare global {
  interface Window {
    __app: TestHook;
  }
}

export function installTestHook(playback: Playback, stats: PageStats, view: View, source: () => Source): void {
  window.__app = {
    get state() {
      return { frame: playback.frame, sign: playback.sign, playing: playback.playing, frameCount: playback.frameCount, speed: playback.speed, source: source() };
    },
    playback,
    stats,
    jointPosition: (name) => (view.avatar ? [...view.avatar.jointPosition(name)] : null),
    // Where a joint or site is drawn in the view (CSS px from its top left): the camera tests frame by it.
    project: (name) => (view.avatar && view.stage ? view.stage.project(view.avatar.jointPosition(name)) : null),
  };
}
