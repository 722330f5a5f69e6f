// sign-frames.ts: the frame loop. The face and trunk rows are read before the hands are posed, so
// a trunk that moves carries the arms' solves: the hand still lands where it is written.
import { describe, expect, it } from 'vitest';
import { signFrames } from '../../../src/keyframes/sign-frames.ts';
import { jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { forwardKinematics, sitePosition } from '../../../src/kinematics/skeleton.ts';
import { IDENTITY, type Quat } from '../../../src/kinematics/quat.ts';
import { distance } from '../../../src/kinematics/vec.ts';
import { BAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { HAND, planOf, rig, skeleton } from './sign-parts.ts';

/** The right palm on each frame of a sign's rows, every driven joint turned from its BAP row. */
function palms(fsw: string) {
  const frames = signFrames(planOf(fsw), rig, 10, 0);
  return Array.from({ length: frames.frames }, (_, f) => {
    const local: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
    for (const d of rig.driven) local[d.index] = jointRotation(frames.bap, f * BAP_COUNT, d.baps);
    return sitePosition(skeleton, forwardKinematics(skeleton, local), rig.palms.r.site);
  });
}

describe('signFrames', () => {
  it('a twisting torso (S374, the trunk rows) carries the arm: the palm stays where the hand is written', () => {
    const still = palms(`M520x540${HAND}`)[0]!;
    const twist = palms(`M520x540${HAND}S37400480x500`);
    expect(twist.length).toBeGreaterThan(1);
    for (const p of twist) expect(distance(p, still)).toBeLessThan(0.001);
  });
});
