// Where fingerspelled letters are made. An alphabet's letter is written as a hand alone in its box
// (no head circle), which the page → body mapping reads as the neutral place in front of the lower
// chest. Signers spell beside the signing shoulder instead, between shoulder and chin height, a
// forearm's length in front: the hand stays there from letter to letter (ASL and GSL alike).
import { add, distance, scale, sub, type Vec3 } from '../kinematics/vec.ts';
import type { HandPlan, HandSide, SignPlan } from './plan.ts';
import type { BodyLandmarks } from './space.ts';

/** How a sign is used in a sentence: a dictionary sign (default) or a fingerspelled letter. */
export type SignRole = 'sign' | 'letter';

/** Height of the spelling place between the shoulder top (0) and the chin (1). */
const HEIGHT = 0.45;
/** Palm centre forward of the chin, metres, nearest first: the forearm raised, the hand clear of the
 * face. A hand pointing forward or down needs it further out than an upright one (the wrist bends
 * only so far), so the first distance at which the arm can turn the hand as written is taken. */
const FORWARD = [0.2, 0.26, 0.32, 0.38];
/** A turn within this of the one written counts as reached, radians (3°). */
const TURN_REACHED = (3 * Math.PI) / 180;
/** Out from the shoulder top, metres: the hand beside the shoulder, not in front of the face. */
const OUT = 0.03;

/**
 * The palm-centre place of fingerspelling for the hand on `side`, humanoid frame, metres. The place
 * is where an upright letter's palm goes; a letter whose fingers point down (`fingerUp`, the upward
 * part of the written finger direction, below 0) drops its palm by up to twice the wrist-to-palm
 * distance, so that pointing straight down its wrist stays where the upright letter's is: the hand
 * hangs below instead of lifting the wrist and the elbow above the shoulder (the Greek Γ Λ Μ Ν Π).
 * Level hands keep the place (their wrist is level with the palm).
 */
export function spellingPlace(body: BodyLandmarks, side: HandSide, forward = FORWARD[0]!, fingerUp = 1): Vec3 {
  const shoulder = body.site(`${side}_shoulder_top`);
  if (!shoulder) throw new Error(`the avatar has no ${side}_shoulder_top site`);
  const out = side === 'r' ? -OUT : OUT; // the right shoulder is on −X
  return [shoulder[0] + out, shoulder[1] + (body.chin[1] - shoulder[1]) * HEIGHT - 2 * wristToPalm(body, side) * Math.max(0, -fingerUp), body.chin[2] + forward];
}

/** Wrist (between the radial and ulnar styloids) to palm centre, metres; 0 if the avatar lacks them. */
function wristToPalm(body: BodyLandmarks, side: HandSide): number {
  const radial = body.site(`${side}_radial_styloid`);
  const ulnar = body.site(`${side}_ulnar_styloid`);
  const palm = body.site(`${side}_palm`);
  return radial && ulnar && palm ? distance(palm, scale(add(radial, ulnar), 0.5)) : 0;
}

/** How far (radians) the arm falls short of turning `hand` as it is written with its palm at `at`. */
export type TurnMiss = (hand: HandPlan, at: Vec3) => number;

/**
 * The plan of a fingerspelled letter, moved to the spelling place: the signing hand (the right one,
 * or the left where only the left is written) goes beside its shoulder; a second hand and every
 * later shape of the hand keep their place relative to it, so a letter that moves (J, Z, ζ) draws
 * its path from there. Orientation, shape, movements and contacts are the letter's own.
 * `turnMiss` (from the arm solver) picks the distance in front; without it the nearest is used.
 * Example: placeLetter(plan of 'M508x508S1f720493x493', body).hands.r.at → beside r_shoulder_top.
 */
export function placeLetter(plan: SignPlan, body: BodyLandmarks, turnMiss?: TurnMiss): SignPlan {
  const side: HandSide | undefined = plan.hands.r ? 'r' : plan.hands.l ? 'l' : undefined;
  if (!side) return plan;
  const hand = plan.hands[side]!;
  let place = spellingPlace(body, side, FORWARD[0], hand.finger[1]);
  if (turnMiss) {
    let best = Infinity;
    for (const forward of FORWARD) {
      const at = spellingPlace(body, side, forward, hand.finger[1]);
      const miss = turnMiss(hand, at);
      if (miss < best - TURN_REACHED / 3) {
        best = miss;
        place = at;
      }
      if (miss <= TURN_REACHED) break;
    }
  }
  const shift = sub(place, hand.at);
  const hands: SignPlan['hands'] = {};
  for (const s of ['r', 'l'] as const) {
    const h = plan.hands[s];
    if (h) hands[s] = { ...h, at: add(h.at, shift), then: h.then.map((t) => ({ ...t, at: add(t.at, shift) })) };
  }
  return { ...plan, hands };
}
