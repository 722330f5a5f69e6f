// What of a hand can touch and be touched: the parts of a touching hand (fingertips, palm, back,
// edge, knuckles) ranked as the writing suggests, and the surfaces of a posed hand or forearm that
// the other hand touches. Metres, humanoid frame.
import { rotate, type Quat } from '../kinematics/quat.ts';
import { add, dot, scale, sub, unit, type Vec3 } from '../kinematics/vec.ts';
import { ancestry, forwardKinematicsInto, isBelow, siteFrame, sitePosition, type Pose, type SkeletonSite } from '../kinematics/skeleton.ts';
import type { HandSide } from '../interpret/plan.ts';
import type { Rig } from './rig.ts';

/** A touching part of the hand. */
export type HandPart = 'thumb_tip' | 'index_tip' | 'middle_tip' | 'ring_tip' | 'pinky_tip' | 'palm' | 'back' | 'ulnar_edge' | 'knuckles';

/** Palm to back of the hand, metres (the palm site is on the palmar skin). */
export const HAND_THICKNESS = 0.026;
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
/** How much the depth between the written hand and the place counts in the direction of touch. */
const DEPTH_WEIGHT = 0.33;

export interface Surface {
  point: Vec3;
  normal: Vec3;
  /** A place on the head: hands are drawn beside the face, so the page alone says which side of
   * the hand touches (the depth the hand is written at does not count). */
  onHead?: boolean;
}

/** What of one hand hand-parts reads, looked up once per rig: handSurfaces runs on every frame of a
 * contact with the other hand, and names would be looked up among all joints each time. */
interface HandLayout {
  /** Skeleton indices of the knuckle and middle-finger joints hand parts and surfaces are placed by (−1: missing). */
  index1: number;
  pinky1: number;
  middle1: number;
  middle2: number;
  middle3: number;
  /** The joints below the wrist, and with them what forwardKinematics needs to place them. */
  below: ReadonlySet<number>;
  placed: readonly number[];
  /** Each finger's distal tip site, where the skeleton has one, with its last joint. */
  tips: { finger: 'thumb' | 'index' | 'middle' | 'ring' | 'pinky'; site: SkeletonSite; last: number }[];
  middleTip: SkeletonSite | undefined;
  forearmSkin: SkeletonSite | undefined;
  /** The hand's pose in handParts, written over by each call (read only within it). */
  pose: Pose;
}

const layouts = new WeakMap<Rig, Partial<Record<HandSide, HandLayout>>>();

function handLayout(rig: Rig, side: HandSide): HandLayout {
  let sides = layouts.get(rig);
  if (!sides) layouts.set(rig, (sides = {}));
  let layout = sides[side];
  if (layout) return layout;
  const { skeleton } = rig;
  const wrist = rig.chains[side].wrist;
  const indices = new Map(skeleton.joints.map((j, i) => [j.name as string, i]));
  const joint = (name: string) => indices.get(`${side}_${name}`) ?? -1;
  const below = new Set(skeleton.joints.flatMap((_, i) => (isBelow(skeleton, i, wrist) ? [i] : [])));
  const tips = (['thumb', 'index', 'middle', 'ring', 'pinky'] as const).flatMap((finger) => {
    const site = rig.sites.get(`${side}_${finger}_distal_tip`);
    return site ? [{ finger, site, last: joint(`${finger}3`) }] : [];
  });
  layout = {
    index1: joint('index1'),
    pinky1: joint('pinky1'),
    middle1: joint('middle1'),
    middle2: joint('middle2'),
    middle3: joint('middle3'),
    below,
    placed: ancestry(skeleton, [wrist, ...below]),
    tips,
    middleTip: rig.sites.get(`${side}_middle_distal_tip`),
    forearmSkin: rig.sites.get(`${side}_forearm_back`),
    pose: { rotation: [], position: [] },
  };
  sides[side] = layout;
  return layout;
}

/** The parts of the hand that can touch, from the wrist in the rest hand frame, in the current shape. */
export function handParts(rig: Rig, side: HandSide, local: readonly Readonly<Quat>[]): { part: HandPart; offset: Vec3; normal: Vec3 }[] {
  const chain = rig.chains[side];
  const layout = handLayout(rig, side);
  const handOnly = rig.skeleton.joints.map((_, i) => (layout.below.has(i) ? local[i] : undefined));
  const pose = forwardKinematicsInto(layout.pose, rig.skeleton, handOnly, layout.placed);
  const wristAt = pose.position[chain.wrist]!;
  const joint = (i: number) => pose.position[i]!;
  const from = (p: Vec3) => sub(p, wristAt);
  const parts: { part: HandPart; offset: Vec3; normal: Vec3 }[] = [];
  for (const { finger, site, last } of layout.tips) {
    const tip = sitePosition(rig.skeleton, pose, site);
    parts.push({ part: `${finger}_tip`, offset: from(tip), normal: unit(sub(tip, pose.position[last]!)) });
  }
  const palm = from(sitePosition(rig.skeleton, pose, rig.palms[side].site));
  const n = chain.restPalm;
  parts.push({ part: 'palm', offset: palm, normal: n });
  parts.push({ part: 'back', offset: sub(palm, scale(n, HAND_THICKNESS)), normal: scale(n, -1) });
  const radial = unit(sub(joint(layout.index1), joint(layout.pinky1)));
  // The index side of the hand is not offered: the index knuckle sticks out as far as the thumb and
  // index tips that signers touch with; "the edge of the hand" is the little-finger side.
  parts.push({ part: 'ulnar_edge', offset: sub(from(joint(layout.pinky1)), scale(radial, EDGE)), normal: scale(radial, -1) });
  parts.push({ part: 'knuckles', offset: add(from(joint(layout.middle1)), scale(chain.restFinger, KNUCKLE)), normal: chain.restFinger });
  return parts;
}

/**
 * The written part of the hand that touches, best first: the one that both reaches furthest toward
 * the place (from where the hand is written) and faces it, with the hand turned as written. A
 * fingertip sticks out for an extended finger, the palm or back faces a flat contact, the knuckles
 * lead a fist. `from`: where the star is drawn from the hand glyph (page units), when it is.
 */
export function touchingParts(rig: Rig, side: HandSide, local: readonly Readonly<Quat>[], hand: Quat, goal: Surface, at: Vec3, from?: { x: number; y: number }): { part: HandPart; offset: Vec3 }[] {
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

/** Surfaces of a posed hand (or its forearm, `arm`) that another hand can touch. */
export function handSurfaces(rig: Rig, side: HandSide, pose: Pose, arm: boolean): (Surface & { name: string })[] {
  const chain = rig.chains[side];
  const layout = handLayout(rig, side);
  const name = SURFACE_NAMES[side];
  const r = pose.rotation[chain.wrist]!;
  const n = rotate(r, chain.restPalm);
  const finger = rotate(r, chain.restFinger);
  const at = (i: number) => pose.position[i]!;
  const radial = unit(sub(at(layout.index1), at(layout.pinky1)));
  if (arm) {
    const mid = scale(add(pose.position[chain.elbow]!, pose.position[chain.wrist]!), 0.5);
    // The skin at mid forearm takes only part of the pronation (the avatar's twist bone): its sides
    // turn with that skin, as the avatar's forearm site does, not with the hand.
    const skin = layout.forearmSkin;
    const turn = skin ? siteFrame(rig.skeleton, pose, skin).rotation : r;
    const fn = rotate(turn, chain.restPalm);
    const fr = rotate(turn, rig.restRadial[side]);
    return [
      { name: name.forearm_inside, point: add(mid, scale(fn, FOREARM)), normal: fn },
      { name: name.forearm_back, point: sub(mid, scale(fn, FOREARM)), normal: scale(fn, -1) },
      { name: name.forearm_top, point: add(mid, scale(fr, FOREARM)), normal: fr },
      { name: name.forearm_under, point: sub(mid, scale(fr, FOREARM)), normal: scale(fr, -1) },
    ];
  }
  const palm = sitePosition(rig.skeleton, pose, rig.palms[side].site);
  const tip = sitePosition(rig.skeleton, pose, layout.middleTip!);
  const wrist = pose.position[chain.wrist]!;
  return [
    { name: name.palm, point: palm, normal: n },
    { name: name.back, point: sub(palm, scale(n, HAND_THICKNESS)), normal: scale(n, -1) },
    { name: name.fingers, point: add(scale(add(at(layout.middle2), at(layout.middle3)), 0.5), scale(n, 0.008)), normal: n },
    { name: name.fingertips, point: tip, normal: finger },
    { name: name.radial_edge, point: add(at(layout.index1), scale(radial, EDGE)), normal: radial },
    { name: name.ulnar_edge, point: sub(at(layout.pinky1), scale(radial, EDGE)), normal: scale(radial, -1) },
    { name: name.wrist, point: sub(wrist, scale(n, HAND_THICKNESS / 2)), normal: scale(n, -1) },
  ];
}

/** The surfaces' names on each hand ('r_palm' …), made once. */
const SURFACES = ['palm', 'back', 'fingers', 'fingertips', 'radial_edge', 'ulnar_edge', 'wrist', 'forearm_inside', 'forearm_back', 'forearm_top', 'forearm_under'] as const;
const surfaceNames = (side: HandSide) => Object.fromEntries(SURFACES.map((s) => [s, `${side}_${s}`])) as Record<(typeof SURFACES)[number], string>;
const SURFACE_NAMES: Record<HandSide, Record<(typeof SURFACES)[number], string>> = { r: surfaceNames('r'), l: surfaceNames('l') };
