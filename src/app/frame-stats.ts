// What each drawn frame of the app's loop costs in JavaScript (ms, performance.now(), 0.1 ms steps
// in Chromium): the part before renderer.render (playback, posing the avatar, the playhead) and the
// render call itself (three.js plus the WebGL calls' JS; the GPU's work runs elsewhere). The last
// FRAMES drawn frames are kept for bench/site.ts (window.__app.stats.frames).

/** Frames kept: 20 s at 60 frames/s. */
const FRAMES = 1200;

export class FrameStats {
  private readonly before = new Float32Array(FRAMES);
  private readonly render = new Float32Array(FRAMES);
  private count = 0;

  record(beforeMs: number, renderMs: number): void {
    const i = this.count++ % FRAMES;
    this.before[i] = beforeMs;
    this.render[i] = renderMs;
  }

  reset(): void {
    this.count = 0;
  }

  /** ms of each kept frame spent before renderer.render, oldest first. */
  outsideRender(): number[] {
    return this.kept(this.before);
  }

  /** ms of each kept frame spent in renderer.render, oldest first. */
  inRender(): number[] {
    return this.kept(this.render);
  }

  private kept(values: Float32Array): number[] {
    const n = Math.min(this.count, FRAMES);
    const start = this.count - n;
    return Array.from({ length: n }, (_, k) => values[(start + k) % FRAMES]!);
  }
}
