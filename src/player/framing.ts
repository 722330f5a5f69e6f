// The signing-space camera that follows the signs (the Front preset), as plain math over a clip and
// the avatar's skeleton — no three.js — so the stage and scripts/hand-extents.ts frame alike.
//
// Why it moves. A viewer reads the mouth as well as the hands; the mouth must be at least 40 px wide
// in a 640 px tall view, so the picture may be at most 16 mouth widths tall at the face (ada's mouth,
// 4.3 cm between the corner sites: 0.69 m; ben's 4.6 cm: 0.74 m; stage.ts takes 15.3). Over the
// 11,978 signs of the ASL dictionary the signing hands (wrists and fingertips, synthesized on ada)
// reach up to 6.6 cm over the top of the head in 99 % of signs, and down to 51 cm under it in the
// median sign, 64 cm in 5 % of signs and 72 cm in 1 %. No fixed picture of that size holds both:
// held still it cuts the hands of 16 % of signs with its top edge 1 cm over the head, 26 % at 5 cm,
// 53 % at 12 cm (the old Front view, 12 cm over the head to the waist, cut 5.3 % but drew the mouth
// 34.6 px wide). So the camera keeps that size and tilts: each sign gets the picture nearest the
// resting one that holds its hands and the face from the forehead to the chin, chosen once for
// the sign, not per frame. It holds still while a sign is made and glides (a smoothstep) only in
// the frames between signs — when the hands travel anyway — from the resting picture before the
// first and back to it after the last, so a looped clip starts and ends alike. The size never
// changes (no zoom): how large the body is stays the viewer's reference for where a sign is made.
// Then the hands of 2.5 % of signs still leave the picture (a wrist in 0.9 %; ben 2.0 %, 1.0 %), mostly
// a fingertip of a sign spanning more than the picture's height, and the camera moves more than
// 2 cm in 21 % of signs (ben 13 %). Figures: npx tsx scripts/hand-extents.ts.
import type { FbaClip } from '../mpeg4/clip.ts';
import { BAP_COUNT } from '../mpeg4/clip.ts';
import { JOINT_BAPS, jointRotation } from '../kinematics/bap-rotation.ts';
import { forwardKinematics, jointIndex, sitePosition, type Skeleton, type SkeletonSite } from '../kinematics/skeleton.ts';
import { IDENTITY, type Quat } from '../kinematics/quat.ts';
import { smoothstep } from '../kinematics/vec.ts';

/** Where a camera is: vertical field of view (degrees), position and the point it looks at
 * (metres, humanoid frame: +x the signer's left, +y up, +z forward). */
export interface PresetView {
  fov: number;
  position: [number, number, number];
  target: [number, number, number];
}

/** A hand takes part in a sign when its wrist leaves its rest place by more than this (m); the other
 * hand of a one-handed sign hangs by the thigh, and the picture does not go after it. */
const SIGNING = 0.08;
/** Room kept between the hands and the picture's edge: this fraction of the half height (3 % =
 * 10 px of a 640 px tall view). */
const EDGE = 0.03;
const FINGERS = ['thumb', 'index', 'middle', 'ring', 'pinky'] as const;

/**
 * The wrists and fingertips of the hands that sign, over frames [start, end) of the clip: x, y, z
 * triples (metres), posed by forward kinematics from the clip's BAPs as the avatar binding poses it.
 */
export function signingHandPoints(clip: FbaClip, skeleton: Skeleton, start: number, end: number): number[] {
  const hands = (['l', 'r'] as const).map((side) => ({
    wrist: jointIndex(skeleton, `${side}_wrist`),
    tips: FINGERS.map((f) => skeleton.sites.find((s) => s.name === `${side}_${f}_distal_tip`)).filter((s): s is SkeletonSite => s !== undefined),
  }));
  const rest = forwardKinematics(skeleton, []);
  const perHand: number[][] = [[], []];
  const moved = [false, false];
  for (let f = Math.max(0, start); f < Math.min(end, clip.frameCount); f++) {
    const local: Readonly<Quat>[] = skeleton.joints.map((j) => {
      const baps = JOINT_BAPS.get(j.name);
      return baps ? jointRotation(clip.bap, f * BAP_COUNT, baps) : IDENTITY;
    });
    const pose = forwardKinematics(skeleton, local);
    hands.forEach((hand, h) => {
      if (hand.wrist < 0) return;
      const w = pose.position[hand.wrist]!;
      const r = rest.position[hand.wrist]!;
      if (Math.hypot(w[0] - r[0], w[1] - r[1], w[2] - r[2]) > SIGNING) moved[h] = true;
      perHand[h]!.push(...w);
      for (const tip of hand.tips) perHand[h]!.push(...sitePosition(skeleton, pose, tip));
    });
  }
  return perHand.flatMap((points, h) => (moved[h] ? points : []));
}

/**
 * How far up (metres; negative: down) to move the camera of `view` so that the points (x, y, z
 * triples) are in its picture, `EDGE` from the edges, nearest to not moving at all. When they do not
 * fit, the highest ones are kept. The camera keeps its size and direction; the picture's vertical
 * extent at a point's depth d is ±tan(fov/2)·d about the line of sight.
 */
export function shiftToHold(view: PresetView, points: readonly number[]): number {
  const half = Math.tan((view.fov * Math.PI) / 360) * (1 - EDGE);
  const [cx, cy, cz] = view.position;
  const [tx, ty, tz] = view.target;
  const along = Math.hypot(tx - cx, tz - cz);
  const slope = (ty - cy) / along; // the line of sight's rise per metre of depth
  let low = -Infinity; // the least shift that keeps every point under the top edge
  let high = Infinity; // the most that keeps every point over the bottom edge
  for (let k = 0; k + 2 < points.length; k += 3) {
    // Depth of the point along the camera's horizontal direction.
    const d = ((points[k]! - cx) * (tx - cx) + (points[k + 2]! - cz) * (tz - cz)) / along;
    if (d <= 0) continue;
    const sight = cy + slope * d; // the line of sight's height at that depth
    low = Math.max(low, points[k + 1]! - sight - half * d);
    high = Math.min(high, points[k + 1]! - sight + half * d);
  }
  if (low > high) return low;
  return Math.min(Math.max(0, low), high);
}

/**
 * The Front camera's vertical shift (metres) over a clip: per sign the shift that holds its hands
 * and `keep` (x, y, z triples that must stay in the picture: the top of the head), held over the
 * sign's frames; between signs, before the first and after the last a smoothstep from one to the
 * next (0 = the resting picture at both ends). Worked out as frames ask for it: a sign's shift is
 * computed (its hands posed over its frames) the first time a frame needs it, so a new clip's first
 * frame costs none when the clip starts at rest, as synthesized clips do (frame 0 is the resting
 * picture), and the player poses that frame without waiting for the whole clip's framing.
 */
export class FollowPath {
  private readonly spans: FbaClip['spans'];
  /** Way points: frame, and the sign whose shift holds there (-1: the resting picture, 0). */
  private readonly way: [frame: number, sign: number][];
  private readonly shots: (number | undefined)[] = [];
  private readonly shifts: Float32Array;
  private readonly known: Uint8Array;

  constructor(
    private readonly clip: FbaClip,
    private readonly skeleton: Skeleton,
    private readonly view: PresetView,
    private readonly keep: readonly number[],
  ) {
    this.spans = [...clip.spans].sort((a, b) => a.start - b.start);
    this.way = [[0, -1]];
    this.spans.forEach((s, i) => this.way.push([s.start, i], [Math.max(s.start, s.end - 1), i]));
    this.way.push([Math.max(0, clip.frameCount - 1), -1]);
    this.shifts = new Float32Array(clip.frameCount);
    this.known = new Uint8Array(clip.frameCount);
  }

  /** The shift at `frame` (clamped to the clip, rounded to a whole frame). */
  at(frame: number): number {
    const f = Math.min(this.clip.frameCount - 1, Math.max(0, Math.round(frame)));
    if (f < 0) return 0;
    if (!this.known[f]) {
      // The way points around f: the first whose frame is past f ends the glide (or the hold) f is in.
      let w = 0;
      while (w + 2 < this.way.length && this.way[w + 1]![0] <= f) w++;
      const [f0] = this.way[w]!;
      const [f1] = this.way[w + 1] ?? this.way[w]!;
      const next = this.way[w + 1] ? w + 1 : w;
      const t = f1 <= f0 ? 1 : smoothstep(Math.min(1, Math.max(0, (f - f0) / (f1 - f0))));
      const s0 = this.shotAt(w);
      // At the start of a glide the next sign is not needed yet.
      this.shifts[f] = t === 0 ? s0 : f1 <= f0 ? this.shotAt(next) : s0 + (this.shotAt(next) - s0) * t;
      this.known[f] = 1;
    }
    return this.shifts[f]!;
  }

  /** Every frame's shift. */
  all(): Float32Array {
    for (let f = 0; f < this.clip.frameCount; f++) this.at(f);
    return this.shifts;
  }

  private shotAt(w: number): number {
    const sign = this.way[w]![1];
    if (sign < 0) return 0;
    const span = this.spans[sign]!;
    return (this.shots[sign] ??= shiftToHold(this.view, [...this.keep, ...signingHandPoints(this.clip, this.skeleton, span.start, span.end)]));
  }
}
