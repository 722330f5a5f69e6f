// rig.ts alone: the joints the BAPs drive, split into each hand's fingers and each arm, the palm
// sites and their offsets from the wrists, the body's places as sites, the hands' radial directions.
import { describe, expect, it } from 'vitest';
import { JOINT_BAPS } from '../../../src/kinematics/bap-rotation.ts';
import { sub, unit } from '../../../src/kinematics/vec.ts';
import { body, rig, skeleton } from './sign-parts.ts';

const names = (list: { index: number }[]) => list.map((d) => skeleton.joints[d.index]!.name).sort();

describe('makeRig', () => {
  it('drives every joint of the skeleton that has BAPs, with its columns', () => {
    expect(names(rig.driven)).toEqual(skeleton.joints.filter((j) => JOINT_BAPS.has(j.name)).map((j) => j.name).sort());
    for (const d of rig.driven) expect(d.baps).toBe(JOINT_BAPS.get(skeleton.joints[d.index]!.name));
  });

  it("each hand's fingers are the driven joints below its wrist: thumb and fingers, not the wrist", () => {
    for (const side of ['r', 'l'] as const) {
      const fingers = names(rig.fingers[side]);
      expect(fingers.length).toBeGreaterThanOrEqual(15);
      expect(fingers.every((n) => new RegExp(`^${side}_(thumb|index|middle|ring|pinky)[0-9]$`).test(n))).toBe(true);
      expect(fingers).toContain(`${side}_thumb1`);
      expect(fingers).toContain(`${side}_pinky3`);
    }
  });

  it('each arm is its shoulder, elbow and wrist', () => {
    expect(names(rig.arms.r)).toEqual(['r_elbow', 'r_shoulder', 'r_wrist']);
    expect(names(rig.arms.l)).toEqual(['l_elbow', 'l_shoulder', 'l_wrist']);
  });

  it("each hand poses its arm and fingers (hand), and handOf names that side for exactly those joints", () => {
    for (const side of ['r', 'l'] as const) {
      expect(rig.hand[side]).toEqual([...rig.arms[side], ...rig.fingers[side]]);
      const own = skeleton.joints.flatMap((_, i) => (rig.handOf[i] === side ? [i] : []));
      expect(own).toEqual(rig.hand[side].map((d) => d.index).sort((a, b) => a - b));
    }
  });

  it("each palm site, offset from its wrist's centre in the default pose", () => {
    for (const side of ['r', 'l'] as const) {
      const palm = rig.palms[side];
      expect(palm.site.name).toBe(`${side}_palm`);
      expect(palm.offset).toEqual(sub(palm.site.position, skeleton.joints[rig.chains[side].wrist]!.center));
    }
  });

  it('the radial direction runs from the little-finger knuckle to the index knuckle', () => {
    const at = (n: string) => skeleton.joints.find((j) => j.name === n)!.center;
    expect(rig.restRadial.r).toEqual(unit(sub(at('r_index1'), at('r_pinky1'))));
    // Mirrored sides: the hands' radial directions point away from each other along X.
    expect(Math.sign(rig.restRadial.r[0])).toBe(-Math.sign(rig.restRadial.l[0]));
  });

  it("the body's places become sites on their joints, with their normals", () => {
    expect([...rig.places.keys()]).toEqual([...body.places.keys()]);
    const forehead = rig.places.get('forehead')!;
    expect(forehead).toMatchObject({ parent: body.places.get('forehead')!.parent, position: body.places.get('forehead')!.at, normal: body.places.get('forehead')!.normal });
  });
});
