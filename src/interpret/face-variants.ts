// The face table's rows (tables/face-symbols.ts) expanded to a variant for every fill and rotation:
// one function per motion kind, run once at module load.
import { FAPS } from '../../tables/fap.ts';
import {
  FACE_ROWS,
  FAP_PAIRS,
  GAZE_MOTION as GAZE,
  HEAD_MOTION as HEAD,
  PATTERN,
  REPEAT6,
  type FaceMotion,
  type FaceRow,
  type FaceStatus,
  type ParamFrame,
  type Pattern,
  type SideRule,
} from '../../tables/face-symbols.ts';
import { byFillRotation, rotationDirection, roundFrame, scale, sum, variantKey, zeroOf, type Dir } from './symbol-variants.ts';

/** One key frame of a face symbol. */
export interface FaceKeyFrame {
  readonly fap: ParamFrame;
  /** Head and neck BAPs (skullbase, vc*), only for the head group. */
  readonly bap?: ParamFrame;
}

export interface FaceVariant {
  readonly frames: readonly FaceKeyFrame[];
  /** 'position': one side only, which side is read from the symbol's x position. */
  readonly side?: 'position';
}

/** A table row with its variants. */
export interface FaceSymbolRow {
  readonly base: number;
  readonly name: string;
  readonly status: FaceStatus;
  /** How fill and rotation are read; for 'not-animated', why. */
  readonly reading: string;
  /** fill·16 + rotation → variant; empty for 'not-animated'. */
  readonly variants: ReadonlyMap<number, FaceVariant>;
}

type Side = 'both' | 'l' | 'r';

/** FAP id → 'l' | 'r' for the paired FAPs. */
export const FAP_SIDE: ReadonlyMap<number, 'l' | 'r'> = new Map(
  FAP_PAIRS.flatMap(([l, r]) => [[l, 'l'], [r, 'r']] as [number, 'l' | 'r'][]),
);

/** Keep one side's FAPs (and all unpaired ones). */
function onSide(frame: ParamFrame, side: Side): ParamFrame {
  if (side === 'both') return frame;
  const out: Record<number, number> = {};
  for (const [k, v] of Object.entries(frame)) {
    const s = FAP_SIDE.get(Number(k));
    if (s === undefined || s === side) out[Number(k)] = v;
  }
  return out;
}

function fapFrames(frames: readonly ParamFrame[]): FaceKeyFrame[] {
  return frames.map((f) => ({ fap: roundFrame(f) }));
}

function bapFrames(frames: readonly ParamFrame[]): FaceKeyFrame[] {
  return frames.map((f) => ({ fap: {}, bap: roundFrame(f) }));
}

function sideOfFill(rule: SideRule, fill: number): Side | 'position' {
  switch (rule) {
    case 'lr6':
      return (['both', 'r', 'l', 'both', 'r', 'l'] as const)[fill] ?? 'both';
    case 'eyes5':
      return (['both', 'r', 'l', 'both', 'position'] as const)[fill] ?? 'both';
    case 'cheeks5':
      return (['both', 'r', 'l', 'r', 'l'] as const)[fill] ?? 'both';
    case 'tense4':
      return (['both', 'r', 'l', 'position'] as const)[fill] ?? 'both';
  }
}

/** Static or moving expression of paired face parts; fill picks the side. */
function sided(rule: SideRule, frames: readonly ParamFrame[]): Map<number, FaceVariant> {
  return byFillRotation((fill) => {
    const side = sideOfFill(rule, fill);
    if (side === 'position') return { frames: fapFrames(frames), side: 'position' };
    return { frames: fapFrames(frames.map((f) => onSide(f, side))) };
  });
}

/** Linear displacement frame for a page direction: dy·up + dx·right (+ offset). */
function along(d: Dir, up: ParamFrame, right: ParamFrame, offset: ParamFrame = {}): Record<number, number> {
  return sum(scale(up, d[1]), scale(right, d[0]), offset);
}

function patterned(pattern: Pattern, displaced: ParamFrame, rest: ParamFrame): ParamFrame[] {
  return PATTERN[pattern].map((k) => (k === 0 ? { ...zeroOf(displaced), ...rest } : sum(scale(displaced, k))));
}

// ---- head: skullbase and neck BAPs ---------------------------------------------------------------

function headStraight(up: ParamFrame, right: ParamFrame): Map<number, FaceVariant> {
  return byFillRotation((fill, rotation) => {
    const d = rotationDirection(rotation);
    const displaced = along(d, up, right);
    return { frames: bapFrames(patterned(REPEAT6[fill] ?? 'once', displaced, zeroOf(up, right))) };
  });
}

/** S302: rotation 0 tilt to the left, 1 to the right; fills 0 once, 1 twice, 2 three times, 3 from one side to the other, 4 back and forth, 5 once. */
function headTilt(): Map<number, FaceVariant> {
  return byFillRotation((fill, rotation) => {
    const s = rotation % 2 === 0 ? -1 : 1;
    const t = scale(HEAD.tiltRight, s);
    const z = zeroOf(HEAD.tiltRight);
    const seq: ParamFrame[][] = [
      [z, t],
      [z, t, z, t],
      [z, t, z, t, z, t],
      [z, t, scale(t, -1)],
      [z, t, scale(t, -1), t, z],
      [z, t],
    ];
    return { frames: bapFrames(seq[fill] ?? [z, t]) };
  });
}

/** Curve: [neutral, half way + bulge, end]; per rotation [dx, dy, bulge x, bulge y]. */
function headCurve(perRotation: readonly (readonly [number, number, number, number])[], up: ParamFrame, right: ParamFrame): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const c = perRotation[rotation % perRotation.length] ?? [0, 1, 0, 0];
    const end = along([c[0], c[1]], up, right);
    const mid = along([c[0] * 0.5 + c[2] * 0.5, c[1] * 0.5 + c[3] * 0.5], up, right);
    return { frames: bapFrames([zeroOf(up, right), mid, end]) };
  });
}

/** S305: rotation 0 turn to the left, 1 turn left and back, 2 turn to the right, 3 turn right and back. */
function headTurn(): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const r = rotation % 4;
    const t = scale(HEAD.turnRight, r < 2 ? -1 : 1);
    const z = zeroOf(HEAD.turnRight);
    return { frames: bapFrames(r % 2 === 0 ? [z, t] : [z, t, z]) };
  });
}

/** S306: the head circles (floor plane seen from above): rotation 0 clockwise, 1 counter-clockwise, 2/3 the same twice. */
function headCircle(): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const r = rotation % 4;
    const cw = r % 2 === 0;
    const turns = r >= 2 ? 2 : 1;
    const k = 0.7;
    const pts: Dir[] = cw ? [[0, 1], [1, 0], [0, -1], [-1, 0]] : [[0, 1], [-1, 0], [0, -1], [1, 0]];
    const frames: ParamFrame[] = [zeroOf(HEAD.floorForward, HEAD.floorRight)];
    for (let t = 0; t < turns; t++) for (const p of pts) frames.push(scale(along(p, HEAD.floorForward, HEAD.floorRight), k));
    frames.push(scale(along([0, 1], HEAD.floorForward, HEAD.floorRight), k));
    return { frames: bapFrames(frames) };
  });
}

/** S307: face tilted, rotation 0 to the left, 1 to the right (held). */
function faceTilt(): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => ({
    frames: bapFrames([sum(scale(HEAD.tiltRight, rotation % 2 === 0 ? -1 : 1))]),
  }));
}

/**
 * S308/S309: the bar is the face line, the stem the nose. Stem up = nose up, down = nose down, crossing =
 * level; stem at the centre = facing forward, at an end = head turned to that side. Rotations 0–7:
 * 0 centre up, 1 left up, 2 left level, 3 left down, 4 centre down, 5 right down, 6 right level,
 * 7 right up; 8–15 mirror them. S309 (tilting) adds a roll toward the turned side (centre: left for
 * 0–7, right for 8–15).
 */
function faceNose(tilting: boolean): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    // The nose turns and pitches toward the rotation's page direction: each −1, 0 or 1.
    const [dx, dy] = rotationDirection(rotation);
    const mirror = rotation >= 8 ? -1 : 1;
    const turn = Math.sign(dx);
    const frame = sum(scale(HEAD.noseUp, Math.sign(dy)), scale(HEAD.turnRight, turn * 0.8));
    if (tilting) {
      const side = turn !== 0 ? Math.sign(turn) : -mirror;
      Object.assign(frame, sum(frame, scale(HEAD.tiltRight, 0.7 * side)));
    }
    return { frames: bapFrames([frame]) };
  });
}

// ---- eye gaze: FAP 23–26 -------------------------------------------------------------------------

function gazeStraight(floor: boolean, pattern: Pattern): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const d = rotationDirection(rotation);
    const disp = floor ? along(d, GAZE.floorForward, GAZE.right, GAZE.floorOffset) : along(d, GAZE.up, GAZE.right);
    const frames = PATTERN[pattern].map((k) =>
      k === 0 ? zeroOf(GAZE.up, GAZE.right) : floor && k < 0 ? sum(GAZE.floorOffset, scale(along(d, GAZE.floorForward, GAZE.right), -1)) : scale(disp, k),
    );
    return { frames: fapFrames(frames) };
  });
}

/** Curved gaze: chord along the rotation's direction, bulging to its left (mirrored: right). */
function gazeCurve(floor: boolean): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const d = rotationDirection(rotation);
    const m = rotation >= 8 ? -1 : 1;
    const perp: Dir = [-d[1] * m, d[0] * m];
    const up = floor ? GAZE.floorForward : GAZE.up;
    const off = floor ? GAZE.floorOffset : {};
    const mid = along([d[0] * 0.5 + perp[0] * 0.4, d[1] * 0.5 + perp[1] * 0.4], up, GAZE.right, off);
    return { frames: fapFrames([zeroOf(GAZE.up, GAZE.right), mid, along(d, up, GAZE.right, off)]) };
  });
}

/** Circling gaze: starts toward the rotation's direction and goes once around counter-clockwise. */
function gazeCircle(): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const frames: ParamFrame[] = [zeroOf(GAZE.up, GAZE.right)];
    for (let i = 0; i <= 4; i++) frames.push(scale(along(rotationDirection(((rotation & 7) + 2 * i) % 8), GAZE.up, GAZE.right), 0.7));
    frames.push(zeroOf(GAZE.up, GAZE.right));
    return { frames: fapFrames(frames) };
  });
}

// ---- jaw: open_jaw 3 (MNS, uni), thrust_jaw 14 (MNS, uni), shift_jaw 15 (MW, + = signer's right) ----

function jaw(floor: boolean): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const [dx, dy] = rotationDirection(rotation);
    const shift = 80 * dx;
    if (!floor) {
      // down opens; up closes from an open jaw
      const start = { 3: dy > 0 ? 450 * dy : 0, 15: 0 };
      const end = { 3: dy < 0 ? -600 * dy : 0, 15: shift };
      return { frames: fapFrames([start, end]) };
    }
    // forward thrusts; back retracts from a thrust jaw
    const start = { 14: dy < 0 ? -300 * dy : 0, 15: 0 };
    const end = { 14: dy > 0 ? 300 * dy : 0, 15: shift };
    return { frames: fapFrames([start, end]) };
  });
}

// ---- tongue: 43 shift tip (MW, + = signer's right), 44 raise tip (MNS), 45 thrust tip (MW), 46 raise body (MNS)

function tongueToward(rest: ParamFrame, shift: number, raise: number): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const [dx, dy] = rotationDirection(rotation);
    return { frames: fapFrames([sum(rest, { 43: shift * dx, 44: raise * dy })]) };
  });
}

/** S35A: rotation = place on the lips (0 upper middle, 2 left corner, 4 lower middle, 6 right corner …); the tip slides along the lip. */
function tongueLick(): Map<number, FaceVariant> {
  return byFillRotation((_fill, rotation) => {
    const [dx, dy] = rotationDirection(rotation);
    const at = (x: number, y: number): ParamFrame => ({ 3: 220, 45: 260, 43: 300 * x, 44: 220 * y });
    // along the lip: sideways on the upper/lower lip, up and down at a corner
    const along = Math.abs(dy) > 0.5;
    const a = along ? at(dx - 0.5, dy) : at(dx, dy + 0.4);
    const b = along ? at(dx + 0.5, dy) : at(dx, dy - 0.4);
    return { frames: fapFrames([{ 3: 0, 45: 0, 43: 0, 44: 0 }, a, b, at(dx, dy)]) };
  });
}

/**
 * S35E tongue pushing the cheek out. Fills 0–2, rotations 0–4: left cheek, lower left, chin, lower right,
 * right cheek; rotations 5–7 (bulge with gaze arrows / small marks): fill 0 right cheek, fill 1 left
 * cheek, fill 2 side by position. Fill 3 (arrows): the bulge moves in the arrow's direction, the cheek is
 * the arrow's side (by position when it points straight up or down).
 */
function tongueCheek(): Map<number, FaceVariant> {
  const bulge = (s: number): ParamFrame => ({ 43: 320 * s, 45: 60, 46: 40, ...(s < 0 ? { 39: 30 } : { 40: 30 }) });
  const chin: ParamFrame = { 45: 120, 44: -150, 16: 90, 18: -60 };
  return byFillRotation((fill, rotation) => {
    const r = rotation & 7;
    if (fill === 3) {
      const [dx, dy] = rotationDirection(rotation);
      const s = dx > 0.1 ? 1 : dx < -0.1 ? -1 : 0;
      const b = s === 0 ? { 43: 320, 45: 60, 46: 40, 39: 30, 40: 30 } : bulge(s);
      const f = [zeroOf(b), b, sum(b, { 44: 150 * dy, 46: 40 + 60 * dy })];
      return s === 0 ? { frames: fapFrames(f), side: 'position' } : { frames: fapFrames(f) };
    }
    let target: ParamFrame | null;
    let position = false;
    if (r === 0) target = bulge(-1);
    else if (r === 1) target = sum(bulge(-1), { 44: -100 });
    else if (r === 2) target = chin;
    else if (r === 3) target = sum(bulge(1), { 44: -100 });
    else if (r === 4) target = bulge(1);
    else if (fill === 1) target = sum(bulge(-1), { 44: 100 });
    else if (fill === 0) target = sum(bulge(1), { 44: 100 });
    else {
      target = { 43: 320, 45: 60, 46: 40, 39: 30, 40: 30 };
      position = true;
    }
    const frames = fapFrames([zeroOf(target), target, scale(target, 0.6), target]);
    return position ? { frames, side: 'position' } : { frames };
  });
}

/** Tongue centre out (tongue thrust 45, jaw 3, MW/MNS). */
const TONGUE_OUT: ParamFrame = { 3: 250, 45: 450 };

/** S35F: fill 0/3 held, 1/4 (zigzags at the sides) wiggles side to side, 2/5 (zigzag above) vibrates with the lips. */
function tongueCentreOut(): Map<number, FaceVariant> {
  return byFillRotation((fill) => {
    const f = fill % 3;
    if (f === 0) return { frames: fapFrames([TONGUE_OUT]) };
    if (f === 1) return { frames: fapFrames([TONGUE_OUT, sum(TONGUE_OUT, { 43: 150 }), sum(TONGUE_OUT, { 43: -150 }), sum(TONGUE_OUT, { 43: 150 }), sum(TONGUE_OUT, { 43: 0 })]) };
    const small = { 3: 100, 45: 250, 16: 0 };
    return { frames: fapFrames([small, { ...small, 16: 80 }, small, { ...small, 16: 80 }, small]) };
  });
}

/** S360: fill 0/2 held, 1/3 (zigzags) moves side to side. */
function tongueCentreIn(): Map<number, FaceVariant> {
  return byFillRotation((fill) => {
    const t = { 3: 120, 46: 120, 44: 60, 43: 0 };
    return fill % 2 === 0
      ? { frames: fapFrames([t]) }
      : { frames: fapFrames([t, { ...t, 43: 120 }, { ...t, 43: -120 }, { ...t, 43: 120 }, t]) };
  });
}

/** Strength of breath symbols by fill pair (0–1 large, 2–3 medium, 4–5 small glyph). */
function breath(frame: ParamFrame): Map<number, FaceVariant> {
  return byFillRotation((fill) => ({ frames: fapFrames([scale(frame, [1, 1, 0.7, 0.7, 0.45, 0.45][fill] ?? 1)]) }));
}

function variantsOf(motion: FaceMotion): Map<number, FaceVariant> {
  switch (motion.kind) {
    case 'still': {
      const variant: FaceVariant = { frames: fapFrames(motion.frames) };
      return byFillRotation(() => variant);
    }
    case 'sided':
      return sided(motion.sides, motion.frames);
    case 'breath':
      return breath(motion.frame);
    case 'headStraight':
      return motion.plane === 'wall' ? headStraight(HEAD.wallUp, HEAD.wallRight) : headStraight(HEAD.floorForward, HEAD.floorRight);
    case 'headCurve':
      return headCurve(motion.arcs, HEAD.wallUp, HEAD.wallRight);
    case 'headTilt':
      return headTilt();
    case 'headTurn':
      return headTurn();
    case 'headCircle':
      return headCircle();
    case 'faceTilt':
      return faceTilt();
    case 'faceNose':
      return faceNose(motion.tilting);
    case 'gazeStraight':
      return gazeStraight(motion.floor, motion.pattern);
    case 'gazeCurve':
      return gazeCurve(motion.floor);
    case 'gazeCircle':
      return gazeCircle();
    case 'jaw':
      return jaw(motion.floor);
    case 'tongueToward':
      return tongueToward(motion.rest, motion.shift, motion.raise);
    case 'tongueLick':
      return tongueLick();
    case 'tongueCheek':
      return tongueCheek();
    case 'tongueCentreOut':
      return tongueCentreOut();
    case 'tongueCentreIn':
      return tongueCentreIn();
  }
}

const FAP_IDS = new Set<number>(FAPS.map((f) => f.id));

function expand(row: FaceRow): FaceSymbolRow {
  const { base, name, reading } = row;
  if (row.status === 'not-animated') return { base, name, status: row.status, reading, variants: new Map() };
  if (row.status === 'neutral') {
    const frame: Record<number, number> = {};
    for (const id of row.faps) frame[id] = 0;
    const variant: FaceVariant = { frames: [{ fap: frame }] };
    return { base, name, status: 'neutral', reading, variants: byFillRotation(() => variant) };
  }
  const variants = variantsOf(row.motion);
  for (const v of variants.values())
    for (const f of v.frames)
      for (const id of Object.keys(f.fap))
        if (!FAP_IDS.has(Number(id))) throw new Error(`face-symbols: unknown FAP ${id} in S${base.toString(16)}`);
  return { base, name, status: 'animated', reading, variants };
}

/** Every head & face base S2FF–S36C with its variants, in base order. */
export const FACE_SYMBOLS: readonly FaceSymbolRow[] = FACE_ROWS.map(expand);
