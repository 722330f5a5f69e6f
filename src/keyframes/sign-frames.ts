// One SignPlan → its BAP and FAP frames. The parts, each with one job: face-trunk.ts (the frame
// count, face and trunk key frames), hand-track.ts (each hand and what earlier frames chose for it),
// hand-progress.ts (where each hand is in its movements and contact at frame f), hand-pose.ts (the
// finger BAPs and the hand as written), arm-frame.ts (the arm solved for the frame), contact.ts
// (what a touching hand touches, with which part, and how far it misses). This file runs the frames.
import { BAP_COUNT } from '../mpeg4/clip.ts';
import { jointRotation, writeJointRotation, type JointBaps } from '../kinematics/bap-rotation.ts';
import { IDENTITY, type Quat } from '../kinematics/quat.ts';
import { forwardKinematicsInto, type Pose } from '../kinematics/skeleton.ts';
import type { HandSide, SignPlan } from '../interpret/plan.ts';
import { armFrame } from './arm-frame.ts';
import { contactReports, type ContactReport } from './contact.ts';
import { faceAndTrunkRows, notAnimated } from './face-trunk.ts';
import { handProgress } from './hand-progress.ts';
import { handGoal, writeFingers } from './hand-pose.ts';
import { handTracks } from './hand-track.ts';
import type { Rig } from './rig.ts';
import { signTiming } from './timing.ts';
import type { Diagnostic } from '../diagnostic.ts';

export interface SignFrames {
  bap: Int32Array; // frames × 186
  fap: Int32Array; // frames × 68
  frames: number;
  /** Largest distance between a contact's effector and its target, metres (NaN without contact). */
  contactMiss: number;
  /** Each contact: the hand, the part of it that touches, what it touches, and the miss (metres). */
  contacts: ContactReport[];
  diagnostics: Diagnostic[];
}

export function signFrames(plan: SignPlan, rig: Rig, multiplier: number, signIndex: number): SignFrames {
  const timing = signTiming(plan, multiplier);
  const rows = faceAndTrunkRows(plan, timing, multiplier, signIndex);
  const { bap, frames: n } = rows;
  const diagnostics: Diagnostic[] = [...plan.notAnimated.map((s) => notAnimated(s, signIndex)), ...rows.diagnostics];
  const tracks = handTracks(plan, rig);
  const local: Readonly<Quat>[] = rig.skeleton.joints.map(() => IDENTITY);
  // Before the hands are posed a frame's row holds only the face's and trunk's BAPs: the driven
  // joints they move are turned from it on every frame; every other joint is at rest until a hand
  // poses it (the arms, and the fingers of a hand solved after another, set back to rest on each
  // frame first: a hand's pose is made before its own arm is solved and while the later hand's
  // fingers wait).
  const moved = rig.driven.filter((d) => movedBy(rows.bapIds, d.baps));
  const turns = (j: number) => moved.some((d) => d.index === j) || tracks.some((t) => t.plan.side === rig.handOf[j]);
  // Each hand's poses, written over on every frame: the one its arm is solved in and, when the
  // other hand touches it, its whole body pose; the frame's readers keep no part of them. The arm's
  // pose reads the shoulder's ancestors (and a touched place's): when none of them turns in this
  // sign (the shoulder itself is at rest there) it is the same on every frame, and made once.
  const poses = tracks.map((t) => ({
    arm: emptyPose(),
    touched: emptyPose(),
    still: t.poseJoints !== undefined && t.poseJoints.every((j) => j === rig.chains[t.plan.side].shoulder || !turns(j)),
  }));
  let contactMiss = Number.NaN;
  for (let f = 0; f < n; f++) {
    const offset = f * BAP_COUNT;
    // Trunk, head and fingers first, from the BAP row so far; arms are solved on top.
    for (let order = 0; order < tracks.length; order++) {
      const side = tracks[order]!.plan.side;
      for (const d of order === 0 ? rig.arms[side] : rig.hand[side]) local[d.index] = IDENTITY;
    }
    for (const d of moved) local[d.index] = jointRotation(bap, offset, d.baps);
    const hands: Partial<Record<HandSide, Pose>> = {};
    for (let order = 0; order < tracks.length; order++) {
      const track = tracks[order]!;
      const side = track.plan.side;
      const progress = handProgress(plan, timing, track, f, order);
      writeFingers(rig.skeleton, track.plan, progress, bap, offset, side);
      for (const d of rig.fingers[side]) local[d.index] = jointRotation(bap, offset, d.baps);
      const posed = poses[order]!;
      const pose = f > 0 && posed.still ? posed.arm : forwardKinematicsInto(posed.arm, rig.skeleton, local, track.poseJoints);
      const chain = rig.chains[side];
      const { solution, touchMiss } = armFrame({ rig, track, chain, pose, local, progress, goal: handGoal(track.plan, progress) }, hands);
      local[chain.shoulder] = solution.shoulder;
      local[chain.elbow] = solution.elbow;
      local[chain.wrist] = solution.wrist;
      if (touchMiss !== undefined) contactMiss = Math.max(Number.isNaN(contactMiss) ? 0 : contactMiss, touchMiss);
      // The other hand touches this one: its surfaces are read from this pose.
      if (track.touched) hands[side] = forwardKinematicsInto(posed.touched, rig.skeleton, local);
    }
    // Arms into the BAP row.
    for (const track of tracks) for (const d of rig.arms[track.plan.side]) writeJointRotation(local[d.index]!, d.baps, bap, offset);
  }
  const reports = contactReports(tracks, signIndex);
  diagnostics.push(...reports.diagnostics);
  return { bap, fap: rows.fap, frames: n, contactMiss, contacts: reports.contacts, diagnostics };
}

const emptyPose = (): Pose => ({ rotation: [], position: [] });

/** Whether a BAP of the joint is among `ids` (1-based). */
const movedBy = (ids: ReadonlySet<number>, baps: JointBaps) => {
  const { x, y, z } = baps.column;
  return ids.has(x + 1) || ids.has(y + 1) || ids.has(z + 1);
};
