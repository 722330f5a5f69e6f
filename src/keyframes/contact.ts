// Contact resolution: on each frame of a touching hand, the surface it touches (a body place or the
// other hand), the part of the hand that touches and the turn that lets it reach (chosen on the first
// frame), where in the place's area it lands, and a new turn when a later frame no longer reaches;
// at the end, what each contact touched and by how much it missed. Metres, humanoid frame.
import { IDENTITY, axisAngle, conjugate, mul, rotate, type Quat } from '../kinematics/quat.ts';
import { add, dot, scale, sub, unit, type Vec3 } from '../kinematics/vec.ts';
import { siteFrame, type Pose } from '../kinematics/skeleton.ts';
import type { ContactPlan, HandSide } from '../interpret/plan.ts';
import { solveArm, type ArmChain, type ArmSolution } from './arm-ik.ts';
import { handSurfaces, touchingParts, type HandPart, type Surface } from './hand-parts.ts';
import type { HandFrame, HandTrack } from './hand-track.ts';
import type { Rig } from './rig.ts';
import type { Diagnostic } from '../diagnostic.ts';

const CONTACT_GAP = 0.006; // metres left between skin surfaces at a touch
const APPROACH = 0.03; // metres the hand stands off before and between touches
/** Misses up to this are a touch, metres (the skin gap is CONTACT_GAP on top). */
export const MISS_ALLOWED = 0.01;
/** Times a touching hand may turn anew within a sign (each a visible change of its turn). */
const RETURNS = 3;
/** Places drawn less than this far below the head centre (head radii) are on the head. */
const HEAD_PLACES_BELOW = 1.2;
/** Touching parts tried, in the order the writing ranks them, when the first cannot reach. */
const PARTS_TRIED = 3;
/** Cost of taking the next-ranked part instead, metres of miss (4 mm). */
const PART_RANK_COST = 0.004;
/** Turns tried (radians about each world axis) when the hand as written cannot reach its contact,
 * by size, smallest first (reachTurn stops at the first too large to win). */
const REACH_TURNS = [0.3, -0.3, 0.6, -0.6, 0.9, -0.9, 1.2, -1.2];
/** Metres of miss a radian of turn weighs in reachTurn: 1 cm as much as 0.3 rad. */
const TURN_COST = 0.033;

export interface ContactReport {
  hand: HandSide;
  /** The part of the hand that touches: 'thumb_tip' … 'pinky_tip', 'palm', 'back', 'ulnar_edge',
   * 'knuckles'. */
  part: HandPart;
  /** A place of tables/body-places.ts, or the other hand's surface ('l_palm', 'r_back', 'l_forearm' …). */
  target: string;
  miss: number;
}

/** What a touching hand aims for on a frame: the point, the part of the hand that leads (from the
 * wrist, rest frame), the hand's turn, and the surface touched. */
export interface ContactAim {
  target: Vec3;
  effector: Vec3;
  hand: Quat;
  goal: Surface;
}

/** Where a touching hand aims on this frame, its hand turned as written (`hand`); `hands`: the
 * other hands posed so far this frame. On the first frame it chooses the surface, the touching part,
 * its turn and where in the place's area (kept on the track for the frames after). */
export function contactAim(frame: HandFrame, contact: ContactPlan, hands: Partial<Record<HandSide, Pose>>, hand: Quat): ContactAim {
  const { rig, track, chain, pose, progress } = frame;
  // The surface touched is chosen once too (the other hand's palm stays its palm as it moves).
  const goal = contactGoal(rig, contact, pose, hands, frame.goal.at, track.target);
  track.target ??= goal.name;
  const centre = add(goal.point, scale(goal.normal, CONTACT_GAP));
  // The touching part and the turn that lets it reach are chosen once, so the hand does not
  // switch fingers mid-sign: the written part first; where it cannot reach even turned, the
  // next part the writing allows that can.
  if (!track.effector) {
    let best: { cost: number; part: { part: HandPart; offset: Vec3 }; turn: Quat } | undefined;
    touchingParts(rig, track.plan.side, frame.local, hand, goal, frame.goal.at, contact.from).slice(0, PARTS_TRIED).forEach((part, rank) => {
      if (best && best.cost < MISS_ALLOWED / 2) return;
      // A part's cost is at least its rank's (its miss is ≥ 0): one that cannot beat the best is not solved.
      if (best && rank * PART_RANK_COST >= best.cost) return;
      // Only a cost under the best less this part's rank can win: turns that cost that alone are not tried.
      const r = reachTurn(chain, pose, part.offset, centre, hand, best ? best.cost - rank * PART_RANK_COST : Infinity);
      const cost = r.cost + rank * PART_RANK_COST;
      if (!best || cost < best.cost) best = { cost, part, turn: r.turn };
    });
    track.effector = best!.part;
    track.reach = best!.turn;
    // A place that names an area of skin (the chest) is touched where in it the arm reaches.
    const turned = mul(best!.turn, hand);
    track.slide = best!.cost < MISS_ALLOWED / 2 ? [0, 0, 0] : slideWithin(rig.body.places.get(goal.name)?.row.extent ?? 0, goal, (p) => solveArm(chain, pose, best!.part.offset, p, turned).miss);
  }
  const surface = add(centre, track.slide ?? [0, 0, 0]);
  // Brushing and rubbing slide along the skin: the movement's part into or out of the
  // surface is dropped.
  const along = sub(progress.along, scale(goal.normal, dot(progress.along, goal.normal)));
  const target =
    progress.contact !== undefined
      ? add(add(surface, scale(goal.normal, progress.contact * APPROACH)), along)
      : // Before the touch the movement arrives at it: the path ends on the contact.
        add(surface, sub(progress.offset, progress.endOffset));
  return { target, effector: track.effector.offset, hand: mul(track.reach!, hand), goal };
}

/** A touching frame whose solve (`solution`, elbow swivel carried on) misses: the elbow may swing
 * further than a frame's step; where the hand has changed shape or turn since the first frame (or
 * slid along the skin) and still misses, it turns anew (RETURNS times at most) and keeps that turn,
 * maybe with another of the writing's first parts. Returns the better solve and the part it leads with. */
export function reachAgain(frame: HandFrame, contact: ContactPlan, aim: ContactAim, solution: ArmSolution): { solution: ArmSolution; effector: Vec3 } {
  const { rig, track, chain, pose } = frame;
  const { target, goal } = aim;
  let { effector, hand } = aim;
  const wide = solveArm(chain, pose, effector, target, hand);
  if (wide.miss < solution.miss) solution = wide;
  if (solution.miss > MISS_ALLOWED && (track.returned ?? 0) < RETURNS) {
    track.returned = (track.returned ?? 0) + 1;
    const unturned = mul(conjugate(track.reach!), hand);
    // The part that touches may change with the hand's shape: the writing's first few.
    for (const part of touchingParts(rig, track.plan.side, frame.local, unturned, goal, frame.goal.at, contact.from).slice(0, PARTS_TRIED)) {
      const again = reachTurn(chain, pose, part.offset, target, unturned);
      const retry = solveArm(chain, pose, part.offset, target, mul(again.turn, unturned));
      if (retry.miss < solution.miss - 1e-4) {
        track.reach = again.turn;
        track.effector = part;
        hand = mul(again.turn, unturned);
        solution = retry;
      }
      if (solution.miss < MISS_ALLOWED / 2) break;
    }
    effector = track.effector!.offset;
  }
  return { solution, effector };
}

/** Keeps a touching frame's miss on the track when it is the largest yet, with why it misses: the
 * place is past the arm's reach, or the wrist and forearm cannot turn the hand so that the written
 * part meets it. */
export function recordMiss(track: HandTrack, chain: ArmChain, pose: Pose, solution: ArmSolution, effector: Vec3, target: Vec3): void {
  if (solution.miss <= (track.miss ?? 0)) return;
  track.miss = solution.miss;
  const reach = Math.hypot(...chain.upper) + Math.hypot(...chain.fore) + Math.hypot(...effector);
  track.why = Math.hypot(...sub(target, pose.position[chain.shoulder]!)) > reach * 0.97 ? 'out of reach' : 'joint limit: the hand cannot turn that part to the place';
}

/** What each contact of a sign touched and how far it missed, and a warning for each that missed. */
export function contactReports(tracks: readonly HandTrack[], signIndex: number): { contacts: ContactReport[]; diagnostics: Diagnostic[] } {
  const contacts: ContactReport[] = [];
  const diagnostics: Diagnostic[] = [];
  for (const t of tracks) {
    if (!t.contact || !t.effector) continue;
    const c: ContactReport = { hand: t.plan.side, part: t.effector.part, target: t.target ?? '', miss: t.miss ?? Number.NaN };
    contacts.push(c);
    if (!(c.miss > MISS_ALLOWED)) continue;
    const why = t.why ?? 'never reached';
    diagnostics.push({ severity: 'warning', code: 'synth.contact-miss', sign: signIndex, message: `the ${c.hand === 'r' ? 'right' : 'left'} hand's ${c.part.replace('_', ' ')} misses ${c.target.replace('_', ' ')} by ${(c.miss * 100).toFixed(1)} cm (${why})` });
  }
  return { contacts, diagnostics };
}

/** Where a contact lands on its target, with the outward skin normal there. For the other hand: its
 * surface that faces the touching hand's written place `at` (or the one `chosen` before). */
export function contactGoal(rig: Rig, contact: ContactPlan, pose: Pose, hands: Partial<Record<HandSide, Pose>>, at: Vec3, chosen?: string): Surface & { name: string } {
  if (contact.target.kind === 'hand') {
    const surfaces = handSurfaces(rig, contact.target.side, hands[contact.target.side] ?? pose, Boolean(contact.target.arm));
    const kept = chosen && surfaces.find((s) => s.name === chosen);
    if (kept) return kept;
    let best = surfaces[0]!;
    let bestScore = -Infinity;
    for (const s of surfaces) {
      const score = dot(s.normal, unit(sub(at, s.point)));
      if (score > bestScore) {
        bestScore = score;
        best = s;
      }
    }
    return best;
  }
  const name = contact.target.place;
  const site = rig.places.get(name)!;
  const frame = siteFrame(rig.skeleton, pose, site);
  return { name, point: frame.position, normal: rotate(frame.rotation, site.normal), onHead: (rig.body.places.get(name)?.row.page[1] ?? 9) < HEAD_PLACES_BELOW };
}

/** The offset within a place's area (radius `extent` on the skin) where the touch reaches best:
 * the centre unless it misses; then eight points around it at half and the whole radius. */
export function slideWithin(extent: number, goal: Surface, miss: (p: Vec3) => number): Vec3 {
  const none: Vec3 = [0, 0, 0];
  if (extent <= 0) return none;
  const at = (o: Vec3) => add(add(goal.point, o), scale(goal.normal, CONTACT_GAP));
  let best = none;
  let bestMiss = miss(at(none));
  if (bestMiss < MISS_ALLOWED / 2) return best;
  // Two directions along the skin, perpendicular to the normal.
  const a = unit(Math.abs(goal.normal[1]) < 0.9 ? [goal.normal[2], 0, -goal.normal[0]] : [1, 0, 0]);
  const b = unit([goal.normal[1] * a[2] - goal.normal[2] * a[1], goal.normal[2] * a[0] - goal.normal[0] * a[2], goal.normal[0] * a[1] - goal.normal[1] * a[0]]);
  for (const r of [extent / 2, extent]) {
    for (let k = 0; k < 8; k++) {
      const angle = (k * Math.PI) / 4;
      const o = add(scale(a, r * Math.cos(angle)), scale(b, r * Math.sin(angle)));
      const m = miss(at(o));
      if (m < bestMiss - 1e-4) {
        bestMiss = m;
        best = o;
      }
    }
  }
  return best;
}

/** The least turn of the hand (world, pre-multiplied) with which the arm reaches `target`; identity
 * when the hand as written reaches it. The place matters more than the exact turn of the hand.
 * `wanted`: the caller can use only a cost below it, so turns whose size alone costs that are not
 * tried (the answer is then the least cost below it, or one not below it). */
export function reachTurn(chain: ArmChain, pose: Pose, effector: Vec3, target: Vec3, hand: Quat, wanted = Infinity): { turn: Quat; cost: number } {
  const miss = (q: Quat) => solveArm(chain, pose, effector, target, mul(q, hand)).miss;
  let best: Quat = [...IDENTITY];
  let bestCost = miss([...IDENTITY]);
  if (bestCost < MISS_ALLOWED / 2) return { turn: best, cost: bestCost };
  for (const angle of REACH_TURNS) {
    // A turn costs at least its own weight (a miss is ≥ 0) and REACH_TURNS grow: once that weight
    // is no less than the best cost, no turn left can win, and none is solved (full arm searches).
    // (A nanometre over `wanted`: the caller's sum with its rank cost must not round under its best.)
    if (Math.abs(angle) * TURN_COST >= Math.min(bestCost, wanted + 1e-9)) break;
    for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as Vec3[]) {
      const q = axisAngle(axis, angle);
      const cost = miss(q) + Math.abs(angle) * TURN_COST;
      if (cost < bestCost) {
        bestCost = cost;
        best = q;
      }
    }
  }
  return { turn: best, cost: bestCost };
}
