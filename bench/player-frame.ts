// JS per frame of the player, in Node: a real clip (dictionary signs with face symbols, so BAPs,
// FAPs and morphs all move) played through Playback onto the bound avatar ada, as the page's frame
// callback does (src/app/player.ts: applyFrame). applyFrame leaves the world matrices up to date,
// redoing only the subtrees that moved, and the stage no longer has three.js recompute the whole
// scene's matrices at each draw (src/player/stage.ts: matrixWorldAutoUpdate off), so this is all the
// pose work of a frame. Drawing itself (WebGL) is not here: bench/site measures it in a browser.
// Prints µs per frame, median and p90 per pass and their range over passes; asserts nothing. After
// the timed passes it checks, frame by frame, that the played avatar's world matrices and morph
// weights are bitwise those of a second avatar posed from scratch (reset, applyFrame, a forced full
// scene.updateMatrixWorld), and prints how many differ.
// Needs ../shared/data (says so otherwise). Argument: passes (default 5).
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSpml } from '../src/notation/index.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { loadAvatar } from '../src/avatar/load.ts';
import { Playback } from '../src/player/playback.ts';
import type { AvatarProfile } from '../src/avatar/profile.ts';
import type { Mesh, Object3D } from 'three';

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
const load = () => loadAvatar(new Uint8Array(readFileSync(resolve(root, 'public/avatars/ada.glb'))), JSON.parse(readFileSync(resolve(root, 'public/avatars/ada.json'), 'utf8')) as AvatarProfile, { file: (uri) => readFileSync(resolve(root, 'public/avatars', uri)) });
const avatar = await load();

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
console.log(`  per frame (Playback.tick → applyFrame, world matrices included): p50 ${range(medians)}, p90 ${range(p90s)}   goal p50 ≤ 500 µs`);

// The check: the played avatar, frame by frame in order, against one posed from scratch each frame.
const reference = await load();
const nodesOf = (root: Object3D) => {
  const list: Object3D[] = [];
  root.traverse((o) => list.push(o));
  return list;
};
const played = nodesOf(avatar.scene);
const fresh = nodesOf(reference.scene);
const weightsOf = (list: Object3D[]) => list.flatMap((o) => ((o as Mesh).morphTargetInfluences ? [(o as Mesh).morphTargetInfluences!] : []));
const playedWeights = weightsOf(played);
const freshWeights = weightsOf(fresh);
let matrixDiffs = 0;
let weightDiffs = 0;
let checked = 0;
playback.seek(0);
playback.play();
let now = 0;
playback.tick(now);
for (; playback.playing; checked++) {
  now += 1000 / clip.frameRate;
  playback.tick(now);
  reference.reset();
  reference.applyFrame(clip, playback.frame);
  reference.scene.updateMatrixWorld(true);
  played.forEach((o, i) => {
    const b = fresh[i]!.matrixWorld.elements;
    if (o.matrixWorld.elements.some((v, k) => !Object.is(v, b[k]))) matrixDiffs++;
  });
  playedWeights.forEach((w, i) => {
    if (w.some((v, k) => !Object.is(v, freshWeights[i]![k]))) weightDiffs++;
  });
}
console.log(`  check over ${checked} frames: world matrices of ${played.length} nodes ${matrixDiffs ? `DIFFER (${matrixDiffs} node-frames)` : 'bitwise the same'}, morph weights of ${playedWeights.length} meshes ${weightDiffs ? `DIFFER (${weightDiffs} mesh-frames)` : 'bitwise the same'} as posed from scratch`);
