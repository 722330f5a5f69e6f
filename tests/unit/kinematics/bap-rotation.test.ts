import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { JOINT_BAPS, decompose, jointRotation, writeJointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { angleBetween, axisAngle, mul, normalize, rotate, type Quat } from '../../../src/kinematics/quat.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';

const row = () => new Int32Array(BAP_COUNT);

describe('BAP values ⇄ joint rotations', () => {
  it('groups every rotation BAP under its joint, one per axis', () => {
    const elbow = JOINT_BAPS.get('r_elbow')!;
    expect(elbow.column.x).toBe(38); // r_elbow_flexion, id 39
    expect(elbow.column.y).toBe(40); // r_elbow_twisting, id 41
    expect(elbow.column.z).toBe(-1);
    let count = 0;
    for (const j of JOINT_BAPS.values()) count += [j.column.x, j.column.y, j.column.z].filter((c) => c >= 0).length;
    expect(count).toBe(183); // 186 less the three HumanoidRoot translations
  });

  it('positive elbow flexion of 90° turns the hanging forearm forward', () => {
    const r = row();
    r[38] = Math.round((Math.PI / 2) * 1e5);
    const q = jointRotation(r, 0, JOINT_BAPS.get('r_elbow')!);
    const forearm = rotate(q, [0, -1, 0]);
    expect(forearm[2]).toBeCloseTo(1, 4);
  });

  it('twists the bone before flexing it, so a bent elbow still rolls the forearm about its length', () => {
    const r = row();
    r[38] = Math.round((Math.PI / 2) * 1e5); // flexed 90°
    r[40] = Math.round((Math.PI / 3) * 1e5); // twisted 60°
    const q = jointRotation(r, 0, JOINT_BAPS.get('r_elbow')!);
    expect(rotate(q, [0, -1, 0])[2]).toBeCloseTo(1, 4); // forearm still points forward
  });

  it('decompose inverts the composition for any rotation (property)', () => {
    const shoulder = JOINT_BAPS.get('l_shoulder')!;
    fc.assert(
      fc.property(fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.05, max: 1, noNaN: true })), (t) => {
        const q = normalize(t as Quat);
        const r = row();
        writeJointRotation(q, shoulder, r, 0);
        expect(angleBetween(jointRotation(r, 0, shoulder), q)).toBeLessThan(1e-4);
      }),
    );
  });

  it('decompose inverts the composition at gimbal lock (z = ±90°), where x and y alone are rounding noise', () => {
    const shoulder = JOINT_BAPS.get('l_shoulder')!;
    // fast-check's counterexample: cos z ≈ 1e-12, x and y read from atan2 of noise missed by 1.04e-4 rad.
    const found = normalize([0.99999999999195, 0.99999999999477, -0.99999999999957, 0.99999999999987]);
    const check = (q: Quat) => {
      const r = row();
      writeJointRotation(q, shoulder, r, 0);
      expect(angleBetween(jointRotation(r, 0, shoulder), q)).toBeLessThan(2e-5);
    };
    check(found);
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.boolean(), fc.double({ min: 0, max: 1e-6, noNaN: true }), (a, b, up, off) => {
        const z = (up ? 1 : -1) * (Math.PI / 2 - off);
        check(normalize(mul(axisAngle([1, 0, 0], a), mul(axisAngle([0, 0, 1], z), axisAngle([0, 1, 0], b)))));
      }),
    );
  });

  it('decompose reads back Rx·Rz·Ry angles', () => {
    const q = mul(axisAngle([1, 0, 0], 0.3), mul(axisAngle([0, 0, 1], -0.5), axisAngle([0, 1, 0], 1.1)));
    const a = decompose(q);
    expect(a.x).toBeCloseTo(0.3, 9);
    expect(a.z).toBeCloseTo(-0.5, 9);
    expect(a.y).toBeCloseTo(1.1, 9);
  });
});
