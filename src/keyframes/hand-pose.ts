// A hand's pose on one frame from its progress: the finger BAPs (its hand shapes blended, finger
// movements' flexion added) and the goal its arm is solved for (finger and palm directions, place).
import { BAPS } from '../../tables/bap.ts';
import { add, hypot, type Vec3 } from '../kinematics/vec.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import { handshapeBapIds } from '../interpret/handshape.ts';
import type { HandPlan, HandSide } from '../interpret/plan.ts';
import { fittedHandshape } from './hand-closure.ts';
import { shapeSegment, type Progress } from './hand-progress.ts';

/** Where the hand's fingers point and its palm faces (unit, world), blended between its shapes, and
 * where it is: the notation's place moved along its paths (metres). */
export function handGoal(hand: HandPlan, p: Progress): { finger: Vec3; palm: Vec3; at: Vec3 } {
  const { a, b, u } = shapeSegment(hand, p.shape);
  return { finger: mix(a.finger, b.finger, u), palm: mix(a.palm, b.palm, u), at: add(hand.at, p.offset) };
}

/** unit(v·(1 − u) + w·u) in one array: handGoal runs for each hand on every frame. */
function mix(v: Readonly<Vec3>, w: Readonly<Vec3>, u: number): Vec3 {
  const x = v[0] * (1 - u) + w[0] * u;
  const y = v[1] * (1 - u) + w[1] * u;
  const z = v[2] * (1 - u) + w[2] * u;
  const n = hypot(x, y, z) || 1;
  return [x / n, y / n, z / n];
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
