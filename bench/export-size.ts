// Export sizes and times: the ten-sign test sentence and one sign with a face, on ada, in every file
// format; for VRML the face keyed over only the vertices that move against every face vertex (the
// paper's one-interpolator-per-vertex player keyed them all), and the seam track (skinned seam
// vertices keyed so bent joints keep the mesh closed) against rigid segments. Prints numbers;
// asserts nothing.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { loadAvatar } from '../src/avatar/load.ts';
import type { AvatarProfile } from '../src/avatar/profile.ts';
import { avatarData } from '../src/export/avatar-data.ts';
import { FILE_FORMATS, type FileFormatName } from '../src/export/formats.ts';
import { exportVrml } from '../src/export/vrml.ts';
import { synthesize } from '../src/keyframes/synthesize.ts';
import { parseNotation } from '../src/notation/index.ts';
import { SENTENCE } from '../tests/fixtures/sentence.ts';

const dir = resolve(import.meta.dirname, '../public/avatars');
const profile = JSON.parse(readFileSync(`${dir}/ada.json`, 'utf8')) as AvatarProfile;
const data = avatarData(await loadAvatar(readFileSync(`${dir}/ada.glb`), profile, { file: (uri) => readFileSync(`${dir}/${uri}`) }));
const mb = (n: number) => `${(n / 1e6).toFixed(2)} MB`;
/** Vertices keyed by each face_ or seam_ CoordinateInterpolator of a VRML file. */
const keyedVertices = (wrl: string, kind: 'face' | 'seam') => [...wrl.matchAll(new RegExp(`DEF ${kind}_\\d+ CoordinateInterpolator \\{ key \\[ ([^\\]]*) \\] keyValue \\[ ([^\\]]*) \\]`, 'g'))].map((m) => m[2]!.split(',').length / m[1]!.trim().split(' ').length);
const sum = (list: number[]) => list.reduce((a, b) => a + b, 0);

for (const [label, text] of [['one sign with a face', 'M540x540S15a00490x480S22a00500x520S30a00482x482'], ['ten-sign sentence', SENTENCE]] as const) {
  const clip = synthesize(parseNotation(text).signs);
  console.log(`\n${label}: ${clip.frameCount} frames at ${clip.frameRate} fps (${(clip.frameCount / clip.frameRate).toFixed(1)} s), ada`);
  for (const format of Object.keys(FILE_FORMATS) as FileFormatName[]) {
    const t = performance.now();
    const out = FILE_FORMATS[format].write(clip, data, `bench.${FILE_FORMATS[format].extension}`);
    const ms = performance.now() - t;
    const bytes = typeof out === 'string' ? Buffer.byteLength(out) : out.byteLength;
    console.log(`  ${FILE_FORMATS[format].label.padEnd(5)} ${mb(bytes).padStart(10)}  ${ms.toFixed(0).padStart(5)} ms`);
  }
  const moving = exportVrml(clip, data);
  const all = exportVrml(clip, data, { faceVertices: 'all' });
  console.log(`  VRML face keyed over moving vertices: ${sum(keyedVertices(moving, 'face'))} vertices, file ${mb(Buffer.byteLength(moving))}`);
  console.log(`  VRML face keyed over all face vertices: ${sum(keyedVertices(all, 'face'))} vertices, file ${mb(Buffer.byteLength(all))} (${(Buffer.byteLength(all) / Buffer.byteLength(moving)).toFixed(2)}×)`);
  const rigid = exportVrml(clip, data, { seams: 'rigid' });
  console.log(`  VRML seams keyed: ${sum(keyedVertices(moving, 'seam'))} seam vertices in ${keyedVertices(moving, 'seam').length} shapes, file ${mb(Buffer.byteLength(moving))}; rigid segments (seams open when joints bend): ${mb(Buffer.byteLength(rigid))} (seam track +${(((Buffer.byteLength(moving) - Buffer.byteLength(rigid)) / Buffer.byteLength(rigid)) * 100).toFixed(0)} %)`);
}
