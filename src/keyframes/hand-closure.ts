// Hand shapes fitted on the avatar at hand. The table's angles (tables/handshapes.ts) are anatomical:
// 0 is a straight finger in the palm plane, side by side with its neighbours. An avatar's rest hand
// is not that (MakeHuman's fingers rest a little curled and fanned out), so per skeleton and side:
// 1. the rest curl is measured and taken out, so a straight finger is straight;
// 2. the fan is closed: each finger turns toward its neighbour until their tips touch, so
//    CONJOINED / FLAT fingers lie together and SPREAD is measured from there;
// 3. where a shape puts the thumb tip on a finger tip (CIRCLE, O, F, baby O …), a few steps of
//    coordinate descent on the thumb (and the touched finger's two proximal joints) close the ring,
//    within anatomical ranges.
// Solved once per shape, side and skeleton, at once or in steps (fitSteps: the Worker fits shapes in
// its idle time, src/engine/warm-up.ts).
import { FINGERS } from '../../tables/handshapes.ts';
import { HANDSHAPE_SLOTS, handshapeBapIds, handshapeOf, handshapeValues, type HandSide, type HandshapePose, type HandshapeSlot } from '../interpret/handshape.ts';
import type { Finger, ThumbState } from '../../tables/handshapes.ts';
import { JOINT_BAPS, jointRotation } from '../kinematics/bap-rotation.ts';
import { add, distance, dot, scale, sub, unit, type Vec3 } from '../kinematics/vec.ts';
import { ancestry, forwardKinematics, sitePosition, type Skeleton, type SkeletonSite } from '../kinematics/skeleton.ts';

const DEG = Math.PI / 180 / 1e-5; // degrees → BAP units
/** Free slots and their ranges in degrees: thumb opposition and the touched finger's knuckle. */
const THUMB_FREE: readonly [slot: string, min: number, max: number][] = [
  ['thumb1_flexion', 0, 60],
  ['thumb1_pivot', 15, 85],
  ['thumb1_twisting', 0, 75],
  ['thumb2_flexion', 0, 55],
  ['thumb3_flexion', 0, 60],
];
const TIP = { index: 'index', middle: 'middle', ring: 'ring', pinky: 'pinky' } as const;
/** Metres from a fingertip (its pad site) to the bone line of the finger beside it when the two lie
 * together: the avatars' end phalanges are about 11 mm thick (measured on ada's and ben's meshes). */
export const FINGERS_TOGETHER = 0.0115;
/** How far the fit may turn a joint from the avatar's rest, degrees. */
const CALIBRATION_RANGE = 40;

const slot = (name: HandshapeSlot) => HANDSHAPE_SLOTS.indexOf(name);

/** One hand of a skeleton, the arm at rest: its joints and sites by name, and `reading(joints, sites)`,
 * a forward kinematics from handshape values (HANDSHAPE_SLOTS order) that poses only what those
 * joints and sites read — their chains from the root (a site's skin turn reads its joint's parent and
 * helper child too). A fit runs it a few thousand times for a shape first seen, and each trial moves
 * one slot: a thumb trial poses the 14 joints of the thumb's chain, not the hand's 30 (with the head's
 * sites' chains), and turns again only the joint whose values changed. Same arithmetic per joint, so
 * the same numbers as posing all of them. */
function handPoser(skeleton: Skeleton, side: HandSide) {
  const ids = handshapeBapIds(side);
  const hand = skeleton.joints.flatMap((j, index) => {
    const baps = JOINT_BAPS.get(j.name);
    return baps && j.name.startsWith(`${side}_`) && /(thumb|index|middle|ring|pinky)/.test(j.name) ? [{ index, baps }] : [];
  });
  const joint = (name: string) => skeleton.joints.findIndex((j) => j.name === name);
  const site = (name: string) => skeleton.sites.find((s) => s.name === name);
  return {
    joint,
    site,
    reading(joints: readonly number[], sites: readonly SkeletonSite[]) {
      const read = [...joints];
      for (const s of sites) read.push(s.parent, ...(s.twist?.helper?.child !== undefined ? [s.twist.helper.child] : []));
      const only = ancestry(skeleton, read);
      const posed = new Set(only);
      // Each turned joint with the BAP values it was last turned by (NaN: not yet).
      const turned = hand.filter((h) => posed.has(h.index)).map((h) => ({ ...h, columns: [h.baps.column.x, h.baps.column.y, h.baps.column.z], was: [NaN, NaN, NaN] }));
      const row = new Int32Array(186);
      const local: (ReturnType<typeof jointRotation> | undefined)[] = skeleton.joints.map(() => undefined);
      return (values: Int32Array) => {
        for (let k = 0; k < ids.length; k++) row[ids[k]! - 1] = values[k]!;
        for (const t of turned) {
          let same = true;
          for (let a = 0; a < 3; a++) {
            const v = t.columns[a]! < 0 ? 0 : row[t.columns[a]!]!;
            if (v !== t.was[a]) same = false;
            t.was[a] = v;
          }
          if (!same) local[t.index] = jointRotation(row, 0, t.baps);
        }
        const p = forwardKinematics(skeleton, local, only);
        return {
          at: (i: number) => p.position[i]!,
          siteAt: (s: SkeletonSite) => sitePosition(skeleton, p, s),
        };
      };
    },
  };
}
type HandPose = ReturnType<ReturnType<ReturnType<typeof handPoser>['reading']>>;

/** Distance from a point to a polyline, and the nearest point on it. */
function toPolyline(p: Vec3, line: readonly Vec3[]): { d: number; at: Vec3 } {
  let best = { d: Infinity, at: line[0]! };
  for (let i = 0; i + 1 < line.length; i++) {
    const a = line[i]!;
    const ab = sub(line[i + 1]!, a);
    const t = Math.max(0, Math.min(1, dot(sub(p, a), ab) / Math.max(1e-12, dot(ab, ab))));
    const at = add(a, scale(ab, t));
    const d = distance(p, at);
    if (d < best.d) best = { d, at };
  }
  return best;
}

/** Minimises f over [−range, range] degrees around 0, coarse to fine; returns BAP units. A step
 * (see Steps) after each pair of trials. */
function* search(f: (value: number) => number, range = CALIBRATION_RANGE): Steps<number> {
  let best = 0;
  let bestF = f(0);
  for (let step = 8; step >= 0.25; step /= 2) {
    for (let improved = true; improved; yield) {
      improved = false;
      for (const s of [-step, step]) {
        const v = best + s * DEG;
        if (Math.abs(v) > range * DEG) continue;
        const g = f(v);
        if (g < bestF - 1e-12) {
          bestF = g;
          best = v;
          improved = true;
        }
      }
    }
  }
  return Math.round(best);
}

/**
 * Per-slot offsets (BAP units, HANDSHAPE_SLOTS order) that make the table's zero true on this hand:
 * each finger straight in the palm plane and lying against its neighbour.
 */
function* calibrate(skeleton: Skeleton, side: HandSide): Steps<Int32Array> {
  const hand = handPoser(skeleton, side);
  const offsets = new Int32Array(HANDSHAPE_SLOTS.length);
  const palm = hand.site(`${side}_palm`);
  if (!palm?.normal) return offsets;
  const normal = unit(palm.normal);
  const points = (f: string) => {
    const joints = [1, 2, 3].map((j) => hand.joint(`${side}_${f}${j}`));
    const tip = hand.site(`${side}_${f}_distal_tip`);
    return joints.every((j) => j >= 0) && tip ? { joints, tip } : undefined;
  };
  const line = (pose: HandPose, p: NonNullable<ReturnType<typeof points>>) => [...p.joints.map(pose.at), pose.siteAt(p.tip)];
  // 1. Straight: every phalanx square to the palm normal.
  for (const f of FINGERS) {
    const p = points(f);
    if (!p) continue;
    const pose = hand.reading(p.joints, [p.tip]);
    for (let j = 0; j < 3; j++) {
      const k = slot(`${f}${j + 1}_flexion` as HandshapeSlot);
      offsets[k] = yield* search((v) => {
        const trial = offsets.slice();
        trial[k] = v;
        const l = line(pose(trial), p);
        return Math.abs(dot(unit(sub(l[j + 1]!, l[j]!)), normal));
      });
    }
  }
  // 2. Together: index and ring against the middle finger, the little finger against the ring.
  for (const [f, beside] of [['index', 'middle'], ['ring', 'middle'], ['pinky', 'ring']] as const) {
    const p = points(f);
    const q = points(beside);
    if (!p || !q) continue;
    const k = slot(`${f}1_pivot`);
    const poseOf = hand.reading([...p.joints, ...q.joints], [p.tip, q.tip]);
    const rest = poseOf(offsets);
    const away = unit(sub(rest.at(p.joints[0]!), rest.at(q.joints[0]!))); // the finger's own side
    offsets[k] = yield* search((v) => {
      const trial = offsets.slice();
      trial[k] = v;
      const pose = poseOf(trial);
      const tip = pose.siteAt(p.tip);
      const near = toPolyline(tip, line(pose, q));
      // Never past the neighbour: a tip on its far side counts as far off.
      const side = dot(sub(tip, near.at), away) > 0 ? 0 : 1;
      return Math.abs(near.d - FINGERS_TOGETHER) + side;
    });
  }
  return offsets;
}

/**
 * A fit in steps: a generator that yields between runs of a few trial poses (one sweep of a search)
 * and returns its answer, so that the engine's Worker can fit shapes in slices of its idle time
 * (src/engine/warm-up.ts) and answer a request between two slices. Run at once, it is the same work.
 */
export type Steps<T> = Generator<void, T, void>;

/** Runs steps to their end. */
function finish<T>(steps: Steps<T>): T {
  for (;;) {
    const next = steps.next();
    if (next.done) return next.value;
  }
}

/** Per skeleton: each side's calibration and each fitted shape (key: base, negative for the left
 * hand — a number, not a string made on each call: writeFingers asks twice per hand and frame), and
 * the fits begun and not finished (a slice of idle time ended inside them). */
interface Fits {
  done: Map<number | HandSide, Int32Array>;
  begun: Map<number | HandSide, Steps<Int32Array>>;
}
const caches = new WeakMap<Skeleton, Fits>();

function fitsOf(skeleton: Skeleton): Fits {
  let fits = caches.get(skeleton);
  if (!fits) caches.set(skeleton, (fits = { done: new Map(), begun: new Map() }));
  return fits;
}

/** The answer for `key`, known or made: a fit begun earlier goes on where it stopped, whoever runs
 * it on (a request, or the next slice of idle time) — each step is the fit's own next step, so the
 * answer is the one a fit run at once gives. */
function* once(fits: Fits, key: number | HandSide, make: () => Steps<Int32Array>): Steps<Int32Array> {
  for (;;) {
    const known = fits.done.get(key);
    if (known) return known;
    let steps = fits.begun.get(key);
    if (!steps) fits.begun.set(key, (steps = make()));
    const next = steps.next();
    if (next.done) {
      fits.begun.delete(key);
      fits.done.set(key, next.value);
      return next.value;
    }
    yield;
  }
}

/** The finger and thumb values of a hand base on this skeleton (HANDSHAPE_SLOTS order). */
export function fittedHandshape(skeleton: Skeleton, base: number, side: HandSide): Int32Array | undefined {
  const known = caches.get(skeleton)?.done.get(side === 'r' ? base : -base);
  return known ?? (handshapeValues(base) ? finish(fitSteps(skeleton, base, side)) : undefined);
}

/** fittedHandshape in steps (see Steps); returns undefined for a base that is not a hand. */
export function* fitSteps(skeleton: Skeleton, base: number, side: HandSide): Steps<Int32Array | undefined> {
  const table = handshapeValues(base);
  if (!table) return undefined;
  const fits = fitsOf(skeleton);
  return yield* once(fits, side === 'r' ? base : -base, function* () {
    const offsets = yield* once(fits, side, () => calibrate(skeleton, side));
    let fitted: Int32Array = table.map((v, k) => v + offsets[k]!);
    // A knuckle spreads only while the finger is straight (its side ligaments lock it when bent), and
    // a pivot about the palm normal would tilt a curled finger sideways: the closing turn fades with
    // the knuckle's flexion.
    for (const f of FINGERS) {
      const pivot = slot(`${f}1_pivot`);
      const flexion = fitted[slot(`${f}1_flexion`)]! * 1e-5; // radians, below 0 when straightened
      fitted[pivot] = table[pivot]! + Math.round(offsets[pivot]! * (flexion <= 0 ? 1 : Math.max(0, Math.cos(flexion))));
    }
    const shape = handshapeOf(base);
    const touches = shape?.thumb.touches;
    if (touches) fitted = yield* close(skeleton, fitted, side, TIP[touches]);
    else if (shape && THUMB_PLACES[shape.thumb.state]) fitted = yield* placeThumb(skeleton, fitted, side, shape);
    return fitted;
  });
}

function* close(skeleton: Skeleton, start: Int32Array, side: HandSide, finger: string): Steps<Int32Array> {
  const values = start.slice();
  const hand = handPoser(skeleton, side);
  const thumbTip = hand.site(`${side}_thumb_distal_tip`);
  const fingerTip = hand.site(`${side}_${finger}_distal_tip`);
  if (!thumbTip || !fingerTip) return values;
  const free = [...THUMB_FREE, [`${finger}1_flexion`, 20, 80] as const, [`${finger}2_flexion`, 20, 100] as const].map(([s, min, max]) => ({ k: slot(s as HandshapeSlot), min: min * DEG, max: max * DEG }));
  const poseOf = hand.reading([], [thumbTip, fingerTip]);
  const gap = () => {
    const pose = poseOf(values);
    // Tip sites sit on the skin of each pad: a ring is closed when they are about a pad apart.
    const d = distance(pose.siteAt(thumbTip), pose.siteAt(fingerTip));
    let drift = 0;
    for (const f of free) drift += ((values[f.k]! - start[f.k]!) / (60 * DEG)) ** 2;
    return Math.max(0, d - 0.008) + 0.0005 * drift;
  };
  return yield* descend(values, free, gap, 12);
}

/** The hand's own frame in the default pose: out of the palm, wrist → knuckles, toward the thumb. */
interface HandFrame {
  normal: Vec3;
  axis: Vec3;
  radial: Vec3;
}
/** Bone line (knuckle, middle and end joints, tip) of each finger in a pose. */
type Lines = Record<Finger, Vec3[]>;
const mid = (a: Vec3, b: Vec3) => scale(add(a, b), 0.5);
const CM = 0.01;

/**
 * Where the thumb tip goes for the thumb states that put it against the closed fingers, from the
 * posed fingers (metres, humanoid frame), and the fingers it may lie between (not counted as touched).
 * Sutton's descriptions and the letters they make: across the front of the closed fingers (S), under
 * the tips of bent fingers (E), along the side of the fist (A), between two fingers (T, N, M), folded
 * onto the palm at the ring finger's base (B, 4).
 */
const THUMB_PLACES: Partial<Record<ThumbState, (l: Lines, h: HandFrame, p: HandshapePose) => { at: Vec3; between?: readonly Finger[] }>> = {
  across: (l, h, p) => {
    const curled = FINGERS.filter((f) => p.fingers[f].state === 'closed' || p.fingers[f].state === 'bent');
    if (curled.length === 0) return { at: add(l.middle[1]!, scale(h.normal, 1.3 * CM)) };
    if (curled.every((f) => p.fingers[f].state === 'bent')) {
      // Under the tips of bent fingers (E): just below the middle and ring tips, toward the wrist.
      return { at: add(mid(l.middle[3]!, l.ring[3]!), scale(h.axis, -1.1 * CM)), between: FINGERS };
    }
    // Across the front of the middle phalanges of the closed fingers, a thumb's half-thickness out.
    const closed = curled.filter((f) => p.fingers[f].state === 'closed');
    const pick = closed.includes('middle') ? 'middle' : closed[0]!;
    return { at: add(mid(l[pick][1]!, l[pick][2]!), scale(h.normal, 1.3 * CM)) };
  },
  along: (l, h) => ({ at: add(add(mid(l.index[0]!, l.index[1]!), scale(h.radial, 1.3 * CM)), scale(h.axis, 0.2 * CM)) }),
  diagonal: (l, h) => ({ at: add(add(mid(l.index[0]!, l.index[1]!), scale(h.radial, 1.6 * CM)), scale(h.axis, 0.6 * CM)) }),
  betweenIM: (l) => ({ at: mid(l.index[1]!, l.middle[1]!), between: ['index', 'middle'] }),
  betweenMR: (l) => ({ at: mid(l.middle[1]!, l.ring[1]!), between: ['middle', 'ring'] }),
  betweenRL: (l) => ({ at: mid(l.ring[1]!, l.pinky[1]!), between: ['ring', 'pinky'] }),
  palm: (l, h) => ({ at: add(add(l.ring[0]!, scale(h.normal, 1.0 * CM)), scale(h.axis, -1.5 * CM)), between: FINGERS }),
};
/** Thumb slots the placement may turn, and their anatomical ranges in degrees (as in the table). */
const THUMB_RANGE: readonly [slot: HandshapeSlot, min: number, max: number][] = [
  ['thumb1_flexion', -60, 70],
  ['thumb1_pivot', -10, 90],
  ['thumb1_twisting', -30, 60],
  ['thumb2_flexion', -10, 80],
  ['thumb3_flexion', -20, 90],
];
/** Metres a thumb bone keeps from a finger's bone line: the two are about this thick together. */
const THUMB_CLEARANCE = 0.013;

/** Puts the thumb tip at its place against the closed fingers, keeping the thumb out of them. */
function* placeThumb(skeleton: Skeleton, start: Int32Array, side: HandSide, shape: HandshapePose): Steps<Int32Array> {
  const hand = handPoser(skeleton, side);
  const palm = hand.site(`${side}_palm`);
  const tipSite = hand.site(`${side}_thumb_distal_tip`);
  const thumb = [2, 3].map((j) => hand.joint(`${side}_thumb${j}`));
  const fingerJoints = Object.fromEntries(FINGERS.map((f) => [f, [1, 2, 3].map((j) => hand.joint(`${side}_${f}${j}`))])) as Record<Finger, number[]>;
  const fingerTips = Object.fromEntries(FINGERS.map((f) => [f, hand.site(`${side}_${f}_distal_tip`)])) as Record<Finger, ReturnType<typeof hand.site>>;
  const wrist = hand.joint(`${side}_wrist`);
  if (!palm?.normal || !tipSite || thumb.some((j) => j < 0) || wrist < 0 || FINGERS.some((f) => !fingerTips[f] || fingerJoints[f].some((j) => j < 0))) return start;
  const values = start.slice();
  const rest = hand.reading([...FINGERS.flatMap((f) => fingerJoints[f]), wrist], [...FINGERS.map((f) => fingerTips[f]!), palm])(values);
  const normal = unit(palm.normal);
  const axis = unit(sub(rest.at(fingerJoints.middle[0]!), rest.at(wrist)));
  const radial = unit(sub(rest.at(fingerJoints.index[0]!), rest.at(fingerJoints.pinky[0]!)));
  const lines = Object.fromEntries(FINGERS.map((f) => [f, [...fingerJoints[f].map(rest.at), rest.siteAt(fingerTips[f]!)]])) as Lines;
  const place = THUMB_PLACES[shape.thumb.state]!(lines, { normal, axis, radial }, shape);
  const palmAt = rest.siteAt(palm);
  const free = THUMB_RANGE.map(([s, min, max]) => ({ k: slot(s), min: min * DEG, max: max * DEG }));
  const poseOf = hand.reading(thumb, [tipSite]);
  const cost = () => {
    const pose = poseOf(values);
    const tip = pose.siteAt(tipSite);
    let c = distance(tip, place.at);
    // The thumb's bones stay out of the fingers (the tip may lie between the two it goes between)
    // and in front of the palm.
    const points = [...thumb.map(pose.at), mid(pose.at(thumb[1]!), tip), tip];
    points.forEach((q, i) => {
      const isTip = i >= points.length - 2;
      for (const f of FINGERS) {
        if (isTip && place.between?.includes(f)) continue;
        c += 2 * Math.max(0, THUMB_CLEARANCE - toPolyline(q, lines[f]).d);
      }
      c += 2 * Math.max(0, 0.008 - dot(sub(q, palmAt), normal));
    });
    return c;
  };
  return yield* descend(values, free, cost, 16);
}

/**
 * Coordinate descent over the free slots of a hand shape (BAP units, each kept within its range):
 * steps of 16° halving to 1°, at most `rounds` sweeps per step size, a change kept only when it
 * lowers `cost`. Changes `values` in place and returns it; a step (see Steps) after each sweep.
 */
function* descend(values: Int32Array, free: readonly { k: number; min: number; max: number }[], cost: () => number, rounds: number): Steps<Int32Array> {
  let best = cost();
  for (let step = 16 * DEG; step >= 1 * DEG; step /= 2) {
    for (let round = 0; round < rounds; round++) {
      let improved = false;
      for (const f of free) {
        for (const d of [-step, step]) {
          const was = values[f.k]!;
          values[f.k] = Math.round(Math.min(f.max, Math.max(f.min, was + d)));
          const g = cost();
          if (g < best - 1e-7) {
            best = g;
            improved = true;
          } else values[f.k] = was;
        }
      }
      yield;
      if (!improved) break;
    }
  }
  return values;
}
