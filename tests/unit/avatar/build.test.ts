// Checks the committed avatars built by scripts/avatars/build_avatars.py (npm run build:avatars):
// glTF validity, size, H-Anim joint/site names, face-unit morphs, profile ↔ glb consistency and the
// H-Anim default rest pose (metres, +Y up, faces +Z, arms down, palms toward the thighs).
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';
import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { gltfLoader } from '../../../src/avatar/load.ts';
import type { AvatarProfile } from '../../../src/avatar/profile.ts';
import validator from 'gltf-validator';
import { HANIM_SITES } from '../../../tables/hanim-joints.ts';
import { avatarFile, glbBytes } from './helpers.ts';

const dir = join(process.cwd(), 'public/avatars');
const names = readdirSync(dir).filter((f) => f.endsWith('.glb')).map((f) => f.slice(0, -4)).sort();

const SIDES = ['l', 'r'] as const;
const JOINTS = [
  'humanoid_root', 'sacroiliac', 'vl5', 'vl3', 'vl1', 'vt10', 'vt6', 'vc7', 'vc4', 'vc2', 'skullbase',
  'temporomandibular',
  ...SIDES.flatMap((s) => [
    `${s}_eyeball_joint`, `${s}_eyelid_joint`, `${s}_sternoclavicular`, `${s}_acromioclavicular`, `${s}_shoulder`,
    `${s}_elbow`, `${s}_radiocarpal`, `${s}_hip`, `${s}_knee`, `${s}_talocrural`,
    `${s}_carpometacarpal_1`, `${s}_metacarpophalangeal_1`, `${s}_carpal_interphalangeal_1`,
    ...[2, 3, 4, 5].flatMap((n) => [
      `${s}_carpometacarpal_${n}`, `${s}_metacarpophalangeal_${n}`,
      `${s}_carpal_proximal_interphalangeal_${n}`, `${s}_carpal_distal_interphalangeal_${n}`,
    ]),
  ]),
];
// every site synthesis knows (tables/hanim-joints.ts), on both avatars
const SITES = Object.keys(HANIM_SITES);
const MORPHS = [
  'browDownLeft', 'browDownRight', 'browInnerUp', 'browOuterUpLeft', 'browOuterUpRight', 'cheekPuff',
  'cheekSquintLeft', 'cheekSquintRight', 'eyeBlinkLeft', 'eyeBlinkRight', 'eyeLookDownLeft', 'eyeLookDownRight',
  'eyeLookInLeft', 'eyeLookInRight', 'eyeLookOutLeft', 'eyeLookOutRight', 'eyeLookUpLeft', 'eyeLookUpRight',
  'eyeSquintLeft', 'eyeSquintRight', 'eyeWideLeft', 'eyeWideRight', 'jawForward', 'jawLeft', 'jawOpen', 'jawRight',
  'mouthClose', 'mouthDimpleLeft', 'mouthDimpleRight', 'mouthFrownLeft', 'mouthFrownRight', 'mouthFunnel',
  'mouthLeft', 'mouthLowerDownLeft', 'mouthLowerDownRight', 'mouthPressLeft', 'mouthPressRight', 'mouthPucker',
  'mouthRight', 'mouthRollLower', 'mouthRollUpper', 'mouthShrugLower', 'mouthShrugUpper', 'mouthSmileLeft',
  'mouthSmileRight', 'mouthStretchLeft', 'mouthStretchRight', 'mouthUpperUpLeft', 'mouthUpperUpRight',
  'noseSneerLeft', 'noseSneerRight', 'tongueOut',
  // built from the mesh's tongue (scripts/avatars/build_avatars.py tongue_units) for FAPs 43, 44, 46
  'tongueTipLeft', 'tongueTipRight', 'tongueTipUp', 'tongueTipDown', 'tongueUp', 'tongueDown',
];

function load(buf: Uint8Array): Promise<GLTF> {
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength) as ArrayBuffer;
  return new Promise((res, rej) => gltfLoader().parse(ab, '', res, rej));
}

describe.each(names)('avatar %s', (name) => {
  const file = join(dir, `${name}.glb`);
  const bytes = glbBytes(name);
  const profile = JSON.parse(readFileSync(join(dir, `${name}.json`), 'utf8')) as AvatarProfile;
  let gltf: GLTF;
  const pos = (n: string): THREE.Vector3 => {
    const o = gltf.scene.getObjectByName(n);
    if (!o) throw new Error(`no node ${n}`);
    return o.getWorldPosition(new THREE.Vector3());
  };
  beforeAll(async () => {
    gltf = await load(bytes);
    gltf.scene.updateMatrixWorld(true);
  });

  it('passes gltf-validator with 0 errors (the glb with the files it names)', async () => {
    const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), { maxIssues: 100, externalResourceFunction: async (uri: string) => avatarFile(uri) });
    const errors = report.issues.messages.filter((m) => m.severity === 0);
    expect(errors).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
  });

  it('is at most 3 MB', () => {
    expect(bytes.byteLength).toBeLessThanOrEqual(3 * 1024 * 1024);
  });

  it('has the H-Anim joints, with identity rest rotations, and the sites', () => {
    const skinned: THREE.SkinnedMesh[] = [];
    gltf.scene.traverse((o) => { if ((o as THREE.SkinnedMesh).isSkinnedMesh) skinned.push(o as THREE.SkinnedMesh); });
    expect(skinned.length).toBeGreaterThan(0);
    const bones = new Set(skinned[0]!.skeleton.bones.map((b) => b.name));
    for (const j of JOINTS) expect(bones, j).toContain(j);
    for (const b of skinned[0]!.skeleton.bones) {
      expect(b.quaternion.angleTo(new THREE.Quaternion()), b.name).toBeLessThan(1e-6);
    }
    for (const s of SITES) {
      const o = gltf.scene.getObjectByName(s);
      expect(o, s).toBeDefined();
      expect(bones.has(s), `${s} is a site, not a joint`).toBe(false);
    }
  });

  it('has the 52 face units and the 6 tongue morphs as morph targets with their names', () => {
    let dict: Record<string, number> | undefined;
    gltf.scene.traverse((o) => {
      const m = o as THREE.Mesh;
      if (m.morphTargetDictionary && Object.keys(m.morphTargetDictionary).length) dict = m.morphTargetDictionary;
    });
    expect(dict).toBeDefined();
    expect(Object.keys(dict!).sort()).toEqual([...MORPHS].sort());
    expect([...profile.morphTargets!.names!].sort()).toEqual([...MORPHS].sort());
  });

  it('profile matches the glb', () => {
    expect(profile.name).toBe(name);
    expect(profile.licence).toBe('CC0-1.0');
    for (const j of profile.joints) {
      const o = gltf.scene.getObjectByName(j.node);
      expect(o, j.node).toBeDefined();
      const p = pos(j.node);
      expect(p.distanceTo(new THREE.Vector3(...(j.center as [number, number, number]))), j.node).toBeLessThan(1e-4);
    }
    for (const s of profile.sites) {
      expect(gltf.scene.getObjectByName(s.node), s.node).toBeDefined();
      expect(gltf.scene.getObjectByName(s.node)!.parent!.name).toBe(s.parent);
    }
    for (const t of profile.twist!) expect(gltf.scene.getObjectByName(t.joint), t.joint).toBeDefined();
    const h11 = new Map(profile.joints.map((j) => [j.name, j.hanim11]));
    expect(h11.get('humanoid_root')).toBe('HumanoidRoot');
    expect(h11.get('l_radiocarpal')).toBe('l_wrist');
    expect(h11.get('l_carpometacarpal_1')).toBe('l_thumb1');
    expect(h11.get('r_carpal_distal_interphalangeal_5')).toBe('r_pinky3');
    for (const f of profile.faps!) {
      for (const r of [...f.positive, ...f.negative]) {
        for (const [m, w] of Object.entries(r.morphs)) {
          expect(MORPHS).toContain(m);
          expect(w).toBeGreaterThan(0);
          expect(w).toBeLessThan(0.1);
        }
      }
    }
    expect(profile.faps!.find((f) => f.fap === 3)?.positive[0]?.morphs.jawOpen).toBeGreaterThan(0);
    // FAPU: plausible adult face distances in metres
    expect(profile.fapu.ES0).toBeGreaterThan(0.05); expect(profile.fapu.ES0).toBeLessThan(0.075);
    expect(profile.fapu.IRISD0).toBeGreaterThan(0.008); expect(profile.fapu.IRISD0).toBeLessThan(0.02);
    expect(profile.fapu.ENS0).toBeGreaterThan(0.03); expect(profile.fapu.ENS0).toBeLessThan(0.07);
    expect(profile.fapu.MNS0).toBeGreaterThan(0.008); expect(profile.fapu.MNS0).toBeLessThan(0.03);
    expect(profile.fapu.MW0).toBeGreaterThan(0.035); expect(profile.fapu.MW0).toBeLessThan(0.065);
  });

  it('puts every site on the skin (a mesh vertex of the bind pose; the eyes: the front of the eyeball)', () => {
    const verts: THREE.Vector3[] = [];
    gltf.scene.traverse((o) => {
      const m = o as THREE.SkinnedMesh;
      if (!m.isSkinnedMesh) return;
      const a = m.geometry.attributes.position as THREE.BufferAttribute;
      for (let i = 0; i < a.count; i++) verts.push(new THREE.Vector3().fromBufferAttribute(a, i));
    });
    for (const s of SITES) {
      const p = pos(s);
      let best = Infinity;
      for (const v of verts) best = Math.min(best, v.distanceToSquared(p));
      expect(Math.sqrt(best), s).toBeLessThan(1e-4);
    }
  });

  it('stands in the H-Anim default pose (metres, +Y up, faces +Z, arms down, palms toward thighs)', () => {
    const box = new THREE.Box3();
    gltf.scene.traverse((o) => {
      const m = o as THREE.SkinnedMesh;
      // bind-pose positions only (three's computeBoundingBox would add the morph extents)
      if (m.isSkinnedMesh) box.union(new THREE.Box3().setFromBufferAttribute(m.geometry.attributes.position as THREE.BufferAttribute));
    });
    expect(Math.abs(box.min.y)).toBeLessThan(0.01); // feet on y = 0
    expect(box.max.y).toBeGreaterThan(1.55);
    expect(box.max.y).toBeLessThan(1.95);
    expect(pos('nose_tip').z).toBeGreaterThan(pos('skullbase').z + 0.05); // faces +Z
    expect(pos('l_eyeball_joint').x).toBeGreaterThan(0); // the avatar's left is +X
    for (const s of SIDES) {
      const sx = s === 'l' ? 1 : -1;
      const sh = pos(`${s}_shoulder`), el = pos(`${s}_elbow`), wr = pos(`${s}_radiocarpal`), hip = pos(`${s}_hip`);
      expect(wr.y).toBeLessThan(el.y - 0.2);
      expect(el.y).toBeLessThan(sh.y - 0.2);
      // arm hangs nearly vertically
      const arm = wr.clone().sub(sh).normalize();
      expect(arm.y).toBeLessThan(-0.97);
      // wrist beside the thigh: below the hip joint height region, outside the hip
      expect(wr.y).toBeLessThan(hip.y + 0.15);
      expect(wr.x * sx).toBeGreaterThan(hip.x * sx);
      expect(Math.abs(wr.z - hip.z)).toBeLessThan(0.12);
      // hand on its own side
      expect(pos(`${s}_palm`).x * sx).toBeGreaterThan(0.1);
      // palm normal points toward the body midline (toward the thigh)
      const n = new THREE.Vector3(...(profile.palmNormalRest[s] as [number, number, number]));
      expect(n.x * -sx).toBeGreaterThan(0.8);
      // palm site lies on the palm side of the hand: toward the midline from the knuckle line
      const mcp = pos(`${s}_metacarpophalangeal_3`);
      expect((pos(`${s}_palm`).x - mcp.x) * -sx).toBeGreaterThan(0);
      // fingertips below the wrist
      for (const f of ['thumb', 'index', 'middle', 'ring', 'pinky']) expect(pos(`${s}_${f}_distal_tip`).y).toBeLessThan(wr.y);
    }
    // face landmarks in order
    expect(pos('forehead').y).toBeGreaterThan(pos('nose_tip').y);
    expect(pos('nose_tip').y).toBeGreaterThan(pos('mouth').y);
    expect(pos('mouth').y).toBeGreaterThan(pos('chin').y);
    expect(pos('l_cheek').x).toBeGreaterThan(0);
    expect(pos('r_cheek').x).toBeLessThan(0);
    expect(pos('sternum').y).toBeGreaterThan(pos('navel').y);
    expect(pos('sternum').z).toBeGreaterThan(pos('vt6').z);
    expect(pos('l_shoulder_top').y).toBeGreaterThan(pos('l_shoulder').y);
  });
});

describe('avatars', () => {
  it('there are at least two', () => expect(names.length).toBeGreaterThanOrEqual(2));
});
