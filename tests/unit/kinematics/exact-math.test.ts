// The allocation-free forms of the kinematics helpers give the very bits of the plain arithmetic they
// replace: hypot as Math.hypot, slerp along a prepared arc, forward kinematics and a joint's
// rotation from its BAPs as the products of their parts.
import { describe, expect, it } from 'vitest';
import { hypot } from '../../../src/kinematics/vec.ts';
import { IDENTITY, axisAngle, mul, normalize, rotate, slerp, slerpArc, slerpAt, angleBetween, type Quat } from '../../../src/kinematics/quat.ts';
import { JOINT_BAPS, jointRotation, type JointBaps } from '../../../src/kinematics/bap-rotation.ts';
import { ancestry, forwardKinematics, forwardKinematicsInto, type Pose } from '../../../src/kinematics/skeleton.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';

/** A seeded generator (mulberry32), so a failure can be reproduced. */
function random(seed: number) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describe('hypot', () => {
  it('is Math.hypot of three and four numbers to the bit (Node 20 V8), over scales, signs, zeros and repeats', () => {
    const r = random(7);
    const value = () => {
      const k = r();
      if (k < 0.05) return 0;
      if (k < 0.08) return -0;
      return (r() - 0.5) * 2 ** Math.floor(r() * 60 - 30);
    };
    let differ = 0;
    for (let i = 0; i < 200_000; i++) {
      const x = value(), y = value(), z = r() < 0.1 ? x : value(), w = r() < 0.1 ? y : value();
      if (!Object.is(hypot(x, y, z), Math.hypot(x, y, z))) differ++;
      if (!Object.is(hypot(x, y, z, w), Math.hypot(x, y, z, w))) differ++;
    }
    expect(differ).toBe(0);
  });

  it('unit quaternions and the special values as Math.hypot has them', () => {
    const r = random(11);
    let differ = 0;
    for (let i = 0; i < 50_000; i++) {
      const q = normalize([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]);
      if (!Object.is(hypot(...q), Math.hypot(...q))) differ++;
    }
    expect(differ).toBe(0);
    expect(hypot(3, 4, 12)).toBe(13);
    expect(hypot(0, -0, 0)).toBe(0);
    expect(hypot(Number.NaN, 1, 2)).toBeNaN();
    expect(hypot(Number.NaN, -Infinity, 2)).toBe(Infinity);
    expect(hypot(1, 2, 3, Number.NaN)).toBeNaN();
    expect(hypot(1e300, 1e300, 1e300)).toBe(Math.hypot(1e300, 1e300, 1e300));
  });
});

describe('slerp along a prepared arc', () => {
  const a = normalize([0.1, 0.7, -0.2, 0.6]);
  const b = normalize([-0.5, 0.1, 0.3, 0.8]);

  it('runs from a to b along the shortest arc, its angle shared out by t', () => {
    const arc = slerpArc(a, b);
    expect(angleBetween(slerpAt([0, 0, 0, 0], arc, 0), a)).toBeLessThan(1e-7);
    expect(angleBetween(slerpAt([0, 0, 0, 0], arc, 1), b)).toBeLessThan(1e-7);
    const whole = angleBetween(a, b);
    expect(angleBetween(a, slerpAt([0, 0, 0, 0], arc, 0.25))).toBeCloseTo(whole / 4, 12);
    // b and −b are one rotation: the arc to −b is the same short one.
    const flipped = slerpArc(a, b.map((v) => -v) as Quat);
    expect(slerpAt([0, 0, 0, 0], flipped, 0.3)).toEqual(slerpAt([0, 0, 0, 0], arc, 0.3));
  });

  it('one arc sampled at many t gives what slerp gives at each, to the bit (also nearly equal rotations)', () => {
    const near = normalize([a[0] + 1e-3, a[1], a[2], a[3]]);
    for (const [p, q] of [[a, b], [a, near], [b, IDENTITY]] as const) {
      const arc = slerpArc(p, q);
      const out: Quat = [0, 0, 0, 0];
      for (let t = 0; t <= 1; t += 0.125) expect(slerpAt(out, arc, t)).toEqual(slerp(p, q, t));
    }
    expect(Math.hypot(...slerp(a, near, 0.5))).toBeCloseTo(1, 15);
  });
});

describe('jointRotation', () => {
  it('is Rx·Rz·Ry of the BAP angles, each turn an axisAngle, to the bit', () => {
    const r = random(3);
    const baps = JOINT_BAPS.get('r_shoulder')!;
    const row = new Int32Array(BAP_COUNT);
    const step = 1e-5;
    for (let i = 0; i < 2000; i++) {
      const pick = () => (r() < 0.25 ? 0 : Math.round((r() - 0.5) * 6e5));
      row[baps.column.x] = pick();
      row[baps.column.y] = pick();
      row[baps.column.z] = pick();
      let q: Quat = [...IDENTITY];
      if (row[baps.column.y]) q = mul(axisAngle([0, 1, 0], baps.sign.y * row[baps.column.y]! * step), q);
      if (row[baps.column.z]) q = mul(axisAngle([0, 0, 1], baps.sign.z * row[baps.column.z]! * step), q);
      if (row[baps.column.x]) q = mul(axisAngle([1, 0, 0], baps.sign.x * row[baps.column.x]! * step), q);
      expect(jointRotation(row, 0, baps)).toEqual(q);
    }
  });

  it('a joint at rest is the shared identity; asked again with the same values, a joint gets its last (read-only) answer, with others a new one', () => {
    const elbow = JOINT_BAPS.get('r_elbow')!;
    const wrist = JOINT_BAPS.get('r_wrist')!;
    const row = new Int32Array(BAP_COUNT);
    expect(jointRotation(row, 0, elbow)).toBe(IDENTITY);
    row[elbow.column.x] = 1000;
    row[wrist.column.z] = 1000;
    const first = jointRotation(row, 0, elbow);
    expect(jointRotation(row, 0, wrist)).not.toEqual(first);
    expect(jointRotation(row, 0, elbow)).toBe(first);
    row[elbow.column.y] = -500;
    const turned = jointRotation(row, 0, elbow);
    expect(turned).not.toEqual(first);
    expect(turned).toEqual(mul(axisAngle([1, 0, 0], elbow.sign.x * 1000 * 1e-5), mul(axisAngle([0, 1, 0], elbow.sign.y * -500 * 1e-5), IDENTITY)));
    expect(jointRotation(row, 0, elbow)).toBe(turned);
    row[elbow.column.y] = 0;
    expect(jointRotation(row, 0, elbow)).toEqual(first);
    row[elbow.column.x] = 2000;
    expect(jointRotation(row, 0, elbow)).toEqual(mul(axisAngle([1, 0, 0], elbow.sign.x * 2000 * 1e-5), IDENTITY));
  });

  it('two joints sharing a column (one made apart from JOINT_BAPS) each get their own rotation, asked in turn', () => {
    const elbow = JOINT_BAPS.get('r_elbow')!;
    const flip = (s: 1 | -1): 1 | -1 => (s === 1 ? -1 : 1);
    const mirrored: JointBaps = { joint: elbow.joint, column: { ...elbow.column }, sign: { x: flip(elbow.sign.x), y: flip(elbow.sign.y), z: flip(elbow.sign.z) } };
    const row = new Int32Array(BAP_COUNT);
    row[elbow.column.x] = 1000;
    row[elbow.column.y] = -500;
    const own = (b: JointBaps) => mul(axisAngle([1, 0, 0], b.sign.x * 1000 * 1e-5), mul(axisAngle([0, 1, 0], b.sign.y * -500 * 1e-5), IDENTITY));
    for (let i = 0; i < 3; i++) {
      expect(jointRotation(row, 0, elbow)).toEqual(own(elbow));
      expect(jointRotation(row, 0, mirrored)).toEqual(own(mirrored));
    }
  });
});

describe('forwardKinematics', () => {
  const skeleton = DEFAULT_SKELETON;
  const r = random(5);
  const local = skeleton.joints.map(() => (r() < 0.3 ? undefined : normalize([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5])));

  it('world rotation = parent world · local, position = parent position + parent world · bone, to the bit', () => {
    const pose = forwardKinematics(skeleton, local);
    skeleton.joints.forEach((j, i) => {
      const q = local[i] ?? IDENTITY;
      if (j.parent < 0) {
        expect(pose.rotation[i]).toEqual([...q]);
        expect(pose.position[i]).toEqual(j.center);
        return;
      }
      const parent = skeleton.joints[j.parent]!;
      const bone = rotate(pose.rotation[j.parent]!, [j.center[0] - parent.center[0], j.center[1] - parent.center[1], j.center[2] - parent.center[2]]);
      const from = pose.position[j.parent]!;
      expect(pose.rotation[i]).toEqual(mul(pose.rotation[j.parent]!, q));
      expect(pose.position[i]).toEqual([from[0] + bone[0], from[1] + bone[1], from[2] + bone[2]]);
    });
  });

  it('with `only`, just those joints, the same as the whole pose; every answer is its own array', () => {
    const hand = skeleton.joints.findIndex((j) => j.name === 'r_index3');
    const only = ancestry(skeleton, [hand]);
    const part = forwardKinematics(skeleton, local, only);
    const whole = forwardKinematics(skeleton, local);
    for (const i of only) {
      expect(part.rotation[i]).toEqual(whole.rotation[i]);
      expect(part.position[i]).toEqual(whole.position[i]);
    }
    expect(part.position.filter(Boolean)).toHaveLength(only.length);
    expect(new Set(whole.position).size).toBe(skeleton.joints.length);
    expect(whole.position[0]).not.toBe(skeleton.joints[0]!.center);
  });

  it('forwardKinematicsInto writes the same pose into the arrays it is given, again and again', () => {
    const out: Pose = { rotation: [], position: [] };
    const whole = forwardKinematics(skeleton, local);
    forwardKinematicsInto(out, skeleton, skeleton.joints.map(() => undefined));
    const arrays = [...out.rotation, ...out.position];
    expect(forwardKinematicsInto(out, skeleton, local)).toBe(out);
    expect(out).toEqual(whole);
    expect([...out.rotation, ...out.position].every((a, i) => a === arrays[i])).toBe(true);
    const hand = ancestry(skeleton, [skeleton.joints.findIndex((j) => j.name === 'l_pinky3')]);
    const other = local.map((q) => (q ? normalize([q[1], q[2], q[3], q[0]]) : q));
    forwardKinematicsInto(out, skeleton, other, hand);
    const moved = forwardKinematics(skeleton, other);
    skeleton.joints.forEach((_, i) => expect(out.position[i]).toEqual((hand.includes(i) ? moved : whole).position[i]));
  });
});
