// Synthesis speed: signs per second over the whole SignPuddle ASL dictionary, single-threaded, and
// how far that is from the floor. Prints numbers; asserts nothing. Needs ../shared/data (says so
// otherwise). Arguments: runs (default 3) and a sign limit for a quick run. Each is timed by the
// clock and by this process's CPU time (user + system): on a machine shared with other work the
// clock counts their time too, the CPU time much less.
//
// The floor is the least any synthesizer must spend: writing the values of its output. For each
// sign, with the frame count its clip has, it allocates the clip's BAP and FAP rows (frames × 186 and
// frames × 68 Int32, as assemble() does) and writes every value once from a cheap per-value
// expression (so the writes cannot be folded into a memset). Nothing else: no reading, no
// interpreting, no IK. "× floor" = synthesis time / floor time over the same frames.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSpml } from '../src/notation/index.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { BAP_COUNT, FAP_COUNT } from '../src/mpeg4/clip.ts';

const path = resolve(import.meta.dirname, '../../shared/data/sgn4.spml');
if (!existsSync(path)) {
  console.log(`no ${path}: nothing to measure`);
  process.exit(0);
}
const runs = Math.max(1, Number(process.argv[2] ?? 3));
const limit = Number(process.argv[3] ?? Infinity);
const signs = parseSpml(readFileSync(path, 'utf8')).entries.flatMap((e) => (e.sign ? [e.sign] : [])).slice(0, limit);

const cpuMs = (since: NodeJS.CpuUsage) => {
  const u = process.cpuUsage(since);
  return (u.user + u.system) / 1000;
};

/** Milliseconds (clock, CPU) to synthesize every sign alone (as the dictionary view does), and the frame counts. */
function synthesisRun(): { ms: number; cpu: number; frames: number[] } {
  const frames: number[] = [];
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  for (const sign of signs) frames.push(synthesize([sign]).frameCount);
  return { ms: performance.now() - t0, cpu: cpuMs(c0), frames };
}

let sink = 0;
/** Milliseconds (clock, CPU) to allocate and write the BAP and FAP values of clips of these frame counts. */
function floorRun(frames: readonly number[]): { ms: number; cpu: number } {
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  for (const n of frames) {
    const bap = new Int32Array(n * BAP_COUNT);
    const fap = new Int32Array(n * FAP_COUNT);
    for (let i = 0; i < bap.length; i++) bap[i] = (i * 7) & 1023;
    for (let i = 0; i < fap.length; i++) fap[i] = (i * 5) & 511;
    sink += bap[bap.length - 1]! + fap[fap.length - 1]!;
  }
  return { ms: performance.now() - t0, cpu: cpuMs(c0) };
}

const stats = (values: number[], digits: number) => {
  const s = [...values].sort((a, b) => a - b);
  return `median ${s[Math.floor(s.length / 2)]!.toFixed(digits)} (${s[0]!.toFixed(digits)}–${s[s.length - 1]!.toFixed(digits)})`;
};

const rates: number[] = [];
const cpuRates: number[] = [];
const floors: number[] = [];
const ratios: number[] = [];
const cpuRatios: number[] = [];
let totalFrames = 0;
for (let run = 0; run < runs; run++) {
  const synthesis = synthesisRun();
  totalFrames = synthesis.frames.reduce((a, b) => a + b, 0);
  // The floor is timed a few times per run (it is short) and its least taken: the JIT's first pass
  // and a stray GC would otherwise make the ratio look better than it is.
  const tries = Array.from({ length: 5 }, () => floorRun(synthesis.frames));
  const floor = Math.min(...tries.map((t) => t.ms));
  const floorCpu = Math.min(...tries.map((t) => t.cpu));
  rates.push((signs.length / synthesis.ms) * 1000);
  cpuRates.push((signs.length / synthesis.cpu) * 1000);
  floors.push(floor);
  ratios.push(synthesis.ms / floor);
  cpuRatios.push(synthesis.cpu / floorCpu);
  console.log(`  run ${run + 1}: synthesis ${Math.round(synthesis.ms)} ms (CPU ${Math.round(synthesis.cpu)} ms), floor ${floor.toFixed(1)} ms (CPU ${floorCpu.toFixed(1)} ms)`);
}
console.log(`synthesized ${signs.length} signs alone, ${totalFrames} frames, ${runs} runs (Node ${process.version}):`);
console.log(`  signs/s: ${stats(rates, 1)}; per CPU second: ${stats(cpuRates, 1)}`);
console.log(`  floor (allocate and write ${totalFrames} × ${BAP_COUNT + FAP_COUNT} Int32 values): ${stats(floors, 1)} ms`);
console.log(`  × floor: ${stats(ratios, 1)}; in CPU time: ${stats(cpuRatios, 1)}   goal ≤ 10`);
if (sink === 0.5) console.log(sink); // keeps the floor's writes observable
