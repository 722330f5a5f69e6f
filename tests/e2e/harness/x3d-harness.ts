// Test page: a sign exported as VRML97 (or X3D) by the project's exporter, loaded into the x_ite
// browser. window.x3dHarness lets Playwright set the clock's fraction, read joint rotations and face
// points back from x_ite, and compare them with the clip as the three.js avatar binding poses it.
import { Quaternion } from 'three';
import { loadAvatar } from '../../../src/avatar/load.ts';
import type { AvatarProfile } from '../../../src/avatar/profile.ts';
import { exportVrml } from '../../../src/export/vrml.ts';
import { exportX3d, x3dJointDef } from '../../../src/export/x3d.ts';
import { avatarData } from '../../../src/export/avatar-data.ts';
import { JOINT_BAPS, jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { jointDrivers, driverRotation } from '../../../src/kinematics/joint-drivers.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import type { Quat } from '../../../src/kinematics/quat.ts';
import type { HAnimJointName } from '../../../tables/hanim-joints.ts';

interface XField { x: number; y: number; z: number; angle: number }
interface XNode { [field: string]: unknown }
interface XScene { getNamedNode(name: string): XNode }
interface XBrowser { createX3DFromString(text: string): Promise<XScene>; replaceWorld(scene: XScene): Promise<void>; currentScene: XScene }
declare const X3D: ((() => Promise<void>) & { getBrowser(selector: string): XBrowser });

const params = new URLSearchParams(location.search);
const fsw = params.get('fsw') ?? 'M540x540S15a00490x480S22a00500x520S30a00482x482';
const format = params.get('format') === 'x3d' ? 'x3d' : 'vrml';
/** DEF name of a joint in the file: H-Anim 1.1 names in VRML, ISO/IEC 19774 names in X3D. */
const jointDef = (joint: string) => (format === 'x3d' ? x3dJointDef(joint) : `hanim_${joint}`);

const frame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));

async function main() {
  await X3D();
  const profile = (await (await fetch('/avatars/ada.json')).json()) as AvatarProfile;
  const glb = await (await fetch('/avatars/ada.glb')).arrayBuffer();
  const avatar = await loadAvatar(glb, profile, { file: (uri: string) => fetch(`/avatars/${uri}`).then((r) => r.arrayBuffer()) });
  const clip = synthesize(parseNotation(fsw).signs);
  const data = avatarData(avatar);
  const text = format === 'x3d' ? exportX3d(clip, data) : exportVrml(clip, data);
  const browser = X3D.getBrowser('#world');
  const scene = await browser.createX3DFromString(text);
  await browser.replaceWorld(scene);
  const interpolators = format === 'x3d' ? [...text.matchAll(/<\w+Interpolator DEF="(\w+)"/g)].map((m) => m[1]!) : [...text.matchAll(/DEF (\w+) (?:Orientation|Position|Coordinate)Interpolator/g)].map((m) => m[1]!);
  const animatedJoints = format === 'x3d' ? [...text.matchAll(/<OrientationInterpolator DEF="rot_(\w+)"/g)].map((m) => m[1]!) : [...text.matchAll(/DEF rot_(\w+) OrientationInterpolator/g)].map((m) => m[1]!);
  const faceCoords = [...text.matchAll(/DEF (face_coord_\d+) Coordinate/g)].map((m) => m[1]!);
  const displacers = [...text.matchAll(/<HAnimDisplacer containerField="displacers" DEF="(\w+)"/g)].map((m) => m[1]!);
  const present = new Set(data.skeleton.joints.map((j) => j.name as HAnimJointName));
  const drivers = new Map(jointDrivers(present).drivers.map((d) => [d.joint as string, d]));
  const node = (name: string) => browser.currentScene.getNamedNode(name);
  const quat = (r: XField): Quat => {
    const s = Math.sin(r.angle / 2);
    return [r.x * s, r.y * s, r.z * s, Math.cos(r.angle / 2)];
  };
  const last = Math.max(1, clip.frameCount - 1);

  const harness = {
    frameCount: clip.frameCount,
    animatedJoints,
    size: text.length,
    /** Sets every interpolator to frame f's key and waits for x_ite to route the values. */
    async setFrame(f: number) {
      for (const name of interpolators) node(name).set_fraction = f / last;
      await frame();
      await frame();
    },
    /** Joint rotations as x_ite holds them (quaternions), and the clip's own at frame f: the joint's
     * BAPs (and those of missing joints folded into it) through jointRotation. */
    rotations(f: number) {
      const row = clip.bap.subarray(f * 186, (f + 1) * 186);
      const masked = Int32Array.from(row, (v, i) => (clip.bapMask[i] ? v : 0));
      return animatedJoints.map((joint) => {
        const d = drivers.get(joint);
        const own = JOINT_BAPS.get(joint as HAnimJointName);
        const expected = d ? driverRotation(masked, d) : own ? jointRotation(masked, 0, own) : [0, 0, 0, 1];
        return { joint, read: quat(node(jointDef(joint)).rotation as XField), expected: [...expected] };
      });
    },
    /** World rotation of a joint: x_ite's Joint rotations multiplied down the chain vs the three.js
     * binding's bone world rotation at frame f (its twist bones spread the twist; the hand agrees). */
    world(joint: string, f: number) {
      const chain: string[] = [];
      const skeleton = data.skeleton;
      for (let i = skeleton.joints.findIndex((j) => j.name === joint); i >= 0; i = skeleton.joints[i]!.parent) chain.unshift(skeleton.joints[i]!.name);
      const q = new Quaternion();
      for (const name of chain) {
        const [x, y, z, w] = quat(node(jointDef(name)).rotation as XField);
        q.multiply(new Quaternion(x, y, z, w));
      }
      avatar.applyFrame(clip, f);
      const bone = avatar.scene.getObjectByName(profile.joints.find((j) => j.hanim11 === joint)!.node)!;
      const b = bone.getWorldQuaternion(new Quaternion());
      avatar.reset();
      return { read: [q.x, q.y, q.z, q.w], expected: [b.x, b.y, b.z, b.w] };
    },
    /** Face points in x_ite now (flattened x, y, z of every face Coordinate). */
    facePoints(): number[] {
      // x_ite skins on the GPU (displacers as textures): in X3D, read the displacers' weights as
      // x_ite holds them, three per displacer so the test's distance is the weight change.
      if (format === 'x3d') return displacers.flatMap((d) => [Number(node(d).weight), 0, 0]);
      return faceCoords.flatMap((c) => {
        const point = node(c).point as Iterable<{ x: number; y: number; z: number }>;
        return [...point].flatMap((p) => [p.x, p.y, p.z]);
      });
    },
    /** The frame whose face is furthest from the first (largest sum of morph weights). */
    faceFrame(): number {
      let best = 0, score = -1;
      for (let f = 0; f < clip.frameCount; f++) {
        let s = 0;
        for (let i = 2; i < 68; i++) if (clip.fapMask[i]) s += Math.abs(clip.fap[f * 68 + i]!);
        if (s > score) [best, score] = [f, s];
      }
      return best;
    },
    clockActive: () => Boolean(node('hanim_clock').isActive),
  };
  (window as unknown as { x3dHarness: typeof harness }).x3dHarness = harness;
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  document.body.dataset.error = String(e?.stack ?? e);
});
