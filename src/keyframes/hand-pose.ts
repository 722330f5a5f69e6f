// A hand's pose on one frame from its progress: the finger BAPs (its hand shapes blended, finger
// movements' flexion added) and the goal its arm is solved for (finger and palm directions, place).
import { BAPS } from '../../tables/bap.ts';
import { add, scale, unit, type Vec3 } from '../kinematics/vec.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import { handshapeBapIds } from '../interpret/handshape.ts';
import type { HandPlan, HandSide } from '../interpret/plan.ts';
import { fittedHandshape } from './hand-closure.ts';
import { shapeSegment, type Progress } from './hand-progress.ts';

/** Where the hand's fingers point and its palm faces (unit, world), blended between its shapes, and
 * where it is: the notation's place moved along its paths (metres). */
export function handGoal(hand: HandPlan, p: Progress): { finger: Vec3; palm: Vec3; at: Vec3 } {
  const { a, b, u } = shapeSegment(hand, p.shape);
  const mix = (v: Vec3, w: Vec3) => unit(add(scale(v, 1 - u), scale(w, u)));
  return { finger: mix(a.finger, b.finger), palm: mix(a.palm, b.palm), at: add(hand.at, p.offset) };
}

/** Writes the hand's finger BAPs into the row at `offset` of `bap` (1e-5 rad): its shapes fitted to
 * the skeleton and blended, plus the finger movements' flexion (`p.fingers`, radians). A shape the
 * table lacks leaves the row as it is. */
export function writeFingers(skeleton: Skeleton, hand: HandPlan, p: Progress, bap: Int32Array, offset: number, side: HandSide) {
  const ids = handshapeBapIds(side);
  const { a: from, b: to, u } = shapeSegment(hand, p.shape);
  const a = fittedHandshape(skeleton, from.base, side);
  const b = fittedHandshape(skeleton, to.base, side);
  if (!a || !b) return;
  const extra = Math.round(p.fingers * 1e5);
  for (let k = 0; k < ids.length; k++) {
    const id = ids[k]!;
    let v = a[k]! + (b[k]! - a[k]!) * u;
    // Finger movements add flexion on the finger flexion joints (not on pivots and twists).
    if (extra !== 0 && FLEXION_SLOT[k]) v = Math.max(-0.3e5, Math.min(1.6e5, v + extra));
    bap[offset + id - 1] = Math.round(v);
  }
}

const BAP_NAME = new Map<number, string>(BAPS.map((b) => [b.id, b.name]));

/** Which handshape slots are flexions (squeeze and flick act on those). */
const FLEXION_SLOT: boolean[] = (() => {
  const ids = handshapeBapIds('r');
  return Array.from(ids, (id) => {
    const name = BAP_NAME.get(id) ?? '';
    return name.endsWith('_flexion') && !name.includes('thumb') && !name.includes('0_');
  });
})();
