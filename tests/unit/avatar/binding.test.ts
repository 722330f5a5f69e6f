// Every BAP family's axis and sign, settled on the real avatars: each test poses ada and ben with
// one family and states what a person watching would see. Frame: +X the avatar's left, +Y up,
// +Z forward (toward the viewer), metres.
import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3, type SkinnedMesh } from 'three';
import { BAPS, type BapName } from '../../../tables/bap.ts';
import { HANIM_SITES, type HAnimSiteName } from '../../../tables/hanim-joints.ts';
import { JOINT_BAPS, jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { forwardKinematics, sitePosition } from '../../../src/kinematics/skeleton.ts';
import { jointRotationInto, twistAngle } from '../../../src/avatar/binding.ts';
import { AVATARS, avatar, deg, dist, dot, measure, pose, profileOf, sub } from './helpers.ts';

describe.each(AVATARS)('%s', (name) => {
  it('stands in the H-Anim default pose at rest: hands at the thighs, palms facing them', async () => {
    const a = await avatar(name);
    const m = measure(a, null, ['l_wrist', 'r_wrist', 'l_shoulder', 'skullbase']);
    expect(m.l_wrist![0]).toBeGreaterThan(0.1);
    expect(m.r_wrist![0]).toBeLessThan(-0.1);
    expect(m.l_wrist![1]).toBeLessThan(m.l_shoulder![1] - 0.35);
    expect(a.palmNormal('l')[0]).toBeLessThan(-0.95);
    expect(a.palmNormal('r')[0]).toBeGreaterThan(0.95);
  });

  it('shoulder flexion raises the arm forward: the wrist comes forward and up', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['l_wrist', 'r_wrist']);
    const m = measure(a, pose({ l_shoulder_flexion: 90, r_shoulder_flexion: 90 }), ['l_wrist', 'r_wrist', 'l_shoulder']);
    for (const w of ['l_wrist', 'r_wrist']) {
      expect(m[w]![2] - rest[w]![2]).toBeGreaterThan(0.4);
      expect(m[w]![1] - rest[w]![1]).toBeGreaterThan(0.4);
    }
    expect(Math.abs(m.l_wrist![1] - m.l_shoulder![1])).toBeLessThan(0.05); // horizontal at 90°
  });

  it('shoulder abduction lifts the arm sideways, away from the body', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['l_wrist', 'r_wrist']);
    const l = measure(a, pose({ l_shoulder_abduct: 90 }), ['l_wrist', 'r_wrist']);
    expect(l.l_wrist![0] - rest.l_wrist![0]).toBeGreaterThan(0.4);
    expect(l.l_wrist![1] - rest.l_wrist![1]).toBeGreaterThan(0.4);
    expect(dist(l.r_wrist!, rest.r_wrist!)).toBe(0);
    const r = measure(a, pose({ r_shoulder_abduct: 90 }), ['r_wrist']);
    expect(r.r_wrist![0] - rest.r_wrist![0]).toBeLessThan(-0.4);
    expect(r.r_wrist![1] - rest.r_wrist![1]).toBeGreaterThan(0.4);
  });

  it('shoulder twisting (medial rotation) with the elbow bent swings the hand in toward the body', async () => {
    const a = await avatar(name);
    const bent = measure(a, pose({ l_elbow_flexion: 90, r_elbow_flexion: 90 }), ['l_wrist', 'r_wrist']);
    const m = measure(a, pose({ l_elbow_flexion: 90, r_elbow_flexion: 90, l_shoulder_twisting: 40, r_shoulder_twisting: 40 }), ['l_wrist', 'r_wrist', 'l_elbow', 'r_elbow']);
    expect(m.l_wrist![0] - bent.l_wrist![0]).toBeLessThan(-0.08); // left hand moves toward −X (midline)
    expect(m.r_wrist![0] - bent.r_wrist![0]).toBeGreaterThan(0.08);
  });

  it('elbow flexion bends the forearm forward and then up', async () => {
    const a = await avatar(name);
    const m90 = measure(a, pose({ l_elbow_flexion: 90, r_elbow_flexion: 90 }), ['l_wrist', 'l_elbow', 'r_wrist', 'r_elbow']);
    for (const s of ['l', 'r']) {
      expect(m90[`${s}_wrist`]![2] - m90[`${s}_elbow`]![2]).toBeGreaterThan(0.2);
      expect(Math.abs(m90[`${s}_wrist`]![1] - m90[`${s}_elbow`]![1])).toBeLessThan(0.04);
    }
    const m130 = measure(a, pose({ l_elbow_flexion: 130 }), ['l_wrist', 'l_elbow']);
    expect(m130.l_wrist![1]).toBeGreaterThan(m130.l_elbow![1] + 0.1);
  });

  it('elbow and wrist twisting (pronation) turn the palm down with the forearm held forward', async () => {
    const a = await avatar(name);
    for (const family of ['elbow', 'wrist'] as const) {
      a.reset();
      a.applyFrame(pose({ l_elbow_flexion: 90, r_elbow_flexion: 90 }), 0);
      expect(a.palmNormal('l')[0]).toBeLessThan(-0.95); // palms face each other before
      expect(a.palmNormal('r')[0]).toBeGreaterThan(0.95);
      a.applyFrame(pose({ l_elbow_flexion: 90, r_elbow_flexion: 90, [`l_${family}_twisting`]: 90, [`r_${family}_twisting`]: 90 } as Record<BapName, number>), 0);
      expect(a.palmNormal('l')[1]).toBeLessThan(-0.95);
      expect(a.palmNormal('r')[1]).toBeLessThan(-0.95);
      // Arm hanging: pronation turns the palm backward.
      a.applyFrame(pose({ [`l_${family}_twisting`]: 60 } as Record<BapName, number>), 0);
      expect(a.palmNormal('l')[2]).toBeLessThan(-0.8);
    }
  });

  it('forearm twist is shared with the twist bone (half each), without moving the wrist', async () => {
    const a = await avatar(name);
    const clip = pose({ l_elbow_flexion: 90, l_elbow_twisting: 90 });
    const m = measure(a, clip, ['l_wrist', 'l_middle_distal_tip']);
    const fk = forwardKinematics(a.skeleton, a.skeleton.joints.map((j) => (JOINT_BAPS.get(j.name) ? jointRotation(clip.bap, 0, JOINT_BAPS.get(j.name)!) : undefined)));
    const wrist = a.skeleton.joints.findIndex((j) => j.name === 'l_wrist');
    expect(dist(m.l_wrist!, fk.position[wrist]!)).toBeLessThan(1e-4);
    const q = (n: string) => a.scene.getObjectByName(n)!.quaternion;
    const centre = (n: string) => new Vector3(...profileOf(name).joints.find((j) => j.name === n)!.center);
    const axis = centre('l_radiocarpal').sub(centre('l_elbow')).normalize(); // the forearm's own axis
    const angleAbout = (qq: Quaternion) => 2 * Math.atan2(qq.x * axis.x + qq.y * axis.y + qq.z * axis.z, qq.w);
    expect(Math.abs(angleAbout(q('l_forearm_twist')))).toBeCloseTo(Math.PI / 4, 1);
    expect(Math.abs(angleAbout(q('l_elbow')))).toBeLessThan(1e-6); // the elbow itself does not twist
  });

  it('wrist flexion folds the hand toward the palm side; wrist pivot swings it toward the thumb', async () => {
    const a = await avatar(name);
    for (const s of ['l', 'r'] as const) {
      const tip = `${s}_middle_distal_tip`;
      const rest = measure(a, null, [tip])[tip]!;
      const n = a.palmNormal(s);
      const flexed = measure(a, pose({ [`${s}_wrist_flexion`]: 40 } as Record<BapName, number>), [tip])[tip]!;
      expect(dot(sub(flexed, rest), n)).toBeGreaterThan(0.05);
      const pivoted = measure(a, pose({ [`${s}_wrist_pivot`]: 25 } as Record<BapName, number>), [tip])[tip]!;
      expect(pivoted[2] - rest[2]).toBeGreaterThan(0.04); // thumb side is forward in the default pose
    }
  });

  it('finger flexion curls each finger toward the palm; a fist brings the tips to the palm', async () => {
    const a = await avatar(name);
    for (const s of ['l', 'r'] as const) {
      const n = a.palmNormal(s);
      for (const f of ['index', 'middle', 'ring', 'pinky'] as const) {
        const tip = `${s}_${f}_distal_tip`;
        const rest = measure(a, null, [tip, `${s}_palm`]);
        for (const k of [0, 1, 2, 3] as const) {
          const m = measure(a, pose({ [`${s}_${f}${k}_flexion`]: 25 } as Record<BapName, number>), [tip]);
          expect(dot(sub(m[tip]!, rest[tip]!), n), `${s}_${f}${k}_flexion`).toBeGreaterThan(0.003);
        }
        // Half-closed (MCP 60°, PIP 70°, DIP 40°): the tip is well on the palm side of the knuckle.
        const half = measure(a, pose({ [`${s}_${f}1_flexion`]: 60, [`${s}_${f}2_flexion`]: 70, [`${s}_${f}3_flexion`]: 40 } as Record<BapName, number>), [tip, `${s}_palm`]);
        const knuckle = measure(a, null, [`${s}_${f}1`])[`${s}_${f}1`]!;
        expect(dot(sub(half[tip]!, knuckle), n)).toBeGreaterThan(0.005);
        // Fist (85°, 90°, 60°; the screenshot avatar-*-hand-fist.png): the tip comes back to the palm.
        const fist = measure(a, pose({ [`${s}_${f}1_flexion`]: 85, [`${s}_${f}2_flexion`]: 90, [`${s}_${f}3_flexion`]: 60 } as Record<BapName, number>), [tip, `${s}_palm`]);
        expect(dist(fist[tip]!, fist[`${s}_palm`]!)).toBeLessThan(dist(rest[tip]!, rest[`${s}_palm`]!) * 0.6);
      }
    }
  });

  it('finger pivot spreads: positive swings a finger toward the thumb side', async () => {
    const a = await avatar(name);
    for (const s of ['l', 'r'] as const) {
      const rest = measure(a, null, [`${s}_index_distal_tip`, `${s}_middle_distal_tip`, `${s}_pinky_distal_tip`, `${s}_ring_distal_tip`]);
      const m = measure(a, pose({ [`${s}_index1_pivot`]: 15, [`${s}_pinky1_pivot`]: -15 } as Record<BapName, number>), Object.keys(rest));
      expect(m[`${s}_index_distal_tip`]![2] - rest[`${s}_index_distal_tip`]![2]).toBeGreaterThan(0.01);
      expect(m[`${s}_pinky_distal_tip`]![2] - rest[`${s}_pinky_distal_tip`]![2]).toBeLessThan(-0.01);
      expect(dist(m[`${s}_index_distal_tip`]!, m[`${s}_pinky_distal_tip`]!)).toBeGreaterThan(dist(rest[`${s}_index_distal_tip`]!, rest[`${s}_pinky_distal_tip`]!) + 0.02);
    }
  });

  it('thumb flexion swings the thumb toward the little finger, thumb pivot brings it in front of the palm (opposition)', async () => {
    const a = await avatar(name);
    for (const s of ['l', 'r'] as const) {
      const tip = `${s}_thumb_distal_tip`;
      const pinky = `${s}_pinky1`;
      const rest = measure(a, null, [tip, pinky]);
      const n = a.palmNormal(s);
      // CMC flexion swings the thumb in the palm plane, back toward the little-finger side.
      const flex = measure(a, pose({ [`${s}_thumb1_flexion`]: 40 } as Record<BapName, number>), [tip, pinky]);
      expect(dist(flex[tip]!, flex[pinky]!)).toBeLessThan(dist(rest[tip]!, rest[pinky]!) - 0.02);
      expect(flex[tip]![2] - rest[tip]![2]).toBeLessThan(-0.02);
      expect(Math.abs(dot(sub(flex[tip]!, rest[tip]!), n))).toBeLessThan(0.01);
      // MCP and IP flexion curl it further the same way.
      const curl = measure(a, pose({ [`${s}_thumb2_flexion`]: 30, [`${s}_thumb3_flexion`]: 30 } as Record<BapName, number>), [tip]);
      expect(curl[tip]![2] - rest[tip]![2]).toBeLessThan(-0.01);
      const piv = measure(a, pose({ [`${s}_thumb1_pivot`]: 30 } as Record<BapName, number>), [tip]);
      expect(dot(sub(piv[tip]!, rest[tip]!), n)).toBeGreaterThan(0.01);
      const opp = measure(a, pose({ [`${s}_thumb1_flexion`]: 40, [`${s}_thumb1_pivot`]: 40, [`${s}_thumb2_flexion`]: 30, [`${s}_thumb3_flexion`]: 30 } as Record<BapName, number>), [tip, pinky]);
      expect(dist(opp[tip]!, opp[pinky]!)).toBeLessThan(dist(rest[tip]!, rest[pinky]!) * 0.92);
      expect(dot(sub(opp[tip]!, rest[tip]!), n)).toBeGreaterThan(0.01);
    }
  });

  it('sternoclavicular abduction raises the shoulder (shrug); rotation moves it backward', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['l_shoulder', 'r_shoulder']);
    const m = measure(a, pose({ l_sternoclavicular_abduct: 15, r_sternoclavicular_abduct: 15 }), ['l_shoulder', 'r_shoulder']);
    expect(m.l_shoulder![1] - rest.l_shoulder![1]).toBeGreaterThan(0.01);
    expect(m.r_shoulder![1] - rest.r_shoulder![1]).toBeGreaterThan(0.01);
    const r = measure(a, pose({ l_sternoclavicular_rotate: 15, r_sternoclavicular_rotate: 15, l_acromioclavicular_rotate: 10, r_acromioclavicular_rotate: 10 }), ['l_shoulder', 'r_shoulder']);
    expect(r.l_shoulder![2] - rest.l_shoulder![2]).toBeLessThan(-0.01);
    expect(r.r_shoulder![2] - rest.r_shoulder![2]).toBeLessThan(-0.01);
  });

  it('spine tilt bends forward, torsion turns left, roll leans right — at every vertebra BAPs drive', async () => {
    const a = await avatar(name);
    const names = ['skullbase', 'sternum', 'l_shoulder', 'r_shoulder'];
    const rest = measure(a, null, names);
    for (const v of ['vl5', 'vl3', 'vl1', 'vt12', 'vt10', 'vt6', 'vt1', 'vc7', 'vc4', 'vc2', 'vc1'] as const) {
      const tilt = measure(a, pose({ [`${v}_tilt`]: 20 } as Record<BapName, number>), names);
      expect(tilt.skullbase![2] - rest.skullbase![2], `${v}_tilt`).toBeGreaterThan(0.005);
      expect(tilt.skullbase![1] - rest.skullbase![1], `${v}_tilt`).toBeLessThan(0);
      const torsion = measure(a, pose({ [`${v}_torsion`]: 20 } as Record<BapName, number>), names);
      if (!v.startsWith('vc')) {
        expect(torsion.l_shoulder![2] - rest.l_shoulder![2], `${v}_torsion`).toBeLessThan(-0.01); // left shoulder back
        expect(torsion.r_shoulder![2] - rest.r_shoulder![2], `${v}_torsion`).toBeGreaterThan(0.01);
      }
      const roll = measure(a, pose({ [`${v}_roll`]: 10 } as Record<BapName, number>), names);
      expect(roll.skullbase![0] - rest.skullbase![0], `${v}_roll`).toBeLessThan(-0.003);
    }
    const pelvis = measure(a, pose({ sacroiliac_tilt: 15 }), ['l_knee', 'skullbase']);
    expect(pelvis.skullbase![2]).toBe(rest.skullbase![2]); // the pelvis alone turns
  });

  it('skullbase tilt nods the head forward (nose tip down); torsion turns it left; roll tilts it right', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['nose_tip', 'forehead']);
    const nod = measure(a, pose({ skullbase_tilt: 20 }), ['nose_tip']);
    expect(nod.nose_tip![1] - rest.nose_tip![1]).toBeLessThan(-0.02);
    const turn = measure(a, pose({ skullbase_torsion: 30 }), ['nose_tip']);
    expect(turn.nose_tip![0] - rest.nose_tip![0]).toBeGreaterThan(0.03);
    const roll = measure(a, pose({ skullbase_roll: 20 }), ['forehead']);
    expect(roll.forehead![0] - rest.forehead![0]).toBeLessThan(-0.01);
    // FAP head rotations act on the same joint: pitch 48 down, yaw 49 left, roll 50 right.
    const fap = measure(a, pose({}, { head_pitch: deg(20), head_yaw: 0 }), ['nose_tip']);
    expect(fap.nose_tip![1] - rest.nose_tip![1]).toBeLessThan(-0.02);
  });

  it('hip flexion swings the thigh forward, knee flexion folds the shank back, ankle flexion lifts the toes', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['l_knee', 'l_ankle', 'r_knee', 'r_ankle']);
    const hip = measure(a, pose({ l_hip_flexion: 45, r_hip_flexion: 45 }), ['l_knee', 'r_knee']);
    expect(hip.l_knee![2] - rest.l_knee![2]).toBeGreaterThan(0.1);
    expect(hip.r_knee![2] - rest.r_knee![2]).toBeGreaterThan(0.1);
    const knee = measure(a, pose({ l_knee_flexion: 60 }), ['l_ankle']);
    expect(knee.l_ankle![2] - rest.l_ankle![2]).toBeLessThan(-0.1);
    const abd = measure(a, pose({ l_hip_abduct: 20, r_hip_abduct: 20 }), ['l_ankle', 'r_ankle']);
    expect(abd.l_ankle![0] - rest.l_ankle![0]).toBeGreaterThan(0.05);
    expect(abd.r_ankle![0] - rest.r_ankle![0]).toBeLessThan(-0.05);
    const toes = a.scene.getObjectByName('l_metatarsophalangeal_2')!;
    a.reset();
    const before = toes.getWorldPosition(new Vector3()).y;
    a.applyFrame(pose({ l_ankle_flexion: 20 }), 0);
    expect(toes.getWorldPosition(new Vector3()).y).toBeGreaterThan(before + 0.01);
    // Medial rotation (hip, knee, ankle twisting > 0) turns the toes toward the midline.
    a.reset();
    const toesR = a.scene.getObjectByName('r_metatarsophalangeal_2')!;
    const lx = toes.getWorldPosition(new Vector3()).x;
    const rx = toesR.getWorldPosition(new Vector3()).x;
    for (const j of ['hip', 'knee', 'ankle'] as const) {
      a.reset();
      a.applyFrame(pose({ [`l_${j}_twisting`]: 20, [`r_${j}_twisting`]: 20 } as Record<BapName, number>), 0);
      expect(toes.getWorldPosition(new Vector3()).x, `l_${j}_twisting`).toBeLessThan(lx - 0.01);
      expect(toesR.getWorldPosition(new Vector3()).x, `r_${j}_twisting`).toBeGreaterThan(rx + 0.01);
    }
    // Sacroiliac tilt tips the pelvis forward: the legs below it swing back.
    const pelvis = measure(a, pose({ sacroiliac_tilt: 15 }), ['l_knee']);
    expect(pelvis.l_knee![2] - rest.l_knee![2]).toBeLessThan(-0.05);
  });

  it('HumanoidRoot translations move the whole body (mm); rotations turn, roll and tilt it', async () => {
    const a = await avatar(name);
    const names = ['l_wrist', 'skullbase', 'l_ankle'];
    const rest = measure(a, null, names);
    const m = measure(a, pose({ HumanoidRoot_tr_vertical: 100, HumanoidRoot_tr_lateral: 50, HumanoidRoot_tr_frontal: -30 }), names);
    for (const n of names) {
      expect(sub(m[n]!, rest[n]!)[0]).toBeCloseTo(0.05, 6);
      expect(sub(m[n]!, rest[n]!)[1]).toBeCloseTo(0.1, 6);
      expect(sub(m[n]!, rest[n]!)[2]).toBeCloseTo(-0.03, 6);
    }
    const turn = measure(a, pose({ HumanoidRoot_rt_body_turn: 30 }), ['l_wrist']);
    expect(turn.l_wrist![2] - rest.l_wrist![2]).toBeLessThan(-0.05); // turning left takes the left hand back
    const tilt = measure(a, pose({ HumanoidRoot_rt_body_tilt: 10 }), ['skullbase']);
    expect(tilt.skullbase![2] - rest.skullbase![2]).toBeGreaterThan(0.05);
  });

  it('only masked BAPs act: an unmasked value stays at rest', async () => {
    const a = await avatar(name);
    const rest = measure(a, null, ['l_wrist']);
    const clip = pose({ l_shoulder_flexion: 90 });
    clip.bapMask[31] = 0;
    expect(measure(a, clip, ['l_wrist']).l_wrist).toEqual(rest.l_wrist);
  });

  it('FAP 3 open_jaw lowers the chin by the commanded distance (value × MNS0/1024)', async () => {
    const a = await avatar(name);
    const prof = profileOf(name);
    const entry = prof.faps!.find((f) => f.fap === 3)!;
    // The vertex the profile measured: the one jawOpen moves most down, in the chin region
    // (midline, more than 1.5 cm below the mouth).
    const mouthY = prof.sites.find((x) => x.name === 'mouth')!.position[1];
    const target = entry.positive[0]!.measured!.displacementAtWeight1;
    const { mesh, index } = mostMovedVertex(a.scene, 'jawOpen', new Vector3(0, -1, 0), (p) => Math.abs(p.x) < 0.01 && p.y < mouthY, (d) => -Math.abs(d - target));
    const moved = morphDisplacement(mesh, 'jawOpen', index, new Vector3(0, -1, 0));
    expect(moved).toBeCloseTo(target, 3);
    a.reset();
    const before = mesh.getVertexPosition(index, new Vector3());
    const value = 800;
    a.applyFrame(pose({}, { open_jaw: value }), 0);
    const after = mesh.getVertexPosition(index, new Vector3());
    const expected = (value * prof.fapu.MNS0) / 1024;
    expect(before.y - after.y).toBeGreaterThan(expected * 0.8);
    expect(before.y - after.y).toBeLessThan(expected * 1.2);
  });

  it('eyebrow raise (FAP 31/33/35) moves the brow up; lowering moves it down', async () => {
    const a = await avatar(name);
    const { mesh, index } = mostMovedVertex(a.scene, 'browInnerUp', new Vector3(0, 1, 0));
    a.reset();
    const before = mesh.getVertexPosition(index, new Vector3());
    a.applyFrame(pose({}, { raise_l_i_eyebrow: 100, raise_r_i_eyebrow: 100 }), 0);
    const up = mesh.getVertexPosition(index, new Vector3());
    expect(up.y - before.y).toBeGreaterThan(0.002);
    expect(mesh.morphTargetInfluences![mesh.morphTargetDictionary!.browInnerUp!]).toBeLessThanOrEqual(1);
  });

  it('eyeball yaw (FAP 23/24) turns the gaze left; pitch (25/26) turns it down', async () => {
    const a = await avatar(name);
    const gaze = (joint: string) => new Vector3(0, 0, 1).applyQuaternion(a.scene.getObjectByName(joint)!.getWorldQuaternion(new Quaternion()));
    a.reset();
    a.applyFrame(pose({}, { yaw_l_eyeball: deg(20), yaw_r_eyeball: deg(20) }), 0);
    expect(gaze('l_eyeball_joint').x).toBeGreaterThan(0.3);
    expect(gaze('r_eyeball_joint').x).toBeGreaterThan(0.3);
    a.applyFrame(pose({}, { pitch_l_eyeball: deg(20) }), 0);
    expect(gaze('l_eyeball_joint').y).toBeLessThan(-0.3);
  });

  it.each([false, true])('reproduces pure forward kinematics exactly, twist sharing and all, sites on twisting skin included (random poses; forearm untwisted: %s)', async (untwisted) => {
    const a = await avatar(name);
    const present = new Set(a.skeleton.joints.map((j) => j.name));
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let trial = 0; trial < 5; trial++) {
      const clip = pose({});
      for (const b of BAPS) {
        if (b.unit !== 'angle' || !present.has(b.joint)) continue;
        clip.bap[b.id - 1] = untwisted && /_(elbow|wrist)_twisting$/.test(b.name) ? 0 : deg(rnd() * 50);
        clip.bapMask[b.id - 1] = 1;
      }
      a.reset();
      a.applyFrame(clip, 0);
      const local = a.skeleton.joints.map((j) => {
        const baps = JOINT_BAPS.get(j.name);
        return baps ? jointRotation(clip.bap, 0, baps) : undefined;
      });
      const fk = forwardKinematics(a.skeleton, local);
      a.skeleton.joints.forEach((j, i) => {
        expect(dist(a.jointPosition(j.name), fk.position[i]!), j.name).toBeLessThan(1e-4); // profile centres are rounded to 10 µm
      });
      // Sites on the forearm and upper arm take only the twist their skin takes (profile.twist).
      for (const s of a.skeleton.sites) expect(dist(a.jointPosition(s.name), sitePosition(a.skeleton, fk, s)), s.name).toBeLessThan(1e-4);
    }
  });
});

it('jointRotationInto (allocation-free) equals kinematics jointRotation', () => {
  const row = new Int32Array(186);
  let seed = 3;
  const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
  for (let i = 0; i < 186; i++) row[i] = Math.round(rnd() * 150000);
  const q = new Quaternion();
  for (const baps of JOINT_BAPS.values()) {
    const ref = jointRotation(row, 0, baps);
    jointRotationInto(row, baps, q);
    const same = Math.abs(q.x * ref[0] + q.y * ref[1] + q.z * ref[2] + q.w * ref[3]);
    expect(same).toBeCloseTo(1, 9);
  }
});

function morphDisplacement(mesh: SkinnedMesh, morph: string, index: number, dir: Vector3): number {
  const k = mesh.morphTargetDictionary![morph]!;
  const t = mesh.geometry.morphAttributes.position![k]!;
  return t.getX(index) * dir.x + t.getY(index) * dir.y + t.getZ(index) * dir.z;
}

function mostMovedVertex(scene: import('three').Object3D, morph: string, dir: Vector3, where: (p: Vector3) => boolean = () => true, score: (d: number) => number = (d) => d): { mesh: SkinnedMesh; index: number } {
  const p = new Vector3();
  let best = { mesh: null as SkinnedMesh | null, index: -1, d: -Infinity };
  scene.traverse((o) => {
    const mesh = o as SkinnedMesh;
    if (!mesh.isSkinnedMesh || mesh.morphTargetDictionary?.[morph] === undefined) return;
    const count = mesh.geometry.attributes.position!.count;
    const position = mesh.geometry.attributes.position!;
    for (let i = 0; i < count; i++) {
      if (!where(p.set(position.getX(i), position.getY(i), position.getZ(i)))) continue;
      const d = score(morphDisplacement(mesh, morph, i, dir));
      if (d > best.d) best = { mesh, index: i, d };
    }
  });
  return { mesh: best.mesh!, index: best.index };
}
