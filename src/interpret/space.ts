// Signing space: where a symbol drawn at a place in the sign box is on the body. SignWriting places
// hands schematically around the head circle (when drawn) and around the sign's centre otherwise, so
// the mapping is relative: offsets from the head circle in head radii, read against the places of
// tables/body-places.ts on the avatar — the place a star touches (pagePlace) and the place a hand
// that does not touch is held off (handPlace) come from the same reading. With no head drawn, the
// hands are around the sign's centre in front of the chest.
import { jointIndex, type Skeleton } from '../kinematics/skeleton.ts';
import { add, distance, scale, unit, type Vec3 } from '../kinematics/vec.ts';
import type { HAnimJointName, HAnimSiteName } from '../../tables/hanim-joints.ts';
import { BODY_PLACE_ROWS, HEAD_RADIUS, PLACE_UNIT_ADA, type BodyPlaceRow } from '../../tables/body-places.ts';
import { GLYPH_SIZES_PACKED } from '../../tables/glyph-sizes.ts';
import type { SignSymbol } from '../notation/types.ts';
import { handPlane, pageAngle, pageVector } from './orientation.ts';

/** Symbol key without the S ('20500') → [width, height], FSW units, unpacked from 'KKKKKWWHH' entries. */
const GLYPH_SIZES: ReadonlyMap<string, readonly [number, number]> = new Map(
  GLYPH_SIZES_PACKED.flatMap((line) => line.split(' ')).map((e) => [e.slice(0, 5), [Number(e.slice(5, 7)), Number(e.slice(7, 9))]] as const),
);

/** The left twin of a place written on the signer's right (name, anchor and site r_ → l_, x negated). */
const mirrored = (r: BodyPlaceRow): BodyPlaceRow => ({
  ...r,
  name: r.name.replace(/^r_/, 'l_'),
  page: [-r.page[0], r.page[1]],
  anchor: r.anchor.replace(/^r_/, 'l_') as HAnimSiteName,
  ...(r.site ? { site: r.site.replace(/^r_/, 'l_') as HAnimSiteName } : {}),
  offset: [-r.offset[0], r.offset[1], r.offset[2]],
  normal: [-r.normal[0], r.normal[1], r.normal[2]],
});

/** Every place of tables/body-places.ts, left twins included. */
const BODY_PLACES: readonly BodyPlaceRow[] = BODY_PLACE_ROWS.flatMap((r) => (r.mirror ? [r, mirrored(r)] : [r]));

/** Glyph extents in FSW units for symbols the size table does not hold (the head circle, a typical
 * hand, anything else). */
export const GLYPH = { head: 36, hand: 28, other: 24 } as const;

/** Width and height of a symbol's glyph, FSW units (tables/glyph-sizes.ts, measured from the font). */
export function glyphSize(s: Pick<SignSymbol, 'base' | 'fill' | 'rotation'>): readonly [number, number] {
  const hex = s.base.toString(16);
  const isHand = s.base < 0x205;
  const size = GLYPH_SIZES.get(isHand ? `${hex}0${(s.rotation % 8).toString(16)}` : `${hex}${s.fill}${s.rotation.toString(16)}`);
  if (size) return size;
  const d = s.base === 0x2ff || s.base === 0x300 ? GLYPH.head : isHand ? GLYPH.hand : GLYPH.other;
  return [d, d];
}

/** The centre of a symbol's glyph on the page, FSW units. */
export function glyphCentre(s: SignSymbol): { x: number; y: number } {
  const [w, h] = glyphSize(s);
  return { x: s.x + w / 2, y: s.y + h / 2 };
}

/** A place on the body in the default pose: the point on the skin, its outward normal, and the joint
 * it moves with. */
export interface BodyPlace {
  row: BodyPlaceRow;
  at: Vec3;
  normal: Vec3;
  parent: number;
}

export interface BodyLandmarks {
  site: (name: HAnimSiteName) => Vec3 | undefined;
  /** Eye level centre of the face surface, chin, sternum, navel, shoulder width (m). */
  face: Vec3;
  chin: Vec3;
  sternum: Vec3;
  navel: Vec3;
  shoulderWidth: number;
  headHeight: number;
  /** How far the right hand reaches from its palm centre (the r_palm site) in the default pose,
   * metres: to the middle fingertip, to the wrist, and to its edges (half the index-to-little
   * knuckle span) — what the edges of a flat hand glyph stand for (handPlace). */
  hand: { tip: number; heel: number; edge: number };
  /** The places of tables/body-places.ts on this avatar, by name. */
  places: ReadonlyMap<string, BodyPlace>;
}

export function landmarks(skeleton: Skeleton): BodyLandmarks {
  const sites = new Map(skeleton.sites.map((s) => [s.name, s.position] as const));
  const parents = new Map(skeleton.sites.map((s) => [s.name, s.parent] as const));
  const get = (name: HAnimSiteName): Vec3 => {
    const p = sites.get(name);
    if (!p) throw new Error(`the avatar has no ${name} site`);
    return p;
  };
  const forehead = get('forehead');
  const nose = get('nose_tip');
  const chin = get('chin');
  const ls = get('l_shoulder_top');
  const rs = get('r_shoulder_top');
  const joint = (name: HAnimJointName): Vec3 => {
    const i = jointIndex(skeleton, name);
    if (i < 0) throw new Error(`the avatar has no ${name} joint`);
    return skeleton.joints[i]!.center;
  };
  const palm = get('r_palm');
  return {
    site: (name) => sites.get(name),
    face: [0, (forehead[1] + nose[1]) / 2, Math.max(forehead[2], nose[2] - 0.01)],
    chin,
    sternum: get('sternum'),
    navel: get('navel'),
    shoulderWidth: ls[0] - rs[0],
    headHeight: (forehead[1] - chin[1]) * 1.45,
    hand: { tip: distance(palm, get('r_middle_distal_tip')), heel: distance(palm, joint('r_wrist')), edge: distance(joint('r_index1'), joint('r_pinky1')) / 2 },
    places: bodyPlaces(get, parents, new Map(skeleton.sites.map((s) => [s.name as string, s] as const))),
  };
}

/** The table's places on an avatar: anchor site + offset scaled by the avatar's face height. */
function bodyPlaces(get: (name: HAnimSiteName) => Vec3, parents: ReadonlyMap<string, number>, own: ReadonlyMap<string, Skeleton['sites'][number]>): Map<string, BodyPlace> {
  const faceHeight = get('forehead')[1] - get('chin')[1];
  const k = faceHeight / PLACE_UNIT_ADA;
  const places = new Map<string, BodyPlace>();
  for (const row of BODY_PLACES) {
    const site = row.site ? own.get(row.site) : undefined;
    if (site) {
      places.set(row.name, { row, at: site.position, normal: unit(site.normal ?? [...row.normal]), parent: site.parent });
      continue;
    }
    const anchor = get(row.anchor);
    const parent = parents.get(row.anchor) ?? 0;
    places.set(row.name, { row, at: add(anchor, scale([...row.offset], PLACE_UNIT_ADA * k)), normal: unit([...row.normal]), parent });
  }
  return places;
}

/**
 * The place a contact drawn at page point `star` touches, read against the head circle (centre
 * `head`, radius `radius` FSW units). A star outside the rim at head height is on the rim (writers
 * draw it just outside so it does not cover the face); below the chin it is read as drawn (neck,
 * shoulders, trunk). `named`: places that a symbol of the sign names (ears, neck, hair), which are
 * chosen only then. The nearest place on the page wins.
 */
export function pagePlace(star: { x: number; y: number }, head: { x: number; y: number }, radius = HEAD_RADIUS, named: ReadonlySet<string> = new Set()): BodyPlaceRow {
  let u = (star.x - head.x) / radius;
  let v = (star.y - head.y) / radius;
  const r = Math.hypot(u, v);
  if (r > 1 && onRim(u, v)) {
    u /= r;
    v /= r;
  }
  let best = BODY_PLACES[0]!;
  let bestD = Infinity;
  for (const row of BODY_PLACES) {
    if (row.named && !named.has(row.name)) continue;
    const d = Math.hypot(row.page[0] - u, row.page[1] - v) - (named.has(row.name) ? 0.5 : 0);
    if (d < bestD) {
      bestD = d;
      best = row;
    }
  }
  return best;
}

/** A star outside the head circle is read on its rim down to this far below the head's centre and
 * this far beside it (head radii): just below the circle is the chin, beside it the cheek; further
 * out are the neck and shoulders. */
const RIM_BELOW = 1.6;
const RIM_BESIDE = 2.8;

/** The trunk place nearest a point in front of the body (for a contact with no head circle drawn:
 * the hand touches the trunk where it is written, `raise` metres higher). */
export function trunkPlaceNear(body: BodyLandmarks, at: Readonly<Vec3>, raise = TOUCH_RAISE): string {
  let best = 'chest';
  let bestD = Infinity;
  for (const name of TRUNK_PLACES) {
    const p = body.places.get(name);
    if (!p) continue;
    const d = Math.hypot(p.at[0] - at[0], p.at[1] - (at[1] + raise));
    if (d < bestD) {
      bestD = d;
      best = name;
    }
  }
  return best;
}

/** A hand drawn with no head circle stands in front of the lower chest (handPlace); one that
 * touches the trunk touches it this much higher, at the chest, unless written lower, metres. */
const TOUCH_RAISE = 0.08;

const TRUNK_PLACES = ['chest', 'r_chest', 'l_chest', 'stomach', 'r_stomach', 'l_stomach'] as const;

/** A hand that does not touch is held this far off the skin of the place it is written at, along
 * the skin's normal, metres: in front of (or beside) the face or trunk, never in it. */
export const OFF_SKIN = 0.05;

/**
 * Where the palm of a hand that does not touch is held, humanoid frame, metres. With a head circle it
 * is read like a contact star (pagePlace, in head radii from the circle's centre): beside the head
 * (down to the chin) the hand is at the face place nearest on the rim — writers push the hand out of
 * the circle — and off its skin; lower it is in front of the neck, shoulder, chest or stomach place
 * nearest where it is drawn, and as far out to the side as drawn. Beside the head its height is the
 * written height of the glyph's centre (writtenHeight); pushed out above the circle it is at the
 * forehead. A hand of the wall plane pushed out below the chin's height (under the circle or beside
 * and below it) is placed by the glyph's top edge, which faces the face (facingEdge): that edge is
 * read as a page point (at the chin, or higher on the face where the glyph overlaps the circle) and
 * the part of the hand drawn there — the fingertips of a hand drawn fingers up, a fist's knuckles —
 * is held at it (nearPart); other hands hold their palm centre where the glyph's centre is read,
 * as does a hand that touches (`byEdge` false: the star says where and with which part). Below the
 * rim the palm is the place's height moved by the written difference. Without a head the sign
 * centre is the neutral signing place in front of the lower chest and 1 FSW unit ≈ shoulder width / 70.
 * Example: ASL THANK YOU, S15a00 at 494x512 under S2ff00 at 482x483 → the fingertips between the
 * mouth and the chin, off the skin, the palm a hand's length lower.
 */
export function handPlace(body: BodyLandmarks, hand: SignSymbol, head: { x: number; y: number } | undefined, radius = HEAD_RADIUS, named: ReadonlySet<string> = new Set(), byEdge = true): Vec3 {
  const centre = glyphCentre(hand);
  if (!head) {
    const unit = body.shoulderWidth / 70;
    const neutral: Vec3 = [0, body.sternum[1] - 0.06, body.sternum[2] + 0.22];
    return [neutral[0] - (centre.x - 500) * unit, neutral[1] - (centre.y - 500) * unit, neutral[2]];
  }
  const edge = byEdge ? facingEdge(hand, head, radius) : undefined;
  if (!edge) return heldAt(body, centre, head, radius, named);
  const part = nearPart(body, hand, { x: edge.x - centre.x, y: centre.y - edge.y });
  const at = heldAt(body, edge, head, radius, named);
  return [at[0] - part[0], at[1] - part[1], at[2] - part[2]];
}

/** Where the part of a hand written at page point `page` is held (handPlace with a head circle). */
function heldAt(body: BodyLandmarks, page: { x: number; y: number }, head: { x: number; y: number }, radius: number, named: ReadonlySet<string>): Vec3 {
  const row = pagePlace(page, head, radius, named);
  const place = body.places.get(row.name);
  if (!place) throw new Error(`the avatar has no place ${row.name}`);
  const u = (page.x - head.x) / radius;
  const v = (page.y - head.y) / radius;
  const at = add(place.at, scale(place.normal, OFF_SKIN));
  if (onRim(u, v)) {
    // Pushed out above or below the circle, the hand is at the forehead or the chin; beside it, at
    // the height drawn.
    return [at[0], writtenHeight(body, Math.min(RIM_BOTTOM, Math.max(RIM_TOP, v))), at[2]];
  }
  // Below the rim the page is read as drawn from the place: out to the side beyond it by as much as
  // written (one head radius is half the head's height on the avatar), higher or lower by the written
  // heights' difference (a shoulder is drawn at the neck's level but sits lower).
  const x = at[0] - (u - row.page[0]) * (body.headHeight / 2);
  const y = place.at[1] + writtenHeight(body, v) - writtenHeight(body, row.page[1]);
  // Moved down from a shoulder the hand would be in the chest: it stays off the trunk in front.
  const trunk = body.places.get(trunkPlaceNear(body, [x, y, at[2]], 0))!;
  return [x, y, Math.max(at[2], trunk.at[2] + OFF_SKIN)];
}

/** The written heights a hand on the rim is held between: the forehead's and the chin's (head radii
 * below the circle's centre, tables/body-places.ts). */
const RIM_TOP = BODY_PLACE_ROWS.find((r) => r.name === 'forehead')!.page[1];
const RIM_BOTTOM = BODY_PLACE_ROWS.find((r) => r.name === 'chin')!.page[1];

/**
 * The middle of a hand glyph's top edge when the hand is pushed out below the chin's written height
 * (glyph centre outside the circle, on the rim — under it or beside it, not further down than the
 * rim reaches) and drawn in the wall plane, where the page's up is up on the body: that edge faces
 * the face and is what the writer put at it. Undefined otherwise: a floor-plane glyph's height on
 * the page is depth, a hand beside the face or above the circle is read at its centre.
 */
function facingEdge(hand: SignSymbol, head: { x: number; y: number }, radius: number): { x: number; y: number } | undefined {
  if (handPlane(hand.fill).plane !== 'wall') return undefined;
  const c = glyphCentre(hand);
  const u = (c.x - head.x) / radius;
  const v = (c.y - head.y) / radius;
  if (Math.hypot(u, v) <= 1 || !onRim(u, v) || v <= RIM_BOTTOM) return undefined;
  return { x: c.x, y: hand.y };
}

/** The flat hand glyph S15a00, fingers up (12 × 27 FSW units, tables/glyph-sizes.ts): its top edge
 * is the middle fingertip, its bottom the wrist, its sides the hand's edges (BodyLandmarks.hand). */
const FLAT_HAND = glyphSize({ base: 0x15a, fill: 0, rotation: 0 });

/**
 * The part of a wall-plane hand drawn at page offset `d` from its glyph's centre (FSW units, x to
 * the page's right, y up), from the palm centre, humanoid frame, metres: along the glyph's up (the
 * fingers) scaled so that the flat hand's top edge is the fingertips and its bottom the wrist, across
 * it so that its sides are the hand's edges — a fist's shorter glyph gives its knuckles.
 */
function nearPart(body: BodyLandmarks, hand: Pick<SignSymbol, 'rotation'>, d: { x: number; y: number }): Vec3 {
  const [ux, uy] = pageVector(pageAngle(hand.rotation).angle);
  const along = d.x * ux + d.y * uy;
  const across = d.x * uy - d.y * ux;
  const a = (along * (along > 0 ? body.hand.tip : body.hand.heel)) / (FLAT_HAND[1] / 2);
  const b = (across * body.hand.edge) / (FLAT_HAND[0] / 2);
  // Page right is the signer's right (−x), page up is up (+y).
  return [-(a * ux + b * uy), a * uy - b * ux, 0];
}

/** Whether a page point (head radii from the circle's centre) is read on the head's rim. */
function onRim(u: number, v: number): boolean {
  return Math.hypot(u, v) <= 1 || (v < RIM_BELOW && Math.abs(u) < RIM_BESIDE);
}

/**
 * The height on the avatar of page level `v` (head radii below the head circle's centre): linear
 * between the heights of the places drawn on the middle of the page (forehead, eyes, nose, mouth,
 * chin, neck, chest, stomach, waist — tables/body-places.ts), beyond them at the last step's scale.
 */
export function writtenHeight(body: BodyLandmarks, v: number): number {
  const ladder = LADDER.flatMap((name) => {
    const p = body.places.get(name);
    return p ? [[p.row.page[1], p.at[1]] as const] : [];
  });
  let i = 0;
  while (i < ladder.length - 2 && v > ladder[i + 1]![0]) i++;
  const [v0, y0] = ladder[i]!;
  const [v1, y1] = ladder[i + 1]!;
  return y0 + ((v - v0) / (v1 - v0)) * (y1 - y0);
}

/** The middle-of-the-page places, top to bottom, that give written heights. */
const LADDER = ['top_of_head', 'forehead', 'r_eye', 'nose', 'mouth', 'chin', 'neck', 'chest', 'stomach', 'waist'] as const;
