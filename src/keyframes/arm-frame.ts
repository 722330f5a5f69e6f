// One hand's arm on one frame: the hand turned as written (and rolled by its movements), aimed at
// its written place drawn back to a relaxed depth or at its contact, solved by arm IK with the elbow
// swivel carried on from the frame before; a goal that has not changed keeps its answer exactly.
import { axisAngle, mul, type Quat } from '../kinematics/quat.ts';
import { add, type Vec3 } from '../kinematics/vec.ts';
import type { Pose } from '../kinematics/skeleton.ts';
import type { HandSide } from '../interpret/plan.ts';
import { handRotation, solveArm, type ArmSolution } from './arm-ik.ts';
import { MISS_ALLOWED, contactAim, reachAgain, recordMiss } from './contact.ts';
import type { HandFrame } from './hand-track.ts';

/** Depths tried for a hand that touches nothing, nearest the notation's place first (metres). */
const DEPTHS = [0, -0.04, -0.08, -0.12];

/** A frame's goal in numbers: target, hand turn, effector, the shoulder parent's rotation. */
const GOAL_KEY = 14;

/** Writes this frame's goal over the last one's in `key` (in place: no arrays per frame); whether
 * every number was within 1e-9 of the last. */
function rewriteGoal(key: Float64Array, target: Readonly<Vec3>, hand: Readonly<Quat>, effector: Readonly<Vec3>, parent: Readonly<Quat>): boolean {
  // Every part is written, whether or not an earlier one differed (each rewrite before the &&).
  let same = rewrite(key, 0, target, 3);
  same = rewrite(key, 3, hand, 4) && same;
  same = rewrite(key, 7, effector, 3) && same;
  return rewrite(key, 10, parent, 4) && same;
}

/** Writes `count` numbers of `values` over key[at…]; whether each was within 1e-9 of the one it replaces. */
function rewrite(key: Float64Array, at: number, values: ArrayLike<number>, count: number): boolean {
  let same = true;
  for (let i = 0; i < count; i++) {
    if (!(Math.abs(values[i]! - key[at + i]!) < 1e-9)) same = false;
    key[at + i] = values[i]!;
  }
  return same;
}

/** The arm's answer for this frame; `touchMiss`: on a frame the hand touches, how far it misses
 * (metres). `hands`: the hands posed so far this frame, for a contact on the other hand. */
export function armFrame(frame: HandFrame, hands: Partial<Record<HandSide, Pose>>): { solution: ArmSolution; touchMiss?: number } {
  const { rig, track, chain, pose, progress, goal } = frame;
  let hand = handRotation(chain, goal.finger, goal.palm);
  if (progress.turn !== 0) hand = mul(axisAngle(goal.finger, progress.turn), hand);
  const contact = track.contact;
  // The point of the hand that leads: for contacts the written part of the hand, else the palm.
  const aim = contact ? contactAim(frame, contact, hands, hand) : undefined;
  let target = aim ? aim.target : goal.at;
  let effector = aim ? aim.effector : rig.palms[track.plan.side].offset;
  if (aim) hand = aim.hand;
  // The depth is tried on the hand's first frame, whose own solve (no swivel yet) is then the
  // one made at the depth chosen.
  let atDepth: ArmSolution | undefined;
  if (!contact && track.depth === undefined) {
    let best = Infinity;
    for (const d of DEPTHS) {
      const tried = solveArm(chain, pose, effector, add(target, [0, 0, d]), hand);
      if (tried.strain < best - 0.05) {
        best = tried.strain;
        track.depth = d;
        atDepth = tried;
      }
    }
  }
  if (!contact) target = add(target, [0, 0, track.depth ?? 0]);
  const key = track.last?.key ?? new Float64Array(GOAL_KEY).fill(Number.NaN);
  const same = rewriteGoal(key, target, hand, effector, pose.rotation[chain.parent]!);
  let solution = same ? track.last!.solution : ((track.swivel === undefined ? atDepth : undefined) ?? solveArm(chain, pose, effector, target, hand, track.swivel));
  const touching = aim !== undefined && progress.contact === 0;
  if (touching && solution.miss > MISS_ALLOWED / 2 && !same) ({ solution, effector } = reachAgain(frame, contact!, aim, solution));
  track.swivel = solution.swivel;
  track.last = { key, solution };
  if (!touching) return { solution };
  recordMiss(track, chain, pose, solution, effector, target);
  return { solution, touchMiss: solution.miss };
}
