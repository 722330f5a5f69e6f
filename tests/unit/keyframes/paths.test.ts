// Movement shapes as a person sees them: synthesize a sign, pose ada on every frame and follow the
// palm, then measure the path's geometry against the arrow's chord (start → end) in the wall plane as
// the signer sees it (page coordinates: u to the signer's right, v up). Sides and turning senses are
// those of the glyphs as the SignWriting font draws them (rotation 0 points up the page; the page is
// the signer's own view):
//   S28800 curve quarter: bulges to the page's right, the arrowhead turning up-left (counter-clockwise);
//          S28808 (mirrored) the other way; S28802 (going left) arches over the top.
//   S29200 hump: bulges to the page's right of an upward chord; S29202 (going left) and S2930a
//          (mirrored, going right) rise above their chords.
//   S29900 wave curve double: two lobes, first to the left, last to the right, the arrowhead turning
//          up-left out of it; S29d00 triple: three lobes, right–left–right.
//   S24600 zigzag: three straight strokes joined by two corners.
//   S2e300 arm circle: the arrowhead on top points left, counter-clockwise; S2e308 clockwise;
//          S2e500 two arrowheads: round twice.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Avatar } from '../../../src/avatar/binding.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { interpretSign } from '../../../src/interpret/interpret.ts';
import { landmarks } from '../../../src/interpret/space.ts';
import { samplePath } from '../../../src/keyframes/paths.ts';
import { MOVEMENTS } from '../../../tables/movements.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';
import { ada, clipOf, jointPath, leftOfChord, page, signedArea, turnAngle } from './palm-path.ts';

let who: Avatar;
beforeAll(async () => {
  who = await ada();
});

/** A right flat hand in front of the chest, palm toward the signer, moving with `movement`. */
const sign = (movement: string) => `M540x540S15a00490x480${movement}500x515`;

interface Measured {
  path: [number, number][];
  chord: number;
  /** Signed distance from the chord per frame, positive to the left of travel (metres). */
  dev: number[];
}
function measure(movement: string): Measured {
  const path = jointPath(who, clipOf(who, sign(movement))).map(page);
  const a = path[0]!;
  const b = path[path.length - 1]!;
  return { path, chord: Math.hypot(b[0] - a[0], b[1] - a[1]), dev: path.map((p) => leftOfChord(p, a, b)) };
}
const heading = (path: [number, number][], from: number, to: number): [number, number] => [path[to]![0] - path[from]![0], path[to]![1] - path[from]![1]];
const deg = (rad: number) => (rad * 180) / Math.PI;

/** Sides of the lobes a path makes about its chord, in order: +1 left of travel, −1 right. Lobes
 * shallower than `floor` (metres) are not counted, so tremor at the chord makes no lobe. */
function lobes(dev: number[], floor: number): { side: number; depth: number }[] {
  const out: { side: number; depth: number }[] = [];
  for (const d of dev) {
    if (Math.abs(d) < floor) continue;
    const side = Math.sign(d);
    const last = out[out.length - 1];
    if (last && last.side === side) last.depth = Math.max(last.depth, Math.abs(d));
    else out.push({ side, depth: Math.abs(d) });
  }
  return out;
}

describe('straight arrows and curves on the posed avatar', () => {
  it('a straight arrow (S22c00, large 14 cm) keeps the palm on its chord', () => {
    const m = measure('S22c00');
    const worst = Math.max(...m.dev.map(Math.abs));
    console.log(`straight: chord ${(m.chord * 100).toFixed(1)} cm, largest distance from it ${(worst * 1000).toFixed(1)} mm`);
    expect(m.chord).toBeGreaterThan(0.12);
    expect(worst).toBeLessThan(0.05 * m.chord);
  });

  // [key, what the glyph shows, side of the bulge (+1 left of travel, −1 right), turn (degrees, + counter-clockwise)]
  const curves: [string, string, number, number][] = [
    ['S28a00', 'quarter curve going up: bulges right, turns left', -1, 90],
    ['S28a08', 'mirrored: bulges left, turns right', 1, -90],
    ['S28a02', 'going left: arches over the top (right of a leftward travel is up)', -1, 90],
    ['S28a0a', 'mirrored, going right: arches over the top too', 1, -90],
    ['S28e00', 'half circle going up: bulges right, turns left by 180°', -1, 180],
    ['S28e08', 'mirrored half circle: bulges left, turns right', 1, -180],
  ];
  for (const [key, what, side, turn] of curves) {
    it(`${key}: ${what}`, () => {
      const m = measure(key);
      const n = m.path.length - 1;
      const bulge = Math.max(...m.dev.map((d) => d * side));
      const wrongSide = Math.max(...m.dev.map((d) => -d * side));
      // Headings over the first and last fifth of the frames.
      const turned = deg(turnAngle(heading(m.path, 0, Math.round(n / 5)), heading(m.path, n - Math.round(n / 5), n)));
      // A circular arc of angle θ over chord c bulges by c·(1 − cos(θ/2)) / (2·sin(θ/2)): 0.21·c for a
      // quarter, 0.5·c for a half circle.
      const theta = (Math.abs(turn) * Math.PI) / 180;
      const sagitta = (m.chord * (1 - Math.cos(theta / 2))) / (2 * Math.sin(theta / 2));
      console.log(`${key}: chord ${(m.chord * 100).toFixed(1)} cm, bulge ${(bulge * 100).toFixed(1)} cm (arc ${(sagitta * 100).toFixed(1)}), on the other side ${(wrongSide * 1000).toFixed(1)} mm, heading turned ${turned.toFixed(0)}°`);
      expect(m.chord).toBeGreaterThan(0.1);
      expect(bulge).toBeGreaterThan(0.7 * sagitta);
      expect(wrongSide).toBeLessThan(0.003);
      // Measured over fifths, the heading turns by 3/5 of the arc or more, the right way.
      expect(turned * Math.sign(turn)).toBeGreaterThan(Math.abs(turn) * 0.5);
    });
  }
});

describe('humps, waves and zigzags on the posed avatar', () => {
  const humps: [string, string, number][] = [
    ['S29402', 'going left: rises above the chord (right of travel)', -1],
    ['S2940a', 'mirrored, going right: rises above the chord (left of travel)', 1],
    ['S29400', 'going up: bulges to the signer\'s right', -1],
  ];
  for (const [key, what, side] of humps) {
    it(`hump ${key}: ${what} midway, and returns to the chord`, () => {
      const m = measure(key);
      const n = m.path.length - 1;
      const mid = m.dev[Math.round(n / 2)]! * side;
      const peakAt = m.dev.map((d) => d * side).indexOf(Math.max(...m.dev.map((d) => d * side)));
      console.log(`${key}: chord ${(m.chord * 100).toFixed(1)} cm, midway ${(mid * 100).toFixed(1)} cm off it, highest at frame ${peakAt} of ${n}`);
      expect(mid).toBeGreaterThan(0.2 * m.chord);
      expect(peakAt / n).toBeGreaterThan(0.3);
      expect(peakAt / n).toBeLessThan(0.7);
      // Rises and comes back down: near the chord at both ends, never on the other side.
      expect(Math.abs(m.dev[Math.round(n / 10)]!)).toBeLessThan(mid / 2);
      expect(Math.abs(m.dev[n - Math.round(n / 10)]!)).toBeLessThan(mid / 2);
      expect(Math.min(...m.dev.map((d) => d * side))).toBeGreaterThan(-0.003);
      if (key === 'S29402' || key === 'S2940a') {
        // "Above": the palm midway is higher than at both ends.
        const { path } = m;
        expect(path[Math.round(n / 2)]![1] - Math.max(path[0]![1], path[n]![1])).toBeGreaterThan(0.2 * m.chord);
      }
    });
  }

  // [key, lobes written, first lobe's side]
  const waves: [string, number, number][] = [
    ['S29b00', 2, 1],
    ['S29e00', 3, -1],
  ];
  for (const [key, count, first] of waves) {
    it(`wave ${key}: crosses the chord from side to side, ${count} lobes, the last to the right of travel`, () => {
      const m = measure(key);
      const found = lobes(m.dev, 0.1 * m.chord);
      console.log(`${key}: chord ${(m.chord * 100).toFixed(1)} cm, lobes ${found.map((l) => `${l.side > 0 ? 'L' : 'R'} ${(l.depth * 100).toFixed(1)} cm`).join(', ')}`);
      expect(found.map((l) => l.side)).toEqual(Array.from({ length: count }, (_, i) => (i % 2 === 0 ? first : -first)));
      expect(found[found.length - 1]!.side).toBe(-1);
      for (const l of found) expect(l.depth).toBeGreaterThan(0.15 * m.chord);
    });
  }

  it('zigzag S24700: straight strokes joined by two sharp corners, going from side to side', () => {
    const m = measure('S24700');
    const { path } = m;
    const n = path.length - 1;
    // Turning at each frame, headings over 3 frames either side (the strokes are 20 frames long).
    const w = 3;
    const turning = path.map((_, i) => (i < w || i > n - w ? 0 : Math.abs(deg(turnAngle(heading(path, i - w, i), heading(path, i, i + w))))));
    const corners = turning.flatMap((a, i) => (a > 60 && a >= (turning[i - 1] ?? 0) && a > (turning[i + 1] ?? 0) ? [i] : []));
    // Between the corners the strokes are straight: no frame away from a corner turns by more than 10°.
    const bent = turning.flatMap((a, i) => (a > 10 && corners.every((c) => Math.abs(c - i) > w) ? [i] : []));
    const lateral = Math.max(...m.dev) - Math.min(...m.dev);
    console.log(`zigzag: corners at frames ${corners.join(', ')} of ${n} (${corners.map((c) => turning[c]!.toFixed(0)).join('°, ')}°), width ${(lateral * 100).toFixed(1)} cm, bent frames: ${bent.join(', ') || 'none'}`);
    expect(corners.length).toBe(2);
    expect(bent).toEqual([]);
    expect(lateral).toBeGreaterThan(0.05);
  });
});

describe('circles on the posed avatar', () => {
  /** Total angle the path sweeps about its centroid, in turns (+ counter-clockwise). */
  const winding = (path: [number, number][]) => {
    const cu = path.reduce((s, p) => s + p[0], 0) / path.length;
    const cv = path.reduce((s, p) => s + p[1], 0) / path.length;
    let total = 0;
    for (let i = 1; i < path.length; i++) total += turnAngle([path[i - 1]![0] - cu, path[i - 1]![1] - cv], [path[i]![0] - cu, path[i]![1] - cv]);
    return total / (2 * Math.PI);
  };
  // [key, what, turns (+ counter-clockwise as the signer sees)]
  const circles: [string, string, number][] = [
    ['S2e300', 'arm circle: counter-clockwise as the signer sees it', 1],
    ['S2e308', 'mirrored arm circle: clockwise', -1],
    ['S2e500', 'double arm circle: counter-clockwise, round twice', 2],
  ];
  for (const [key, what, turns] of circles) {
    it(`${key} ${what}; returns to its start and encloses the circle's area`, () => {
      const path = jointPath(who, clipOf(who, sign(key))).map(page);
      const n = path.length - 1;
      const across = Math.max(...path.map((p) => Math.hypot(p[0] - path[0]![0], p[1] - path[0]![1])));
      const back = Math.hypot(path[n]![0] - path[0]![0], path[n]![1] - path[0]![1]);
      // One round's area against a circle of the measured diameter.
      const round = path.slice(0, Math.round(n / Math.abs(turns)) + 1);
      const area = signedArea(round);
      const circle = (Math.PI * across * across) / 4;
      const wound = winding(path);
      console.log(`${key}: ${(across * 100).toFixed(1)} cm across, ends ${(back * 1000).toFixed(1)} mm from its start, area ${(area / circle).toFixed(2)} of the circle, ${wound.toFixed(2)} turns`);
      expect(across).toBeGreaterThan(0.08);
      expect(back).toBeLessThan(0.1 * across);
      expect((area / circle) * Math.sign(turns)).toBeGreaterThan(0.8);
      expect(Math.abs(wound - turns)).toBeLessThan(0.15);
    });
  }
});

describe('samplePath itself', () => {
  const body = landmarks(DEFAULT_SKELETON);
  const plan = (movement: string) => interpretSign(parseNotation(sign(movement)).signs[0]!, body).movements[0]!;

  it('every path starts where the hand is (offset 0 at t = 0)', () => {
    const off: string[] = [];
    for (const [base, row] of MOVEMENTS) {
      if (row.k === 0) continue; // arrowheads modify the arrow they are drawn on
      const key = `S${base.toString(16)}00`;
      const o: Vec3 = samplePath(plan(key), 0).offset;
      if (Math.hypot(...o) > 1e-9) off.push(`${key} ${row.shape} starts ${(Math.hypot(...o) * 100).toFixed(1)} cm away`);
    }
    expect(off).toEqual([]);
  });

  it('a quarter curve going up (S28a00) bulges to the signer\'s right (−X) and ends straight above its start', () => {
    const m = plan('S28a00');
    const mid = samplePath(m, 0.5).offset;
    const end = samplePath(m, 1).offset;
    expect(mid[0]).toBeLessThan(-0.02);
    expect(Math.abs(end[0])).toBeLessThan(1e-9);
    expect(end[1]).toBeCloseTo(0.14, 6);
    expect(samplePath(plan('S28a08'), 0.5).offset[0]).toBeGreaterThan(0.02);
  });

  it('a hump going left (S29402) is up midway and back on the line at the end', () => {
    const m = plan('S29402');
    expect(samplePath(m, 0.5).offset[1]).toBeGreaterThan(0.03);
    expect(Math.abs(samplePath(m, 1).offset[1])).toBeLessThan(1e-9);
  });
});
