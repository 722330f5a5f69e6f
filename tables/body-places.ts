/**
 * Places on the body that SignWriting writes, and where each is on the page around the head circle.
 *
 * Source: written by the team from how the SignPuddle ASL dictionary (../shared/data/sgn4.spml) draws
 * contacts — the contact star sits on the place touched, inside the head circle or just outside its
 * rim (ASL FATHER, entry 113: star above the circle = forehead; MOTHER 733: below it = chin; HOME
 * 1105: at the right rim, mid height = cheek; KNOW 702, THINK 205: upper right rim = forehead side
 * and temple; DEAF 2260: right rim = cheek by the ear, lower right = mouth corner) — and from the
 * face parts the head symbols draw in the circle (eyes, nose, mouth, ears, neck). Body positions are
 * measured on the bundled avatar ada (src/kinematics/default-skeleton.ts) from its landmark sites and scaled
 * to another avatar by its face height (forehead to chin). docs/signwriting-conventions.md gives the
 * readings where the writing is ambiguous.
 *
 * Row format ({@link BodyPlaceRow}): name; `page` [u, v] = where the place is drawn relative to the
 * head circle's centre, in head-circle radii (18 FSW units), u toward page right (the signer's
 * right), v down the page; `anchor` = the avatar site the place is measured from; `offset` [x, y, z]
 * = place − anchor on ada in face heights (ada's face height, forehead to chin, is 0.1335 m), humanoid
 * frame (+x the signer's left, +y up, +z forward); `normal` = outward skin normal on ada, humanoid
 * frame (unnormalised). Rows are written for the middle or the signer's RIGHT side; `mirror: true`
 * stands for the left twin too (x of page, offset and normal negated, name prefix r_ → l_; added by
 * src/interpret/space.ts); `site` = the avatar's own skin site for this place where it has one (its
 * measured position and normal then replace anchor, offset and normal); `extent` = radius
 * of the skin area the place names, metres (trunk and shoulder places; face places are points).
 */
import type { HAnimSiteName } from './hanim-joints.ts';

export interface BodyPlaceRow {
  readonly name: string;
  readonly page: readonly [number, number];
  readonly anchor: HAnimSiteName;
  readonly offset: readonly [number, number, number];
  readonly normal: readonly [number, number, number];
  readonly mirror?: boolean;
  /** The avatar site (tables/hanim-joints.ts HANIM_SITES, measured on the skin with its normal)
   * that is this place: used where the avatar has it, the anchor and offset otherwise. */
  readonly site?: HAnimSiteName;
  /** Radius of the area the place names on the skin, metres (0: a point): the writing puts a star on
   * "the chest", not on one spot of it, so a touch anywhere within it is at the place. */
  readonly extent?: number;
  /** Only chosen when a symbol of the sign names it (ears S330, neck S36A, hair S36B …), not from
   * the star's position alone. */
  readonly named?: boolean;
}

/** The places, middle and signer's right; src/interpret/space.ts adds the left twins of `mirror` rows. */
export const BODY_PLACE_ROWS: readonly BodyPlaceRow[] = [
  // Head and face, inside the circle or on its rim.
  { name: 'forehead', page: [0, -0.6], anchor: 'forehead', offset: [0, 0, 0], normal: [0, 0.25, 1], site: 'forehead' },
  { name: 'r_forehead', page: [0.5, -0.6], anchor: 'forehead', offset: [-0.34, -0.02, -0.09], normal: [-0.35, 0.2, 1] },
  { name: 'r_temple', page: [0.8, -0.55], anchor: 'forehead', offset: [-0.5, -0.22, -0.32], normal: [-1, 0, 0.7], mirror: true, site: 'r_temple' },
  { name: 'r_eye', page: [0.35, -0.15], anchor: 'nose_tip', offset: [-0.22, 0.24, -0.22], normal: [0, 0, 1], mirror: true, site: 'r_eye' },
  { name: 'nose', page: [0, 0.1], anchor: 'nose_tip', offset: [0, 0, 0], normal: [0, 0, 1], site: 'nose_tip' },
  { name: 'r_cheek', page: [0.9, 0.05], anchor: 'r_cheek', offset: [-0.08, -0.04, -0.06], normal: [-0.6, 0, 0.8], mirror: true },
  { name: 'mouth', page: [0, 0.5], anchor: 'mouth', offset: [0, 0, 0], normal: [0, 0, 1], site: 'mouth' },
  { name: 'r_mouth_corner', page: [0.35, 0.55], anchor: 'mouth', offset: [-0.19, -0.02, -0.08], normal: [-0.3, 0, 1], mirror: true, site: 'r_mouth_corner' },
  { name: 'r_jaw', page: [0.7, 0.7], anchor: 'chin', offset: [-0.42, 0.2, -0.3], normal: [-0.7, -0.2, 0.7], mirror: true },
  { name: 'chin', page: [0, 0.9], anchor: 'chin', offset: [0, 0, 0], normal: [0, -0.35, 1], site: 'chin' },
  { name: 'r_ear', page: [1.05, -0.1], anchor: 'r_cheek', offset: [-0.25, 0.04, -0.64], normal: [-1, 0, 0], mirror: true, named: true, site: 'r_tragion' },
  { name: 'top_of_head', page: [0, -1.1], anchor: 'forehead', offset: [0, 0.35, -0.7], normal: [0, 1, 0], named: true, site: 'skull_vertex' },
  // Neck and trunk, below the circle.
  { name: 'neck', page: [0, 1.9], anchor: 'chin', offset: [0, -0.45, -0.5], normal: [0, 0, 1], site: 'throat' },
  { name: 'r_shoulder', page: [2.2, 1.9], anchor: 'r_shoulder_top', offset: [0, -0.12, 0.4], normal: [0, 0.5, 0.85], mirror: true, extent: 0.02 },
  { name: 'chest', page: [0, 2.5], anchor: 'sternum', offset: [0, 0.1, 0], normal: [0, 0, 1], extent: 0.04 },
  { name: 'r_chest', page: [0.9, 2.4], anchor: 'sternum', offset: [-0.6, 0.15, -0.08], normal: [-0.2, 0, 1], mirror: true, extent: 0.04 },
  { name: 'stomach', page: [0, 3.6], anchor: 'navel', offset: [0, 0.75, 0.05], normal: [0, 0, 1], extent: 0.04, site: 'stomach' },
  { name: 'r_stomach', page: [0.9, 3.6], anchor: 'navel', offset: [-0.6, 0.75, -0.05], normal: [-0.25, 0, 1], mirror: true, extent: 0.04 },
  { name: 'waist', page: [0, 4.5], anchor: 'navel', offset: [0, 0, 0], normal: [0, 0, 1], extent: 0.04 },
];


/** Face height of ada (forehead to chin site), metres: the unit of `offset`. */
export const PLACE_UNIT_ADA = 0.1335;

/** Head-circle radius, FSW units (the S2FF glyph is 36 × 35). */
export const HEAD_RADIUS = 18;

/**
 * Head and body symbols that are places, not movements: base → the place (or places, by side) they
 * name. 'head' = the head circle itself (the reference the other places are read against).
 * Source: the ISWA 2010 names (../shared/data/iswa_base_names_unicode.txt).
 */
export const PLACE_SYMBOLS: ReadonlyMap<number, { readonly what: string; readonly places: readonly string[] }> = new Map([
  [0x2ff, { what: 'HEAD: the head circle, the reference for places on the head and body', places: [] }],
  [0x300, { what: 'HEAD RIM: the head outline, the reference for places on the head and body', places: [] }],
  [0x312, { what: 'FOREHEAD CONTACT', places: ['forehead'] }],
  [0x330, { what: 'EARS', places: ['r_ear', 'l_ear'] }],
  [0x332, { what: 'NOSE CONTACT', places: ['nose'] }],
  [0x36a, { what: 'NECK', places: ['neck'] }],
  [0x36b, { what: 'HAIR', places: ['top_of_head'] }],
]);

/** LIMB COMBINATION, LIMB LENGTH-1 … 7, FINGER (S376–S37E): arm segments drawn on the page; a contact
 * drawn on one is a contact with that arm (the other hand's forearm). */
export const LIMB_RANGE = { first: 0x376, last: 0x37e } as const;
