// Each hand of a sign as the frame loop carries it: what the plan asks of it, and what earlier
// frames chose for it (depth, elbow swivel, the touching part and its turn), so that later frames
// move on from there.
import type { Quat } from '../kinematics/quat.ts';
import { add, type Vec3 } from '../kinematics/vec.ts';
import { ancestry, type Pose } from '../kinematics/skeleton.ts';
import type { ContactPlan, HandPlan, MovementPlan, SignPlan } from '../interpret/plan.ts';
import type { ArmChain, ArmSolution } from './arm-ik.ts';
import type { Progress } from './hand-progress.ts';
import type { HandPart } from './hand-parts.ts';
import { samplePath } from './paths.ts';
import type { Rig } from './rig.ts';

export interface HandTrack {
  plan: HandPlan;
  movements: MovementPlan[];
  contact?: ContactPlan;
  /** How far the hand is drawn back toward the body from the notation's place (metres, ≤ 0). The
   * page gives no depth: the hand comes as close as it needs for a relaxed wrist. */
  depth?: number;
  /** The elbow swivel of the previous frame, so the elbow moves on smoothly. */
  swivel?: number;
  /** The previous frame's goal and answer: a hand whose goal has not changed keeps its pose exactly. */
  last?: { key: Float64Array; solution: ArmSolution };
  /** The part of the hand that touches (from the wrist, rest frame), chosen on the first frame. */
  effector?: { part: HandPart; offset: Vec3 };
  /** A turn (world, pre-multiplied) that lets the hand reach its contact where the hand as written
   * cannot: the least found, chosen on the first frame; identity when none is needed. */
  reach?: Quat;
  /** Largest effector-to-target distance over the touching frames, metres. */
  miss?: number;
  why?: string;
  /** How often the hand has turned anew at a touch it no longer reached. */
  returned?: number;
  /** Where in a place's area the hand touches, from its centre, metres. */
  slide?: Vec3;
  target?: string;
  /** The joints a frame reads from the body's pose for this hand (forwardKinematics' `only`): the
   * shoulder and its parent for the arm, the touched place's joint; all (undefined) when it
   * touches the other hand, whose surfaces are read. */
  poseJoints?: number[];
  /** Where its movements end, relative to their start (constant over the sign). */
  endOffset: Vec3;
  /** The other hand touches this one: its posed surfaces are read after its arm is solved. */
  touched: boolean;
}

/** The sign's hands in the order their arms are solved: a hand that is only touched holds still and
 * is placed first; the touching hand reaches for it. */
export function handTracks(plan: SignPlan, rig: Rig): HandTrack[] {
  const tracks: HandTrack[] = [];
  for (const side of ['r', 'l'] as const) {
    const hand = plan.hands[side];
    if (!hand) continue;
    const movements = plan.movements.filter((m) => m.hands.includes(side));
    const contact = plan.contacts.find((c) => c.hand === side);
    const place = contact?.target.kind === 'place' ? rig.places.get(contact.target.place) : undefined;
    const poseJoints = contact?.target.kind === 'hand' || (contact && !place) ? undefined : ancestry(rig.skeleton, [rig.chains[side].shoulder, ...(place ? [place.parent] : [])]);
    let endOffset: Vec3 = [0, 0, 0];
    for (const m of movements) endOffset = add(endOffset, samplePath(m, 1).offset);
    tracks.push({ plan: hand, movements, contact, poseJoints, endOffset, touched: false });
  }
  for (const t of tracks) t.touched = tracks.some((o) => o.contact?.target.kind === 'hand' && o.contact.target.side === t.plan.side);
  tracks.sort((a, b) => Number(Boolean(a.contact?.target.kind === 'hand')) - Number(Boolean(b.contact?.target.kind === 'hand')));
  return tracks;
}

/** One hand on one frame, as the parts that aim and solve it read it. */
export interface HandFrame {
  rig: Rig;
  track: HandTrack;
  chain: ArmChain;
  /** The body's pose this frame: the joints the hand reads (track.poseJoints), its fingers posed. */
  pose: Pose;
  /** Local joint rotations so far this frame, index-aligned with the skeleton. */
  local: readonly Readonly<Quat>[];
  progress: Progress;
  /** The hand as written on this frame (hand-pose.ts handGoal): finger and palm directions, and the
   * notation's place moved along its paths. */
  goal: { finger: Vec3; palm: Vec3; at: Vec3 };
}
