// JS per frame of the player, in Node: a real clip (dictionary signs with face symbols, so BAPs,
// FAPs and morphs all move) played through Playback onto the bound avatar ada, as the page's frame
// callback does (src/app/main.ts: applyFrame), plus the scene's matrix update that three.js'
// renderer.render runs before drawing (so moving matrix work from applyFrame into the renderer
// would not look like a saving). Drawing itself (WebGL) is not here: bench/site measures it in a
// browser. Prints µs per frame, median and p90 per pass and their range over passes; asserts nothing.
// Needs ../shared/data (says so otherwise). Argument: passes (default 5).
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSpml } from '../src/notation/index.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { loadAvatar } from '../src/avatar/load.ts';
import { Playback } from '../src/player/playback.ts';
import type { AvatarProfile } from '../src/avatar/profile.ts';

const root = resolve(import.meta.dirname, '..');
const spml = resolve(root, '../shared/data/sgn4.spml');
if (!existsSync(spml)) {
  console.log(`no ${spml}: nothing to measure`);
  process.exit(0);
}
const passes = Math.max(1, Number(process.argv[2] ?? 5));
// Eight entries that write face symbols (heads and faces are S2ff–S36x) and move their hands.
const signs = parseSpml(readFileSync(spml, 'utf8'))
  .entries.flatMap((e) => (e.sign && /S3[0-5][0-9a-f]/.test(e.fsw ?? '') && /S2[2-9a-f][0-9a-f]/.test(e.fsw ?? '') ? [e.sign] : []))
  .slice(0, 8);
const clip = synthesize(signs);
const avatar = await loadAvatar(new Uint8Array(readFileSync(resolve(root, 'public/avatars/ada.glb'))), JSON.parse(readFileSync(resolve(root, 'public/avatars/ada.json'), 'utf8')) as AvatarProfile, { file: (uri) => readFileSync(resolve(root, 'public/avatars', uri)) });

const target = new EventTarget();
let frames = 0;
target.addEventListener('frame', () => frames++);
const playback = new Playback(target, (frame) => avatar.applyFrame(clip, frame));
playback.load(clip, false);

const quantile = (sorted: number[], q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
const medians: number[] = [];
const p90s: number[] = [];
// One warm-up pass first: the numbers are for a page that has been signing, not for the JIT's first compile.
for (let pass = -1; pass < passes; pass++) {
  const times: number[] = [];
  playback.seek(0);
  playback.play();
  let now = 0;
  playback.tick(now); // the first tick only starts the clock
  while (playback.playing) {
    now += 1000 / clip.frameRate; // one clip frame per tick, as at 25 frames/s
    const t0 = performance.now();
    playback.tick(now);
    avatar.scene.updateMatrixWorld();
    times.push((performance.now() - t0) * 1000);
  }
  if (pass < 0) continue;
  times.sort((a, b) => a - b);
  medians.push(quantile(times, 0.5));
  p90s.push(quantile(times, 0.9));
}
const range = (v: number[]) => {
  const s = [...v].sort((a, b) => a - b);
  return `${s[Math.floor(s.length / 2)]!.toFixed(0)} µs (${s[0]!.toFixed(0)}–${s[s.length - 1]!.toFixed(0)})`;
};
console.log(`player frame in Node ${process.version}: ${signs.length} signs, ${clip.frameCount} frames, ${passes} passes, avatar ada (${frames} frame events):`);
console.log(`  per frame (Playback.tick → applyFrame, + the renderer's scene.updateMatrixWorld): p50 ${range(medians)}, p90 ${range(p90s)}   goal p50 ≤ 500 µs`);
