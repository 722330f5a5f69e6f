// SignPlan: what one sign box means, with no time and no joints yet — which hand, its shape, where
// it is and which way fingers and palm point, the movements, contacts, dynamics and face cues.
import type { ContactRow, MovementRow } from '../../tables/movements.ts';
import type { SignSymbol } from '../notation/types.ts';
import type { Vec3 } from '../kinematics/vec.ts';
import type { HandSide } from './handshape.ts';

export type { HandSide };

export interface HandPlan {
  side: HandSide;
  symbol: SignSymbol;
  /** Hand shape base (S100–S204). */
  base: number;
  /** Later hand symbols of the same hand, in reading order: the shapes (and orientations) it
   * changes into over the movement. */
  then: HandPlan[];
  /** Unit vector from wrist toward the fingers (the hand's long axis), humanoid frame. */
  finger: Vec3;
  /** Unit vector out of the palm, humanoid frame. */
  palm: Vec3;
  /** Where the palm centre is, humanoid frame, metres. */
  at: Vec3;
}

export interface MovementPlan {
  symbol: SignSymbol;
  row: MovementRow;
  /** Hands that perform it (arrow fill: 0 right, 1 left, 2 both as a unit). */
  hands: HandSide[];
  /** Unit direction of travel (the arrow's chord), humanoid frame. */
  direction: Vec3;
  /** Unit vector in the movement plane, 90° counter-clockwise from `direction` as the signer sees
   * the plane; a curve drawn unmirrored bends toward it (turns left), mirrored away from it. */
  side: Vec3;
  /** +1: turns counter-clockwise as the signer sees it (unmirrored glyph); −1: mirrored. */
  turn: 1 | -1;
}

/** What a contact touches: a place on the body (tables/body-places.ts, by name), or the other hand
 * or arm — which of its surfaces (palm, back, fingers, edge, wrist, forearm) is chosen where the
 * hands meet, as the surface that faces the touching hand. */
export type ContactTarget = { kind: 'place'; place: string } | { kind: 'hand'; side: HandSide; arm?: boolean };

export interface ContactPlan {
  symbol: SignSymbol;
  row: ContactRow;
  hand: HandSide;
  target: ContactTarget;
  /** Page vector from the touching hand's glyph centre to the star (FSW units, y down): the side
   * of the hand that touches. */
  from?: { x: number; y: number };
}

export interface SignPlan {
  hands: Partial<Record<HandSide, HandPlan>>;
  movements: MovementPlan[];
  contacts: ContactPlan[];
  /** The paper's D: 3 slow, 2 normal, 1 fast. */
  duration: number;
  /** How two moving hands share time. 'uneven' is ISWA "every other time": N = 2·k·D·P. */
  alternation: 'together' | 'alternating' | 'uneven';
  /** Speed profile of the movement: smooth (ease in and out), tense (quick start, hard stop),
   * relaxed (gentle sine), gradual (even speed). */
  easing: 'smooth' | 'tense' | 'relaxed' | 'gradual';
  /** Symbols the plan does not animate, and why. */
  notAnimated: { key: string; reason: string }[];
  /** Symbols read as places (head circle and rim, face parts that name a place, limbs, a second
   * star of the same touch), not animated themselves; `as` says what they placed. */
  places: { key: string; as: string }[];
  /** Symbols of the face, head and body groups, for their own interpreters. */
  face: SignSymbol[];
  body: SignSymbol[];
  /** Punctuation: a pause of this many seconds instead of a sign. */
  pause?: number;
}
