// Movement paths: where a moving hand is, relative to its start, at time t ∈ [0, 1] of the movement
// (metres, humanoid frame). Curves and circles are true arcs sampled every frame, not straight lines
// between key frames. `turn` is the hand's extra roll about its forearm (radians) for rotations, and
// `fingers` the extra finger flexion (radians) for squeeze, flick and hinge.
import { MOVEMENT_SIZES } from '../../tables/movements.ts';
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

/** Samples one movement at t ∈ [0, 1]. The second hand of an alternation is sampled at a shifted t by
 * its caller (sign-frames.ts), not here. */
export function samplePath(m: MovementPlan, t: number): PathSample {
  const { row } = m;
  const size = MOVEMENT_SIZES[row.size];
  const d = m.direction;
  // The bend side: in-plane left for wall/floor curves, out of the plane when the curve hits a surface.
  const hitSide: Vec3 | undefined = row.hits === 'front-wall' ? [0, 0, 1] : row.hits === 'chest' ? [0, 0, -1] : row.hits === 'ceiling' ? [0, 1, 0] : row.hits === 'floor' ? [0, -1, 0] : undefined;
  const left = hitSide ? unit(cross(cross(d, hitSide), d)) : scale(m.side, m.turn);
  // A curve turns toward `left`, so it bulges the other way: for the unmirrored glyph to the right of
  // travel (S28800 and the hump S29200 drawn: the arc bulges to the page's right, the arrowhead turns
  // up-left; mirrored, the other side). A hump bulges as a curve does: a hump written going left
  // (S29202) or, mirrored, going right (S2930a) rises above its chord. Into the surface when it hits one.
  const bulge = hitSide ? left : scale(left, -1);
  const n = Math.max(1, row.count);
  const along = (x: number) => scale(d, size * x);
  switch (row.shape) {
    case 'straight':
    case 'arrowhead': {
      // Repeated strokes go out and come back, ending out.
      const k = n * 2 - 1;
      const u = t * k;
      const seg = Math.floor(Math.min(u, k - 1e-9));
      const f = u - seg;
      return { ...ZERO, offset: along(seg % 2 === 0 ? f : 1 - f) };
    }
    case 'curve': {
      const arc = ((row.arc ?? 90) * Math.PI) / 180;
      // The chord is along d: the start heading is turned right by half the arc.
      const [h, hLeft] = arcFrame(d, left, arc / 2);
      return { ...ZERO, offset: arcPoint(h, hLeft, size, arc, t) };
    }
    case 'curve-then-straight': {
      const [h, hLeft] = arcFrame(d, left, Math.PI / 4);
      if (t < 0.5) return { ...ZERO, offset: arcPoint(h, hLeft, size * 0.6, Math.PI / 2, t * 2) };
      const end = arcPoint(h, hLeft, size * 0.6, Math.PI / 2, 1);
      return { ...ZERO, offset: add(end, scale(rotateIn(d, left, Math.PI / 4), size * 0.5 * (t * 2 - 1))) };
    }
    case 'hump':
      return { ...ZERO, offset: add(along(t), scale(bulge, size * 0.35 * Math.abs(Math.sin(t * Math.PI * n)))) };
    case 'wave': {
      // One lobe per curve the glyph draws (WAVE CURVE DOUBLE: two, TRIPLE: three), side to side;
      // the last lobe bulges as a curve does and the arrowhead turns out of it (S29900, S29d00 drawn).
      const lobes = Math.sin(t * Math.PI * n) * (n % 2 === 0 ? -1 : 1);
      return { ...ZERO, offset: add(along(t), scale(bulge, size * 0.25 * lobes)) };
    }
    case 'zigzag':
    case 'peaks': {
      // Straight strokes from side to side; +1 so the path starts where the hand is.
      const w = triangle(t * n * (row.shape === 'peaks' ? 1 : 1.5)) + 1;
      return { ...ZERO, offset: add(along(t), scale(left, size * 0.3 * w)) };
    }
    case 'loop': {
      // Travel along d with a loop at the middle of each repetition.
      const a = t * Math.PI * 2 * n;
      const r = size * 0.25;
      return { ...ZERO, offset: add(along(t), add(scale(d, -r * Math.sin(a)), scale(left, r * (1 - Math.cos(a))))) };
    }
    case 'box':
    case 'corner':
    case 'check':
    case 'bend':
    case 'cross':
    case 'curved-cross':
      return { ...ZERO, offset: polyline(cornerPoints(row.shape, d, left, size), t) };
    case 'arm-circle':
    case 'wrist-circle':
    case 'finger-circles':
    case 'travel-rotation':
    case 'spiral': {
      // A circle through the start point, heading along the arrow and turning toward `left`
      // (counter-clockwise as the signer sees it for the unmirrored glyph).
      // Arm circles are drawn small but made with the whole arm.
      const diameter = size * (row.shape === 'arm-circle' ? 3 : row.shape === 'wrist-circle' ? 1.2 : row.shape === 'finger-circles' ? 0.5 : 1);
      const r = (diameter / 2) * (row.shape === 'spiral' ? 0.5 + 0.5 * t : 1);
      const a = t * Math.PI * 2 * n;
      const circle = add(scale(d, r * Math.sin(a)), scale(left, r * (1 - Math.cos(a))));
      const travel = row.shape === 'travel-rotation' || row.shape === 'spiral' ? along(t) : ([0, 0, 0] as Vec3);
      return { ...ZERO, offset: add(circle, travel) };
    }
    case 'rotation':
      // The forearm rolls one way and back per repetition (about 90°).
      return { ...ZERO, turn: m.turn * (Math.PI / 2) * Math.sin(t * Math.PI * n) };
    case 'shaking':
      return { ...ZERO, offset: scale(d, size * 0.3 * Math.sin(t * Math.PI * 8)), turn: 0.25 * Math.sin(t * Math.PI * 8) };
    case 'wrist-flex':
      return { ...ZERO, offset: scale(d, size * 0.3 * Math.sin(t * Math.PI * n)) };
    case 'squeeze':
      return { ...ZERO, fingers: 1.1 * Math.sin(t * Math.PI * n) };
    case 'flick':
      // From closed to open: fingers start curled and spring straight.
      return { ...ZERO, fingers: 1.2 * (1 - smoothstep(Math.min(1, t * n * 2 - Math.floor(t * n) * 2))) };
    case 'squeeze-flick':
      return { ...ZERO, fingers: 1.0 * Math.sin(t * Math.PI * 2) };
    case 'hinge':
      return { ...ZERO, fingers: 0.8 * Math.abs(Math.sin(t * Math.PI * n)) };
    case 'scissors':
    case 'finger-contact':
      return { ...ZERO, fingers: 0.5 * Math.sin(t * Math.PI * n) };
  }
}

const triangle = (x: number) => {
  const f = x - Math.floor(x);
  return f < 0.5 ? 4 * f - 1 : 3 - 4 * f;
};

function cornerPoints(shape: string, d: Vec3, left: Vec3, size: number): Vec3[] {
  const o: Vec3 = [0, 0, 0];
  const s = (a: number, b: number): Vec3 => add(scale(d, a * size), scale(left, b * size));
  switch (shape) {
    case 'box':
      return [o, s(0, 0.6), s(1, 0.6), s(1, 0), o];
    case 'corner':
      return [o, s(0.6, 0), s(0.6, 0.6)];
    case 'check':
      return [o, s(0.3, -0.3), s(1, 0.4)];
    case 'bend':
      return [o, s(0.6, 0), s(1, 0.3)];
    default: // crosses: one stroke, then one across it
      return [o, s(1, 0), s(0.5, 0.4), s(0.5, -0.4)];
  }
}

function polyline(points: Vec3[], t: number): Vec3 {
  const segments = points.length - 1;
  const u = Math.min(segments - 1e-9, t * segments);
  const i = Math.floor(u);
  const f = u - i;
  const a = points[i]!;
  const b = points[i + 1]!;
  return add(a, scale([b[0] - a[0], b[1] - a[1], b[2] - a[2]], f));
}
