/**
 * Head and face symbols S2FF–S36C → MPEG-4 FAP key frames (and head BAPs), the lookup tables of the
 * paper's §2.3 ("the FAP key-frames are determined, based on the existing facial expression/animation
 * symbols, from predefined lookup tables for each symbol").
 *
 * Source: derived by the team from the ISWA 2010 base names (../shared/data/iswa_base_names_unicode.txt),
 * the ISWA 2010 valid fills and rotations (../shared/data/iswa2010_valid_fills_rotations.json), the
 * glyphs of every fill/rotation as drawn by the Sutton SignWriting font (looked at, not copied), and the
 * MPEG-4 FAP semantics of ./fap.ts. Magnitudes were sized against the avatars' FAP calibration
 * (public/avatars/*.json "faps": the FAP value at which a morph reaches full weight), so values stay
 * within what a face can do (eyelid fully closed ≈ 1024 IRISD, full smile ≈ 1000 MNS, full jaw ≈ 2300 MNS).
 *
 * Units: FAP values in the FAPU of ./fap.ts (IRISD, ES, ENS, MNS, MW; eyeball and tongue-roll angles in
 * AU = 1e-5 rad). BAP values (head and neck only, see HEAD_BAPS) in 1e-5 rad with the signs of ./bap.ts
 * (tilt + bends forward, torsion + turns to the humanoid's left, roll + leans to the humanoid's right).
 *
 * Row format ({@link FaceRow}): base, ISWA name (Unicode 8, without "SIGNWRITING "), status ('animated' |
 * 'neutral' | 'not-animated'), reading (how fill and rotation are read, or why the symbol is not
 * animated); a 'neutral' row lists the FAPs it drives explicitly to 0 (e.g. EYEBROWS STRAIGHT NEUTRAL: the
 * resting face, written on purpose; like any symbol it overrides an earlier symbol of the same sign on
 * those FAPs); an 'animated' row has a `motion` ({@link FaceMotion}): a kind and its literal key frames
 * or magnitudes. src/interpret/face-variants.ts expands each motion kind (one function each) into a
 * variant for every fill 0–5 and rotation 0–15, valid or not (fills/rotations ISWA does not define fall
 * back to the nearest defined reading): a list of key frames, each a sparse FAP id → value map and, for
 * head movements, a sparse BAP id → value map. One key frame is a held expression; several are a
 * movement (blink, gaze shift, nod …). To animate a face symbol differently, edit its row; a new way of
 * reading fill and rotation is a new kind there.
 *
 * The rows were written out once (values rounded as the variants round them) from the builder code this
 * file held before; the expanded variants were checked to be identical, fill by fill and rotation by
 * rotation, for every base.
 *
 * How fill and rotation are read (from the glyphs):
 * - Sides. Page right is the signer's right (SignWriting writes the face in the same expressive viewpoint
 *   as the hands). Eyebrows, breath, mouth corners/wrinkles, air (6 fills): 0 both (in a head circle),
 *   1 right, 2 left, 3 both (no circle), 4 right, 5 left. Eyes (5 fills): 0 both, 1 right, 2 left, 3 both
 *   without circle, 4 one eye without circle (which eye: from its x position, see `side: 'position'`).
 *   Cheeks, ears (5 fills): 0 both, 1 right, 2 left, 3 right, 4 left. Tense cheeks (4 fills): 0 both,
 *   1 right, 2 left, 3 one side by position. Other face parts: fill = drawing variant (with or without
 *   head circle, size), same movement.
 * - Directions. Rotation r = 0…7 turns the arrow counter-clockwise in 45° steps from straight up
 *   (0 up, 1 up-left, 2 left, 3 down-left, 4 down, 5 down-right, 6 right, 7 up-right); r = 8…15 are the
 *   mirror images (left ↔ right). Wall plane: up/down/left/right as drawn. Floor plane: page up = forward
 *   (away from the signer), page down = back toward the signer.
 * - Repetition of head movements (6 fills): 0 once, 1 twice, 2 back and forth, 3 three times, 4 back and
 *   forth twice, 5 once (arrow without head circle).
 */

/** A sparse FAP id → value map (or BAP id → value map). */
export type ParamFrame = Readonly<Record<number, number>>;

export type FaceStatus = 'animated' | 'neutral' | 'not-animated';

/** Which side each fill writes (see the header): 6 fills l/r/both, eyes, cheeks, tense cheeks. */
export type SideRule = 'lr6' | 'eyes5' | 'cheeks5' | 'tense4';

/** Repetition patterns: multipliers of the displacement, after the neutral start (shared with the
 * body symbols, whose fills count repetitions the same way). */
export const PATTERN = {
  once: [0, 1],
  twice: [0, 1, 0, 1],
  thrice: [0, 1, 0, 1, 0, 1],
  backForth: [0, 1, -1, 0],
  backForthTwice: [0, 1, -1, 1, -1, 0],
} as const;
export type Pattern = keyof typeof PATTERN;
/** The repetition each of the six fills of a movement symbol writes. */
export const REPEAT6: readonly Pattern[] = ['once', 'twice', 'backForth', 'thrice', 'backForthTwice', 'once'];

/** How an animated row moves; each kind is one function of src/interpret/face-variants.ts. */
export type FaceMotion =
  /** The same key frames for every fill and rotation. */
  | { readonly kind: 'still'; readonly frames: readonly ParamFrame[] }
  /** Key frames of paired face parts; the fill picks the side by `sides`. */
  | { readonly kind: 'sided'; readonly sides: SideRule; readonly frames: readonly ParamFrame[] }
  /** One frame, scaled by the fill pair (0–1 strong, 2–3 medium, 4–5 light). */
  | { readonly kind: 'breath'; readonly frame: ParamFrame }
  /** Head moves along the rotation's direction in a plane (HEAD_MOTION), fill = repetition (REPEAT6). */
  | { readonly kind: 'headStraight'; readonly plane: 'wall' | 'floor' }
  /** Head sways along a wall-plane arc; per rotation [dx, dy, bulge x, bulge y]. */
  | { readonly kind: 'headCurve'; readonly arcs: readonly (readonly [number, number, number, number])[] }
  | { readonly kind: 'headTilt' | 'headTurn' | 'headCircle' | 'faceTilt' }
  /** Face direction (nose up/down, turned); `tilting` adds a roll toward the turned side. */
  | { readonly kind: 'faceNose'; readonly tilting: boolean }
  | { readonly kind: 'gazeStraight'; readonly floor: boolean; readonly pattern: Pattern }
  | { readonly kind: 'gazeCurve' | 'jaw'; readonly floor: boolean }
  | { readonly kind: 'gazeCircle' | 'tongueLick' | 'tongueCheek' | 'tongueCentreOut' | 'tongueCentreIn' }
  /** Tongue at `rest`, its tip shifted (FAP 43) and raised (FAP 44) along the rotation's direction. */
  | { readonly kind: 'tongueToward'; readonly rest: ParamFrame; readonly shift: number; readonly raise: number };

interface RowHead {
  readonly base: number;
  readonly name: string;
  /** How fill and rotation are read; for 'not-animated', why. */
  readonly reading: string;
}
export type FaceRow =
  | (RowHead & { readonly status: 'animated'; readonly motion: FaceMotion })
  | (RowHead & { readonly status: 'neutral'; readonly faps: readonly number[] })
  | (RowHead & { readonly status: 'not-animated' });

/** Left/right FAP pairs (left id → right id); FAPs not listed are unpaired (jaw, mid lips, tongue, nose tip …). */
export const FAP_PAIRS: readonly (readonly [left: number, right: number])[] = [
  [6, 7], [8, 9], [10, 11], [12, 13], [19, 20], [21, 22], [23, 24], [25, 26], [27, 28], [29, 30],
  [31, 32], [33, 34], [35, 36], [37, 38], [39, 40], [41, 42], [53, 54], [55, 56], [57, 58], [59, 60],
  [61, 62], [65, 66], [67, 68],
];

/** The head and neck BAPs head symbols use (ids of ./bap.ts). */
export const HEAD_BAPS = {
  skullbaseRoll: 48,
  skullbaseTorsion: 49,
  skullbaseTilt: 50,
  vc4Roll: 60,
  vc4Torsion: 61,
  vc4Tilt: 62,
  vc7Roll: 69,
  vc7Tilt: 71,
} as const;

/** Head displacements, BAP id (HEAD_BAPS) → 1e-5 rad. */
export const HEAD_MOTION = {
  /** Wall plane: head moves up (chin up) / toward the signer's right (leans right). */
  wallUp: { 50: -15000, 62: -8000 },
  wallRight: { 48: 12000, 60: 6000 },
  /** Floor plane: head juts forward (neck forward, head counter-tilted) / shifts toward the signer's right. */
  floorForward: { 71: 12000, 50: -10000 },
  floorRight: { 69: 6000, 48: -5000 },
  /** Head turned toward the signer's right (torsion + turns left). */
  turnRight: { 49: -25000, 61: -10000 },
  /** Head tilted (rolled) toward the signer's right. */
  tiltRight: { 48: 15000, 60: 8000 },
  /** Nose up (head pitched back). */
  noseUp: { 50: -15000, 62: -6000 },
} as const satisfies Record<string, ParamFrame>;

/** Eye gaze displacements, FAP 23–26 → AU (1e-5 rad); yaw + = toward the face's left, pitch + = down. */
export const GAZE_MOTION = {
  up: { 25: -20000, 26: -20000 },
  right: { 23: -30000, 24: -30000 },
  /** Floor plane: gaze travels along the floor plane: forward ≈ level, back toward the signer = down. */
  floorForward: { 25: -10000, 26: -10000 },
  floorOffset: { 25: 14000, 26: 14000 },
} as const satisfies Record<string, ParamFrame>;

/** First and last base this table covers. */
export const FACE_RANGE = { first: 0x2ff, last: 0x36c } as const;

/** Every head & face base S2FF–S36C, in base order. */
export const FACE_ROWS: readonly FaceRow[] = [
  { base: 0x2ff, name: 'HEAD', status: 'not-animated', reading: 'the head circle is the reference the face symbols are drawn in and a location for hand placement; its fills/rotations mark parts of the outline, not a movement' },
  { base: 0x300, name: 'HEAD RIM', status: 'not-animated', reading: 'the head rim mark is a location on the head outline (rotation = where), for contacts and placement, not a movement' },
  { base: 0x301, name: 'HEAD MOVEMENT-WALLPLANE STRAIGHT', status: 'animated', reading: 'head moves in the wall plane (up = chin up, sideways = leans to that side) on skullbase + vc4; rotation = direction; fill: 0 once, 1 twice, 2 back and forth, 3 three times, 4 back and forth twice, 5 once', motion: { kind: 'headStraight', plane: 'wall' } },
  { base: 0x302, name: 'HEAD MOVEMENT-WALLPLANE TILT', status: 'animated', reading: 'head tilts (roll on skullbase + vc4); rotation 0 to the left, 1 to the right; fill 0 once, 1 twice, 2 three times, 3 from this side to the other, 4 back and forth, 5 once', motion: { kind: 'headTilt' } },
  { base: 0x303, name: 'HEAD MOVEMENT-FLOORPLANE STRAIGHT', status: 'animated', reading: 'head moves in the floor plane (forward = juts forward: vc7 forward, skullbase back; sideways = shifts: vc7 roll, skullbase counter-roll); rotation = direction; fill as S301', motion: { kind: 'headStraight', plane: 'floor' } },
  { base: 0x304, name: 'HEAD MOVEMENT-WALLPLANE CURVE', status: 'animated', reading: 'head sways along a wall-plane arc: rotation 0 over the top to the left, 1 under to the right, 2 over to the right, 3 under to the left; fill: head circle or not', motion: { kind: 'headCurve', arcs: [[-1, 0, 0, 0.6], [1, 0, 0, -0.6], [1, 0, 0, 0.6], [-1, 0, 0, -0.6]] } },
  { base: 0x305, name: 'HEAD MOVEMENT-FLOORPLANE CURVE', status: 'animated', reading: 'head turns (floor-plane arc, torsion on skullbase + vc4): rotation 0 to the left, 1 to the left and back, 2 to the right, 3 to the right and back; fill: head circle or not', motion: { kind: 'headTurn' } },
  { base: 0x306, name: 'HEAD MOVEMENT CIRCLE', status: 'animated', reading: 'head circles (floor plane): rotation 0 clockwise seen from above, 1 counter-clockwise, 2 and 3 the same twice; fill: head circle or not', motion: { kind: 'headCircle' } },
  { base: 0x307, name: 'FACE DIRECTION POSITION NOSE FORWARD TILTING', status: 'animated', reading: 'face tilted (held roll): rotation 0 to the left, 1 to the right; fills: drawing variants (in head, over a line, over the shoulder bar, without head)', motion: { kind: 'faceTilt' } },
  { base: 0x308, name: 'FACE DIRECTION POSITION NOSE UP OR DOWN', status: 'animated', reading: 'face direction: nose up/down/level, facing forward or turned (see faceNose); fill: head circle, bar, small', motion: { kind: 'faceNose', tilting: false } },
  { base: 0x309, name: 'FACE DIRECTION POSITION NOSE UP OR DOWN TILTING', status: 'animated', reading: 'face direction with tilt: as S308 plus a roll toward the turned side', motion: { kind: 'faceNose', tilting: true } },
  { base: 0x30a, name: 'EYEBROWS STRAIGHT UP', status: 'animated', reading: 'both/one eyebrow raised; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: 90, 32: 90, 33: 70, 34: 70, 35: 80, 36: 80 }] } },
  { base: 0x30b, name: 'EYEBROWS STRAIGHT NEUTRAL', status: 'neutral', reading: 'eyebrows in their neutral position; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', faps: [31, 32, 33, 34, 35, 36, 37, 38] },
  { base: 0x30c, name: 'EYEBROWS STRAIGHT DOWN', status: 'animated', reading: 'eyebrows lowered and drawn together; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: -80, 32: -80, 33: -70, 34: -70, 35: -60, 36: -60, 37: 30, 38: 30 }] } },
  { base: 0x30d, name: 'DREAMY EYEBROWS NEUTRAL DOWN', status: 'animated', reading: 'inner part neutral, outer part down (name: inner, outer); fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: 0, 32: 0, 33: -30, 34: -30, 35: -70, 36: -70 }] } },
  { base: 0x30e, name: 'DREAMY EYEBROWS DOWN NEUTRAL', status: 'animated', reading: 'inner part down, outer part neutral; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: -70, 32: -70, 33: -35, 34: -35, 35: 0, 36: 0, 37: 20, 38: 20 }] } },
  { base: 0x30f, name: 'DREAMY EYEBROWS UP NEUTRAL', status: 'animated', reading: 'inner part up, outer part neutral (worried/sad brows); fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: 90, 32: 90, 33: 45, 34: 45, 35: 0, 36: 0 }] } },
  { base: 0x310, name: 'DREAMY EYEBROWS NEUTRAL UP', status: 'animated', reading: 'inner part neutral, outer part up; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 31: 0, 32: 0, 33: 40, 34: 40, 35: 90, 36: 90 }] } },
  { base: 0x311, name: 'FOREHEAD NEUTRAL', status: 'neutral', reading: 'smooth forehead: eyebrows at rest; fill: head circle or not', faps: [31, 32, 33, 34, 35, 36] },
  { base: 0x312, name: 'FOREHEAD CONTACT', status: 'not-animated', reading: 'marks a touch on the forehead: a contact location for the hand (movement/contact interpreter), not a movement of the face' },
  { base: 0x313, name: 'FOREHEAD WRINKLED', status: 'animated', reading: 'wrinkled forehead: horizontal wrinkles come from raising the brows (FAP has no wrinkle parameter); fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 31: 70, 32: 70, 33: 60, 34: 60, 35: 50, 36: 50 }] } },
  { base: 0x314, name: 'EYES OPEN', status: 'neutral', reading: 'eyes open as at rest; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', faps: [19, 20, 21, 22] },
  { base: 0x315, name: 'EYES SQUEEZED', status: 'animated', reading: 'eyes squeezed shut; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 1024, 20: 1024, 21: 250, 22: 250, 37: 25, 38: 25 }] } },
  { base: 0x316, name: 'EYES CLOSED', status: 'animated', reading: 'eyes closed; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 1024, 20: 1024, 21: 60, 22: 60 }] } },
  { base: 0x317, name: 'EYE BLINK SINGLE', status: 'animated', reading: 'one blink: open → closed → open; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 0, 20: 0 }, { 19: 1024, 20: 1024 }, { 19: 0, 20: 0 }] } },
  { base: 0x318, name: 'EYE BLINK MULTIPLE', status: 'animated', reading: 'three blinks; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 0, 20: 0 }, { 19: 1024, 20: 1024 }, { 19: 0, 20: 0 }, { 19: 1024, 20: 1024 }, { 19: 0, 20: 0 }, { 19: 1024, 20: 1024 }, { 19: 0, 20: 0 }] } },
  { base: 0x319, name: 'EYES HALF OPEN', status: 'animated', reading: 'eyes half open (lids a little lowered); fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 450, 20: 450 }] } },
  { base: 0x31a, name: 'EYES WIDE OPEN', status: 'animated', reading: 'eyes wide open (upper lids raised); fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: -250, 20: -250 }] } },
  { base: 0x31b, name: 'EYES HALF CLOSED', status: 'animated', reading: 'eyes half closed (lids mostly lowered); fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 650, 20: 650, 21: 60, 22: 60 }] } },
  { base: 0x31c, name: 'EYES WIDENING MOVEMENT', status: 'animated', reading: 'eyes widen: neutral → wide; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 0, 20: 0 }, { 19: -250, 20: -250 }] } },
  { base: 0x31d, name: 'EYE WINK', status: 'animated', reading: 'wink (squeezed blink): open → squeezed shut → open; fill 0 both eyes as drawn; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 0, 20: 0, 21: 0, 22: 0 }, { 19: 1024, 20: 1024, 21: 200, 22: 200 }, { 19: 0, 20: 0, 21: 0, 22: 0 }] } },
  { base: 0x31e, name: 'EYELASHES UP', status: 'animated', reading: 'eyelashes up: eyes opened upward (lids raised, slight upward gaze); fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: -150, 20: -150, 25: -6000, 26: -6000 }] } },
  { base: 0x31f, name: 'EYELASHES DOWN', status: 'animated', reading: 'eyelashes down: lids lowered, looking down; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 600, 20: 600, 25: 15000, 26: 15000 }] } },
  { base: 0x320, name: 'EYELASHES FLUTTERING', status: 'animated', reading: 'eyelashes fluttering: quick small blinks; fill: 0 both, 1 right, 2 left, 3 both, 4 one eye (side from its x position)', motion: { kind: 'sided', sides: 'eyes5', frames: [{ 19: 0, 20: 0 }, { 19: 700, 20: 700 }, { 19: 0, 20: 0 }, { 19: 700, 20: 700 }, { 19: 0, 20: 0 }, { 19: 700, 20: 700 }, { 19: 0, 20: 0 }] } },
  { base: 0x321, name: 'EYEGAZE-WALLPLANE STRAIGHT', status: 'animated', reading: 'gaze moves in the wall plane; rotation = direction; fill: drawing variant (both eyes in a face, without face, one arrow, small arrow; the eyes move together)', motion: { kind: 'gazeStraight', floor: false, pattern: 'once' } },
  { base: 0x322, name: 'EYEGAZE-WALLPLANE STRAIGHT DOUBLE', status: 'animated', reading: 'gaze moves twice in the wall plane; rotation = direction; fill as S321', motion: { kind: 'gazeStraight', floor: false, pattern: 'twice' } },
  { base: 0x323, name: 'EYEGAZE-WALLPLANE STRAIGHT ALTERNATING', status: 'animated', reading: 'gaze alternates back and forth in the wall plane; rotation = first direction; fill as S321', motion: { kind: 'gazeStraight', floor: false, pattern: 'backForth' } },
  { base: 0x324, name: 'EYEGAZE-FLOORPLANE STRAIGHT', status: 'animated', reading: 'gaze moves in the floor plane (forward ≈ level into the distance, back toward the signer = down); rotation = direction; fill as S321', motion: { kind: 'gazeStraight', floor: true, pattern: 'once' } },
  { base: 0x325, name: 'EYEGAZE-FLOORPLANE STRAIGHT DOUBLE', status: 'animated', reading: 'gaze moves twice in the floor plane; fill as S321', motion: { kind: 'gazeStraight', floor: true, pattern: 'twice' } },
  { base: 0x326, name: 'EYEGAZE-FLOORPLANE STRAIGHT ALTERNATING', status: 'animated', reading: 'gaze alternates back and forth in the floor plane; fill as S321', motion: { kind: 'gazeStraight', floor: true, pattern: 'backForth' } },
  { base: 0x327, name: 'EYEGAZE-WALLPLANE CURVED', status: 'animated', reading: 'gaze sweeps along a wall-plane arc: chord in the rotation direction, bulging to its left (mirrored rotations: right); fill: drawing variant', motion: { kind: 'gazeCurve', floor: false } },
  { base: 0x328, name: 'EYEGAZE-FLOORPLANE CURVED', status: 'animated', reading: 'gaze sweeps along a floor-plane arc; as S327 in the floor plane', motion: { kind: 'gazeCurve', floor: true } },
  { base: 0x329, name: 'EYEGAZE-WALLPLANE CIRCLING', status: 'animated', reading: 'gaze circles once, starting toward the rotation direction; fill: drawing variant', motion: { kind: 'gazeCircle' } },
  { base: 0x32a, name: 'CHEEKS PUFFED', status: 'animated', reading: 'cheeks puffed out; fill: 0 both, 1 right, 2 left, 3 right, 4 left', motion: { kind: 'sided', sides: 'cheeks5', frames: [{ 16: 40, 17: 40, 39: 60, 40: 60 }] } },
  { base: 0x32b, name: 'CHEEKS NEUTRAL', status: 'neutral', reading: 'cheeks at rest; fill: 0 both, 1 right, 2 left, 3 right, 4 left', faps: [39, 40, 41, 42] },
  { base: 0x32c, name: 'CHEEKS SUCKED', status: 'animated', reading: 'cheeks sucked in (negative puff, mouth corners drawn in); fill: 0 both, 1 right, 2 left, 3 right, 4 left', motion: { kind: 'sided', sides: 'cheeks5', frames: [{ 6: -30, 7: -30, 39: -40, 40: -40 }] } },
  { base: 0x32d, name: 'TENSE CHEEKS HIGH', status: 'animated', reading: 'tense cheeks high: cheeks lifted (no wrinkle FAP exists; lift stands in); fill: 0 both, 1 right, 2 left, 3 one side by position', motion: { kind: 'sided', sides: 'tense4', frames: [{ 41: 150, 42: 150 }] } },
  { base: 0x32e, name: 'TENSE CHEEKS MIDDLE', status: 'animated', reading: 'tense cheeks middle: cheeks lifted a little, mouth corners pulled back; fill as S32D', motion: { kind: 'sided', sides: 'tense4', frames: [{ 6: 40, 7: 40, 41: 80, 42: 80 }] } },
  { base: 0x32f, name: 'TENSE CHEEKS LOW', status: 'animated', reading: 'tense cheeks low: mouth corners pulled out and down; fill as S32D', motion: { kind: 'sided', sides: 'tense4', frames: [{ 6: 50, 7: 50, 12: -80, 13: -80 }] } },
  { base: 0x330, name: 'EARS', status: 'not-animated', reading: 'the ears symbol marks the ears as a place (contact/location); MPEG-4 ear FAPs 65–68 would wiggle the ears, which signing does not do' },
  { base: 0x331, name: 'NOSE NEUTRAL', status: 'neutral', reading: 'nose at rest; fill: head circle or not', faps: [61, 62, 63, 64] },
  { base: 0x332, name: 'NOSE CONTACT', status: 'not-animated', reading: 'marks a touch on the nose: a contact location for the hand, not a movement of the face' },
  { base: 0x333, name: 'NOSE WRINKLES', status: 'animated', reading: 'nose wrinkled: nostrils widened and nose raised, cheeks lifted; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 41: 60, 42: 60, 61: 25, 62: 25, 63: 15 }] } },
  { base: 0x334, name: 'NOSE WIGGLES', status: 'animated', reading: 'nose wiggles: raised and bent from side to side, nostrils in turn; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 61: 0, 62: 0, 63: 0, 64: 0 }, { 61: 30, 62: 0, 63: 12, 64: 10 }, { 61: 0, 62: 30, 63: 0, 64: -10 }, { 61: 30, 62: 0, 63: 12, 64: 10 }, { 61: 0, 62: 0, 63: 0, 64: 0 }] } },
  { base: 0x335, name: 'AIR BLOWING OUT', status: 'animated', reading: 'air blown out: lips rounded and pushed, slightly open, cheeks a little puffed; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left (side of the mouth)', motion: { kind: 'sided', sides: 'lr6', frames: [{ 3: 120, 6: -50, 7: -50, 16: 200, 17: 200, 39: 20, 40: 20 }] } },
  { base: 0x336, name: 'AIR SUCKING IN', status: 'animated', reading: 'air sucked in: rounded lips, cheeks drawn in; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 3: 80, 6: -60, 7: -60, 16: 150, 17: 150, 39: -30, 40: -30 }] } },
  { base: 0x337, name: 'AIR BLOW SMALL ROTATIONS', status: 'animated', reading: 'air blown out in small puffs; rotation (direction of the air) is not representable by FAPs; fill: drawing variant', motion: { kind: 'still', frames: [{ 3: 0, 6: 0, 7: 0, 16: 0, 17: 0, 39: 0, 40: 0 }, { 3: 120, 6: -50, 7: -50, 16: 200, 17: 200, 39: 20, 40: 20 }, { 3: 48, 6: -20, 7: -20, 16: 80, 17: 80, 39: 8, 40: 8 }, { 3: 120, 6: -50, 7: -50, 16: 200, 17: 200, 39: 20, 40: 20 }, { 3: 48, 6: -20, 7: -20, 16: 80, 17: 80, 39: 8, 40: 8 }, { 3: 120, 6: -50, 7: -50, 16: 200, 17: 200, 39: 20, 40: 20 }] } },
  { base: 0x338, name: 'AIR SUCK SMALL ROTATIONS', status: 'animated', reading: 'air sucked in small puffs; rotation not representable by FAPs; fill: drawing variant', motion: { kind: 'still', frames: [{ 3: 0, 6: 0, 7: 0, 16: 0, 17: 0, 39: 0, 40: 0 }, { 3: 80, 6: -60, 7: -60, 16: 150, 17: 150, 39: -30, 40: -30 }, { 3: 32, 6: -24, 7: -24, 16: 60, 17: 60, 39: -12, 40: -12 }, { 3: 80, 6: -60, 7: -60, 16: 150, 17: 150, 39: -30, 40: -30 }, { 3: 32, 6: -24, 7: -24, 16: 60, 17: 60, 39: -12, 40: -12 }, { 3: 80, 6: -60, 7: -60, 16: 150, 17: 150, 39: -30, 40: -30 }] } },
  { base: 0x339, name: 'BREATH INHALE', status: 'animated', reading: 'inhale: lips part, nostrils widen; fill pairs 0–1, 2–3, 4–5 = strong, medium, light', motion: { kind: 'breath', frame: { 3: 150, 5: -40, 61: 15, 62: 15 } } },
  { base: 0x33a, name: 'BREATH EXHALE', status: 'animated', reading: 'exhale: lips pushed a little, slightly open, cheeks a little puffed; fill pairs = strength', motion: { kind: 'breath', frame: { 3: 100, 16: 120, 17: 120, 39: 15, 40: 15 } } },
  { base: 0x33b, name: 'MOUTH CLOSED NEUTRAL', status: 'neutral', reading: 'mouth closed at rest; fill: head circle or not', faps: [3, 4, 5, 6, 7, 12, 13, 16, 17] },
  { base: 0x33c, name: 'MOUTH CLOSED FORWARD', status: 'animated', reading: 'closed lips pushed forward; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: -40, 7: -40, 16: 250, 17: 250 }] } },
  { base: 0x33d, name: 'MOUTH CLOSED CONTACT', status: 'neutral', reading: 'closed mouth; the contact star is for the hand touching the mouth (contact interpreter)', faps: [3, 4, 5, 6, 7, 16, 17] },
  { base: 0x33e, name: 'MOUTH SMILE', status: 'animated', reading: 'smile: corners raised and stretched; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: 40, 7: 40, 12: 450, 13: 450, 53: 40, 54: 40, 59: 400, 60: 400 }] } },
  { base: 0x33f, name: 'MOUTH SMILE WRINKLED', status: 'animated', reading: 'wrinkled smile: smile with lifted cheeks; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: 40, 7: 40, 12: 450, 13: 450, 21: 60, 22: 60, 41: 90, 42: 90, 53: 40, 54: 40, 59: 400, 60: 400, 61: 15, 62: 15 }] } },
  { base: 0x340, name: 'MOUTH SMILE OPEN', status: 'animated', reading: 'open smile: smile, jaw open, teeth shown; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 350, 4: -60, 5: -80, 6: 40, 7: 40, 12: 450, 13: 450, 53: 40, 54: 40, 59: 400, 60: 400 }] } },
  { base: 0x341, name: 'MOUTH FROWN', status: 'animated', reading: 'frown: corners down, chin raised; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 12: -250, 13: -250, 18: 80, 59: -250, 60: -250 }] } },
  { base: 0x342, name: 'MOUTH FROWN WRINKLED', status: 'animated', reading: 'wrinkled frown: frown with lower lip pushed up; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 5: 60, 12: -250, 13: -250, 18: 150, 59: -250, 60: -250 }] } },
  { base: 0x343, name: 'MOUTH FROWN OPEN', status: 'animated', reading: 'open frown: frown with jaw open; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 300, 5: -80, 12: -250, 13: -250, 18: 80, 59: -250, 60: -250 }] } },
  { base: 0x344, name: 'MOUTH OPEN CIRCLE', status: 'animated', reading: 'mouth open in a small circle: rounded lips; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 450, 6: -60, 7: -60, 16: 100, 17: 100, 53: -60, 54: -60 }] } },
  { base: 0x345, name: 'MOUTH OPEN FORWARD', status: 'animated', reading: 'mouth open, lips pushed forward; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 350, 6: -70, 7: -70, 16: 250, 17: 250 }] } },
  { base: 0x346, name: 'MOUTH OPEN WRINKLED', status: 'animated', reading: 'mouth open, wrinkled (grimace: lips drawn back, nose and cheeks lifted); fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 400, 4: -120, 5: -100, 41: 90, 42: 90, 61: 15, 62: 15 }] } },
  { base: 0x347, name: 'MOUTH OPEN OVAL', status: 'animated', reading: 'mouth open oval; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 650, 6: -30, 7: -30 }] } },
  { base: 0x348, name: 'MOUTH OPEN OVAL WRINKLED', status: 'animated', reading: 'mouth open oval, wrinkled; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 650, 4: -80, 6: -30, 7: -30, 41: 90, 42: 90, 61: 15, 62: 15 }] } },
  { base: 0x349, name: 'MOUTH OPEN OVAL YAWN', status: 'animated', reading: 'yawn (oval, wide open); fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 1300, 4: -80, 6: -40, 7: -40 }] } },
  { base: 0x34a, name: 'MOUTH OPEN RECTANGLE', status: 'animated', reading: 'mouth open rectangle: lips drawn back from the teeth; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 550, 4: -150, 5: -150, 6: 60, 7: 60 }] } },
  { base: 0x34b, name: 'MOUTH OPEN RECTANGLE WRINKLED', status: 'animated', reading: 'mouth open rectangle, wrinkled; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 550, 4: -150, 5: -150, 6: 60, 7: 60, 41: 90, 42: 90, 61: 15, 62: 15 }] } },
  { base: 0x34c, name: 'MOUTH OPEN RECTANGLE YAWN', status: 'animated', reading: 'yawn (rectangle, wide open, lips drawn back); fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 1300, 4: -150, 5: -150, 6: 70, 7: 70 }] } },
  { base: 0x34d, name: 'MOUTH KISS', status: 'animated', reading: 'kiss: lips pursed and pushed; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: -90, 7: -90, 16: 350, 17: 350, 53: -90, 54: -90 }] } },
  { base: 0x34e, name: 'MOUTH KISS FORWARD', status: 'animated', reading: 'kiss forward: lips pushed further, jaw a little forward; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: -100, 7: -100, 14: 60, 16: 500, 17: 500, 53: -90, 54: -90 }] } },
  { base: 0x34f, name: 'MOUTH KISS WRINKLED', status: 'animated', reading: 'wrinkled kiss: pursed lips, chin raised, cheeks lifted; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 6: -90, 7: -90, 16: 350, 17: 350, 18: 120, 41: 50, 42: 50, 53: -90, 54: -90 }] } },
  { base: 0x350, name: 'MOUTH TENSE', status: 'animated', reading: 'tense mouth: lips pressed and stretched, chin raised; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 40, 5: 40, 6: 50, 7: 50, 18: 60 }] } },
  { base: 0x351, name: 'MOUTH TENSE FORWARD', status: 'animated', reading: 'tense mouth pushed forward; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 40, 5: 40, 16: 150, 17: 150, 18: 80 }] } },
  { base: 0x352, name: 'MOUTH TENSE SUCKED', status: 'animated', reading: 'tense mouth, lips sucked in; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 250, 5: 200, 16: -100, 17: -150 }] } },
  { base: 0x353, name: 'LIPS PRESSED TOGETHER', status: 'animated', reading: 'lips pressed together; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 60, 5: 80, 6: 30, 7: 30, 18: 60 }] } },
  { base: 0x354, name: 'LIP LOWER OVER UPPER', status: 'animated', reading: 'lower lip pushed up over the upper; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 50, 5: 200, 16: 200, 18: 150 }] } },
  { base: 0x355, name: 'LIP UPPER OVER LOWER', status: 'animated', reading: 'upper lip pulled down over the lower; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 4: 200, 5: -50, 16: -80, 17: 200 }] } },
  { base: 0x356, name: 'MOUTH CORNERS', status: 'animated', reading: 'mouth corners pulled back (tense corners); fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 6: 70, 7: 70, 12: 60, 13: 60 }] } },
  { base: 0x357, name: 'MOUTH WRINKLES SINGLE', status: 'animated', reading: 'wrinkle beside the mouth corner: corner and cheek lifted (no wrinkle FAP exists; lift stands in); fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 6: 40, 7: 40, 12: 120, 13: 120, 41: 70, 42: 70 }] } },
  { base: 0x358, name: 'MOUTH WRINKLES DOUBLE', status: 'animated', reading: 'double wrinkles beside the mouth corner: stronger corner and cheek lift; fill: 0 both, 1 right, 2 left, 3 both, 4 right, 5 left', motion: { kind: 'sided', sides: 'lr6', frames: [{ 6: 50, 7: 50, 12: 180, 13: 180, 41: 120, 42: 120 }] } },
  { base: 0x359, name: 'TONGUE STICKING OUT FAR', status: 'animated', reading: 'tongue sticks out far; rotation = where the tip points (up toward the nose, down toward the chin, to a side); fill: head circle or not', motion: { kind: 'tongueToward', rest: { 3: 300, 45: 600 }, shift: 150, raise: 250 } },
  { base: 0x35a, name: 'TONGUE LICKING LIPS', status: 'animated', reading: 'tongue licks the lips: rotation = place (0 upper lip, 2 left corner, 4 lower lip, 6 right corner, odd = between); the tip slides along the lip; fill: head circle or not', motion: { kind: 'tongueLick' } },
  { base: 0x35b, name: 'TONGUE TIP BETWEEN LIPS', status: 'animated', reading: 'tongue tip between the lips; rotation = direction of the tip; fill: head circle or not', motion: { kind: 'tongueToward', rest: { 3: 60, 45: 120 }, shift: 120, raise: 80 } },
  { base: 0x35c, name: 'TONGUE TIP TOUCHING INSIDE MOUTH', status: 'animated', reading: 'tongue tip touches the inside of the mouth; rotation = where (up = palate, sides = inside the cheeks); fill: head circle or not', motion: { kind: 'tongueToward', rest: { 3: 80, 44: 120, 46: 80 }, shift: 250, raise: 100 } },
  { base: 0x35d, name: 'TONGUE INSIDE MOUTH RELAXED', status: 'animated', reading: 'tongue relaxed inside the open mouth; rotation = slight direction of the tongue; fill: head circle or not', motion: { kind: 'tongueToward', rest: { 3: 120, 44: -50, 46: -50 }, shift: 80, raise: 40 } },
  { base: 0x35e, name: 'TONGUE MOVES AGAINST CHEEK', status: 'animated', reading: 'tongue pushes the cheek out and moves in it (see tongueCheek for the rotations)', motion: { kind: 'tongueCheek' } },
  { base: 0x35f, name: 'TONGUE CENTRE STICKING OUT', status: 'animated', reading: 'tongue centre sticks out; fill 0/3 held, 1/4 (zigzags at the sides) wiggles side to side, 2/5 (zigzag above) vibrates with the lips (raspberry)', motion: { kind: 'tongueCentreOut' } },
  { base: 0x360, name: 'TONGUE CENTRE INSIDE MOUTH', status: 'animated', reading: 'tongue centre inside the mouth; fill 0/2 held, 1/3 (zigzags) moves side to side', motion: { kind: 'tongueCentreIn' } },
  { base: 0x361, name: 'TEETH', status: 'animated', reading: 'teeth shown: lips parted; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 60, 4: -100, 5: -100 }] } },
  { base: 0x362, name: 'TEETH MOVEMENT', status: 'animated', reading: 'teeth move (chatter/grind): jaw opens and closes a little, lips parted; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 80, 4: -100, 5: -100 }, { 3: 210, 4: -100, 5: -100 }, { 3: 80, 4: -100, 5: -100 }, { 3: 210, 4: -100, 5: -100 }, { 3: 80, 4: -100, 5: -100 }] } },
  { base: 0x363, name: 'TEETH ON TONGUE', status: 'animated', reading: 'teeth on the tongue (tongue bitten): tip out a little between the teeth; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 120, 4: -60, 5: -60, 45: 150 }] } },
  { base: 0x364, name: 'TEETH ON TONGUE MOVEMENT', status: 'animated', reading: 'teeth move on the tongue: repeated bite; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 320, 4: -60, 5: -60, 45: 250 }, { 3: 120, 4: -60, 5: -60, 45: 150 }, { 3: 320, 4: -60, 5: -60, 45: 250 }, { 3: 120, 4: -60, 5: -60, 45: 150 }, { 3: 320, 4: -60, 5: -60, 45: 250 }] } },
  { base: 0x365, name: 'TEETH ON LIPS', status: 'animated', reading: 'teeth on the lower lip ("f" shape): lower lip tucked under the upper teeth; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 60, 4: -120, 5: 150, 16: -80 }] } },
  { base: 0x366, name: 'TEETH ON LIPS MOVEMENT', status: 'animated', reading: 'teeth move on the lip: repeated; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 180, 4: -120, 5: 190, 16: -80 }, { 3: 60, 4: -120, 5: 150, 16: -80 }, { 3: 180, 4: -120, 5: 190, 16: -80 }, { 3: 60, 4: -120, 5: 150, 16: -80 }, { 3: 180, 4: -120, 5: 190, 16: -80 }] } },
  { base: 0x367, name: 'TEETH BITE LIPS', status: 'animated', reading: 'teeth bite the lower lip hard; fill: drawing variant (head circle or not), same expression', motion: { kind: 'still', frames: [{ 3: 80, 4: -150, 5: 180, 16: -100 }] } },
  { base: 0x368, name: 'MOVEMENT-WALLPLANE JAW', status: 'animated', reading: 'jaw moves in the wall plane: down opens (FAP 3), up closes from open, sideways shifts (FAP 15); rotation = direction; fill: drawing variant', motion: { kind: 'jaw', floor: false } },
  { base: 0x369, name: 'MOVEMENT-FLOORPLANE JAW', status: 'animated', reading: 'jaw moves in the floor plane: forward thrusts (FAP 14), back retracts from thrust, sideways shifts; rotation = direction; fill: drawing variant', motion: { kind: 'jaw', floor: true } },
  { base: 0x36a, name: 'NECK', status: 'not-animated', reading: 'the neck symbol is a place (neck outline, with marks for a point on the neck) for contacts and hand placement; neck movement is written with head movement symbols' },
  { base: 0x36b, name: 'HAIR', status: 'not-animated', reading: 'hair is a location on the head for contacts and placement; no FAP or BAP moves hair' },
  { base: 0x36c, name: 'EXCITEMENT', status: 'animated', reading: 'excitement (drawn around the head): an animated, heightened face — eyes wide, brows raised, pulsing; fill: drawing variant', motion: { kind: 'still', frames: [{ 19: 0, 20: 0, 31: 0, 32: 0, 35: 0, 36: 0 }, { 19: -180, 20: -180, 31: 60, 32: 60, 35: 60, 36: 60 }, { 19: -100, 20: -100, 31: 35, 32: 35, 35: 35, 36: 35 }, { 19: -180, 20: -180, 31: 60, 32: 60, 35: 60, 36: 60 }] } },
];
