// Shared by the movement-shape, easing and pause tests: synthesize FSW for the bundled avatar ada and
// read back where the palm really is on every frame, posed on the glTF avatar (three.js scene graph in
// Node), plus the plane geometry those tests measure with. Units: metres, humanoid frame (+X the
// signer's left, +Y up, +Z forward).
import { expect } from 'vitest';
import { parseNotation } from '../../../src/notation/index.ts';
import { synthesize, type SynthesisOptions } from '../../../src/keyframes/synthesize.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';
import { avatar } from '../avatar/helpers.ts';

export const ada = (): Promise<Avatar> => avatar('ada');

/** The clip of some FSW on ada, with no hold after each sign (so a span is only its movement). */
export function clipOf(who: Avatar, fsw: string, options: SynthesisOptions = {}): FbaClip {
  const parsed = parseNotation(fsw);
  expect(parsed.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  return synthesize(parsed.signs, { skeleton: who.skeleton, holdFrames: 0, ...options });
}

/** Where `joint` is on each frame of the first sign's span (start … end − 1). */
export function jointPath(who: Avatar, clip: FbaClip, joint = 'r_palm'): Vec3[] {
  const { start, end } = clip.spans[0]!;
  const path: Vec3[] = [];
  for (let f = start; f < end; f++) {
    who.reset();
    who.applyFrame(clip, f);
    path.push(who.jointPosition(joint));
  }
  return path;
}

/** A wall-plane point as the signer sees it on the page: u to the signer's right (−X), v up (+Y). */
export const page = (p: Vec3): [number, number] => [-p[0], p[1]];

/** Signed distance of page point p from the chord a→b, positive to the left of travel (counter-clockwise). */
export function leftOfChord(p: [number, number], a: [number, number], b: [number, number]): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  return ((p[1] - a[1]) * dx - (p[0] - a[0]) * dy) / Math.hypot(dx, dy);
}

/** Signed angle (radians, counter-clockwise positive) from page direction a to page direction b. */
export const turnAngle = (a: [number, number], b: [number, number]) => Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);

/** Shoelace area of a closed page polygon: positive when it runs counter-clockwise. */
export function signedArea(points: [number, number][]): number {
  let s = 0;
  for (let i = 0; i < points.length; i++) {
    const p = points[i]!;
    const q = points[(i + 1) % points.length]!;
    s += p[0] * q[1] - q[0] * p[1];
  }
  return s / 2;
}

/** Distances between consecutive points (the per-frame speed, metres per frame). */
export const steps = (path: Vec3[]) => path.slice(1).map((p, i) => Math.hypot(p[0] - path[i]![0], p[1] - path[i]![1], p[2] - path[i]![2]));
