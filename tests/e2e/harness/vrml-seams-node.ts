// Node side of the VRML seam check in tests/e2e/export.spec.ts (run with tsx, which resolves the
// notation package as the app's bundler does): ASL sorry (fist: fingers closed; rubbing the chest:
// elbow bent) exported as VRML97 on ada, with the most bent frame and where the right wrist and elbow
// are then.
// Usage: tsx tests/e2e/harness/vrml-seams-node.ts keyed|rigid → JSON on stdout.
import { readFileSync } from 'node:fs';
import { loadAvatar } from '../../../src/avatar/load.ts';
import { avatarData } from '../../../src/export/avatar-data.ts';
import { jointTransformsAt, poseTrack, TRANSFORM_SIZE } from '../../../src/export/pose.ts';
import { exportVrml } from '../../../src/export/vrml.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { parseNotation } from '../../../src/notation/index.ts';

const SORRY = 'M518x530S1f700494x500S21100484x492';

async function main() {
  const seams = process.argv[2] === 'rigid' ? 'rigid' : 'keyed';
  const data = avatarData(await loadAvatar(readFileSync('public/avatars/ada.glb'), JSON.parse(readFileSync('public/avatars/ada.json', 'utf8')), { file: (uri) => readFileSync(`public/avatars/${uri}`) }));
  const clip = synthesize(parseNotation(SORRY).signs);
  const track = poseTrack(clip, data);
  const joints = data.skeleton.joints;
  const J = joints.length;
  const elbow = joints.findIndex((j) => j.name === 'r_elbow');
  const w = (f: number) => Math.abs(track.rotations[(f * J + elbow) * 4 + 3]!);
  // The most bent frame: the largest right-elbow rotation (smallest |w| of its quaternion).
  let bent = 0;
  for (let f = 1; f < clip.frameCount; f++) if (w(f) < w(bent)) bent = f;
  const g = jointTransformsAt(track, data.skeleton, bent);
  /** Where a joint's centre is at the bent frame (world, metres). */
  const at = (name: string) => {
    const i = joints.findIndex((j) => j.name === name);
    const c = joints[i]!.center, o = i * TRANSFORM_SIZE;
    return [0, 1, 2].map((r) => g[o + r]! * c[0] + g[o + 3 + r]! * c[1] + g[o + 6 + r]! * c[2] + g[o + 9 + r]!);
  };
  process.stdout.write(JSON.stringify({ wrl: exportVrml(clip, data, { seams }), bent, last: clip.frameCount - 1, wrist: at('r_wrist'), elbow: at('r_elbow'), elbowAngle: 2 * Math.acos(w(bent)) }));
}

void main();
