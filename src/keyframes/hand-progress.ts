// The plan of a hand's key moments over its sign: at frame f, how far along its movement paths it
// is (eased, alternated), the turn and finger flexion they add, how far through its hand-shape
// change, and where in its contact (standing off, touching, sliding along the skin).
import { CONTACT_KINDS } from '../../tables/movements.ts';
import { add, smoothstep, type Vec3 } from '../kinematics/vec.ts';
import type { HandPlan, SignPlan } from '../interpret/plan.ts';
import type { HandTrack } from './hand-track.ts';
import { samplePath } from './paths.ts';
import type { SignTiming } from './timing.ts';

/** Speed profiles over a movement's time, t ∈ [0, 1]. */
const EASE: Record<SignPlan['easing'], (t: number) => number> = {
  smooth: smoothstep,
  tense: (t) => 1 - (1 - t) ** 3,
  relaxed: (t) => (1 - Math.cos(Math.PI * t)) / 2,
  gradual: (t) => t,
};

export interface Progress {
  /** 0…1 along the movement path. */
  t: number;
  /** Path samples of the hand's movements. */
  offset: Vec3;
  turn: number;
  fingers: number;
  /** 0…1 of a hand-shape change. */
  shape: number;
  /** During contact frames: 0 touching, 1 stood off; undefined outside contact. */
  contact?: number;
  /** Movement offset applied to a contact target (brushing and rubbing move along the surface). */
  along: Vec3;
  /** Where the movement ends, relative to its start. */
  endOffset: Vec3;
}

/** Frame f of the hand solved `order`-th (0 or 1) in its sign. */
export function handProgress(plan: SignPlan, timing: SignTiming, track: Pick<HandTrack, 'movements' | 'contact' | 'endOffset'>, f: number, order: number): Progress {
  const moveFrames = timing.movement;
  let t = moveFrames > 1 ? Math.min(1, f / (moveFrames - 1)) : moveFrames === 1 ? 1 : 0;
  // Uneven alternation: the first hand moves in the first half while the second holds, then the reverse.
  if (plan.alternation === 'uneven' && moveFrames > 0) {
    const half = moveFrames / 2;
    t = order === 0 ? Math.min(1, f / Math.max(1, half - 1)) : Math.max(0, Math.min(1, (f - half) / Math.max(1, half - 1)));
  }
  t = EASE[plan.easing](t);
  let offset: Vec3 = [0, 0, 0];
  const endOffset = track.endOffset;
  let turn = 0;
  let fingers = 0;
  for (const m of track.movements) {
    // Alternating hands: the second runs half a repetition behind.
    const shift = plan.alternation === 'alternating' && order === 1 ? 0.5 / Math.max(1, m.row.count) : 0;
    const s = samplePath(m, plan.alternation === 'alternating' ? (t + shift) % 1.000001 : t);
    offset = add(offset, s.offset);
    turn += s.turn;
    fingers += s.fingers;
  }
  const progress: Progress = { t, offset, turn, fingers, shape: t, along: [0, 0, 0], endOffset };
  const c = track.contact;
  if (c) {
    const slides = CONTACT_KINDS[c.row.kind].slides;
    const touchFrames = timing.contact;
    const inContact = f >= moveFrames;
    if (slides) {
      // The hand keeps touching while it moves along the surface.
      progress.contact = 0;
      progress.along = offset;
    } else if (moveFrames === 0 || inContact) {
      const k = f - moveFrames; // 0…touchFrames−1
      progress.contact = touchFrames === 4 ? [1, 0, 1, 0][k] ?? 0 : [1, 0][k] ?? 0;
    }
  }
  return progress;
}

/** The two shapes of a hand's sequence around progress `shape` (0…1), and how far between them. */
export function shapeSegment(hand: HandPlan, shape: number): { a: HandPlan; b: HandPlan; u: number } {
  const n = hand.then.length;
  if (n === 0) return { a: hand, b: hand, u: 0 };
  const x = Math.min(n - 1e-9, shape * n);
  const i = Math.floor(x);
  return { a: i === 0 ? hand : hand.then[i - 1]!, b: hand.then[i]!, u: x - i };
}
