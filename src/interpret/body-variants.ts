// The body table's rows (tables/body-symbols.ts) expanded to key frames for every fill and rotation:
// one function per movement (the row's `motion`), run once at module load. Values in 1e-5 rad, signs as
// in tables/bap.ts (see the table's header).
import { BODY_BAPS as K, BODY_ROWS, SPINE_CURVED, SPINE_EVEN, SPINE_JOINTS, type BodyMotion, type BodyStatus, type SpineJoint } from '../../tables/body-symbols.ts';
import { PATTERN, REPEAT6, type ParamFrame } from '../../tables/face-symbols.ts';
import { byFillRotation, rotationDirection, roundFrame, scale, sum, zeroOf, type Frame } from './symbol-variants.ts';

/** A table row with its variants. */
export interface BodySymbolRow {
  readonly base: number;
  readonly name: string;
  readonly status: BodyStatus;
  readonly reading: string;
  /** fill·16 + rotation → key frames; empty for 'not-animated'. */
  readonly variants: ReadonlyMap<number, readonly ParamFrame[]>;
  /** Variants whose key frames are all zero: an explicit neutral posture (S36D level shoulder line). */
  readonly neutralKeys: ReadonlySet<number>;
}

/** Spread a total spine angle over the joints. */
function spine(axis: 'tilt' | 'torsion' | 'roll', total: number, weights: Readonly<Record<SpineJoint, number>> = SPINE_EVEN, into: Frame = {}): Frame {
  for (const [j, w] of Object.entries(weights) as [SpineJoint, number][]) into[SPINE_JOINTS[j][axis]] = (into[SPINE_JOINTS[j][axis]] ?? 0) + total * w;
  return into;
}

/** The fill's repetition (REPEAT6) of a displacement, after the neutral start. */
function patterned(fill: number, displaced: Frame): Frame[] {
  return PATTERN[REPEAT6[fill] ?? 'once'].map((k) => (k === 0 ? zeroOf(displaced) : scale(displaced, k)));
}

/** Raise (+) or lower (−) one shoulder (s = +1 right, −1 left), amount −1…1. */
function shoulderRaise(s: number, amount: number): Frame {
  const v = amount >= 0 ? 15000 * amount : 6000 * amount;
  return { [s > 0 ? K.rSternoclavicularAbduct : K.lSternoclavicularAbduct]: v };
}

/** Shoulder forward (+) or back (−): sternoclavicular rotate, + = backward. */
function shoulderForward(s: number, amount: number): Frame {
  return { [s > 0 ? K.rSternoclavicularRotate : K.lSternoclavicularRotate]: -10000 * amount };
}

/** S36F: a shoulder moves in the wall plane. */
function shoulderWall(fill: number, rotation: number): Frame[] {
  const s = rotation < 8 ? 1 : -1;
  const [dx, dy] = rotationDirection(rotation);
  return patterned(fill, sum(shoulderRaise(s, dy), spine('roll', 6000 * dx)));
}

/** S370: a shoulder moves in the floor plane (forward = protraction, the trunk turns with it). */
function shoulderFloor(fill: number, rotation: number): Frame[] {
  const s = rotation < 8 ? 1 : -1;
  const [dx, dy] = rotationDirection(rotation);
  // right shoulder forward turns the trunk toward the left (torsion +)
  return patterned(fill, sum(shoulderForward(s, dy), spine('torsion', 6000 * s * dy, SPINE_CURVED), spine('roll', 4000 * dx)));
}

/** S371: the trunk tilts from the waist so that the marked shoulder moves in the ball's direction. */
function shoulderTiltWaist(fill: number, rotation: number): Frame[] {
  const s = rotation < 8 ? 1 : -1;
  const [dx, dy] = rotationDirection(rotation);
  // the shoulder moving down (or outward) leans the trunk to its side; moving up leans it away
  const roll = Math.max(-1, Math.min(1, dx - s * dy));
  return patterned(fill, sum(spine('roll', 15000 * roll), shoulderRaise(s, 0.3 * dy)));
}

/** S36D: shoulder line (fill 0), shoulders over hips (fill 1: both tilted; fill 2: shoulders tilted over level hips). */
function shoulderLine(fill: number, rotation: number): Frame[] {
  const r = rotation % 4;
  const f = fill % 3;
  if (f === 2) {
    // shoulder line tilted over level hips: a lateral bend of the spine
    const s = r <= 1 ? 1 : -1; // 0, 1: right shoulder higher; 2, 3: left higher
    return [sum(shoulderRaise(s, 0.3), spine('roll', -8000 * s))];
  }
  if (r === 0 || r === 2) return [{ [K.lSternoclavicularAbduct]: 0, [K.rSternoclavicularAbduct]: 0 }];
  const s = r === 1 ? 1 : -1; // line rising to the right: right shoulder higher
  if (f === 0) return [shoulderRaise(s, 0.55)];
  // shoulders and hips tilted alike: that side's shoulder and hip hiked (sacroiliac roll + = left hip up)
  return [sum(shoulderRaise(s, 0.45), { [K.sacroiliacRoll]: 5000 * s * -1 })];
}

/** S36E: stepped shoulder line (see the header). */
function shoulderPositions(fill: number, rotation: number): Frame[] {
  const r = rotation % 6;
  const first = r <= 2; // right side / up form
  const slant = r === 1 || r === 4 ? -1 : r === 2 || r === 5 ? 1 : 0;
  const lean = slant === 0 ? {} : spine('roll', 5000 * slant);
  let f: Frame;
  switch (fill) {
    case 0:
      f = first ? sum(shoulderRaise(1, 1), shoulderRaise(-1, 1)) : sum(shoulderRaise(1, -1), shoulderRaise(-1, -1));
      break;
    case 1:
      f = shoulderRaise(first ? 1 : -1, 1);
      break;
    case 2:
      f = shoulderRaise(first ? 1 : -1, -1);
      break;
    case 3:
      f = first ? sum(shoulderRaise(1, 1), shoulderRaise(-1, -1)) : sum(shoulderRaise(-1, 1), shoulderRaise(1, -1));
      break;
    default: {
      // small single marks: 0 left raised, 1 right raised, 2 both forward, 3 both back, 4 right up (line /), 5 left up (line \)
      const marks: Frame[] = [
        shoulderRaise(-1, 0.8),
        shoulderRaise(1, 0.8),
        sum(shoulderForward(1, 1), shoulderForward(-1, 1)),
        sum(shoulderForward(1, -1), shoulderForward(-1, -1)),
        sum(shoulderRaise(1, 0.5), spine('roll', -4000)),
        sum(shoulderRaise(-1, 0.5), spine('roll', 4000)),
      ];
      return [marks[r] ?? {}];
    }
  }
  return [sum(f, lean)];
}

/** S372 torso straight stretch/lean in the wall plane. */
function torsoStretch(fill: number, rotation: number): Frame[] {
  const r = rotation % 4;
  const back = fill % 2 === 1;
  const up: Frame = sum(spine('tilt', -5000), shoulderRaise(1, 0.2), shoulderRaise(-1, 0.2));
  const down: Frame = sum(spine('tilt', 12000), shoulderRaise(1, -0.4), shoulderRaise(-1, -0.4));
  const lean = (s: number, vertical: Frame): Frame => sum(spine('roll', 12000 * s), scale(vertical, 0.5));
  if (!back) {
    const target = [up, lean(-1, up), down, lean(1, up)][r] ?? up;
    return [zeroOf(target), target];
  }
  // fill 1/3: 0 up and back down, 1 down-right, 2 down and back up, 3 down-left
  if (r === 0) return [zeroOf(up), up, sum(zeroOf(up), zeroOf(down))];
  if (r === 2) return [zeroOf(down), down, sum(zeroOf(up), zeroOf(down))];
  const target = lean(r === 1 ? 1 : -1, down);
  return [zeroOf(target), target];
}

/** S373 torso curved bend: rotation 0 to the left, 1 forward, 2 to the right, 3 backward; fill 1/3 bend and return. */
function torsoBend(fill: number, rotation: number): Frame[] {
  const r = rotation % 4;
  const target =
    r === 0 ? spine('roll', -30000, SPINE_CURVED)
    : r === 2 ? spine('roll', 30000, SPINE_CURVED)
    : r === 1 ? spine('tilt', 45000, SPINE_CURVED)
    : spine('tilt', -18000, SPINE_CURVED);
  return fill % 2 === 1 ? [zeroOf(target), target, zeroOf(target)] : [zeroOf(target), target];
}

/**
 * S374 torso twist (floor plane seen from above). Fill 0/2: arc in front of the shoulder line, rotation
 * 0 twist to the left, 1 to the left and back, 2 to the right, 3 to the right and back. Fill 1/3: arc
 * behind the line, which turns the front the other way.
 */
function torsoTwist(fill: number, rotation: number): Frame[] {
  const r = rotation % 4;
  let s = r < 2 ? 1 : -1; // + = turn left
  if (fill % 2 === 1) s = -s;
  const target = spine('torsion', 45000 * s, SPINE_CURVED);
  return r % 2 === 1 ? [zeroOf(target), target, zeroOf(target)] : [zeroOf(target), target];
}

/** S375: upper body tilts from the hip joints (see the header); rotation = direction, page up = forward. */
function hipTilt(fill: number, rotation: number): Frame[] {
  const [dx, dy] = rotationDirection(rotation);
  const tilt = dy >= 0 ? 35000 * dy : 15000 * dy;
  const roll = 20000 * dx;
  const f: Frame = { [K.rootTilt]: tilt, [K.sacroiliacTilt]: -tilt, [K.rootRoll]: roll, [K.sacroiliacRoll]: -roll };
  return patterned(fill, f);
}

const MOTIONS: Readonly<Record<BodyMotion, (fill: number, rotation: number) => Frame[]>> = {
  shoulderLine,
  shoulderPositions,
  shoulderWall,
  shoulderFloor,
  shoulderTiltWaist,
  torsoStretch,
  torsoBend,
  torsoTwist,
  hipTilt,
};

/** Every trunk and limb base S36D–S37E with its variants, in base order. */
export const BODY_SYMBOLS: readonly BodySymbolRow[] = BODY_ROWS.map((row): BodySymbolRow => {
  const { base, name, reading } = row;
  if (row.status === 'not-animated') return { base, name, status: row.status, reading, variants: new Map(), neutralKeys: new Set() };
  const motion = MOTIONS[row.motion];
  const variants = byFillRotation((fill, rotation): readonly ParamFrame[] => motion(fill, rotation).map(roundFrame));
  const neutralKeys = new Set<number>();
  for (const [k, frames] of variants) if (frames.every((f) => Object.values(f).every((v) => v === 0))) neutralKeys.add(k);
  return { base, name, status: 'animated', reading, variants, neutralKeys };
});
