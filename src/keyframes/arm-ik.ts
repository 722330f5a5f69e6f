// Inverse kinematics for one arm: put a point of the hand (palm centre or a fingertip) at a target
// with the hand turned as the notation asks. Analytic two-bone solution (shoulder, elbow hinge) with
// the elbow's swivel chosen among natural positions so the wrist stays within its range; the wrist
// takes the remaining turn. The paper names contact as its main open problem; this closes it.
import { JOINT_BAPS, decomposeY } from '../kinematics/bap-rotation.ts';
import { IDENTITY, angleBetween, axisAngleInto, conjugate, conjugateMulInto, fromBasis, fromBasisInto, mul, mulInto, rotate, rotateInto, type Quat } from '../kinematics/quat.ts';
import { add, cross, crossInto, dot, length, scale, sub, unit, type Vec3 } from '../kinematics/vec.ts';
import type { Pose, Skeleton } from '../kinematics/skeleton.ts';
import type { HandSide } from '../interpret/plan.ts';

/** Forearm and wrist ranges in BAP terms, radians (positive: flexion toward the palm, radial pivot,
 * pronation of the forearm). */
const WRIST_RANGE = { flexion: [-1.2, 1.35], pivot: [-0.45, 0.35], twist: [-1.4, 1.55] } as const;
const ELBOW_MAX = 2.5; // rad, full flexion
// Elbow swivel candidates about the shoulder–wrist line, from the natural elbow-down-and-out pole.
const SWIVELS = [-140, -105, -70, -45, -25, -10, 0, 10, 25, 45, 65, 100, 135].map((d) => (d * Math.PI) / 180);
/** Their half-angle sines and cosines (axisAngle's), worked out once: every whole-range pass tries them. */
const SWIVEL_SIN = SWIVELS.map((a) => Math.sin(a / 2));
const SWIVEL_COS = SWIVELS.map((a) => Math.cos(a / 2));
/** Swivel step between frames, radians. */
const STEP = (4 * Math.PI) / 180;
/** Finer steps tried around the best candidate on a sign's first frame, radians. */
const REFINE = [12, 6, 3].map((d) => (d * Math.PI) / 180);
/** Weight of the turn the forearm and wrist cannot make (rad², past their ranges) against comfort:
 * the hand must face as written; only among poses that do is the most relaxed one chosen. */
const OUTSIDE_WEIGHT = 300;
/** Weight of the elbow lifted above the shoulder (the upper arm's rise, sine of its angle above the
 * horizontal, squared): signers drop the hand and bend the wrist rather than lift the elbow, so a
 * 30° rise costs as much as a turn 7° short of the written one. */
const ELBOW_RISE_WEIGHT = 60;
const quat = (): Quat => [0, 0, 0, 1];
const vec = (): Vec3 => [0, 0, 0];
const X_AXIS: Vec3 = [1, 0, 0];
const Y_AXIS: Vec3 = [0, 1, 0];
const Z_AXIS: Vec3 = [0, 0, 1];
// Indexed reads, not a destructured pair: V8 runs the array iterator for that, three times a trial pose.
const clamp = (v: number, range: readonly [number, number]) => Math.min(range[1], Math.max(range[0], v));

export interface ArmChain {
  side: HandSide;
  /** Joint indices in the skeleton; `parent` is the shoulder's parent. */
  parent: number;
  shoulder: number;
  elbow: number;
  wrist: number;
  /** Shoulder→elbow and elbow→wrist in the default pose. */
  upper: Vec3;
  fore: Vec3;
  /** Rest hand frame: finger axis and palm normal. */
  restFinger: Vec3;
  restPalm: Vec3;
}

export function armChain(skeleton: Skeleton, side: HandSide): ArmChain {
  const find = (name: string) => {
    const i = skeleton.joints.findIndex((j) => j.name === name);
    if (i < 0) throw new Error(`the avatar has no ${name} joint`);
    return i;
  };
  const shoulder = find(`${side}_shoulder`);
  const elbow = find(`${side}_elbow`);
  const wrist = find(`${side}_wrist`);
  const middle = find(`${side}_middle1`);
  const c = (i: number) => skeleton.joints[i]!.center;
  const palmSite = skeleton.sites.find((s) => s.name === `${side}_palm`);
  const restFinger = unit(sub(c(middle), c(wrist)));
  const restPalm = unit(palmSite?.normal ?? [side === 'l' ? -1 : 1, 0, 0]);
  return { side, parent: skeleton.joints[shoulder]!.parent, shoulder, elbow, wrist, upper: sub(c(elbow), c(shoulder)), fore: sub(c(wrist), c(elbow)), restFinger, restPalm };
}

/** World rotation of a hand whose fingers point along `finger` with the palm facing `palm`. */
export function handRotation(chain: ArmChain, finger: Readonly<Vec3>, palm: Readonly<Vec3>): Quat {
  let rest = restHands.get(chain);
  if (!rest) restHands.set(chain, (rest = conjugate(handFrame(chain.restFinger, chain.restPalm))));
  return mul(handFrame(finger, palm), rest);
}

/** The rest hand frame's inverse of each chain (handRotation runs for each hand on every frame). */
const restHands = new WeakMap<ArmChain, Quat>();

/** The rotation whose X is along f and Y along n's part across f. */
function handFrame(f: Readonly<Vec3>, n: Readonly<Vec3>): Quat {
  const a = unit(f);
  let b = sub(n, scale(a, dot(n, a)));
  if (length(b) < 1e-6) b = Math.abs(a[1]) < 0.9 ? cross(a, [0, 1, 0]) : cross(a, [1, 0, 0]);
  b = unit(b);
  return fromBasis(a, b, cross(a, b));
}

export interface ArmSolution {
  shoulder: Quat; // local
  elbow: Quat; // local
  wrist: Quat; // local
  /** Distance from the effector to the target after limits, metres. */
  miss: number;
  /** How hard the pose is: wrist and shoulder twist against their ranges (0 = relaxed). */
  strain: number;
  /** The elbow's swivel about the shoulder–wrist line (radians from the natural down-and-out). */
  swivel: number;
  /** Angle between the hand's turn reached and the one asked, radians (0 within the joint ranges). */
  turnMiss: number;
}


/**
 * Elbow flexion φ (about −X) that puts the wrist `distance` from the shoulder, in closed form:
 * |u + R(φ)·f|² = |u|² + |f|² + 2(C + A·cos φ + B·sin φ) with u, f the rest upper arm and forearm.
 */
function elbowFlexion(upper: Readonly<Vec3>, fore: Readonly<Vec3>, distance: number): number {
  const ux = upper[0], uy = upper[1], uz = upper[2];
  const fx = fore[0], fy = fore[1], fz = fore[2];
  const C = ux * fx;
  const A = uy * fy + uz * fz;
  const B = uy * fz - uz * fy;
  const K = (distance * distance - (ux * ux + uy * uy + uz * uz) - (fx * fx + fy * fy + fz * fz)) / 2;
  const R = Math.hypot(A, B);
  const phi = Math.atan2(B, A) + Math.acos(Math.max(-1, Math.min(1, (K - C) / R)));
  return Math.min(ELBOW_MAX, Math.max(0, phi));
}

/**
 * Solves the arm so that `effector` (a point fixed in the hand, given relative to the wrist in the
 * default pose) reaches `target` with the hand at world rotation `hand`, in a body posed as `pose`
 * (whose shoulder parent is already placed).
 */
export function solveArm(chain: ArmChain, pose: Pose, effector: Readonly<Vec3>, target: Readonly<Vec3>, hand: Readonly<Quat>, previousSwivel?: number): ArmSolution {
  const parent = pose.rotation[chain.parent]!;
  const shoulderAt = pose.position[chain.shoulder]!;
  // A whole-range solve asked again with the same goal (a touching part's choice solves the pose its
  // first frame, its retry and its slide ask for) is given back: the same inputs, the same answer.
  const kept = previousSwivel === undefined ? keptSolve(chain, parent, shoulderAt, effector, target, hand) : undefined;
  if (kept) return kept;
  const M = MISS;
  let handNow = copyInto(M.asked, hand);
  let best: ArmSolution | undefined;
  for (let pass = 0; pass < 2; pass++) {
    const wristTarget = rotateInto(M.wristTarget, handNow, effector);
    wristTarget[0] = target[0] - wristTarget[0];
    wristTarget[1] = target[1] - wristTarget[1];
    wristTarget[2] = target[2] - wristTarget[2];
    // The hand reached turns as asked (the miss is the arm's reach, not the wrist's range): the
    // second pass would aim the wrist where the first did (within a nanometre) and find its answer.
    if (pass === 1 && Math.hypot(wristTarget[0] - M.firstWrist[0], wristTarget[1] - M.firstWrist[1], wristTarget[2] - M.firstWrist[2]) < 1e-9) break;
    M.firstWrist[0] = wristTarget[0];
    M.firstWrist[1] = wristTarget[1];
    M.firstWrist[2] = wristTarget[2];
    const goal = wristGoal(chain, parent, shoulderAt, wristTarget, handNow, hand);
    // From one frame to the next the elbow moves on from where it was: search near the last swivel
    // (smooth, and three times cheaper); the first frame of a sign searches the whole natural range.
    let swivels: readonly number[] = SWIVELS;
    if (previousSwivel !== undefined) {
      M.steps[0] = previousSwivel - STEP;
      M.steps[1] = previousSwivel;
      M.steps[2] = previousSwivel + STEP;
      swivels = M.steps;
    }
    const solution = searchSwivels(goal, swivels, previousSwivel, { shoulder: quat(), elbow: quat(), wrist: quat(), miss: 0, strain: 0, swivel: 0, turnMiss: 0 });
    if (previousSwivel === undefined) {
      // The coarse candidates are 15–35° apart: close in on the best one.
      for (const step of REFINE) {
        M.pair[0] = solution.swivel - step;
        M.pair[1] = solution.swivel + step;
        const near = searchSwivels(goal, M.pair, undefined, M.near);
        if (near.strain < solution.strain) copySolution(solution, near);
      }
    }
    const shoulderWorld = mulInto(M.shoulderWorld, parent, solution.shoulder);
    handNow = mulInto(M.handNow, mulInto(M.armWorld, shoulderWorld, solution.elbow), solution.wrist);
    // The wrist (shoulder + shoulderWorld·(upper + elbow·fore)) and the effector on the hand reached.
    const wristAt = rotateInto(M.wristAt, solution.elbow, chain.fore);
    wristAt[0] = chain.upper[0] + wristAt[0];
    wristAt[1] = chain.upper[1] + wristAt[1];
    wristAt[2] = chain.upper[2] + wristAt[2];
    rotateInto(wristAt, shoulderWorld, wristAt);
    const at = rotateInto(M.at, handNow, effector);
    solution.miss = Math.hypot(shoulderAt[0] + wristAt[0] + at[0] - target[0], shoulderAt[1] + wristAt[1] + at[1] - target[1], shoulderAt[2] + wristAt[2] + at[2] - target[2]);
    solution.turnMiss = angleBetween(handNow, hand);
    if (!best || solution.miss < best.miss) best = solution;
    if (solution.miss < 1e-4) break;
  }
  if (previousSwivel === undefined) keepSolve(chain, parent, shoulderAt, effector, target, hand, best!);
  return best!;
}

/** The last whole-range solves, their inputs (shoulder parent's rotation, shoulder, effector,
 * target, hand: 17 numbers) and answers, in a ring: a sign's hand asks for the same solve within
 * a few dozen others. */
const KEPT = 64;
const KEY_LENGTH = 17;
const keptKeys = new Float64Array(KEPT * KEY_LENGTH);
const keptSolutions: { chain: ArmChain; solution: ArmSolution }[] = [];
let keptNext = 0;
const solveKey = new Float64Array(KEY_LENGTH);

function writeKey(parent: Readonly<Quat>, shoulderAt: Readonly<Vec3>, effector: Readonly<Vec3>, target: Readonly<Vec3>, hand: Readonly<Quat>): Float64Array {
  const k = solveKey;
  for (let i = 0; i < 4; i++) k[i] = parent[i]!;
  for (let i = 0; i < 3; i++) k[4 + i] = shoulderAt[i]!;
  for (let i = 0; i < 3; i++) k[7 + i] = effector[i]!;
  for (let i = 0; i < 3; i++) k[10 + i] = target[i]!;
  for (let i = 0; i < 4; i++) k[13 + i] = hand[i]!;
  return k;
}

function keptSolve(chain: ArmChain, parent: Readonly<Quat>, shoulderAt: Readonly<Vec3>, effector: Readonly<Vec3>, target: Readonly<Vec3>, hand: Readonly<Quat>): ArmSolution | undefined {
  const k = writeKey(parent, shoulderAt, effector, target, hand);
  for (let e = 0; e < keptSolutions.length; e++) {
    if (keptSolutions[e]!.chain !== chain) continue;
    const at = e * KEY_LENGTH;
    let i = 0;
    // Equal values, and zeros of the same sign (an atan2 of −0 is not that of 0).
    while (i < KEY_LENGTH && Object.is(keptKeys[at + i], k[i])) i++;
    if (i === KEY_LENGTH) return keptSolutions[e]!.solution;
  }
  return undefined;
}

function keepSolve(chain: ArmChain, parent: Readonly<Quat>, shoulderAt: Readonly<Vec3>, effector: Readonly<Vec3>, target: Readonly<Vec3>, hand: Readonly<Quat>, solution: ArmSolution): void {
  keptKeys.set(writeKey(parent, shoulderAt, effector, target, hand), keptNext * KEY_LENGTH);
  keptSolutions[keptNext] = { chain, solution };
  keptNext = (keptNext + 1) % KEPT;
}

/** What the trial poses of one pass of solveArm share: the wrist's distance and direction from the
 * shoulder, the natural elbow pole, the unrolled bend; `hand` is the turn aimed at (on a second pass,
 * the reachable one), `toAsked` the turn from it to the one written. */
interface WristGoal {
  chain: ArmChain;
  distance: number;
  /** Unit shoulder → wrist. */
  v1: Vec3;
  /** Unit direction of the natural elbow (down and out), perpendicular to v1. */
  pole: Vec3;
  inverseParent: Quat;
  unrolled: UpperArm;
  /** The frame of swivel 0: (v1, pole, v1 × pole); a swivel's frame is it turned about v1. */
  frame: Quat;
  /** frame · the unrolled upper arm from rest · its bend: the unrolled forearm's world turn at swivel 0. */
  unrolledArm: Quat;
  /** conj(hand)·asked: the turn from the one aimed at to the one written. */
  toAsked: Quat;
  upperLength: number;
  hand: Readonly<Quat>;
}

/** The natural elbow direction of each side, before it is made perpendicular to shoulder → wrist. */
const OUTWARD: Record<HandSide, Vec3> = { r: [-0.35, -1, -0.15], l: [0.35, -1, -0.15] };

/** The goal of one pass, in GOAL (written over by the next pass). */
function wristGoal(chain: ArmChain, parent: Quat, shoulderAt: Vec3, wristTarget: Vec3, hand: Readonly<Quat>, asked: Readonly<Quat>): WristGoal {
  const goal = GOAL;
  const tx = wristTarget[0] - shoulderAt[0], ty = wristTarget[1] - shoulderAt[1], tz = wristTarget[2] - shoulderAt[2];
  const reach = Math.hypot(chain.upper[0], chain.upper[1], chain.upper[2]) + Math.hypot(chain.fore[0], chain.fore[1], chain.fore[2]);
  const toWrist = Math.hypot(tx, ty, tz);
  const distance = Math.min(Math.max(toWrist, reach * 0.3), reach * 0.9995);
  const v1 = goal.v1;
  const n = toWrist || 1;
  v1[0] = tx / n;
  v1[1] = ty / n;
  v1[2] = tz / n;
  // The pole: the outward direction less its part along v1, unit.
  const outward = OUTWARD[chain.side];
  const along = dot(outward, v1);
  const pole = goal.pole;
  pole[0] = outward[0] - v1[0] * along;
  pole[1] = outward[1] - v1[1] * along;
  pole[2] = outward[2] - v1[2] * along;
  if (length(pole) < 1e-6) {
    pole[0] = 0;
    pole[1] = 0;
    pole[2] = -1;
  }
  const p = length(pole) || 1;
  pole[0] /= p;
  pole[1] /= p;
  pole[2] /= p;
  goal.chain = chain;
  goal.distance = distance;
  goal.inverseParent[0] = -parent[0];
  goal.inverseParent[1] = -parent[1];
  goal.inverseParent[2] = -parent[2];
  goal.inverseParent[3] = parent[3];
  goal.hand = hand;
  // The forearm's roll moves the wrist a little (the forearm is not exactly on its twist axis):
  // solve the bend with no roll, find the roll, and solve the bend again with it. The unrolled
  // bend is the same for every swivel.
  upperArm(goal.unrolled, chain, IDENTITY, distance);
  fromBasisInto(goal.frame, v1, pole, crossInto(G.v3, v1, pole));
  mulInto(goal.unrolledArm, mulInto(goal.unrolledArm, goal.frame, goal.unrolled.fromRest), goal.unrolled.bend);
  conjugateMulInto(goal.toAsked, hand, asked);
  goal.upperLength = length(chain.upper) || 1;
  return goal;
}

/** Scratch rotations and vectors of searchSwivels' trial poses, written over for each: a sign tries
 * ~1,000 of them, and fresh arrays for every intermediate kept the garbage collector busy. */
const T = { swivel: quat(), frame: quat(), turn: quat(), arm: quat(), shoulder: quat(), roll: quat(), wrist: quat(), hand: quat(), pivot: quat(), flex: quat() };
/** solveArm's scratch: the goal of a pass, the swivels tried, the refined candidate, the miss. */
const GOAL: WristGoal = { chain: undefined as unknown as ArmChain, distance: 0, v1: vec(), pole: vec(), inverseParent: quat(), unrolled: { bend: quat(), fromRest: quat() }, frame: quat(), unrolledArm: quat(), toAsked: quat(), upperLength: 1, hand: IDENTITY };
const G = { v3: vec() };
const MISS = {
  asked: quat(),
  handNow: quat(),
  shoulderWorld: quat(),
  armWorld: quat(),
  wristTarget: vec(),
  firstWrist: vec(),
  wristAt: vec(),
  at: vec(),
  steps: [0, 0, 0],
  pair: [0, 0],
  near: { shoulder: quat(), elbow: quat(), wrist: quat(), miss: 0, strain: 0, swivel: 0, turnMiss: 0 } as ArmSolution,
};
const copyInto = (out: Quat, q: Readonly<Quat>): Quat => {
  out[0] = q[0];
  out[1] = q[1];
  out[2] = q[2];
  out[3] = q[3];
  return out;
};
function copySolution(out: ArmSolution, from: Readonly<ArmSolution>): void {
  copyInto(out.shoulder, from.shoulder);
  copyInto(out.elbow, from.elbow);
  copyInto(out.wrist, from.wrist);
  out.miss = from.miss;
  out.strain = from.strain;
  out.swivel = from.swivel;
  out.turnMiss = from.turnMiss;
}

/** The most relaxed pose among the elbow swivels given that turns the hand as asked, into `best`. */
function searchSwivels(goal: WristGoal, swivels: readonly number[], previous: number | undefined, best: ArmSolution): ArmSolution {
  const { chain, v1, hand } = goal;
  const coarse = swivels === SWIVELS;
  for (let k = 0; k < swivels.length; k++) {
    const swivel = swivels[k]!;
    const turn = coarse ? swivelTurn(T.swivel, v1, k) : axisAngleInto(T.swivel, v1, swivel);
    // The swivel frame is the pass's unswivelled one turned about v1: (v1, turn·pole, v1 × turn·pole).
    const frame = mulInto(T.frame, turn, goal.frame);
    const unrolledTurn = conjugateMulInto(T.turn, mulInto(T.turn, turn, goal.unrolledArm), hand);
    const rolled = rolledArm(chain, forearmTwist(chain, unrolledTurn), goal.distance);
    const bend = rolled.bend;
    const armWorld = mulInto(T.arm, frame, rolled.fromRest);
    const wanted = conjugateMulInto(T.turn, mulInto(T.turn, armWorld, bend), hand);
    const shoulder = mulInto(T.shoulder, goal.inverseParent, armWorld);
    const cost = limitedForearm(chain, wanted, T.roll, T.wrist);
    // Humeral rotation past about 70° either way is a strain too.
    const humeral = decomposeY(shoulder);
    const jump = previous === undefined ? 0 : 2 * (swivel - previous) ** 2;
    // The turn the limits leave undone, measured on the whole hand (radians): the hand reached is
    // armWorld·bend·roll·wrist = hand·conj(wanted)·roll·wrist, its angle from the turn asked that of
    // conj(wanted)·roll·wrist from conj(hand)·asked.
    const undone = conjugateMulInto(T.hand, wanted, mulInto(T.hand, T.roll, T.wrist));
    const turnMiss = angleBetween(undone, goal.toAsked);
    // The upper arm's rise: the up part of its unit direction (armWorld·upper over its length).
    const rise = Math.max(0, rotatedY(armWorld, chain.upper) / goal.upperLength);
    const strain = OUTSIDE_WEIGHT * turnMiss ** 2 + ELBOW_RISE_WEIGHT * rise ** 2 + cost + 0.15 * (swivel / 1.2) ** 2 + (humeral / 1.3) ** 4 + jump;
    if (k === 0 || strain < best.strain) {
      copyInto(best.shoulder, shoulder);
      mulInto(best.elbow, bend, T.roll);
      copyInto(best.wrist, T.wrist);
      best.miss = 0;
      best.strain = strain;
      best.swivel = swivel;
      best.turnMiss = turnMiss;
    }
  }
  return best;
}

/** The Y component of q rotating v (rotateInto's, alone). */
function rotatedY(q: Readonly<Quat>, v: Readonly<Vec3>): number {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  const tx = 2 * (y * vz - z * vy);
  const ty = 2 * (z * vx - x * vz);
  const tz = 2 * (x * vy - y * vx);
  return vy + w * ty + (z * tx - x * tz);
}

/** axisAngle(v1, SWIVELS[k]) from the sines and cosines worked out once, into `out`. */
function swivelTurn(out: Quat, v1: Readonly<Vec3>, k: number): Quat {
  const s = SWIVEL_SIN[k]!;
  out[0] = v1[0] * s;
  out[1] = v1[1] * s;
  out[2] = v1[2] * s;
  out[3] = SWIVEL_COS[k]!;
  return out;
}

/** The last rolled upper arm solved (into ROLLED): the forearm's twist is often at a limit for many
 * swivels in a row (clamped to the same value), and the bend then is the same. */
const lastRolled: { chain: ArmChain | undefined; twist: number; distance: number } = { chain: undefined, twist: Number.NaN, distance: Number.NaN };
const ROLLED: UpperArm = { bend: quat(), fromRest: quat() };

/** upperArm with the forearm rolled by `twist` (forearmTwist's BAP-signed pronation, radians), in
 * arrays that the next call writes over. */
function rolledArm(chain: ArmChain, twist: number, distance: number): UpperArm {
  const last = lastRolled;
  if (last.chain === chain && Object.is(last.twist, twist) && Object.is(last.distance, distance)) return ROLLED;
  upperArm(ROLLED, chain, axisAngleInto(U.roll, Y_AXIS, twist * FOREARM_BAPS[chain.side].elbow.sign.y), distance);
  last.chain = chain;
  last.twist = twist;
  last.distance = distance;
  return ROLLED;
}

interface UpperArm {
  bend: Quat;
  fromRest: Quat;
}

const ELBOW_AXIS: Vec3 = [-1, 0, 0];
/** rolledArm's and upperArm's scratch. */
const U = { roll: quat(), fore: vec(), b: vec(), u1: vec(), u2: vec(), u3: vec() };

/**
 * The elbow bend (local) that puts the wrist `distance` from the shoulder with the forearm rolled by
 * `roll`, and the turn from the default pose's upper-arm frame (along shoulder→wrist, the elbow off
 * that line) to the swivel frame's axes: the upper arm's world rotation is swivelFrame · fromRest.
 * Written into `out`.
 */
function upperArm(out: UpperArm, chain: ArmChain, roll: Readonly<Quat>, distance: number): UpperArm {
  const upper = chain.upper;
  const fore = rotateInto(U.fore, roll, chain.fore);
  const bend = axisAngleInto(out.bend, ELBOW_AXIS, elbowFlexion(upper, fore, distance));
  // b = upper + bend·fore, u1 its direction, u2 the upper arm's part across it, both unit.
  const b = rotateInto(U.b, bend, fore);
  b[0] = upper[0] + b[0];
  b[1] = upper[1] + b[1];
  b[2] = upper[2] + b[2];
  const n1 = length(b) || 1;
  const u1 = U.u1;
  u1[0] = b[0] / n1;
  u1[1] = b[1] / n1;
  u1[2] = b[2] / n1;
  const along = dot(upper, u1);
  const u2 = U.u2;
  u2[0] = upper[0] - u1[0] * along;
  u2[1] = upper[1] - u1[1] * along;
  u2[2] = upper[2] - u1[2] * along;
  const n2 = length(u2) || 1;
  u2[0] /= n2;
  u2[1] /= n2;
  u2[2] /= n2;
  const q = fromBasisInto(out.fromRest, u1, u2, crossInto(U.u3, u1, u2));
  q[0] = -q[0];
  q[1] = -q[1];
  q[2] = -q[2];
  return out;
}

/** The forearm and wrist BAPs of each side, looked up once (searchSwivels asks per swivel). */
const FOREARM_BAPS = { r: { elbow: JOINT_BAPS.get('r_elbow')!, wrist: JOINT_BAPS.get('r_wrist')! }, l: { elbow: JOINT_BAPS.get('l_elbow')!, wrist: JOINT_BAPS.get('l_wrist')! } } as const;

/** The forearm's pronation of limitedForearm alone, BAP-signed and within its range (radians). */
function forearmTwist(chain: ArmChain, wanted: Quat): number {
  const x = wanted[0], y = wanted[1], z = wanted[2], w = wanted[3];
  // Matrix entries of the wanted rotation for the Y·X·Z split.
  const m02 = 2 * (x * z + y * w);
  const m22 = 1 - 2 * (x * x + y * y);
  return clamp(Math.atan2(m02, m22) * FOREARM_BAPS[chain.side].elbow.sign.y, WRIST_RANGE.twist);
}

/**
 * The hand's turn relative to the unrolled forearm, split as the arm does it: the forearm rolls
 * (pronation, carried by the elbow's twisting BAP and spread over the forearm twist bone) and the
 * wrist flexes and pivots on top of that roll: R = Ry(τ) · Rx(p) · Rz(f). Each part is kept within
 * its range; the cost (returned) says how hard (or, past the range, how far off) the pose is. The
 * roll and the wrist's turn are written into `roll` and `wrist`.
 */
function limitedForearm(chain: ArmChain, wanted: Quat, roll: Quat, wrist: Quat): number {
  const { elbow, wrist: wristBaps } = FOREARM_BAPS[chain.side];
  const x = wanted[0], y = wanted[1], z = wanted[2], w = wanted[3];
  // Matrix entries of the wanted rotation for the Y·X·Z split.
  const m10 = 2 * (x * y + z * w);
  const m11 = 1 - 2 * (x * x + z * z);
  const m12 = 2 * (y * z - x * w);
  const pRaw = Math.asin(Math.max(-1, Math.min(1, -m12)));
  const fRaw = Math.atan2(m10, m11);
  // BAP-signed: positive flexion toward the palm, radial pivot, pronation.
  const flex = fRaw * wristBaps.sign.z;
  const pivot = pRaw * wristBaps.sign.x;
  const f = clamp(flex, WRIST_RANGE.flexion);
  const p = clamp(pivot, WRIST_RANGE.pivot);
  const t = forearmTwist(chain, wanted);
  axisAngleInto(roll, Y_AXIS, t * elbow.sign.y);
  mulInto(wrist, axisAngleInto(T.pivot, X_AXIS, p * wristBaps.sign.x), axisAngleInto(T.flex, Z_AXIS, f * wristBaps.sign.z));
  // Comfort only: what the limits leave undone is measured on the whole hand by the caller.
  return (f / 1.2) ** 2 + (p / 0.5) ** 2 + (t / 1.3) ** 2;
}
