// One SignPlan → its BAP and FAP frames: hand shapes on the finger BAPs, each frame's hand place
// along the movement path, contacts reached by arm IK, face and body key frames placed on the BAP
// timeline and interpolated, so BAP and FAP frame counts are always equal.
import { BAPS } from '../../tables/bap.ts';
import type { HAnimSiteName } from '../../tables/hanim-joints.ts';
import { BAP_COUNT, FAP_COUNT } from '../mpeg4/clip.ts';
import { JOINT_BAPS, jointRotation, writeJointRotation } from '../kinematics/bap-rotation.ts';
import { IDENTITY, axisAngle, conjugate, mul, rotate, type Quat } from '../kinematics/quat.ts';
import { add, dot, scale, smoothstep, sub, unit, type Vec3 } from '../kinematics/vec.ts';
import { ancestry, forwardKinematics, siteFrame, sitePosition, type Skeleton, type SkeletonSite } from '../kinematics/skeleton.ts';
import { handshapeBapIds } from '../interpret/handshape.ts';
import { fittedHandshape } from './hand-closure.ts';
import type { ContactPlan, HandPlan, HandSide, MovementPlan, SignPlan } from '../interpret/plan.ts';
import type { BodyLandmarks } from '../interpret/space.ts';
import { faceKeyframes } from '../interpret/face.ts';
import { bodyKeyframes } from '../interpret/body.ts';
import { armChain, handRotation, solveArm, type ArmChain, type ArmSolution } from './arm-ik.ts';
import { samplePath } from './paths.ts';
import { placeKeyframes, signTiming } from './timing.ts';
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

export interface ContactReport {
  hand: HandSide;
  /** The part of the hand that touches: 'thumb_tip' … 'pinky_tip', 'palm', 'back', 'ulnar_edge',
   * 'knuckles'. */
  part: HandPart;
  /** A place of tables/body-places.ts, or the other hand's surface ('l_palm', 'r_back', 'l_forearm' …). */
  target: string;
  miss: number;
}

/** Everything about the body that stays the same from sign to sign. */
export interface Rig {
  skeleton: Skeleton;
  body: BodyLandmarks;
  chains: Record<HandSide, ArmChain>;
  /** Skeleton index of every joint that has BAPs, with its BAP columns. */
  driven: { index: number; baps: NonNullable<ReturnType<typeof JOINT_BAPS.get>> }[];
  /** The driven joints below each wrist (fingers and thumb). */
  fingers: Record<HandSide, Rig['driven']>;
  /** Shoulder, elbow and wrist of each arm, with their BAP columns. */
  arms: Record<HandSide, Rig['driven']>;
  /** Each palm site, and its offset from the wrist in the default pose. */
  palms: Record<HandSide, { site: SkeletonSite; offset: Vec3 }>;
  /** Sites by name. */
  sites: ReadonlyMap<HAnimSiteName, SkeletonSite>;
  /** The places of tables/body-places.ts as sites that move with their joints, with their normals. */
  places: ReadonlyMap<string, SkeletonSite & { normal: Vec3 }>;
  /** Each hand's thumb-side direction across the knuckles (little → index knuckle), default pose. */
  restRadial: Record<HandSide, Vec3>;
}

export function makeRig(skeleton: Skeleton, body: BodyLandmarks): Rig {
  const driven = skeleton.joints.flatMap((j, index) => {
    const baps = JOINT_BAPS.get(j.name);
    return baps ? [{ index, baps }] : [];
  });
  const chains = { r: armChain(skeleton, 'r'), l: armChain(skeleton, 'l') };
  const below = (wrist: number) => driven.filter((d) => isBelow(skeleton, d.index, wrist));
  const arm = (c: ArmChain) => driven.filter((d) => d.index === c.shoulder || d.index === c.elbow || d.index === c.wrist);
  const sites = new Map(skeleton.sites.map((s) => [s.name, s]));
  const palm = (side: HandSide) => {
    const site = sites.get(`${side}_palm`)!;
    return { site, offset: sub(site.position, skeleton.joints[chains[side].wrist]!.center) };
  };
  const centre = (name: string) => skeleton.joints[skeleton.joints.findIndex((j) => j.name === name)]!.center;
  const radial = (side: HandSide) => unit(sub(centre(`${side}_index1`), centre(`${side}_pinky1`)));
  return {
    skeleton,
    body,
    chains,
    driven,
    fingers: { r: below(chains.r.wrist), l: below(chains.l.wrist) },
    arms: { r: arm(chains.r), l: arm(chains.l) },
    palms: { r: palm('r'), l: palm('l') },
    sites,
    places: new Map([...body.places].map(([name, p]) => [name, { name: name as SkeletonSite['name'], parent: p.parent, position: p.at, normal: p.normal }])),
    restRadial: { r: radial('r'), l: radial('l') },
  };
}

const CONTACT_GAP = 0.006; // metres left between skin surfaces at a touch
const APPROACH = 0.03; // metres the hand stands off before and between touches

interface HandTrack {
  plan: HandPlan;
  movements: MovementPlan[];
  contact?: ContactPlan;
  /** How far the hand is drawn back toward the body from the notation's place (metres, ≤ 0). The
   * page gives no depth: the hand comes as close as it needs for a relaxed wrist. */
  depth?: number;
  /** The elbow swivel of the previous frame, so the elbow moves on smoothly. */
  swivel?: number;
  /** The previous frame's goal and answer: a hand whose goal has not changed keeps its pose exactly. */
  last?: { key: number[]; solution: ArmSolution };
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

/** Depths tried for a hand that touches nothing, nearest the notation's place first. */
const DEPTHS = [0, -0.04, -0.08, -0.12];

export function signFrames(plan: SignPlan, rig: Rig, multiplier: number, signIndex: number): SignFrames {
  const timing = signTiming(plan, multiplier);
  // Face and body key frames on the BAP timeline (the paper's step rule), linear in between.
  const face = faceKeyframes(plan.face);
  const trunk = bodyKeyframes(plan.body);
  // A face or body animation of several key frames needs time even on a still hand: P frames per
  // key-frame step (past the paper, where a static sign is one frame and a blink would be lost).
  const keys = Math.max(face.keyframes.length, trunk.keyframes.length);
  const n = Math.max(timing.total, keys > 1 ? (keys - 1) * multiplier + 1 : 1);
  const bap = new Int32Array(n * BAP_COUNT);
  const fap = new Int32Array(n * FAP_COUNT);
  const diagnostics: Diagnostic[] = plan.notAnimated.map((s) => ({ severity: 'warning', code: 'synth.not-animated', sign: signIndex, message: `${s.key} not animated: ${s.reason}` }));
  // The face and trunk tables do not move anything for place symbols (head circle, ears, limbs …):
  // the plan has read them as places.
  const placed = new Set(plan.places.map((p) => p.key));
  for (const s of [...face.notAnimated, ...trunk.notAnimated]) if (!placed.has(s.key)) diagnostics.push({ severity: 'warning', code: 'synth.not-animated', sign: signIndex, message: `${s.key} not animated: ${s.reason}` });
  placeSparse(face.keyframes.map((k) => k.fap), fap, FAP_COUNT, n);
  placeSparse(mergeBap(face.keyframes, trunk.keyframes), bap, BAP_COUNT, n);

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
  // A hand that is only touched holds still and is placed first; the touching hand reaches for it.
  tracks.sort((a, b) => Number(Boolean(a.contact?.target.kind === 'hand')) - Number(Boolean(b.contact?.target.kind === 'hand')));

  const local: Readonly<Quat>[] = rig.skeleton.joints.map(() => IDENTITY);
  let contactMiss = Number.NaN;
  for (let f = 0; f < n; f++) {
    const offset = f * BAP_COUNT;
    // Trunk, head and fingers first, from the BAP row so far; arms are solved on top.
    for (const d of rig.driven) local[d.index] = jointRotation(bap, offset, d.baps);
    const handAt: Partial<Record<HandSide, ReturnType<typeof forwardKinematics>>> = {};
    for (let order = 0; order < tracks.length; order++) {
      const track = tracks[order]!;
      const side = track.plan.side;
      const progress = handProgress(plan, timing, track, f, order);
      writeFingers(rig.skeleton, track, progress, bap, offset, side);
      for (const d of rig.fingers[side]) local[d.index] = jointRotation(bap, offset, d.baps);
      const pose = forwardKinematics(rig.skeleton, local, track.poseJoints);
      const chain = rig.chains[side];
      const { finger, palm, at } = handGoal(track, progress);
      const turn = progress.turn;
      let hand = handRotation(chain, finger, palm);
      if (turn !== 0) hand = mul(axisAngle(finger, turn), hand);
      // The point of the hand that leads: for contacts the written part of the hand, else the palm.
      let target = at;
      let effector = rig.palms[side].offset;
      const contact = track.contact;
      let touchGoal: Surface | undefined;
      if (contact) {
        // The surface touched is chosen once too (the other hand's palm stays its palm as it moves).
        const goal = contactGoal(rig, contact, pose, handAt, at, track.target);
        touchGoal = goal;
        track.target ??= goal.name;
        const centre = add(goal.point, scale(goal.normal, CONTACT_GAP));
        // The touching part and the turn that lets it reach are chosen once, so the hand does not
        // switch fingers mid-sign: the written part first; where it cannot reach even turned, the
        // next part the writing allows that can.
        if (!track.effector) {
          let best: { cost: number; part: { part: HandPart; offset: Vec3 }; turn: Quat } | undefined;
          touchingParts(rig, side, local, hand, goal, at, contact.from).slice(0, PARTS_TRIED).forEach((part, rank) => {
            if (best && best.cost < MISS_ALLOWED / 2) return;
            const r = reachTurn(chain, pose, part.offset, centre, hand);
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
        effector = track.effector.offset;
        hand = mul(track.reach!, hand);
        // Brushing and rubbing slide along the skin: the movement's part into or out of the
        // surface is dropped.
        const along = sub(progress.along, scale(goal.normal, dot(progress.along, goal.normal)));
        if (progress.contact !== undefined) target = add(add(surface, scale(goal.normal, progress.contact * APPROACH)), along);
        // Before the touch the movement arrives at it: the path ends on the contact.
        else target = add(surface, sub(progress.offset, progress.endOffset));
      }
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
      const key = [...target, ...hand, ...effector, ...pose.rotation[chain.parent]!];
      const same = track.last && track.last.key.every((v, i) => Math.abs(v - key[i]!) < 1e-9);
      let solution = same ? track.last!.solution : ((track.swivel === undefined ? atDepth : undefined) ?? solveArm(chain, pose, effector, target, hand, track.swivel));
      if (contact && progress.contact === 0 && solution.miss > MISS_ALLOWED / 2 && !same) {
        // Touching: the elbow may swing further than a frame's step to reach the place.
        const wide = solveArm(chain, pose, effector, target, hand);
        if (wide.miss < solution.miss) solution = wide;
        // The hand has changed shape or turn since the first frame (or slid along the skin) and
        // no longer reaches: it turns anew (a few times at most) and keeps that turn.
        if (solution.miss > MISS_ALLOWED && (track.returned ?? 0) < RETURNS) {
          track.returned = (track.returned ?? 0) + 1;
          const unturned = mul(conjugate(track.reach!), hand);
          // The part that touches may change with the hand's shape: the writing's first few.
          for (const part of touchingParts(rig, side, local, unturned, touchGoal!, at, contact.from).slice(0, PARTS_TRIED)) {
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
      }
      track.swivel = solution.swivel;
      track.last = { key, solution };
      local[chain.shoulder] = solution.shoulder;
      local[chain.elbow] = solution.elbow;
      local[chain.wrist] = solution.wrist;
      if (contact && progress.contact === 0) {
        contactMiss = Math.max(Number.isNaN(contactMiss) ? 0 : contactMiss, solution.miss);
        if (!(solution.miss <= (track.miss ?? 0))) {
          track.miss = solution.miss;
          // Why it misses: the place is past the arm's reach, or the wrist and forearm cannot turn
          // the hand so that the written part meets it.
          const reach = Math.hypot(...chain.upper) + Math.hypot(...chain.fore) + Math.hypot(...effector);
          track.why = Math.hypot(...sub(target, pose.position[chain.shoulder]!)) > reach * 0.97 ? 'out of reach' : 'joint limit: the hand cannot turn that part to the place';
        }
      }
      if (!track.touched) continue;
      handAt[side] = forwardKinematics(rig.skeleton, local);
    }
    // Arms into the BAP row.
    for (const track of tracks) for (const d of rig.arms[track.plan.side]) writeJointRotation(local[d.index]!, d.baps, bap, offset);
  }
  const contacts: ContactReport[] = [];
  for (const t of tracks) {
    if (!t.contact || !t.effector) continue;
    const c: ContactReport = { hand: t.plan.side, part: t.effector.part, target: t.target ?? '', miss: t.miss ?? Number.NaN };
    contacts.push(c);
    if (!(c.miss > MISS_ALLOWED)) continue;
    const why = t.why ?? 'never reached';
    diagnostics.push({ severity: 'warning', code: 'synth.contact-miss', sign: signIndex, message: `the ${c.hand === 'r' ? 'right' : 'left'} hand's ${c.part.replace('_', ' ')} misses ${c.target.replace('_', ' ')} by ${(c.miss * 100).toFixed(1)} cm (${why})` });
  }
  return { bap, fap, frames: n, contactMiss, contacts, diagnostics };
}

/** Speed profiles over a movement's time, t ∈ [0, 1]. */
const EASE: Record<SignPlan['easing'], (t: number) => number> = {
  smooth: smoothstep,
  tense: (t) => 1 - (1 - t) ** 3,
  relaxed: (t) => (1 - Math.cos(Math.PI * t)) / 2,
  gradual: (t) => t,
};

interface Progress {
  /** 0…1 along the movement path. */
  t: number;
  /** Path samples of the hand's movements. */
  offset: Vec3;
  turn: number;
  fingers: number;
  /** 0…1 of a hand-shape change. */
  shape: number;
  /** During contact frames: 0 touching, 1 stood off; undefined outside contact. */
  contact?: number;
  /** Movement offset applied to a contact target (brushing and rubbing move along the surface). */
  along: Vec3;
  /** Where the movement ends, relative to its start. */
  endOffset: Vec3;
}

function handProgress(plan: SignPlan, timing: ReturnType<typeof signTiming>, track: HandTrack, f: number, order: number): Progress {
  const moveFrames = timing.movement;
  let t = moveFrames > 1 ? Math.min(1, f / (moveFrames - 1)) : moveFrames === 1 ? 1 : 0;
  // Uneven alternation: the first hand moves in the first half while the second holds, then the reverse.
  if (plan.alternation === 'uneven' && moveFrames > 0) {
    const half = moveFrames / 2;
    t = order === 0 ? Math.min(1, f / Math.max(1, half - 1)) : Math.max(0, Math.min(1, (f - half) / Math.max(1, half - 1)));
  }
  t = EASE[plan.easing](t);
  let offset: Vec3 = [0, 0, 0];
  const endOffset = track.endOffset;
  let turn = 0;
  let fingers = 0;
  for (const m of track.movements) {
    // Alternating hands: the second runs half a repetition behind.
    const shift = plan.alternation === 'alternating' && order === 1 ? 0.5 / Math.max(1, m.row.count) : 0;
    const s = samplePath(m, plan.alternation === 'alternating' ? (t + shift) % 1.000001 : t);
    offset = add(offset, s.offset);
    turn += s.turn;
    fingers += s.fingers;
  }
  const progress: Progress = { t, offset, turn, fingers, shape: t, along: [0, 0, 0], endOffset };
  const c = track.contact;
  if (c) {
    const kind = c.row.kind;
    const touchFrames = timing.contact;
    const inContact = f >= moveFrames;
    if (kind === 'brush' || kind === 'rub') {
      // The hand keeps touching while it moves along the surface.
      progress.contact = 0;
      progress.along = offset;
    } else if (moveFrames === 0 || inContact) {
      const k = f - moveFrames; // 0…touchFrames−1
      progress.contact = touchFrames === 4 ? [1, 0, 1, 0][k] ?? 0 : [1, 0][k] ?? 0;
    }
    if (progress.contact !== undefined && kind !== 'brush' && kind !== 'rub') progress.along = [0, 0, 0];
  }
  return progress;
}

/** The two shapes of a hand's sequence around progress `shape` (0…1), and how far between them. */
function shapeSegment(hand: HandPlan, shape: number): { a: HandPlan; b: HandPlan; u: number } {
  const n = hand.then.length;
  if (n === 0) return { a: hand, b: hand, u: 0 };
  const x = Math.min(n - 1e-9, shape * n);
  const i = Math.floor(x);
  return { a: i === 0 ? hand : hand.then[i - 1]!, b: hand.then[i]!, u: x - i };
}

function handGoal(track: HandTrack, p: Progress): { finger: Vec3; palm: Vec3; at: Vec3 } {
  const { a, b, u } = shapeSegment(track.plan, p.shape);
  const mix = (v: Vec3, w: Vec3) => unit(add(scale(v, 1 - u), scale(w, u)));
  return { finger: mix(a.finger, b.finger), palm: mix(a.palm, b.palm), at: add(track.plan.at, p.offset) };
}

function writeFingers(skeleton: Skeleton, track: HandTrack, p: Progress, bap: Int32Array, offset: number, side: HandSide) {
  const ids = handshapeBapIds(side);
  const { a: from, b: to, u } = shapeSegment(track.plan, p.shape);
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

function isBelow(skeleton: Skeleton, index: number, ancestor: number): boolean {
  for (let i = skeleton.joints[index]!.parent; i >= 0; i = skeleton.joints[i]!.parent) if (i === ancestor) return true;
  return false;
}

/** A touching part of the hand. */
export type HandPart = 'thumb_tip' | 'index_tip' | 'middle_tip' | 'ring_tip' | 'pinky_tip' | 'palm' | 'back' | 'ulnar_edge' | 'knuckles';

/** Misses up to this are a touch, metres (the skin gap is CONTACT_GAP on top). */
const MISS_ALLOWED = 0.01;
/** Palm to back of the hand, metres (the palm site is on the palmar skin). */
const HAND_THICKNESS = 0.026;
/** From the index or pinky knuckle joint out to the skin of the hand's edge, metres. */
const EDGE = 0.011;
/** Knuckle joint to the skin over it, metres. */
const KNUCKLE = 0.012;
/** Forearm radius at mid forearm, metres. */
const FOREARM = 0.028;
/** Hand length, metres: scales how far a part sticks out toward the place against how it faces it. */
const HAND_LENGTH = 0.18;
/** Weight of facing the place against sticking out toward it, for the flat parts (palm, back, edge,
 * knuckles): a tie-break between a palm and a back that stick out alike. A fingertip touches with
 * its pad whichever way it points, so only how far it sticks out counts. */
const FACING = 0.2;
/** Times a touching hand may turn anew within a sign (each a visible change of its turn). */
const RETURNS = 3;
/** Places drawn less than this far below the head centre (head radii) are on the head. */
const HEAD_PLACES_BELOW = 1.2;
/** How much the depth between the written hand and the place counts in the direction of touch. */
const DEPTH_WEIGHT = 0.33;
/** Touching parts tried, in the order the writing ranks them, when the first cannot reach. */
const PARTS_TRIED = 3;
/** Cost of taking the next-ranked part instead, metres of miss (4 mm). */
const PART_RANK_COST = 0.004;
/** Turns tried (radians about each world axis) when the hand as written cannot reach its contact. */
const REACH_TURNS = [0.3, -0.3, 0.6, -0.6, 0.9, -0.9, 1.2, -1.2];

interface Surface {
  point: Vec3;
  normal: Vec3;
  /** A place on the head: hands are drawn beside the face, so the page alone says which side of
   * the hand touches (the depth the hand is written at does not count). */
  onHead?: boolean;
}

/** The parts of the hand that can touch, from the wrist in the rest hand frame, in the current shape. */
function handParts(rig: Rig, side: HandSide, local: readonly Readonly<Quat>[]): { part: HandPart; offset: Vec3; normal: Vec3 }[] {
  const chain = rig.chains[side];
  const handOnly = rig.skeleton.joints.map((_, i) => (isBelow(rig.skeleton, i, chain.wrist) ? local[i] : undefined));
  const pose = forwardKinematics(rig.skeleton, handOnly);
  const wristAt = pose.position[chain.wrist]!;
  const joint = (name: string) => pose.position[rig.skeleton.joints.findIndex((j) => j.name === `${side}_${name}`)]!;
  const from = (p: Vec3) => sub(p, wristAt);
  const parts: { part: HandPart; offset: Vec3; normal: Vec3 }[] = [];
  for (const f of ['thumb', 'index', 'middle', 'ring', 'pinky'] as const) {
    const site = rig.sites.get(`${side}_${f}_distal_tip`);
    if (!site) continue;
    const tip = sitePosition(rig.skeleton, pose, site);
    parts.push({ part: `${f}_tip`, offset: from(tip), normal: unit(sub(tip, joint(`${f}3`))) });
  }
  const palm = from(sitePosition(rig.skeleton, pose, rig.palms[side].site));
  const n = chain.restPalm;
  parts.push({ part: 'palm', offset: palm, normal: n });
  parts.push({ part: 'back', offset: sub(palm, scale(n, HAND_THICKNESS)), normal: scale(n, -1) });
  const radial = unit(sub(joint('index1'), joint('pinky1')));
  // The index side of the hand is not offered: the index knuckle sticks out as far as the thumb and
  // index tips that signers touch with; "the edge of the hand" is the little-finger side.
  parts.push({ part: 'ulnar_edge', offset: sub(from(joint('pinky1')), scale(radial, EDGE)), normal: scale(radial, -1) });
  parts.push({ part: 'knuckles', offset: add(from(joint('middle1')), scale(chain.restFinger, KNUCKLE)), normal: chain.restFinger });
  return parts;
}

/**
 * The written part of the hand that touches: the one that both reaches furthest toward the place
 * (from where the hand is written) and faces it, with the hand turned as written. A fingertip
 * sticks out for an extended finger, the palm or back faces a flat contact, the knuckles lead a fist.
 */
function touchingParts(rig: Rig, side: HandSide, local: readonly Readonly<Quat>[], hand: Quat, goal: Surface, at: Vec3, from?: { x: number; y: number }): { part: HandPart; offset: Vec3 }[] {
  // Toward the place: across the page as the star sits from the hand glyph (page right = −X, page
  // down = −Y), in depth as the place lies from where the hand is written.
  const d = sub(goal.point, at);
  const across = from ? Math.hypot(from.x, from.y) : 0;
  const planar = Math.hypot(d[0], d[1]);
  // The depth the hand is written at is a guess (the page has none): it counts a third, and not at
  // all at the head.
  const depth = goal.onHead ? 0 : DEPTH_WEIGHT;
  const dir = across > 2 ? unit([(-from!.x / across) * Math.max(planar, 0.05), (-from!.y / across) * Math.max(planar, 0.05), d[2] * depth]) : unit(d);
  // How far each part sticks out from the middle of the hand (the palm centre) toward the place.
  const palm = rig.palms[side].offset;
  return handParts(rig, side, local)
    .map((p) => ({ part: p.part, offset: p.offset, score: dot(rotate(hand, sub(p.offset, palm)), dir) / HAND_LENGTH - (p.part.endsWith('_tip') ? 0 : FACING * dot(rotate(hand, p.normal), goal.normal)) }))
    .sort((a, b) => b.score - a.score)
    .map(({ part, offset }) => ({ part, offset }));
}

/** Surfaces of a posed hand (or its forearm) that another hand can touch. */
function handSurfaces(rig: Rig, side: HandSide, pose: ReturnType<typeof forwardKinematics>, arm: boolean): (Surface & { name: string })[] {
  const chain = rig.chains[side];
  const r = pose.rotation[chain.wrist]!;
  const n = rotate(r, chain.restPalm);
  const finger = rotate(r, chain.restFinger);
  const at = (name: string) => pose.position[rig.skeleton.joints.findIndex((j) => j.name === `${side}_${name}`)]!;
  const radial = unit(sub(at('index1'), at('pinky1')));
  if (arm) {
    const mid = scale(add(pose.position[chain.elbow]!, pose.position[chain.wrist]!), 0.5);
    // The skin at mid forearm takes only part of the pronation (the avatar's twist bone): its sides
    // turn with that skin, as the avatar's forearm site does, not with the hand.
    const skin = rig.sites.get(`${side}_forearm_back`);
    const turn = skin ? siteFrame(rig.skeleton, pose, skin).rotation : r;
    const fn = rotate(turn, chain.restPalm);
    const fr = rotate(turn, rig.restRadial[side]);
    return [
      { name: `${side}_forearm_inside`, point: add(mid, scale(fn, FOREARM)), normal: fn },
      { name: `${side}_forearm_back`, point: sub(mid, scale(fn, FOREARM)), normal: scale(fn, -1) },
      { name: `${side}_forearm_top`, point: add(mid, scale(fr, FOREARM)), normal: fr },
      { name: `${side}_forearm_under`, point: sub(mid, scale(fr, FOREARM)), normal: scale(fr, -1) },
    ];
  }
  const palm = sitePosition(rig.skeleton, pose, rig.palms[side].site);
  const tip = sitePosition(rig.skeleton, pose, rig.sites.get(`${side}_middle_distal_tip`)!);
  const wrist = pose.position[chain.wrist]!;
  return [
    { name: `${side}_palm`, point: palm, normal: n },
    { name: `${side}_back`, point: sub(palm, scale(n, HAND_THICKNESS)), normal: scale(n, -1) },
    { name: `${side}_fingers`, point: add(scale(add(at('middle2'), at('middle3')), 0.5), scale(n, 0.008)), normal: n },
    { name: `${side}_fingertips`, point: tip, normal: finger },
    { name: `${side}_radial_edge`, point: add(at('index1'), scale(radial, EDGE)), normal: radial },
    { name: `${side}_ulnar_edge`, point: sub(at('pinky1'), scale(radial, EDGE)), normal: scale(radial, -1) },
    { name: `${side}_wrist`, point: sub(wrist, scale(n, HAND_THICKNESS / 2)), normal: scale(n, -1) },
  ];
}

/** Where a contact lands on its target, with the outward skin normal there. For the other hand: its
 * surface that faces the touching hand's written place. */
function contactGoal(rig: Rig, contact: ContactPlan, pose: ReturnType<typeof forwardKinematics>, hands: Partial<Record<HandSide, ReturnType<typeof forwardKinematics>>>, at: Vec3, chosen?: string): Surface & { name: string } {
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
function slideWithin(extent: number, goal: Surface, miss: (p: Vec3) => number): Vec3 {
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
 * when the hand as written reaches it. The place matters more than the exact turn of the hand. */
function reachTurn(chain: ArmChain, pose: ReturnType<typeof forwardKinematics>, effector: Vec3, target: Vec3, hand: Quat): { turn: Quat; cost: number } {
  const miss = (q: Quat) => solveArm(chain, pose, effector, target, mul(q, hand)).miss;
  let best: Quat = [...IDENTITY];
  let bestCost = miss([...IDENTITY]);
  if (bestCost < MISS_ALLOWED / 2) return { turn: best, cost: bestCost };
  for (const angle of REACH_TURNS) {
    for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as Vec3[]) {
      const q = axisAngle(axis, angle);
      // 1 cm of miss weighs as much as 0.3 rad of turn.
      const cost = miss(q) + Math.abs(angle) * 0.033;
      if (cost < bestCost) {
        bestCost = cost;
        best = q;
      }
    }
  }
  return { turn: best, cost: bestCost };
}

/** Places sparse key frames every step frames and interpolates linearly between them. */
function placeSparse(keys: Map<number, number>[], rows: Int32Array, stride: number, frames: number) {
  if (keys.length === 0) return;
  const at = placeKeyframes(keys.length, frames);
  const ids = new Set<number>();
  for (const k of keys) for (const id of k.keys()) ids.add(id);
  for (const id of ids) {
    for (let i = 0; i < keys.length; i++) {
      const a = keys[i]!.get(id) ?? 0;
      const b = keys[Math.min(i + 1, keys.length - 1)]!.get(id) ?? 0;
      const from = at[i]!;
      const to = i + 1 < keys.length ? at[i + 1]! : frames - 1;
      for (let f = from; f <= to; f++) {
        const u = to === from ? 0 : (f - from) / (to - from);
        rows[f * stride + id - 1] = Math.round(a + (b - a) * u);
      }
    }
  }
}

function mergeBap(face: { bap: Map<number, number> }[], body: { bap: Map<number, number> }[]): Map<number, number>[] {
  const n = Math.max(face.length, body.length);
  const pick = (list: { bap: Map<number, number> }[], i: number) => list[Math.min(i, list.length - 1)]?.bap ?? new Map<number, number>();
  return Array.from({ length: n }, (_, i) => new Map([...pick(body, i), ...pick(face, i)]));
}
