// Saving the chosen signs: FSW text, SWML-S 1.1, one SVG with the signs side by side, and a PNG.
import { key2symid } from '@sutton-signwriting/core/convert';
import { fsw as ttf } from '@sutton-signwriting/font-ttf';
import type { Sign } from '../notation/types.ts';
import { formatFsw } from '../notation/format.ts';
import { writeWebm, type EncodedVideoFrameData } from '../export/webm.ts';
import { loadSignGlyphs } from './fonts.ts';

const GAP = 20; // px between signs

/** Example: toFsw([sign]) → 'M518x529S14c20481x471S27106503x489' (signs separated by spaces). */
export function toFsw(signs: readonly Sign[]): string {
  return signs.map((s) => formatFsw(s)).join(' ');
}

const escapeXml = (s: string) => s.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** SWML-S 1.1 as SignPuddle writes it; x/y are FSW coordinates, symbols are ISWA ids.
 * Example: toSwml([sign]) → '<?xml …?><swml dialect="S" version="1.1"><sign lane="M"><symbol x="481" y="471">01-05-001-01-03-01</symbol>…' */
export function toSwml(signs: readonly Sign[]): string {
  const body = signs
    .map((s) => {
      const gloss = s.gloss ? `\n    <gloss>${escapeXml(s.gloss)}</gloss>` : '';
      const symbols = s.symbols.map((y) => `\n    <symbol x="${y.x}" y="${y.y}">${key2symid(y.key)}</symbol>`).join('');
      return `  <sign lane="${s.lane}">${gloss}${symbols}\n  </sign>`;
    })
    .join('\n');
  return `<?xml version="1.0" encoding="UTF-8"?>\n<swml dialect="S" version="1.1">\n${body}\n</swml>\n`;
}

function size(svg: string): [number, number] {
  const w = /width="([\d.]+)"/.exec(svg);
  const h = /height="([\d.]+)"/.exec(svg);
  return [Number(w?.[1] ?? 100), Number(h?.[1] ?? 100)];
}

/** One SVG with the signs in a row, each drawn by font-ttf (it needs the SignWriting fonts installed
 * where it is opened). Example: toSvg([sign]).startsWith('<svg') → true */
export function toSvg(signs: readonly Sign[]): string {
  let x = 0;
  let height = 0;
  const parts = signs.map((s) => {
    const svg = ttf.signSvg(formatFsw(s));
    const [w, h] = size(svg);
    const placed = svg.replace('<svg ', `<svg x="${x}" `);
    x += w + GAP;
    height = Math.max(height, h);
    return placed;
  });
  const width = Math.max(1, x - GAP);
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">${parts.join('')}</svg>`;
}

/** A PNG of the signs in a row, drawn on a canvas with the page's SignWriting fonts (an SVG in an
 * <img> could not see them). Resolves to a Blob. */
export async function toPng(signs: readonly Sign[]): Promise<Blob> {
  // A canvas draws with the glyphs loaded at that moment, and never again: their chunks first.
  await loadSignGlyphs(signs);
  const images = await Promise.all(
    signs.map(
      (s) =>
        new Promise<HTMLImageElement>((resolve, reject) => {
          const img = new Image();
          img.onload = () => resolve(img);
          img.onerror = () => reject(new Error('sign image failed'));
          // '-Z1', zoom 1: without a zoom, font-ttf's signPng sizes its canvas by an undefined zoom (NaN)
          // and gives a blank 1×1 image
          img.src = ttf.signPng(`${formatFsw(s)}-Z1`);
        }),
    ),
  );
  const width = Math.max(1, images.reduce((sum, i) => sum + i.width + GAP, -GAP));
  const height = Math.max(1, ...images.map((i) => i.height));
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d')!;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, width, height);
  let x = 0;
  for (const img of images) {
    ctx.drawImage(img, x, 0);
    x += img.width + GAP;
  }
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'));
}

/** Offers a download of text or a Blob under a file name. */
export function download(name: string, data: string | Blob, type = 'text/plain'): void {
  const blob = typeof data === 'string' ? new Blob([data], { type: `${type};charset=utf-8` }) : data;
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = name;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// ---- animation downloads ------------------------------------------------------------------------

/** Human-readable size, e.g. formatSize(13_595_294) → '13.6 MB'. */
export function formatSize(bytes: number): string {
  if (bytes < 1000) return `${bytes} B`;
  if (bytes < 1e6) return `${(bytes / 1e3).toFixed(1)} kB`;
  return `${(bytes / 1e6).toFixed(1)} MB`;
}

/** What the page needs to film the avatar frame by frame. */
export interface VideoSource {
  canvas: HTMLCanvasElement;
  frameRate: number;
  frameCount: number;
  /** Poses the avatar at a frame of the clip and draws the canvas now. */
  showFrame(frame: number): void;
}

/** Frames between key frames: a player can seek to any 2 s. */
const KEY_EVERY_SECONDS = 2;

/**
 * The clip as a WebM video (VP8): each frame posed, drawn and encoded with its own timestamp
 * (f / frameRate), so the video lasts exactly frameCount / frameRate however slowly the page draws.
 * Main thread (it needs the canvas); yields to the page between frames. Reports progress as a
 * fraction of frames; an aborted signal stops and rejects.
 */
export async function recordVideo(source: VideoSource, onProgress: (fraction: number) => void, signal: AbortSignal): Promise<Blob> {
  if (typeof VideoEncoder === 'undefined') throw new Error('this browser cannot encode video (no WebCodecs)');
  // VP8 wants even dimensions: the frame is cropped by at most one pixel each way.
  const width = source.canvas.width & ~1;
  const height = source.canvas.height & ~1;
  const config: VideoEncoderConfig = { codec: 'vp8', width, height, bitrate: 4_000_000, framerate: source.frameRate };
  if (!(await VideoEncoder.isConfigSupported(config)).supported) throw new Error('this browser cannot encode VP8 video');
  const frames: EncodedVideoFrameData[] = [];
  let failure: Error | null = null;
  const encoder = new VideoEncoder({
    output: (chunk) => {
      const data = new Uint8Array(chunk.byteLength);
      chunk.copyTo(data);
      frames.push({ data, timeMs: chunk.timestamp / 1000, key: chunk.type === 'key' });
    },
    error: (e) => (failure = e instanceof Error ? e : new Error(String(e))),
  });
  encoder.configure(config);
  const frameUs = 1e6 / source.frameRate;
  const keyEvery = Math.max(1, Math.round(KEY_EVERY_SECONDS * source.frameRate));
  try {
    for (let f = 0; f < source.frameCount; f++) {
      if (signal.aborted) throw new DOMException('cancelled', 'AbortError');
      if (failure) throw failure;
      source.showFrame(f);
      const frame = new VideoFrame(source.canvas, { timestamp: Math.round(f * frameUs), duration: Math.round(frameUs), visibleRect: { x: 0, y: 0, width, height } });
      encoder.encode(frame, { keyFrame: f % keyEvery === 0 });
      frame.close();
      onProgress((f + 1) / source.frameCount);
      // Let the page breathe (and the encoder drain) between frames.
      if (encoder.encodeQueueSize > 2 || f % 4 === 3) await new Promise((r) => setTimeout(r, 0));
    }
    await encoder.flush();
    if (failure) throw failure;
  } finally {
    if (encoder.state !== 'closed') encoder.close();
  }
  const webm = writeWebm({ width, height, codec: 'V_VP8', durationMs: (source.frameCount * 1000) / source.frameRate, frames });
  return new Blob([webm as BlobPart], { type: 'video/webm' });
}

/** The formats the "Save as" buttons offer for the animation (data-export values). */
export type AnimationFormat = 'vrml' | 'x3d' | 'bap' | 'fap' | 'gltf' | 'bvh' | 'video';

export interface AnimationExportUi {
  panel: HTMLElement;
  bar: HTMLProgressElement;
  text: HTMLElement;
  save: HTMLButtonElement;
  cancel: HTMLButtonElement;
}

/**
 * The progress panel of one export at a time: shows progress while the file is made (in the Worker,
 * or recorded for video), then the file's name and size with a Save button; Cancel drops it.
 * `make` resolves to the file's content and reports its fraction done; a newer export or Cancel
 * aborts its signal, which stops the work (the Worker's export is ended, the video stops recording),
 * and the rejection that follows is not shown as an error.
 */
export function animationExports(ui: AnimationExportUi) {
  let current: AbortController | null = null;
  let ready: { name: string; data: Blob } | null = null;
  const close = () => {
    ui.panel.hidden = true;
    ready = null;
  };
  ui.cancel.addEventListener('click', () => {
    current?.abort();
    current = null;
    close();
  });
  ui.save.addEventListener('click', () => {
    if (!ready) return;
    download(ready.name, ready.data);
    ui.text.textContent = `Saved ${ready.name} (${formatSize(ready.data.size)}).`;
    ui.save.hidden = true;
    ui.cancel.textContent = 'Close';
    ready = null;
  });
  return {
    async run(name: string, mime: string, make: (progress: (fraction: number) => void, signal: AbortSignal) => Promise<string | Uint8Array | Blob>): Promise<void> {
      current?.abort();
      const controller = new AbortController();
      current = controller;
      ready = null;
      ui.panel.hidden = false;
      ui.save.hidden = true;
      ui.cancel.textContent = 'Cancel';
      ui.bar.hidden = false;
      ui.bar.removeAttribute('value'); // indeterminate until the maker reports
      ui.text.textContent = `Making ${name}…`;
      try {
        const content = await make((fraction) => {
          if (controller.signal.aborted) return;
          ui.bar.value = Math.max(0, Math.min(1, fraction));
        }, controller.signal);
        if (controller.signal.aborted) return;
        const data = content instanceof Blob ? content : new Blob([content as BlobPart], { type: mime });
        ready = { name, data };
        ui.bar.hidden = true;
        ui.text.textContent = `${name} is ready: ${formatSize(data.size)}.`;
        ui.save.textContent = `Save ${name}`;
        ui.save.hidden = false;
        ui.cancel.textContent = 'Discard';
      } catch (error) {
        if (controller.signal.aborted) return;
        ui.bar.hidden = true;
        ui.text.textContent = `${name} was not made: ${error instanceof Error ? error.message : String(error)}`;
        ui.cancel.textContent = 'Close';
      } finally {
        if (current === controller) current = null;
      }
    },
  };
}
