/**
 * Trunk and limb symbols S36D–S37E → MPEG-4 BAP key frames (shoulder raise, torso lean, tilt, twist),
 * which the paper left for future work.
 *
 * Source: derived by the team from the ISWA 2010 base names (../shared/data/iswa_base_names_unicode.txt),
 * the valid fills and rotations (../shared/data/iswa2010_valid_fills_rotations.json), the glyphs of every
 * fill/rotation as the Sutton SignWriting font draws them (looked at, not copied), and the BAP joints and
 * sign conventions of ./bap.ts.
 *
 * Units: BAP values in 1e-5 rad (BAP file version 3.1), signs as in ./bap.ts: sternoclavicular abduct +
 * raises the outer end of the clavicle (shrug), sternoclavicular rotate + moves it backward (retraction);
 * spine tilt + bends forward, torsion + turns toward the humanoid's left, roll + leans toward the
 * humanoid's right; the same for HumanoidRoot 184–186 and sacroiliac 1–3.
 *
 * Choices:
 * - Torso lean, bend and twist are distributed over the lumbar and thoracic joints the avatars have:
 *   vl5, vl3, vl1, vt10, vt6 (SPINE_JOINTS). A straight lean spreads evenly; a curved bend and a twist
 *   weigh the upper joints more (SPINE_CURVED).
 * - Tilting the upper body from the hip joints (S375) rotates the HumanoidRoot (184–186) and counter-
 *   rotates the sacroiliac (1–3) by the same amount, so the pelvis-and-legs branch stays put while the
 *   spine branch (HumanoidRoot → vl5 → …) tilts about the hips.
 * - Shoulder symbols drive the sternoclavicular joints (24/25 abduct, 26/27 rotate); sideways movements of
 *   a shoulder lean the spine a little.
 *
 * Row format ({@link BodyRow}): base, ISWA name (Unicode 8, without "SIGNWRITING "), status, reading
 * (how fill and rotation are read, or why the symbol is not animated) and, for animated rows, `motion`:
 * the function of src/interpret/body-variants.ts that turns fill·16 + rotation into a list of key
 * frames, each a sparse BAP id → value map (that file holds the magnitudes, in the units above).
 * The rows were written out once from the builder code this file held before; the expanded variants
 * were checked to be identical for every base, fill and rotation.
 *
 * How fill and rotation are read (page right = signer's right, as for the hands):
 * - S36F/S370/S371: a bar (the shoulder line) with an arrow or a ball-and-stick at one end; rotations 0–7
 *   put it at the right end (right shoulder), 8–15 at the left end (mirrored direction); rotation turns the
 *   direction counter-clockwise in 45° steps from up (as all arrows). Wall plane: up/down/sideways; floor
 *   plane: page up = forward. Fill = repetition: 0 once, 1 twice, 2 back and forth, 3 three times,
 *   4 back and forth twice, 5 once (arrow alone).
 * - S36E stepped shoulder line: fill 0 both shoulders, 1 one shoulder raised, 2 one lowered, 3 one up and
 *   the other down, 4 small single marks; rotation 0–2 the right side / up form, 3–5 the left side / down
 *   form; 1, 4 draw the line slanting up to the right (trunk leaning left), 2, 5 slanting down (leaning right).
 */

export type BodyStatus = 'animated' | 'neutral' | 'not-animated';

/** The movement functions of src/interpret/body-variants.ts, one per animated base. */
export type BodyMotion =
  | 'shoulderLine'
  | 'shoulderPositions'
  | 'shoulderWall'
  | 'shoulderFloor'
  | 'shoulderTiltWaist'
  | 'torsoStretch'
  | 'torsoBend'
  | 'torsoTwist'
  | 'hipTilt';

interface RowHead {
  readonly base: number;
  readonly name: string;
  readonly reading: string;
}
export type BodyRow = (RowHead & { readonly status: 'animated'; readonly motion: BodyMotion }) | (RowHead & { readonly status: 'not-animated' });

/** BAP ids used here (names as in ./bap.ts). */
export const BODY_BAPS = {
  sacroiliacTilt: 1,
  sacroiliacTorsion: 2,
  sacroiliacRoll: 3,
  lSternoclavicularAbduct: 24,
  rSternoclavicularAbduct: 25,
  lSternoclavicularRotate: 26,
  rSternoclavicularRotate: 27,
  rootTurn: 184,
  rootRoll: 185,
  rootTilt: 186,
} as const;

/** Spine joints the torso symbols drive: [tilt, torsion, roll] BAP ids. */
export const SPINE_JOINTS = {
  vl5: { tilt: 122, torsion: 121, roll: 120 },
  vl3: { tilt: 116, torsion: 115, roll: 114 },
  vl1: { tilt: 110, torsion: 109, roll: 108 },
  vt10: { tilt: 101, torsion: 100, roll: 99 },
  vt6: { tilt: 89, torsion: 88, roll: 87 },
} as const;
export type SpineJoint = keyof typeof SPINE_JOINTS;
/** Weights of a straight lean: even over the joints. */
export const SPINE_EVEN: Readonly<Record<SpineJoint, number>> = { vl5: 0.2, vl3: 0.2, vl1: 0.2, vt10: 0.2, vt6: 0.2 };
/** Weights of a curved bend or a twist: more in the thoracic spine. */
export const SPINE_CURVED: Readonly<Record<SpineJoint, number>> = { vl5: 0.1, vl3: 0.15, vl1: 0.2, vt10: 0.25, vt6: 0.3 };

export const BODY_RANGE = { first: 0x36d, last: 0x37e } as const;

/** Every trunk and limb base S36D–S37E, in base order. */
export const BODY_ROWS: readonly BodyRow[] = [
  { base: 0x36d, name: 'SHOULDER HIP SPINE', status: 'animated', reading: 'shoulder line (fill 0), shoulders and hips (1), shoulders over level hips (2); rotation 0/2 level (neutral reference), 1 right side higher, 3 left side higher', motion: 'shoulderLine' },
  { base: 0x36e, name: 'SHOULDER HIP POSITIONS', status: 'animated', reading: 'stepped shoulder line: fill 0 both up/down, 1 one raised, 2 one lowered, 3 one up other down, 4 single marks; rotation 0–2 right/up forms, 3–5 left/down forms, slanted forms lean the trunk', motion: 'shoulderPositions' },
  { base: 0x36f, name: 'WALLPLANE SHOULDER HIP MOVE', status: 'animated', reading: 'a shoulder moves in the wall plane: rotation 0–7 right shoulder, 8–15 left, direction as arrows; fill = repetition', motion: 'shoulderWall' },
  { base: 0x370, name: 'FLOORPLANE SHOULDER HIP MOVE', status: 'animated', reading: 'a shoulder moves in the floor plane (forward/back, sideways): rotation 0–7 right shoulder, 8–15 left; fill = repetition', motion: 'shoulderFloor' },
  { base: 0x371, name: 'SHOULDER TILTING FROM WAIST', status: 'animated', reading: 'the trunk tilts from the waist, the marked shoulder moving in the ball’s direction: rotation 0–7 right shoulder, 8–15 left; fill = repetition', motion: 'shoulderTiltWaist' },
  { base: 0x372, name: 'TORSO-WALLPLANE STRAIGHT STRETCH', status: 'animated', reading: 'torso stretches up (extension, shoulders lift) or slumps down, or leans diagonally: fill 0/2 rotation 0 up, 1 up-left, 2 down, 3 up-right; fill 1/3 rotation 0 up and back, 1 down-right, 2 down and back, 3 down-left', motion: 'torsoStretch' },
  { base: 0x373, name: 'TORSO-WALLPLANE CURVED BEND', status: 'animated', reading: 'torso bends in a curve: rotation 0 left, 1 forward, 2 right, 3 backward; fill 1/3 bend and return; weighted to the thoracic spine', motion: 'torsoBend' },
  { base: 0x374, name: 'TORSO-FLOORPLANE TWISTING', status: 'animated', reading: 'torso twists: rotation 0 left, 1 left and back, 2 right, 3 right and back; fills 1/3 (arc behind the line) reverse the direction', motion: 'torsoTwist' },
  { base: 0x375, name: 'UPPER BODY TILTING FROM HIP JOINTS', status: 'animated', reading: 'upper body tilts from the hips (HumanoidRoot rotation countered at the sacroiliac): rotation = direction (page up = forward); fill = repetition', motion: 'hipTilt' },
  { base: 0x376, name: 'LIMB COMBINATION', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x377, name: 'LIMB LENGTH-1', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x378, name: 'LIMB LENGTH-2', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x379, name: 'LIMB LENGTH-3', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x37a, name: 'LIMB LENGTH-4', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x37b, name: 'LIMB LENGTH-5', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x37c, name: 'LIMB LENGTH-6', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x37d, name: 'LIMB LENGTH-7', status: 'not-animated', reading: 'limb symbols are the stick-figure segments of Sutton MovementWriting (dance and body-movement notation): they draw a limb segment with a length and an angle, not an articulation of sign language; signing arms and hands come from the hand and movement symbols' },
  { base: 0x37e, name: 'FINGER', status: 'not-animated', reading: 'the finger segment of the MovementWriting stick figure (as the limb symbols); sign-language fingers come from the handshape symbols' },
];
