// Movement paths: where a moving hand is, relative to its start, at time t ∈ [0, 1] of the movement
// (metres, humanoid frame). Curves and circles are true arcs sampled every frame, not straight lines
// between key frames. `turn` is the hand's extra roll about its forearm (radians) for rotations, and
// `fingers` the extra finger flexion (radians) for squeeze, flick and hinge.
import { MOVEMENT_SIZES, type MovementShape } from '../../tables/movements.ts';
import { add, cross, scale, smoothstep, unit, type Vec3 } from '../kinematics/vec.ts';
import type { MovementPlan } from '../interpret/plan.ts';

export interface PathSample {
  offset: Vec3;
  turn: number;
  fingers: number;
}

const ZERO: PathSample = { offset: [0, 0, 0], turn: 0, fingers: 0 };

/** A point on an arc that starts at the origin heading `h`, turning by `arc` radians toward `left`
 * (a unit vector perpendicular to `h`, in the plane of the arc). */
function arcPoint(h: Vec3, left: Vec3, chord: number, arc: number, t: number): Vec3 {
  if (Math.abs(arc) < 1e-6) return scale(h, chord * t);
  const radius = chord / (2 * Math.sin(Math.abs(arc) / 2));
  const a = arc * t;
  const s = Math.sign(arc);
  // x along the start heading, y toward the turning side.
  return add(scale(h, radius * Math.sin(Math.abs(a))), scale(left, s * radius * (1 - Math.cos(a))));
}

const rotateIn = (d: Vec3, left: Vec3, angle: number): Vec3 => add(scale(d, Math.cos(angle)), scale(left, Math.sin(angle)));
/** An arc whose chord runs along `d`: it starts heading `before` radians to the right of `d` and turns
 * toward `left`; returns the start heading and its own left, for arcPoint. */
const arcFrame = (d: Vec3, left: Vec3, before: number): [Vec3, Vec3] => [rotateIn(d, left, -before), rotateIn(d, left, Math.PI / 2 - before)];

/** What a sampler reads: the movement, its time, and the frame its path is drawn in. */
interface PathFrame {
  m: MovementPlan;
  /** 0…1 of the movement. */
  t: number;
  /** The row's path extent, metres. */
  size: number;
  /** The arrow's direction (unit). */
  d: Vec3;
  /** The side the path turns toward (unit). */
  left: Vec3;
  /** The side a curve bulges to (unit). */
  bulge: Vec3;
  /** Repetitions, at least 1. */
  n: number;
}

type Sampler = (p: PathFrame) => PathSample;

const along = (p: PathFrame, x: number): Vec3 => scale(p.d, p.size * x);

/** Straight strokes, repeated ones going out and coming back, ending out. */
const strokes: Sampler = (p) => {
  const k = p.n * 2 - 1;
  const u = p.t * k;
  const seg = Math.floor(Math.min(u, k - 1e-9));
  const f = u - seg;
  return { ...ZERO, offset: along(p, seg % 2 === 0 ? f : 1 - f) };
};

/** Straight strokes from side to side, `frequency` zigs per repetition; +1 so the path starts where
 * the hand is. */
const sideToSide =
  (frequency: number): Sampler =>
  (p) => {
    const w = triangle(p.t * p.n * frequency) + 1;
    return { ...ZERO, offset: add(along(p, p.t), scale(p.left, p.size * 0.3 * w)) };
  };

/** A polyline through the corners `points` gives (from the origin `o`; `s(a, b)` is a along the
 * arrow and b toward the turning side, in sizes). */
const corners =
  (points: (s: (a: number, b: number) => Vec3, o: Vec3) => Vec3[]): Sampler =>
  ({ d, left, size, t }) =>
    ({ ...ZERO, offset: polyline(points((a, b) => add(scale(d, a * size), scale(left, b * size)), [0, 0, 0]), t) });

/** One stroke, then one across it. */
const crossing = corners((s, o) => [o, s(1, 0), s(0.5, 0.4), s(0.5, -0.4)]);

/** A circle through the start point, heading along the arrow and turning toward `left`
 * (counter-clockwise as the signer sees it for the unmirrored glyph), `diameter` sizes across;
 * `travels`: it moves along the arrow as it turns; `grows`: its radius grows from half to whole. */
const circle =
  (diameter: number, { travels = false, grows = false } = {}): Sampler =>
  (p) => {
    const { t, d, left } = p;
    const r = ((p.size * diameter) / 2) * (grows ? 0.5 + 0.5 * t : 1);
    const a = t * Math.PI * 2 * p.n;
    const round = add(scale(d, r * Math.sin(a)), scale(left, r * (1 - Math.cos(a))));
    return { ...ZERO, offset: add(round, travels ? along(p, t) : ([0, 0, 0] as Vec3)) };
  };

/** Extra finger flexion `amplitude`·sin(πnt) (radians): the fingers bend and come back n times. */
const fingerBend =
  (amplitude: number): Sampler =>
  ({ t, n }) =>
    ({ ...ZERO, fingers: amplitude * Math.sin(t * Math.PI * n) });

/** Each movement shape's path (a shape of tables/movements.ts MOVEMENT_SHAPES without one here does
 * not compile). */
const SAMPLERS: Record<MovementShape, Sampler> = {
  straight: strokes,
  arrowhead: strokes,
  curve: (p) => {
    const arc = ((p.m.row.arc ?? 90) * Math.PI) / 180;
    // The chord is along d: the start heading is turned right by half the arc.
    const [h, hLeft] = arcFrame(p.d, p.left, arc / 2);
    return { ...ZERO, offset: arcPoint(h, hLeft, p.size, arc, p.t) };
  },
  'curve-then-straight': ({ d, left, size, t }) => {
    const [h, hLeft] = arcFrame(d, left, Math.PI / 4);
    if (t < 0.5) return { ...ZERO, offset: arcPoint(h, hLeft, size * 0.6, Math.PI / 2, t * 2) };
    const end = arcPoint(h, hLeft, size * 0.6, Math.PI / 2, 1);
    return { ...ZERO, offset: add(end, scale(rotateIn(d, left, Math.PI / 4), size * 0.5 * (t * 2 - 1))) };
  },
  hump: (p) => ({ ...ZERO, offset: add(along(p, p.t), scale(p.bulge, p.size * 0.35 * Math.abs(Math.sin(p.t * Math.PI * p.n)))) }),
  wave: (p) => {
    // One lobe per curve the glyph draws (WAVE CURVE DOUBLE: two, TRIPLE: three), side to side;
    // the last lobe bulges as a curve does and the arrowhead turns out of it (S29900, S29d00 drawn).
    const lobes = Math.sin(p.t * Math.PI * p.n) * (p.n % 2 === 0 ? -1 : 1);
    return { ...ZERO, offset: add(along(p, p.t), scale(p.bulge, p.size * 0.25 * lobes)) };
  },
  zigzag: sideToSide(1.5),
  peaks: sideToSide(1),
  loop: (p) => {
    // Travel along d with a loop at the middle of each repetition.
    const a = p.t * Math.PI * 2 * p.n;
    const r = p.size * 0.25;
    return { ...ZERO, offset: add(along(p, p.t), add(scale(p.d, -r * Math.sin(a)), scale(p.left, r * (1 - Math.cos(a))))) };
  },
  box: corners((s, o) => [o, s(0, 0.6), s(1, 0.6), s(1, 0), o]),
  corner: corners((s, o) => [o, s(0.6, 0), s(0.6, 0.6)]),
  check: corners((s, o) => [o, s(0.3, -0.3), s(1, 0.4)]),
  bend: corners((s, o) => [o, s(0.6, 0), s(1, 0.3)]),
  cross: crossing,
  'curved-cross': crossing,
  // Arm circles are drawn small but made with the whole arm.
  'arm-circle': circle(3),
  'wrist-circle': circle(1.2),
  'finger-circles': circle(0.5),
  'travel-rotation': circle(1, { travels: true }),
  spiral: circle(1, { travels: true, grows: true }),
  // The forearm rolls one way and back per repetition (about 90°).
  rotation: ({ m, t, n }) => ({ ...ZERO, turn: m.turn * (Math.PI / 2) * Math.sin(t * Math.PI * n) }),
  shaking: ({ d, size, t }) => ({ ...ZERO, offset: scale(d, size * 0.3 * Math.sin(t * Math.PI * 8)), turn: 0.25 * Math.sin(t * Math.PI * 8) }),
  'wrist-flex': ({ d, size, t, n }) => ({ ...ZERO, offset: scale(d, size * 0.3 * Math.sin(t * Math.PI * n)) }),
  squeeze: fingerBend(1.1),
  // From closed to open: fingers start curled and spring straight.
  flick: ({ t, n }) => ({ ...ZERO, fingers: 1.2 * (1 - smoothstep(Math.min(1, t * n * 2 - Math.floor(t * n) * 2))) }),
  'squeeze-flick': ({ t }) => ({ ...ZERO, fingers: 1.0 * Math.sin(t * Math.PI * 2) }),
  hinge: ({ t, n }) => ({ ...ZERO, fingers: 0.8 * Math.abs(Math.sin(t * Math.PI * n)) }),
  scissors: fingerBend(0.5),
  'finger-contact': fingerBend(0.5),
};

/** Samples one movement at t ∈ [0, 1]. The second hand of an alternation is sampled at a shifted t by
 * its caller (hand-progress.ts), not here. */
export function samplePath(m: MovementPlan, t: number): PathSample {
  const { row } = m;
  const d = m.direction;
  // The bend side: in-plane left for wall/floor curves, out of the plane when the curve hits a surface.
  const hitSide: Vec3 | undefined = row.hits === 'front-wall' ? [0, 0, 1] : row.hits === 'chest' ? [0, 0, -1] : row.hits === 'ceiling' ? [0, 1, 0] : row.hits === 'floor' ? [0, -1, 0] : undefined;
  const left = hitSide ? unit(cross(cross(d, hitSide), d)) : scale(m.side, m.turn);
  // A curve turns toward `left`, so it bulges the other way: for the unmirrored glyph to the right of
  // travel (S28800 and the hump S29200 drawn: the arc bulges to the page's right, the arrowhead turns
  // up-left; mirrored, the other side). A hump bulges as a curve does: a hump written going left
  // (S29202) or, mirrored, going right (S2930a) rises above its chord. Into the surface when it hits one.
  const bulge = hitSide ? left : scale(left, -1);
  return SAMPLERS[row.shape]({ m, t, size: MOVEMENT_SIZES[row.size], d, left, bulge, n: Math.max(1, row.count) });
}

const triangle = (x: number) => {
  const f = x - Math.floor(x);
  return f < 0.5 ? 4 * f - 1 : 3 - 4 * f;
};

function polyline(points: Vec3[], t: number): Vec3 {
  const segments = points.length - 1;
  const u = Math.min(segments - 1e-9, t * segments);
  const i = Math.floor(u);
  const f = u - i;
  const a = points[i]!;
  const b = points[i + 1]!;
  return add(a, scale([b[0] - a[0], b[1] - a[1], b[2] - a[2]], f));
}
