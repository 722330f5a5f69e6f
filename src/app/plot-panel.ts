// The curves panel: the parameters the clip drives offered in a picker (the viewer's picks kept
// across clips; at first the right elbow and shoulder), their curves drawn once per clip or pick
// (plots.ts draws, loaded with the first clip), and the playhead an element over the canvas that
// each frame on screen only moves by a transform: nothing is drawn, laid out or painted again.
import type { FbaClip } from '../mpeg4/clip.ts';
import { later } from './later.ts';

export interface PlotElements {
  canvas: HTMLCanvasElement;
  params: HTMLSelectElement;
  legend: HTMLUListElement;
  /** Over the canvas, as wide as its curves' box: its left edge is the playhead. */
  playhead: HTMLElement;
}

export interface PlotPanel {
  /** A new clip: its parameters offered, its curves drawn. */
  showClip(clip: FbaClip): Promise<void>;
  /** The playhead at a frame of the clip shown. */
  playhead(frame: number): void;
}

/** Picked at first, when driven: something to look at from the start. */
const FIRST_PICKS = /r_elbow_flexion|r_shoulder_flexion/;

/** Which options are picked for a new clip: those picked before that it drives; when none, the
 * first picks. Example: picks([{ id: 'bap:19', label: 'BAP 19 r_elbow_flexion' }], new Set()) → ['bap:19'] */
export function picks(options: readonly { id: string; label: string }[], before: ReadonlySet<string>): string[] {
  const kept = options.filter((o) => before.has(o.id));
  return (kept.length > 0 ? kept : options.filter((o) => FIRST_PICKS.test(o.label))).map((o) => o.id);
}

/** The playhead's transform at `frame` of `frameCount`: across its own width, the curves' box. */
export function playheadTransform(frame: number, frameCount: number): string {
  return `translateX(${(frameCount < 2 ? 0 : (100 * frame) / (frameCount - 1)).toFixed(3)}%)`;
}

/** `frame()` is the frame the player shows. */
export function plotPanel(el: PlotElements, frame: () => number): PlotPanel {
  let plots: Awaited<ReturnType<typeof later.plots>> | undefined;
  let clip: FbaClip | null = null;
  let frameCount = 0;
  let transform = '';
  // Off screen (the panel is below the player on most screens) the playhead is not moved; it is
  // put where the frame is when it comes into view. The observer tells without reading layout.
  let onScreen = false;
  let at = 0;
  new IntersectionObserver((entries) => {
    onScreen = entries.at(-1)?.isIntersecting ?? false;
    if (onScreen) playhead(at);
  }).observe(el.canvas);

  function playhead(shown: number) {
    at = shown;
    if (!onScreen) return;
    const next = playheadTransform(shown, frameCount);
    if (next !== transform) el.playhead.style.transform = transform = next;
  }

  function redraw() {
    if (!plots) return;
    const series = plots.drawPlot(el.canvas, clip, [...el.params.selectedOptions].map((o) => o.value));
    // The playhead's box in % of the canvas, which CSS scales to the panel's width.
    const { width, height } = el.canvas;
    const box = plots.plotArea(width, height);
    Object.assign(el.playhead.style, { left: `${(100 * box.left) / width}%`, width: `${(100 * (box.right - box.left)) / width}%`, top: `${(100 * box.top) / height}%`, height: `${(100 * (box.bottom - box.top)) / height}%` });
    frameCount = clip?.frameCount ?? 0;
    el.playhead.hidden = frameCount < 2;
    playhead(frame());
    el.legend.replaceChildren(
      ...series.map((s) => {
        const li = document.createElement('li');
        const swatch = document.createElement('span');
        swatch.className = 'swatch';
        swatch.style.background = s.color;
        const option = [...el.params.options].find((o) => o.value === s.id);
        li.append(swatch, `${option?.text ?? s.id} (${s.id.startsWith('bap') ? 'degrees' : 'FAPU'})`);
        return li;
      }),
    );
  }
  el.params.addEventListener('change', redraw);

  return {
    async showClip(next) {
      clip = next;
      plots ??= await later.plots();
      if (clip !== next) return; // a newer clip came while the curves' code loaded
      const options = plots.driven(next);
      const picked = new Set(picks(options, new Set([...el.params.selectedOptions].map((o) => o.value))));
      el.params.replaceChildren(...options.map((o) => new Option(o.label, o.id, false, picked.has(o.id))));
      redraw();
    },
    playhead(frame) {
      if (plots) playhead(frame);
    },
  };
}
