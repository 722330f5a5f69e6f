// After npm run build:lib: the package as a consumer sees it, by its own name (Node resolves a
// package's self-reference through "exports"). The module reads and synthesizes a sign in Node, and
// a TypeScript file importing it type-checks against the "types" declarations. Exits 1 otherwise.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';

const core = await import('signwriting-avatar');
const { signs, diagnostics } = core.parseFsw('M518x529S14c20481x471S27106503x489');
const clip = core.synthesize(signs);
if (signs.length !== 1 || diagnostics.length !== 0 || !(clip.frameCount > 0)) {
  console.error('package: parseFsw/synthesize gave', { signs: signs.length, diagnostics, frames: clip.frameCount });
  process.exit(1);
}
// signwriting-avatar/avatar: ada loaded in Node with the package's three.js, the clip as an AnimationClip.
const avatarLib = await import('signwriting-avatar/avatar');
const ada = await avatarLib.loadAvatar(readFileSync('public/avatars/ada.glb'), JSON.parse(readFileSync('public/avatars/ada.json', 'utf8')), { file: (uri) => readFileSync(`public/avatars/${uri}`) });
const animation = avatarLib.fbaAnimationClip(ada, clip);
if (!(animation.tracks.length > 0 && animation.tracks.some((t) => t.name.endsWith('.quaternion')))) {
  console.error('package: signwriting-avatar/avatar gave an AnimationClip without joint tracks', animation.tracks.length);
  process.exit(1);
}
const dir = 'test-results/package-check';
mkdirSync(dir, { recursive: true });
writeFileSync(
  `${dir}/consumer.ts`,
  `import { parseFsw, synthesize, type FbaClip } from 'signwriting-avatar';\nimport { fbaAnimationClip, type Avatar } from 'signwriting-avatar/avatar';\nconst clip: FbaClip = synthesize(parseFsw('M518x529S14c20481x471').signs);\nexport const toMixer = (avatar: Avatar) => fbaAnimationClip(avatar, clip);\n// @ts-expect-error a clip's frameCount is a number\nconst wrong: string = clip.frameCount;\nexport { wrong };\n`,
);
execFileSync('npx', ['tsc', '--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--skipLibCheck', '--types', 'node', `${dir}/consumer.ts`], { stdio: 'inherit' });
console.log(`package ok: ${Object.keys(core).length} exports; 1 sign → ${clip.frameCount} frames; avatar: ${Object.keys(avatarLib).length} exports, ${animation.tracks.length} tracks on ada; declarations type-check`);
