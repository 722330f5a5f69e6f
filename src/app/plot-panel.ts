// The curves panel: the parameters the clip drives offered in a picker (the viewer's picks kept
// across clips; at first the right elbow and shoulder), their curves drawn once per clip or pick
// on an off-screen canvas, and per frame only that copied under the playhead (plots.ts draws, loaded
// with the first clip).
import type { FbaClip } from '../mpeg4/clip.ts';
import { later } from './later.ts';

export interface PlotElements {
  canvas: HTMLCanvasElement;
  params: HTMLSelectElement;
  legend: HTMLUListElement;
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

/** `frame()` is the frame the player shows. */
export function plotPanel(el: PlotElements, frame: () => number): PlotPanel {
  const base = document.createElement('canvas');
  let plots: Awaited<ReturnType<typeof later.plots>> | undefined;
  let clip: FbaClip | null = null;

  function redraw() {
    if (!plots) return;
    base.width = el.canvas.width;
    base.height = el.canvas.height;
    const series = plots.drawPlot(base, clip, [...el.params.selectedOptions].map((o) => o.value));
    plots.drawPlayhead(el.canvas, base, clip?.frameCount ?? 0, frame());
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
    playhead(at) {
      plots?.drawPlayhead(el.canvas, base, clip?.frameCount ?? 0, at);
    },
  };
}
