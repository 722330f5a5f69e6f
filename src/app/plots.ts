// BAP and FAP curves of the current clip over time, for the parameters the user picks, and the
// sign spans (the playhead is an element over the canvas: plot-panel.ts). BAP angles are drawn in degrees (1e-5 rad in the clip), BAP
// translations in mm, FAPs in their FAPU units as stored.
import { BAPS } from '../../tables/bap.ts';
import { FAPS } from '../../tables/fap.ts';
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';

// Plot margins, px.
const LEFT = 48;
const RIGHT = 8;
const TOP = 8;
const BOTTOM = 22;
const COLORS = ['#0b5cad', '#b3261e', '#1b7a3a', '#8a4baf', '#9a5b00', '#006b75', '#c2185b', '#3f51b5'];

/** Where the curves are drawn in a canvas of that size (px): the playhead spans the same box.
 * Example: plotArea(720, 200) → { left: 48, right: 712, top: 8, bottom: 178 } */
export function plotArea(width: number, height: number): { left: number; right: number; top: number; bottom: number } {
  return { left: LEFT, right: width - RIGHT, top: TOP, bottom: height - BOTTOM };
}

export interface Series {
  /** 'bap:12' or 'fap:31'. */
  id: string;
  label: string;
  color: string;
}

/** Options for the picker: the parameters the clip drives. Example: driven(clip)[0] → { id: 'bap:1', label: 'BAP 1 sacroiliac_tilt' } */
export function driven(clip: FbaClip): { id: string; label: string }[] {
  const out: { id: string; label: string }[] = [];
  for (let i = 0; i < BAP_COUNT; i++) if (clip.bapMask[i]) out.push({ id: `bap:${i + 1}`, label: `BAP ${i + 1} ${BAPS[i]?.name ?? ''}` });
  for (let i = 2; i < FAP_COUNT; i++) if (clip.fapMask[i]) out.push({ id: `fap:${i + 1}`, label: `FAP ${i + 1} ${FAPS[i]?.name ?? ''}` });
  return out;
}

/** The curve of one parameter in display units: degrees for BAP angles, mm, FAPU. */
function curve(clip: FbaClip, id: string): Float32Array {
  const [kind, n] = id.split(':') as ['bap' | 'fap', string];
  const col = Number(n) - 1;
  const out = new Float32Array(clip.frameCount);
  const source = kind === 'bap' ? clip.bap : clip.fap;
  const stride = kind === 'bap' ? BAP_COUNT : FAP_COUNT;
  const scale = kind === 'bap' && BAPS[col]?.unit !== 'mm' ? (1e-5 * 180) / Math.PI : 1;
  for (let f = 0; f < clip.frameCount; f++) out[f] = source[f * stride + col]! * scale;
  return out;
}

/** Draws the selected series; returns them with their colours for the legend. */
export function drawPlot(canvas: HTMLCanvasElement, clip: FbaClip | null, ids: readonly string[]): Series[] {
  const ctx = canvas.getContext('2d');
  if (!ctx) return [];
  const w = canvas.width;
  const h = canvas.height;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  if (!clip || clip.frameCount < 2) return [];
  const { left, right, top, bottom } = plotArea(w, h);
  const n = clip.frameCount;
  const x = (f: number) => left + ((right - left) * f) / (n - 1);
  // Sign spans as light bands, so curves read against the signs they belong to.
  ctx.fillStyle = '#eef3f8';
  for (const s of clip.spans) ctx.fillRect(x(s.start), top, Math.max(1, x(Math.max(s.start, s.end - 1)) - x(s.start)), bottom - top);
  const curves = ids.map((id) => curve(clip, id));
  let min = Infinity;
  let max = -Infinity;
  for (const c of curves)
    for (const v of c) {
      if (v < min) min = v;
      if (v > max) max = v;
    }
  if (!Number.isFinite(min)) {
    min = -1;
    max = 1;
  }
  if (max - min < 1e-6) {
    min -= 1;
    max += 1;
  }
  const y = (v: number) => bottom - ((bottom - top) * (v - min)) / (max - min);
  ctx.strokeStyle = '#8a8f96';
  ctx.lineWidth = 1;
  ctx.strokeRect(left, top, right - left, bottom - top);
  ctx.fillStyle = '#333';
  ctx.font = '11px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(max.toFixed(1), left - 4, top + 10);
  ctx.fillText(min.toFixed(1), left - 4, bottom);
  if (min < 0 && max > 0) {
    ctx.strokeStyle = '#c8ccd2';
    ctx.beginPath();
    ctx.moveTo(left, y(0));
    ctx.lineTo(right, y(0));
    ctx.stroke();
  }
  ctx.textAlign = 'left';
  ctx.fillText('0 s', left, h - 6);
  ctx.textAlign = 'right';
  ctx.fillText(`${((n - 1) / clip.frameRate).toFixed(2)} s`, right, h - 6);
  const series = ids.map((id, i) => ({ id, label: id, color: COLORS[i % COLORS.length]! }));
  ctx.lineWidth = 2;
  for (const [i, s] of series.entries()) {
    const c = curves[i]!;
    ctx.strokeStyle = s.color;
    ctx.beginPath();
    for (let f = 0; f < n; f++) {
      const px = x(f);
      const py = y(c[f]!);
      if (f === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    }
    ctx.stroke();
  }
  return series;
}
