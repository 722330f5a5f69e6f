// The contact sites of the committed avatars (scripts/avatars/sites.py): every site of HANIM_SITES is on each
// avatar, in the glb and the profile, on the right bone, with an outward unit normal; left and right mirror;
// and each lies on the body part its name says (ordering of the face landmarks, arm and hand places).
import { describe, it, expect, beforeAll } from 'vitest';
import * as THREE from 'three';
import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { gltfLoader } from '../../../src/avatar/load.ts';
import { HANIM_JOINTS, HANIM_SITES, type HAnimSiteName } from '../../../tables/hanim-joints.ts';
import { skeletonFromProfile } from '../../../src/avatar/profile.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';
import { AVATARS, glbBytes, profileOf, sub, dot } from './helpers.ts';

type V = [number, number, number];
const SIDES = [['l', 1], ['r', -1]] as const;
const NAMES = Object.keys(HANIM_SITES) as HAnimSiteName[];

function load(name: string): Promise<GLTF> {
  const buf = glbBytes(name);
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength) as ArrayBuffer;
  return new Promise((res, rej) => gltfLoader().parse(ab, '', res, rej));
}
const norm = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);

/** Nearest point to p on the segment a-b. */
function onSegment(p: Vec3, a: Vec3, b: Vec3): Vec3 {
  const ab = sub(b, a);
  const len2 = dot(ab, ab);
  const t = len2 > 0 ? Math.min(1, Math.max(0, dot(sub(p, a), ab) / len2)) : 0;
  return [a[0] + ab[0] * t, a[1] + ab[1] * t, a[2] + ab[2] * t];
}

/**
 * Which way each site's surface faces in the default pose (arms down, palms toward the thighs, thumbs
 * forward), for the left side (the right mirrors x): its normal must lie within 60° of it.
 */
const FRONT: V = [0, 0, 1], BACK: V = [0, 0, -1], UP: V = [0, 1, 0], DOWN: V = [0, -1, 0];
const OUT: V = [1, 0, 0], IN: V = [-1, 0, 0];
const FACING: Record<string, V> = {
  skull_vertex: UP, forehead: FRONT, sellion: FRONT, l_temple: OUT, l_eye: FRONT, l_infraorbitale: FRONT,
  nose_tip: FRONT, l_cheek: FRONT, upper_lip: FRONT, mouth: FRONT, lower_lip: FRONT, l_mouth_corner: FRONT,
  supramenton: FRONT, chin: FRONT, l_gonion: OUT, l_tragion: OUT, l_earlobe: DOWN,
  throat: FRONT, l_neck: OUT,
  suprasternale: FRONT, sternum: FRONT, substernale: FRONT, l_thelion: FRONT, stomach: FRONT, navel: FRONT,
  l_shoulder_top: UP, l_acromion: OUT,
  l_upper_arm: OUT, l_biceps: FRONT, l_humeral_lateral_epicondyle: OUT, l_olecranon: BACK, l_elbow_crease: FRONT,
  l_radiale: OUT, l_forearm_back: OUT, l_forearm_inside: IN, l_wrist_back: OUT, l_wrist_inside: IN,
  l_radial_styloid: FRONT, l_ulnar_styloid: BACK,
  l_palm: IN, l_hand_back: OUT, l_hand_pinky_side: BACK, l_hand_thumb_side: FRONT,
  l_metacarpal_phalanx_2: FRONT, l_metacarpal_phalanx_5: BACK,
  l_index_knuckle: OUT, l_middle_knuckle: OUT, l_ring_knuckle: OUT, l_pinky_knuckle: OUT,
  // the thumb lies in front of the palm, its pad turned toward the index (back and in)
  l_thumb_pad: [-Math.SQRT1_2, 0, -Math.SQRT1_2], l_index_pad: IN, l_middle_pad: IN, l_ring_pad: IN, l_pinky_pad: IN,
  l_thumb_distal_tip: DOWN, l_index_distal_tip: DOWN, l_middle_distal_tip: DOWN, l_ring_distal_tip: DOWN,
  l_pinky_distal_tip: DOWN,
};

describe('HANIM_SITES', () => {
  it('says which way every left/unpaired site faces (the table above covers the closed list)', () => {
    const leftOrMiddle = NAMES.filter((n) => !n.startsWith('r_'));
    expect(Object.keys(FACING).sort()).toEqual(leftOrMiddle.sort());
    for (const n of NAMES.filter((k) => k.startsWith('l_'))) expect(NAMES, n).toContain(`r_${n.slice(2)}`);
  });
});

describe.each(AVATARS)('sites of %s', (name) => {
  const profile = profileOf(name);
  const skeleton = skeletonFromProfile(profile);
  let gltf: GLTF;
  const at = (n: string): Vec3 => {
    const o = gltf.scene.getObjectByName(n);
    if (!o) throw new Error(`no node ${n}`);
    const p = o.getWorldPosition(new THREE.Vector3());
    return [p.x, p.y, p.z];
  };
  const row = new Map(profile.sites.map((s) => [s.name, s]));
  const normal = (n: string): Vec3 => row.get(n)!.normal!;
  beforeAll(async () => {
    gltf = await load(name);
    gltf.scene.updateMatrixWorld(true);
  });

  it('has every site of HANIM_SITES in the profile and the glb, and no other', () => {
    expect([...row.keys()].sort()).toEqual([...NAMES].sort());
    expect(skeleton.sites.map((s) => s.name).sort()).toEqual([...NAMES].sort());
    for (const n of NAMES) {
      const o = gltf.scene.getObjectByName(n)!;
      expect(o.userData.hanimType, n).toBe('Site');
      const p = at(n);
      row.get(n)!.position.forEach((v, k) => expect(Math.abs(p[k]! - v), n).toBeLessThan(1e-4));
    }
  });

  it('hangs each site on the joint HANIM_SITES names (after folding the twist bones)', () => {
    const joints = new Map(profile.joints.map((j) => [j.name, j]));
    for (const s of profile.sites) {
      expect(gltf.scene.getObjectByName(s.node)!.parent!.name, s.name).toBe(s.parent);
      let j = joints.get(s.parent);
      while (j && !j.hanim11) j = joints.get(j.parent ?? '');
      expect(j?.hanim11, s.name).toBe(HANIM_SITES[s.name as HAnimSiteName].parent);
      expect(HANIM_JOINTS[HANIM_SITES[s.name as HAnimSiteName].parent].iso, s.name).toBe(j?.name);
    }
  });

  it('gives every site an outward unit normal, carried into the skeleton', () => {
    const joints = skeleton.joints;
    for (const site of skeleton.sites) {
      const n = site.normal!;
      expect(n, site.name).toBeDefined();
      expect(Math.abs(norm(n) - 1), site.name).toBeLessThan(1e-3);
      expect(n).toEqual(normal(site.name));
      // out of the body: away from the nearest bone of the skeleton (segments joint -> parent joint)
      let best: Vec3 | null = null;
      let bestD = Infinity;
      for (const j of joints) {
        if (j.parent < 0) continue;
        const q = onSegment(site.position, joints[j.parent]!.center, j.center);
        const d = norm(sub(site.position, q));
        if (d < bestD) [best, bestD] = [q, d];
      }
      const out = sub(site.position, best!);
      expect(dot(n, out) / norm(out), `${site.name} faces into the body`).toBeGreaterThan(0);
      // and the way the place faces on the body
      const side = site.name.startsWith('r_') ? -1 : 1;
      const f = FACING[site.name.startsWith('r_') ? `l_${site.name.slice(2)}` : site.name]!;
      expect(dot(n, [f[0] * side, f[1], f[2]]), `${site.name} faces ${f}`).toBeGreaterThan(0.5);
    }
  });

  it('mirrors left and right sites (positions and normals)', () => {
    for (const n of NAMES.filter((k) => k.startsWith('l_'))) {
      const l = row.get(n)!, r = row.get(`r_${n.slice(2)}`)!;
      expect(r.parent, n).toBe(l.parent.startsWith('l_') ? `r_${l.parent.slice(2)}` : l.parent);
      const pl = l.position, pr = r.position, nl = l.normal!, nr = r.normal!;
      expect(Math.abs(pl[0] + pr[0]) + Math.abs(pl[1] - pr[1]) + Math.abs(pl[2] - pr[2]), n).toBeLessThan(2e-5);
      expect(Math.abs(nl[0] + nr[0]) + Math.abs(nl[1] - nr[1]) + Math.abs(nl[2] - nr[2]), n).toBeLessThan(1e-3);
      expect(pl[0], `${n} on the left (+x)`).toBeGreaterThan(0);
    }
    for (const n of NAMES.filter((k) => !k.startsWith('l_') && !k.startsWith('r_'))) {
      expect(Math.abs(row.get(n)!.position[0]), `${n} on the midline`).toBeLessThan(1e-4);
    }
  });

  it('puts the face landmarks in order', () => {
    const y = (n: string) => at(n)[1], x = (n: string) => at(n)[0], z = (n: string) => at(n)[2];
    const down = ['skull_vertex', 'forehead', 'sellion', 'nose_tip', 'upper_lip', 'mouth', 'lower_lip', 'supramenton', 'chin', 'throat', 'suprasternale', 'sternum', 'substernale', 'stomach', 'navel'];
    for (let i = 1; i < down.length; i++) expect(y(down[i - 1]!), `${down[i - 1]} above ${down[i]}`).toBeGreaterThan(y(down[i]!));
    // the lips stand out of the profile, the sellion and the supramenton are dents
    expect(z('upper_lip')).toBeGreaterThan(z('mouth'));
    expect(z('lower_lip')).toBeGreaterThan(z('supramenton'));
    expect(z('forehead')).toBeLessThan(z('nose_tip'));
    for (const [s, sx] of SIDES) {
      const X = (n: string) => x(`${s}_${n}`) * sx;
      const eye = at(`${s}_eyeball_joint`);
      // the eye site is the front of the eyeball, at the pupil
      expect(Math.abs(y(`${s}_eye`) - eye[1])).toBeLessThan(1e-4);
      expect(z(`${s}_eye`) - eye[2]).toBeGreaterThan(0.008);
      expect(X('eye')).toBeCloseTo(eye[0] * sx, 4);
      // temples: beside and behind the eyes, at brow height
      expect(X('temple')).toBeGreaterThan(X('eye') + 0.02);
      expect(z(`${s}_temple`)).toBeLessThan(z(`${s}_eye`) - 0.03);
      expect(y(`${s}_temple`)).toBeGreaterThan(y(`${s}_eye`));
      expect(y(`${s}_temple`)).toBeLessThan(y('forehead'));
      // the orbit rim below the pupil, above the nose tip; the cheek beside and below it
      expect(y(`${s}_infraorbitale`)).toBeLessThan(y(`${s}_eye`) - 0.008);
      expect(y(`${s}_infraorbitale`)).toBeGreaterThan(y('nose_tip'));
      expect(Math.abs(X('infraorbitale') - X('eye'))).toBeLessThan(0.006);
      expect(X('cheek')).toBeGreaterThan(X('infraorbitale'));
      // ears: outermost, well behind the eyes, tragion between the temple and the earlobe in height
      expect(X('tragion')).toBeGreaterThan(X('temple'));
      expect(z(`${s}_tragion`)).toBeLessThan(z(`${s}_eye`) - 0.04);
      expect(y(`${s}_tragion`)).toBeLessThan(y(`${s}_temple`));
      expect(y(`${s}_earlobe`)).toBeLessThan(y(`${s}_tragion`) - 0.015);
      // mouth corners beside the stomion; the jaw angle below the ear, behind the mouth, outside it
      expect(X('mouth_corner')).toBeGreaterThan(0.015);
      expect(Math.abs(y(`${s}_mouth_corner`) - y('mouth'))).toBeLessThan(0.008);
      expect(y(`${s}_gonion`)).toBeLessThan(y(`${s}_earlobe`));
      expect(y(`${s}_gonion`)).toBeGreaterThan(y('chin') - 0.01);
      expect(z(`${s}_gonion`)).toBeLessThan(z(`${s}_mouth_corner`) - 0.05);
      expect(X('gonion')).toBeGreaterThan(X('mouth_corner') + 0.015);
      // neck sides beside the throat, between the jaw and the notch
      expect(X('neck')).toBeGreaterThan(0.03);
      expect(y(`${s}_neck`)).toBeLessThan(y('chin'));
      expect(y(`${s}_neck`)).toBeGreaterThan(y('suprasternale'));
      // chest sides: beside the sternum, between the notch and the xiphoid
      expect(X('thelion')).toBeGreaterThan(0.05);
      expect(y(`${s}_thelion`)).toBeLessThan(y('suprasternale'));
      expect(y(`${s}_thelion`)).toBeGreaterThan(y('substernale'));
      // shoulders: the top above, the acromion outside
      expect(y(`${s}_shoulder_top`)).toBeGreaterThan(y(`${s}_acromion`));
      expect(X('acromion')).toBeGreaterThan(X('shoulder_top'));
    }
  });

  it('puts the arm and hand places on their segment', () => {
    for (const [s, sx] of SIDES) {
      const p = (n: string) => at(`${s}_${n}`);
      const X = (n: string) => p(n)[0] * sx;
      const sh = p('shoulder'), el = p('elbow'), wr = p('radiocarpal');
      for (const n of ['upper_arm', 'biceps']) {
        expect(p(n)[1], n).toBeLessThan(sh[1] - 0.05);
        expect(p(n)[1], n).toBeGreaterThan(el[1] + 0.05);
      }
      for (const n of ['humeral_lateral_epicondyle', 'olecranon', 'elbow_crease', 'radiale']) {
        expect(Math.abs(p(n)[1] - el[1]), n).toBeLessThan(0.03);
      }
      expect(p('olecranon')[2]).toBeLessThan(el[2] - 0.02);
      expect(p('elbow_crease')[2]).toBeGreaterThan(el[2] + 0.02);
      expect(X('humeral_lateral_epicondyle')).toBeGreaterThan(el[0] * sx + 0.015);
      expect(p('radiale')[1]).toBeLessThan(p('humeral_lateral_epicondyle')[1]);
      for (const n of ['forearm_back', 'forearm_inside']) {
        expect(p(n)[1], n).toBeLessThan(el[1] - 0.05);
        expect(p(n)[1], n).toBeGreaterThan(wr[1] + 0.05);
      }
      // the back of the forearm, wrist and hand on the outside (the palms face the thighs), the inside toward them
      expect(X('forearm_back')).toBeGreaterThan(X('forearm_inside') + 0.03);
      for (const n of ['wrist_back', 'wrist_inside', 'radial_styloid', 'ulnar_styloid']) {
        expect(p(n)[1] - wr[1], n).toBeGreaterThan(0);
        expect(p(n)[1] - wr[1], n).toBeLessThan(0.02);
      }
      expect(X('wrist_back')).toBeGreaterThan(X('wrist_inside') + 0.02);
      expect(p('radial_styloid')[2]).toBeGreaterThan(p('ulnar_styloid')[2] + 0.02);
      expect(X('hand_back')).toBeGreaterThan(X('palm') + 0.015);
      expect(p('hand_thumb_side')[2]).toBeGreaterThan(p('hand_pinky_side')[2] + 0.04);
      // knuckles at their MCP joints, index to little finger from the front back; the sides outside them
      const fingers = [['index', 2], ['middle', 3], ['ring', 4], ['pinky', 5]] as const;
      for (const [f, k] of fingers) {
        const mcp = p(`metacarpophalangeal_${k}`);
        expect(Math.abs(p(`${f}_knuckle`)[1] - mcp[1]), f).toBeLessThan(0.015);
        expect(X(`${f}_knuckle`), f).toBeGreaterThan(mcp[0] * sx);
      }
      for (let i = 1; i < fingers.length; i++) expect(p(`${fingers[i - 1]![0]}_knuckle`)[2]).toBeGreaterThan(p(`${fingers[i]![0]}_knuckle`)[2]);
      expect(p('metacarpal_phalanx_2')[2]).toBeGreaterThan(p('index_knuckle')[2]);
      expect(p('metacarpal_phalanx_5')[2]).toBeLessThan(p('pinky_knuckle')[2]);
      // pads: at the middle of their phalanx (thumb: the proximal one), on the palm side of it
      const pads = [['thumb', 'metacarpophalangeal_1', 'carpal_interphalangeal_1'],
        ...fingers.map(([f, k]) => [f, `carpal_proximal_interphalangeal_${k}`, `carpal_distal_interphalangeal_${k}`] as const)] as const;
      for (const [f, a, b] of pads) {
        const pa = p(a), pb = p(b), pad = p(`${f}_pad`);
        const t = dot(sub(pad, pa), sub(pb, pa)) / dot(sub(pb, pa), sub(pb, pa));
        expect(t, `${f} pad along its phalanx`).toBeGreaterThan(0.2);
        expect(t, `${f} pad along its phalanx`).toBeLessThan(0.8);
        expect(dot(sub(pad, onSegment(pad, pa, pb)), profile.palmNormalRest[s]), `${f} pad on the palm side`).toBeGreaterThan(0);
      }
    }
  });
});
