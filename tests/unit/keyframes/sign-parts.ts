// Shared set-up of the sign-frames part tests: the bundled avatar ada's rig, and plans read from
// FSW written here (a right flat hand in front of the chest, symbols beside it).
import { parseNotation } from '../../../src/notation/index.ts';
import { interpretSign } from '../../../src/interpret/interpret.ts';
import { landmarks } from '../../../src/interpret/space.ts';
import type { SignPlan } from '../../../src/interpret/plan.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';
import { makeRig } from '../../../src/keyframes/rig.ts';

export const skeleton = DEFAULT_SKELETON;
export const body = landmarks(skeleton);
export const rig = makeRig(skeleton, body);

export const planOf = (fsw: string): SignPlan => interpretSign(parseNotation(fsw).signs[0]!, body);

/** A right flat hand, palm toward the signer, in front of the chest. */
export const HAND = 'S15a00490x480';
/** Both flat hands side by side. */
export const TWO_HANDS = 'S15a00470x480S15a08510x480';
export const UP = 'S22a00500x520'; // straight arrow, small, wall plane: k = 1
export const jointNamed = (name: string) => skeleton.joints.findIndex((j) => j.name === name);
