// Speed a visitor feels (issue 13), on the built site in headless Debian Chromium with software GL.
// Builds the site and the <signing-avatar> element into a temporary folder (or takes --dir=FOLDER,
// a built site with the element in FOLDER/element/), serves it with the small static server below —
// which gzips like a real host — and loads it cold (a fresh browser context per run: empty cache,
// no service worker) at #text=hello. Prints each row's median and range over --runs=N runs (5).
// Prints numbers; asserts nothing. Usage: npm run bench:site [-- --runs=5 --dir=FOLDER --port=5196]
// (--verbose lists each run's requests before the first draw: arrival ms after navigation, KB, path;
// --first measures only the first view: bytes, the first draw and its phases; --floor also loads the
// floor pages of bench/floor/ — a bare WebGL triangle, three.js's, a three.js skinned mesh — each run;
// --frames measures the first view and the frames while signing only, no edits, no element;
// --frames-min=N times at least N drawn frames (40); --trace=FILE keeps that trace; --compositor
// traces each cold load up to the first draw and counts the pictures Chromium composited meanwhile).
//
// What is measured, and how:
// - first avatar draw: the app's performance.mark('avatar-first-draw') (src/app/first-view.ts);
//   a build without it falls back to the first WebGL draw call of the page (the stage draws nothing
//   but the avatar, so both name the same moment; the row says which was used).
//   Its phases (PHASES): the marks the page sets on the way (src/app/first-view.ts, src/player/stage.ts)
//   and when three.js first asks for a WebGL context; per phase also the ms spent inside WebGL calls
//   (the page's thread blocks there while Chromium's GPU process — SwiftShader here — makes the
//   context, links programs, draws) and inside the meshopt decoder's WebAssembly. The wrappers that
//   time them are taken off at the first draw.
// - pictures composited before it (--compositor): the display compositor's swaps from navigation to
//   the first draw (Chromium's trace, category viz), and the GPU process's main thread time in them.
//   In headless Chromium on SwiftShader a swap composites the whole window and reads it back (tens
//   of ms each, on the thread that also runs WebGL's commands: the context's queries, the programs'
//   links and the draw queue behind it). Most are the browser's own (the tab's throbber and favicon
//   while the page loads); those with a picture of the page after the WebGL context was made are
//   counted apart: the page's own share of that wait. Tracing costs a little time of its own.
// - bytes before it: the gzip bodies the server sent for the requests it received before that moment
//   (the server's own log, so the service worker's and the Worker's fetches count too).
// - edit → new clip playing: from the edit (in the page, performance.now()) to the end of the first
//   draw call's task once the new clip is in (body[data-clip] changed, or the element's ready event).
//   UI: the notation box's input event (the app debounces typing); URL: location.hash = #fsw=…;
//   element: setAttribute('fsw', …) (its fsw property sets the same attribute). Beside it, for URL
//   and element edits, "on screen": to the end of the next frame the page renders after that draw
//   (a message posted from that frame's first animation frame callback, ahead of the page's own,
//   runs first after the frame's style, layout and paint, which the canvas's new picture is
//   committed with) — work the page does after the draw call but before that frame (its DOM changes
//   laid out) delays it there, not in the first; work the page posts for after that frame does not.
// - JS per rendered frame: each requestAnimationFrame callback that drew, timed around the callback
//   (so it includes the WebGL calls' JS, not the GPU's work, which runs in Chromium's GPU process);
//   when the app records its own split (window.__app.stats.frames) the share outside renderer.render
//   is printed too. The same callbacks' main-thread CPU time (Chromium's trace: FireAnimationFrame's
//   thread duration, for the callbacks that drew) is printed beside them: on a loaded machine the
//   wall clock also counts the time the thread waited for a core. Of that CPU time, the app's part
//   before renderer.render (playback.tick, wrapped with trace time stamps: posing the avatar, the
//   camera, the page's per-frame updates); and after the callbacks, the page's own style, layout
//   and paint in the same frame (what its DOM changes cost once the JS has run). The clip loops, and
//   the trace runs until --frames-min frames were drawn (a loaded machine draws a few a second).
import { execFileSync } from 'node:child_process';
import { createServer, type Server } from 'node:http';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser, type Page } from '@playwright/test';

const args = new Map(process.argv.slice(2).map((a) => a.replace(/^--/, '').split('=') as [string, string]));
const RUNS = Number(args.get('runs') ?? 5);
const PORT = Number(args.get('port') ?? 5196);
/** --first: only the first view (bytes, first draw and its phases), no edits, frames or element. */
const FIRST_ONLY = args.has('first');
/** --frames: only the first view and the frames while signing (no edits timed, no element). */
const FRAMES_ONLY = args.has('frames');
/** --trace=FILE: the last run's devtools trace of the frames while signing is written there. */
const TRACE = args.get('trace');
/** Drawn frames timed at least (--frames-min=N). */
const FRAMES_MIN = Number(args.get('frames-min') ?? 40);
/** --compositor: each cold load traced (category viz) up to the first draw for the pictures composited. */
const COMPOSITOR = args.has('compositor');
/** --floor: also the floor pages (bench/floor/floor.ts), each run beside the app's, same cold context. */
const FLOOR = args.has('floor');
const FLOOR_KINDS = { webgl: 'WebGL2 context, one flat triangle, no three.js', triangle: "three.js, the stage's renderer settings and lights, one lit triangle", skinned: 'the same, one skinned mesh (4,290 vertices, 70 bones)' } as const;
const ROOT = resolve(import.meta.dirname, '..');

/** One, two and three signs (HELLO; HELLO + a two-hand sign; + a third), two sets so that every
 * edit changes the clip. */
const TEXTS = [
  ['M518x529S14c20481x471S27106503x489', 'M518x529S14c20481x471S27106503x489 M546x519S2ff00482x483S15a20500x462S26500524x448', 'M518x529S14c20481x471S27106503x489 M546x519S2ff00482x483S15a20500x462S26500524x448 M539x518S30007482x483S14c20516x468S20600491x471'],
  ['M520x540S15a00490x480S22a00500x520', 'M520x540S15a00490x480S22a00500x520 M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468', 'M520x540S15a00490x480S22a00500x520 M518x533S1870a489x515S18701482x490S20500508x496S2e734500x468 M518x529S14c20481x471S20537503x489'],
];

// ---- build ---------------------------------------------------------------------------------------
function build(): { dir: string; temporary: boolean } {
  const given = args.get('dir');
  if (given) return { dir: resolve(given), temporary: false };
  const dir = mkdtempSync(join(tmpdir(), 'bench-site-'));
  const vite = join(ROOT, 'node_modules/.bin/vite');
  execFileSync(vite, ['build', '--outDir', dir, '--emptyOutDir', '--logLevel', 'warn'], { cwd: ROOT, stdio: 'inherit' });
  execFileSync(vite, ['build', '--config', 'vite.element.config.ts', '--outDir', join(dir, 'element'), '--emptyOutDir', '--logLevel', 'warn'], { cwd: ROOT, stdio: 'inherit' });
  return { dir, temporary: true };
}

/** The floor pages into DIR/floor/ (vite with no config of the app's: a plain static build). */
async function buildFloor(dir: string): Promise<void> {
  const { build: viteBuild } = await import('vite');
  await viteBuild({ root: join(ROOT, 'bench/floor'), configFile: false, base: './', logLevel: 'warn', build: { outDir: join(dir, 'floor'), emptyOutDir: true, target: 'es2022' } });
}

// ---- static server -------------------------------------------------------------------------------
const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.webmanifest': 'application/manifest+json', '.svg': 'image/svg+xml', '.png': 'image/png', '.glb': 'model/gltf-binary', '.bin': 'application/octet-stream', '.ttf': 'font/ttf', '.woff2': 'font/woff2', '.wasm': 'application/wasm' };
/** Already compressed: sent as they are (a host's gzip leaves them alone too). */
const STORED = new Set(['.png', '.woff2']);

interface Sent {
  url: string;
  /** Epoch ms the request arrived. */
  at: number;
  bytes: number;
}

function serve(dir: string, log: Sent[]): Promise<Server> {
  const cache = new Map<string, Buffer>();
  const server = createServer((req, res) => {
    const url = decodeURIComponent((req.url ?? '/').split(/[?#]/)[0]!);
    let file = normalize(join(dir, url));
    if (file.startsWith(dir) && existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!file.startsWith(dir) || !existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    const ext = extname(file);
    const gzip = !STORED.has(ext) && /\bgzip\b/.test(String(req.headers['accept-encoding'] ?? ''));
    let body = cache.get(file + gzip);
    if (!body) cache.set(file + gzip, (body = gzip ? gzipSync(readFileSync(file), { level: 6 }) : readFileSync(file)));
    log.push({ url, at: Date.now(), bytes: body.length });
    res.writeHead(200, { 'Content-Type': TYPES[ext] ?? 'application/octet-stream', 'Content-Length': body.length, 'Cache-Control': 'no-cache', ...(gzip ? { 'Content-Encoding': 'gzip' } : {}) });
    res.end(body);
  });
  return new Promise((ok) => server.listen(PORT, '127.0.0.1', () => ok(server)));
}

// ---- CPU time of Chromium's processes -----------------------------------------------------------
/** A switch Chromium ignores, to find this bench's browser among the machine's processes. */
const MARKER = `--bench-site-${process.pid}`;
/** Clock ticks per second of /proc's utime and stime (Linux's USER_HZ). */
const TICKS = 100;
/** CPU ms used so far by this bench's Chromium and its child processes, by process type (renderer,
 * gpu-process, browser, and the rest as other). On a loaded machine the wall clock waits for other
 * jobs; CPU time does not. Null where /proc cannot be read. */
function chromiumCpu(): Record<string, number> | null {
  try {
    const procs = readdirSync('/proc')
      .filter((d) => /^\d+$/.test(d))
      .flatMap((pid) => {
        try {
          const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
          const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
          return [{ pid: Number(pid), ppid: Number(f[1]), ms: ((Number(f[11]) + Number(f[12])) / TICKS) * 1000, cmd: readFileSync(`/proc/${pid}/cmdline`, 'utf8') }];
        } catch {
          return []; // gone meanwhile
        }
      });
    const ours = new Set(procs.filter((p) => p.cmd.includes(MARKER)).map((p) => p.pid));
    for (let grew = true; grew; ) {
      grew = false;
      for (const p of procs)
        if (!ours.has(p.pid) && ours.has(p.ppid)) {
          ours.add(p.pid);
          grew = true;
        }
    }
    const out: Record<string, number> = { renderer: 0, 'gpu-process': 0, browser: 0, other: 0 };
    for (const p of procs) {
      if (!ours.has(p.pid)) continue;
      const type = /--type=([a-z-]+)/.exec(p.cmd)?.[1] ?? 'browser';
      out[type in out ? type : 'other']! += p.ms;
    }
    return out;
  } catch {
    return null;
  }
}

// ---- in-page probes (an init script: runs before the page's own) -------------------------------
/** tsx compiles the functions sent to the page with esbuild's keepNames, which calls __name. */
const KEEP_NAMES = { content: 'globalThis.__name = (f) => f;' };
declare global {
  interface Window {
    __bench: {
      firstGlDraw: number | null;
      frames: number[];
      /** done(t, shown): the end of the draw's task, and of the next frame rendered after it. */
      waiters: { ready: () => boolean; done: (t: number, shown: number) => void }[];
      /** When the page first asked a canvas for a WebGL context (ms after navigation). */
      contextAsked: number | null;
      /** ms spent inside WebGL calls (the page's thread waits there for Chromium's GPU process, which
       * makes the context, compiles the shaders and draws) and inside the meshopt decoder's
       * WebAssembly, summed from navigation; read at each performance.mark into `at`. */
      glMs: number;
      wasmMs: number;
      at: Record<string, { glMs: number; wasmMs: number }>;
    };
  }
}
function probes() {
  const bench: Window['__bench'] = { firstGlDraw: null, frames: [], waiters: [], contextAsked: null, glMs: 0, wasmMs: 0, at: {} };
  window.__bench = bench;
  let drew = false;
  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype] as unknown as Record<string, (...a: unknown[]) => unknown>[])
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
      const original = proto[name];
      if (!original) continue;
      proto[name] = function (this: unknown, ...a: unknown[]) {
        bench.firstGlDraw ??= performance.now();
        drew = true;
        if (bench.waiters.length) {
          const ready = bench.waiters.filter((w) => w.ready());
          bench.waiters = bench.waiters.filter((w) => !ready.includes(w));
          // The end of this task: the whole picture has been drawn; and the end of the next frame
          // rendered, when the page has put it on screen.
          for (const w of ready) {
            let drawn: number | undefined;
            let shown: number | undefined;
            const both = () => drawn !== undefined && shown !== undefined && w.done(drawn, shown);
            setTimeout(() => {
              drawn = performance.now();
              both();
            }, 0);
            nextFrame.push((t) => {
              shown = t;
              both();
            });
            window.requestAnimationFrame(() => undefined); // a frame comes even if the page asks none
          }
        }
        return original.apply(this, a);
      };
    }
  // Waiting for the end of the next frame rendered (its style, layout and paint): a message posted
  // from that frame's first animation-frame callback, before the page's own callback runs, so it is
  // the first task after the frame — not behind what the page itself posts for after the frame.
  let nextFrame: ((t: number) => void)[] = [];
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) =>
    raf((time) => {
      if (nextFrame.length > 0) {
        const waiting = nextFrame;
        nextFrame = [];
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          const t = performance.now();
          for (const w of waiting) w(t);
        };
        channel.port2.postMessage(0);
      }
      drew = false;
      const start = performance.now();
      callback(time);
      if (drew) {
        bench.frames.push(performance.now() - start);
        console.timeStamp('bench:drew'); // marks this callback in the trace (frame CPU time)
      }
    });
  // The first view's breakdown (phases()): time in every WebGL call until the first avatar draw, then
  // the calls are unwrapped again, so the per-frame numbers are not the wrappers'.
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, ...a: unknown[]) {
    if (/webgl/.test(String(a[0])) && bench.contextAsked === null) {
      bench.contextAsked = performance.now();
      bench.at['context asked'] = { glMs: bench.glMs, wasmMs: bench.wasmMs };
    }
    const start = performance.now();
    try {
      return (getContext as (...x: unknown[]) => unknown).apply(this, a);
    } finally {
      bench.glMs += performance.now() - start;
    }
  } as typeof getContext;
  const unwrap: (() => void)[] = [];
  for (const proto of [WebGL2RenderingContext.prototype, WebGLRenderingContext.prototype] as unknown as Record<string, unknown>[])
    for (const name of Object.getOwnPropertyNames(proto)) {
      const original = Object.getOwnPropertyDescriptor(proto, name)?.value as ((...a: unknown[]) => unknown) | undefined;
      if (typeof original !== 'function' || name === 'constructor') continue;
      proto[name] = function (this: unknown, ...a: unknown[]) {
        const start = performance.now();
        try {
          return original.apply(this, a);
        } finally {
          bench.glMs += performance.now() - start;
        }
      };
      unwrap.push(() => (proto[name] = original));
    }
  // three's MeshoptDecoder instantiates its WebAssembly on the page's thread and calls its exports.
  const instantiate = WebAssembly.instantiate as (...a: unknown[]) => Promise<WebAssembly.WebAssemblyInstantiatedSource>;
  (WebAssembly as { instantiate: unknown }).instantiate = async (...a: unknown[]) => {
    const result = await instantiate.apply(WebAssembly, a);
    const exports: Record<string, unknown> = {};
    for (const [key, value] of Object.entries(result.instance.exports))
      exports[key] =
        typeof value === 'function'
          ? (...x: unknown[]) => {
              const start = performance.now();
              try {
                return (value as (...y: unknown[]) => unknown)(...x);
              } finally {
                bench.wasmMs += performance.now() - start;
              }
            }
          : value;
    return { module: result.module, instance: { exports } };
  };
  const mark = performance.mark.bind(performance);
  performance.mark = (name: string, options?: PerformanceMarkOptions) => {
    const entry = mark(name, options);
    bench.at[name] ??= { glMs: bench.glMs, wasmMs: bench.wasmMs };
    if (name === 'avatar-first-draw') for (const u of unwrap) u();
    return entry;
  };
}

// ---- measurements --------------------------------------------------------------------------------
/** The first view in phases, each ending at a moment the page marks (src/app/first-view.ts,
 * src/player/stage.ts) or the probes see: [what ends it, the row's words]. */
const PHASES = [
  ['html', 'HTML parsed (domInteractive)'],
  ['first-view:script', "the page's first script runs"],
  ['context asked', 'three.js and the stage code in (a WebGL context asked for)'],
  ['stage:webgl', 'WebGL context made (renderer, extensions, canvas size)'],
  ['stage:compile', 'avatar loaded: files in, glTF parsed, meshopt decoded, bound'],
  ['stage:compiled', 'shaders handed to the GPU process to compile'],
  ['avatar-first-draw', 'first draw (waits for the programs to link, then draws)'],
] as const;
interface Phase {
  /** ms after navigation. */
  end: number;
  /** ms since the phase before (from navigation for the first). */
  ms: number;
  /** Of those, ms inside WebGL calls and inside the meshopt decoder's WebAssembly. */
  glMs: number;
  wasmMs: number;
}

interface Run {
  /** By PHASES' first column; a phase the build does not mark is missing. */
  phases: Record<string, Phase>;
  /** When the avatar's .glb had arrived (responseEnd, ms after navigation). */
  glbIn: number | null;
  /** CPU ms Chromium's processes used from navigation until the draw was seen, by process type. */
  cpu: Record<string, number> | null;
  /** --compositor: the pictures composited before the first draw. */
  composited: Composited | null;
  drawMs: number;
  signal: string;
  kb: number;
  requests: number;
  fontsKb: number;
  avatarKb: number;
  edits: Record<string, number | null>;
  frameP50: number;
  frameP90: number;
  /** The same frames' main-thread CPU ms (trace). */
  frameCpuP50: number;
  frameCpuP90: number;
  /** Their part before renderer.render (playback.tick), main-thread CPU ms (trace). */
  tickCpuP50: number | null;
  tickCpuP90: number | null;
  /** The page's style, layout and paint after those callbacks, main-thread CPU ms (trace). */
  pageCpuP50: number;
  pageCpuP90: number;
  /** Callbacks that drew while traced. */
  framesDrawn: number;
  appP50: number | null;
  appP90: number | null;
}

const pct = (values: number[], p: number) => {
  const s = [...values].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))]! : NaN;
};

/** Where an edit's time went, by the engine's measures (src/engine/client.ts: `engine <op>` from
 * request to answer, detail.worker = the handler's run in the Worker), per `${kind} ${signs}`. */
interface Split {
  requests: number;
  /** ms from the first request to the last answer's arrival, summed over requests. */
  engineMs: number;
  workerMs: number;
  /** ms of the edit outside the engine's requests: main thread before and after, and the draw. */
  restMs: number;
  /** ms from the edit to the end of the next frame rendered after the draw (on screen). */
  shownMs: number;
}
const SPLITS: Record<string, Split[]> = {};

/** Runs `change` in the page and resolves with the ms from it to the end of the first draw that shows
 * the new clip; null when nothing came within 5 s (the build does not react to that change). */
async function timeChange(page: Page, kind: 'ui' | 'url' | 'element', text: string): Promise<number | null> {
  const result = await page.evaluate(
    ([kind, text]) =>
      new Promise<{ ms: number; split: Split } | null>((resolve) => {
        const bench = window.__bench;
        let arrived = false;
        const element = document.querySelector('signing-avatar');
        const before = document.body.dataset.clip;
        if (element) element.addEventListener('ready', () => (arrived = true), { once: true });
        const start = performance.now();
        const done = (t: number, shown: number) => {
          // The engine keeps the latest measure per op: one per op an edit asks for.
          const engine = (performance.getEntriesByType('measure') as PerformanceMeasure[]).filter((m) => m.name.startsWith('engine ') && m.startTime >= start && m.startTime + m.duration <= t);
          const engineMs = engine.reduce((n, m) => n + m.duration, 0);
          const workerMs = engine.reduce((n, m) => n + ((m.detail as { worker?: number } | null)?.worker ?? 0), 0);
          resolve({ ms: t - start, split: { requests: engine.length, engineMs, workerMs, restMs: t - start - engineMs, shownMs: shown - start } });
        };
        bench.waiters.push({ ready: () => (element ? arrived : document.body.dataset.clip !== before), done });
        setTimeout(() => resolve(null), 5_000);
        if (kind === 'element') element!.setAttribute('fsw', text);
        else if (kind === 'url') location.hash = `#fsw=${encodeURIComponent(text)}`;
        else {
          const box = document.getElementById('notation') as HTMLTextAreaElement;
          box.value = text;
          box.dispatchEvent(new Event('input', { bubbles: true }));
        }
      }),
    [kind, text] as const,
  );
  if (result) (SPLITS[`${kind} ${text.split(' ').length}`] ??= []).push(result.split);
  return result?.ms ?? null;
}

async function runApp(browser: Browser, base: string, log: Sent[]): Promise<Run> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.addInitScript(KEEP_NAMES);
  await page.addInitScript(probes);
  log.length = 0;
  if (COMPOSITOR) await browser.startTracing(page, { categories: COMPOSITOR_TRACE });
  const cpuBefore = chromiumCpu();
  await page.goto(`${base}/#text=hello`);
  await page.waitForFunction(() => performance.getEntriesByName('avatar-first-draw').length > 0 || window.__bench.firstGlDraw !== null, null, { timeout: 60_000 });
  const cpuAfter = chromiumCpu();
  const cpu = cpuBefore && cpuAfter ? Object.fromEntries(Object.entries(cpuAfter).map(([k, v]) => [k, v - (cpuBefore[k] ?? 0)])) : null;
  const drawn = await page.evaluate(() => {
    const mark = performance.getEntriesByName('avatar-first-draw')[0];
    return { ms: mark ? mark.startTime : window.__bench.firstGlDraw!, signal: mark ? 'mark' : 'first GL draw', origin: performance.timeOrigin };
  });
  const composited = COMPOSITOR ? compositedBefore(await browser.stopTracing(), drawn.ms) : null;
  const at = drawn.origin + drawn.ms;
  const before = log.filter((s) => s.at <= at);
  const seen = await page.evaluate(() => {
    const mark = (name: string) => performance.getEntriesByName(name, 'mark')[0]?.startTime ?? null;
    const b = window.__bench;
    return {
      ends: {
        html: (performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming).domInteractive,
        'context asked': b.contextAsked,
        ...Object.fromEntries(['first-view:script', 'stage:webgl', 'stage:compile', 'stage:compiled', 'avatar-first-draw'].map((n) => [n, mark(n)])),
      } as Record<string, number | null>,
      at: b.at,
      glbIn: (performance.getEntriesByType('resource') as PerformanceResourceTiming[]).find((r) => /\/avatars\/[^/]+\.glb$/.test(r.name))?.responseEnd ?? null,
    };
  });
  const phases: Record<string, Phase> = {};
  let last = { end: 0, glMs: 0, wasmMs: 0 };
  for (const [key] of PHASES) {
    const end = seen.ends[key];
    if (end === null || end === undefined) continue;
    const sums = seen.at[key] ?? { glMs: last.glMs, wasmMs: last.wasmMs };
    phases[key] = { end, ms: end - last.end, glMs: sums.glMs - last.glMs, wasmMs: sums.wasmMs - last.wasmMs };
    last = { end, ...sums };
  }
  const kb = (list: Sent[]) => list.reduce((n, s) => n + s.bytes, 0) / 1024;
  if (args.has('verbose')) for (const s of before) console.log(`    ${(s.at - drawn.origin).toFixed(0).padStart(6)} ms ${(s.bytes / 1024).toFixed(1).padStart(8)} KB ${s.url}`);
  const edits: Record<string, number | null> = {};
  let frames: { all: number[]; app: number[] | null } = { all: [], app: null };
  let cpuFrames: ReturnType<typeof drawnFrameCpu> = { all: [], tick: [], page: [] };
  if (!FIRST_ONLY) {
    // The words' clip first: the edits replace it.
    await page.waitForFunction(() => document.body.dataset.clip !== undefined, null, { timeout: 60_000 });
    await page.waitForTimeout(500);
    for (let n = 0; n < (FRAMES_ONLY ? 0 : 3); n++) {
      for (const [kind, set] of [['ui', 0], ['url', 1]] as const) {
        edits[`${kind} ${n + 1}`] = await timeChange(page, kind, TEXTS[set]![n]!);
        await page.waitForTimeout(300);
      }
    }
    // Frames while signing three signs (about 4 s of clip, looped): at least 2.5 s and FRAMES_MIN
    // drawn frames are timed (a loaded machine draws a few frames a second), at most 60 s.
    await timeChange(page, 'ui', TEXTS[1]![2]!);
    await page.evaluate(() => {
      const playback = (window as { __app?: { playback: { loop: boolean; tick(now: number): void } } }).__app?.playback;
      if (playback) playback.loop = true;
      // The app's part of each frame before renderer.render (player.ts: playback.tick poses the
      // avatar and updates the page), marked in the trace for its CPU time.
      if (playback && !Object.hasOwn(playback, 'tick')) {
        const tick = playback.tick.bind(playback);
        playback.tick = (now) => {
          console.timeStamp('bench:tick');
          tick(now);
          console.timeStamp('bench:ticked');
        };
      }
      window.__bench.frames = [];
      (window as { __app?: { stats: { frames?: { reset(): void } } } }).__app?.stats.frames?.reset();
    });
    await browser.startTracing(page, { categories: ['devtools.timeline'] });
    await page.waitForTimeout(2500);
    await page.waitForFunction((n) => window.__bench.frames.length >= n, FRAMES_MIN, { timeout: 60_000 }).catch(() => undefined);
    const trace = await browser.stopTracing();
    if (TRACE) writeFileSync(TRACE, trace);
    cpuFrames = drawnFrameCpu(trace);
    frames = await page.evaluate(() => {
      const split = (window as { __app?: { stats: { frames?: { outsideRender(): number[] } } } }).__app?.stats.frames;
      return { all: window.__bench.frames, app: split ? split.outsideRender() : null };
    });
  }
  await context.close();
  return {
    phases,
    glbIn: seen.glbIn,
    cpu,
    composited,
    drawMs: drawn.ms,
    signal: drawn.signal,
    kb: kb(before),
    requests: before.length,
    fontsKb: kb(before.filter((s) => /\.(ttf|woff2?)$/.test(s.url))),
    avatarKb: kb(before.filter((s) => /\/avatars\/.*\.(glb|bin)$/.test(s.url))), // the glb and, if fetched before the draw, its face morphs
    edits,
    frameP50: pct(frames.all, 50),
    frameP90: pct(frames.all, 90),
    frameCpuP50: pct(cpuFrames.all, 50),
    frameCpuP90: pct(cpuFrames.all, 90),
    tickCpuP50: cpuFrames.tick.length ? pct(cpuFrames.tick, 50) : null,
    tickCpuP90: cpuFrames.tick.length ? pct(cpuFrames.tick, 90) : null,
    pageCpuP50: pct(cpuFrames.page, 50),
    pageCpuP90: pct(cpuFrames.page, 90),
    framesDrawn: cpuFrames.all.length,
    appP50: frames.app ? pct(frames.app, 50) : null,
    appP90: frames.app ? pct(frames.app, 90) : null,
  };
}

/** Per animation-frame callback that drew (the probes' 'bench:drew' time stamp inside it), from a
 * devtools.timeline trace, main-thread CPU ms: the whole callback (FireAnimationFrame's tdur); the
 * app's part before renderer.render (thread time between the 'bench:tick' and 'bench:ticked' stamps
 * around playback.tick); and the rendering of the page that follows the callback in the same frame
 * (style, layout, paint: what the frame's DOM changes cost after the JS). */
function drawnFrameCpu(trace: Buffer): { all: number[]; tick: number[]; page: number[] } {
  type Event = { name: string; ph: string; ts: number; dur?: number; tts?: number; tdur?: number; tid: number; args?: { data?: { message?: string } } };
  const events = (JSON.parse(trace.toString()) as { traceEvents: Event[] }).traceEvents;
  const stamps = (message: string) => events.filter((e) => e.name === 'TimeStamp' && e.args?.data?.message === message);
  const [drew, ticks, ticked] = [stamps('bench:drew'), stamps('bench:tick'), stamps('bench:ticked')];
  const inside = (marks: Event[], f: Event) => marks.find((m) => m.tid === f.tid && m.ts >= f.ts && m.ts <= f.ts + f.dur!);
  const callbacks = events.filter((e) => e.name === 'FireAnimationFrame' && e.ph === 'X' && e.tdur !== undefined);
  const timeline = events.filter((e) => e.ph === 'X' && (e.name === 'FireAnimationFrame' || PAGE_RENDERING.has(e.name))).sort((a, b) => a.ts - b.ts);
  const out = { all: [] as number[], tick: [] as number[], page: [] as number[] };
  for (const f of callbacks) {
    if (!inside(drew, f)) continue;
    out.all.push(f.tdur! / 1000);
    const [from, to] = [inside(ticks, f), inside(ticked, f)];
    if (from?.tts !== undefined && to?.tts !== undefined) out.tick.push((to.tts - from.tts) / 1000);
    // After the callbacks (another may follow in the same frame), up to the frame's last step,
    // Layerize; events nested in one counted (Paint in Paint) are not counted again.
    let page = 0;
    let covered = f.ts + f.dur!;
    for (const e of timeline) {
      if (e.tid !== f.tid || e.ts < covered) continue;
      if (e.name === 'FireAnimationFrame') {
        if (page > 0) break;
        covered = e.ts + e.dur!;
        continue;
      }
      page += (e.tdur ?? 0) / 1000;
      covered = e.ts + e.dur!;
      if (e.name === 'Layerize') break;
    }
    out.page.push(page);
  }
  return out;
}
/** The trace events of the page's own rendering after the frame's callbacks. */
const PAGE_RENDERING = new Set(['UpdateLayoutTree', 'Layout', 'PrePaint', 'Paint', 'Layerize']);

/** The pictures composited before the first draw (--compositor). */
interface Composited {
  /** The display compositor's swaps from navigation to the first-draw mark, and the GPU process's
   * main thread ms in them. */
  swaps: number;
  ms: number;
  /** Of those, after the stage's WebGL context was made ('stage:webgl'), the ones with a new picture
   * of the page in them (not only the browser's own), and their ms. */
  page: number;
  pageMs: number;
}
const COMPOSITOR_TRACE = ['viz', 'blink.user_timing'];

/** Reads a trace of COMPOSITOR_TRACE over one load: the swaps (SkiaOutputSurfaceImplOnGpu::SwapBuffers)
 * up to the page's 'avatar-first-draw' mark, `drawMs` after navigation. A swap has a picture of the
 * page when a compositor frame from a frame sink other than the browser's (client id 0) was received
 * since the swap before. */
function compositedBefore(trace: Buffer, drawMs: number): Composited {
  type Event = { name: string; ts: number; dur?: number; args?: { chrome_graphics_pipeline?: { step?: string; frame_sink_id?: { frame_sink_client_id?: number } } } };
  const events = (JSON.parse(trace.toString()) as { traceEvents: Event[] }).traceEvents.sort((a, b) => a.ts - b.ts);
  const out: Composited = { swaps: 0, ms: 0, page: 0, pageMs: 0 };
  const draw = events.find((e) => e.name === 'avatar-first-draw');
  if (!draw) return out;
  const start = draw.ts - drawMs * 1000;
  const context = events.find((e) => e.name === 'stage:webgl')?.ts ?? Infinity;
  let pagePicture = false;
  for (const e of events) {
    if (e.ts < start || e.ts > draw.ts) continue;
    const step = e.args?.chrome_graphics_pipeline;
    if (step?.step === 'STEP_RECEIVE_COMPOSITOR_FRAME' && step.frame_sink_id?.frame_sink_client_id !== 0) pagePicture = true;
    if (e.name !== 'SkiaOutputSurfaceImplOnGpu::SwapBuffers' || e.dur === undefined) continue;
    out.swaps++;
    out.ms += e.dur / 1000;
    if (e.ts > context && pagePicture) {
      out.page++;
      out.pageMs += e.dur / 1000;
    }
    pagePicture = false;
  }
  return out;
}

/** One cold load of a floor page: ms to its first-draw mark, the CPU ms until then, and (--compositor)
 * the pictures composited. */
async function runFloor(browser: Browser, url: string): Promise<{ drawMs: number; cpu: number | null; composited: Composited | null }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  if (COMPOSITOR) await browser.startTracing(page, { categories: COMPOSITOR_TRACE });
  const before = chromiumCpu();
  await page.goto(url);
  await page.waitForFunction(() => performance.getEntriesByName('avatar-first-draw').length > 0, null, { timeout: 60_000 });
  const after = chromiumCpu();
  const drawMs = await page.evaluate(() => performance.getEntriesByName('avatar-first-draw')[0]!.startTime);
  const composited = COMPOSITOR ? compositedBefore(await browser.stopTracing(), drawMs) : null;
  await context.close();
  const total = (c: Record<string, number>) => Object.values(c).reduce((a, b) => a + b, 0);
  return { drawMs, cpu: before && after ? total(after) - total(before) : null, composited };
}

async function runElement(browser: Browser, base: string): Promise<(number | null)[]> {
  const context = await browser.newContext({ viewport: { width: 800, height: 700 } });
  const page = await context.newPage();
  await page.addInitScript(KEEP_NAMES);
  await page.addInitScript(probes);
  await page.goto(`${base}/element/bench.html`);
  await page.waitForFunction(() => window.__bench.firstGlDraw !== null, null, { timeout: 60_000 });
  await page.waitForTimeout(500);
  const out: (number | null)[] = [];
  for (let n = 0; n < 3; n++) {
    out.push(await timeChange(page, 'element', TEXTS[n % 2]![n]!));
    await page.waitForTimeout(300);
  }
  await context.close();
  return out;
}

// ---- report --------------------------------------------------------------------------------------
const fmt = (values: (number | null)[], digits = 0, unit = '') => {
  const v = values.filter((x): x is number => x !== null && Number.isFinite(x));
  if (v.length === 0) return 'n/a (no reaction)';
  const s = [...v].sort((a, b) => a - b);
  const median = s.length % 2 ? s[(s.length - 1) / 2]! : (s[s.length / 2 - 1]! + s[s.length / 2]!) / 2;
  return `${median.toFixed(digits)}${unit} (${s[0]!.toFixed(digits)}–${s.at(-1)!.toFixed(digits)})${v.length < values.length ? ` [${values.length - v.length} of ${values.length} runs no reaction]` : ''}`;
};

async function main() {
  const { dir, temporary } = build();
  const page = join(dir, 'element/bench.html');
  if (existsSync(join(dir, 'element/signing-avatar.js')))
    writeFileSync(page, `<!doctype html><meta charset="utf-8"><title>bench</title><script type="module" src="./signing-avatar.js"></script><signing-avatar fsw="${TEXTS[1]![0]}" style="display:block;width:480px;height:360px"></signing-avatar>`);
  if (FLOOR) await buildFloor(dir);
  const log: Sent[] = [];
  const server = await serve(dir, log);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: [MARKER, '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const base = `http://127.0.0.1:${PORT}`;
  const runs: Run[] = [];
  const element: (number | null)[][] = [];
  const floor = Object.fromEntries(Object.keys(FLOOR_KINDS).map((k) => [k, [] as Awaited<ReturnType<typeof runFloor>>[]]));
  try {
    for (let i = 0; i < RUNS; i++) {
      runs.push(await runApp(browser, base, log));
      if (existsSync(page) && !FIRST_ONLY && !FRAMES_ONLY) element.push(await runElement(browser, base));
      if (FLOOR) for (const kind of Object.keys(FLOOR_KINDS)) floor[kind]!.push(await runFloor(browser, `${base}/floor/?kind=${kind}`));
    }
  } finally {
    await browser.close();
    server.close();
    if (temporary) rmSync(dir, { recursive: true, force: true });
  }
  const col = <K extends keyof Run>(k: K) => runs.map((r) => r[k] as number | null);
  console.log(`site bench: ${RUNS} cold runs, #text=hello, median (min–max); gzip bodies as the server sent them`);
  console.log(`  bytes before the avatar is first drawn   ${fmt(col('kb'), 0, ' KB')} in ${fmt(col('requests'))} requests`);
  console.log(`    of which SignWriting fonts            ${fmt(col('fontsKb'), 0, ' KB')}`);
  console.log(`    of which the avatar (.glb, .bin)      ${fmt(col('avatarKb'), 0, ' KB')}`);
  console.log(`  navigation → first avatar draw           ${fmt(col('drawMs'), 0, ' ms')} (signal: ${[...new Set(runs.map((r) => r.signal))].join(', ')})`);
  console.log(`    by phase: ends at (ms after navigation) · takes (ms) · of which in WebGL calls, i.e. mostly waiting for the GPU process (ms)`);
  for (const [key, words] of PHASES) {
    const of = (k: keyof Phase) => runs.map((r) => r.phases[key]?.[k] ?? null);
    if (of('end').every((v) => v === null)) continue;
    const wasm = key === 'stage:compile' ? ` · meshopt WebAssembly ${fmt(of('wasmMs'), 0)}` : '';
    console.log(`    ${words.padEnd(62)} ${fmt(of('end'), 0).padEnd(16)} · ${fmt(of('ms'), 0).padEnd(16)} · GL ${fmt(of('glMs'), 0)}${wasm}`);
  }
  console.log(`    (the avatar's .glb had arrived at ${fmt(col('glbIn'), 0, ' ms')})`);
  if (runs.every((r) => r.cpu)) {
    const cpu = (k: string) => fmt(runs.map((r) => (k === 'total' ? Object.values(r.cpu!).reduce((a, b) => a + b, 0) : r.cpu![k]!)), 0);
    console.log(`    CPU ms of Chromium's processes until the draw was seen (10 ms ticks; the same on a loaded machine): renderer ${cpu('renderer')} · GPU process ${cpu('gpu-process')} · browser ${cpu('browser')} · other ${cpu('other')} · total ${cpu('total')}`);
  }
  const composited = (list: (Composited | null)[]) => {
    const c = list.filter((x): x is Composited => x !== null);
    return c.length ? ` · composited ${fmt(c.map((x) => x.swaps))} pictures in ${fmt(c.map((x) => x.ms), 0, ' ms')} of the GPU process's main thread` : '';
  };
  if (COMPOSITOR) {
    const c = runs.map((r) => r.composited!);
    console.log(`    pictures composited before the draw (trace): ${fmt(c.map((x) => x.swaps))} in ${fmt(c.map((x) => x.ms), 0, ' ms')} of the GPU process's main thread; after the WebGL context, with a picture of the page ${fmt(c.map((x) => x.page))} in ${fmt(c.map((x) => x.pageMs), 0, ' ms')}`);
  }
  if (FLOOR)
    for (const [kind, words] of Object.entries(FLOOR_KINDS))
      console.log(`    floor, ${words.padEnd(70)} ${fmt(floor[kind]!.map((f) => f.drawMs), 0, ' ms')} · CPU ${fmt(floor[kind]!.map((f) => f.cpu), 0, ' ms')}${composited(floor[kind]!.map((f) => f.composited))}`);
  if (FIRST_ONLY) return;
  for (const kind of ['ui', 'url'])
    console.log(`  edit → new clip drawn, ${kind === 'ui' ? 'UI (typing, debounced)' : 'URL #fsw= (no debounce)'}  ${[1, 2, 3].map((n) => `${n} sign${n > 1 ? 's' : ''} ${fmt(runs.map((r) => r.edits[`${kind} ${n}`] ?? null), 0, ' ms')}`).join(' / ')}`);
  if (element.length) console.log(`  edit → new clip drawn, element fsw attribute  ${[0, 1, 2].map((n) => `${n + 1} sign${n ? 's' : ''} ${fmt(element.map((e) => e[n] ?? null), 0, ' ms')}`).join(' / ')}`);
  for (const kind of ['url', 'element']) {
    const rows = [1, 2, 3].map((n) => SPLITS[`${kind} ${n}`] ?? []);
    if (rows.every((r) => r.length === 0)) continue;
    const part = (r: Split[], k: keyof Split, unit: string) => fmt(r.map((x) => x[k]), 0, unit);
    console.log(`    ${kind}: edit → the next frame rendered after that draw (on screen)  ${rows.map((r, i) => `${i + 1} sign${i ? 's' : ''} ${part(r, 'shownMs', ' ms')}`).join(' / ')}`);
    console.log(`    ${kind}: engine requests / ms request→answer / of which in the Worker / outside the engine  ${rows.map((r, i) => `${i + 1}: ${part(r, 'requests', '')} / ${part(r, 'engineMs', '')} / ${part(r, 'workerMs', '')} / ${part(r, 'restMs', '')}`).join(' · ')}`);
  }
  console.log(`  JS per rendered frame while signing (rAF callback incl. WebGL calls) p50 ${fmt(col('frameP50'), 2, ' ms')} · p90 ${fmt(col('frameP90'), 2, ' ms')}`);
  console.log(`    the same callbacks' main-thread CPU time (trace) p50 ${fmt(col('frameCpuP50'), 2, ' ms')} · p90 ${fmt(col('frameCpuP90'), 2, ' ms')} · ${fmt(col('framesDrawn'))} frames drawn`);
  if (runs.every((r) => r.tickCpuP50 !== null)) console.log(`      of which outside renderer.render (playback.tick: posing, camera, the page's per-frame updates) p50 ${fmt(col('tickCpuP50'), 2, ' ms')} · p90 ${fmt(col('tickCpuP90'), 2, ' ms')}`);
  console.log(`    then the page's style, layout and paint in the same frames, main-thread CPU (trace) p50 ${fmt(col('pageCpuP50'), 2, ' ms')} · p90 ${fmt(col('pageCpuP90'), 2, ' ms')}`);
  if (runs.every((r) => r.appP50 !== null)) console.log(`    outside renderer.render, wall clock (app's own split) p50 ${fmt(col('appP50'), 2, ' ms')} · p90 ${fmt(col('appP90'), 2, ' ms')}`);
}

await main();
