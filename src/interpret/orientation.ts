// Hand and arrow orientation from a symbol's fill and rotation, in the humanoid frame (+X the
// signer's left, +Y up, +Z forward). SignWriting is drawn from the signer's own view: the page's
// right is the signer's right (−X); up the page is up (+Y) in the wall plane and forward (+Z) in the
// floor plane. Rotations 0–7 turn the glyph counter-clockwise in 45° steps; 8–f are the mirrored
// glyph turned clockwise (checked on the font's glyphs: S10001 points up-left, S10009 up-right).
import { cross, unit, type Vec3 } from '../kinematics/vec.ts';
import { HINGED_ASIDE } from '../../tables/handshapes.ts';

/** Angle of the glyph's "up" on the page, radians counter-clockwise, and whether it is mirrored. */
export function pageAngle(rotation: number): { angle: number; mirrored: boolean } {
  const mirrored = rotation >= 8;
  const steps = rotation % 8;
  return { angle: ((mirrored ? -steps : steps) * Math.PI) / 4, mirrored };
}

/** The page's [x (the reader's right), y (up)] unit vector at `angle` counter-clockwise from up. */
export function pageVector(angle: number): [x: number, y: number] {
  return [-Math.sin(angle), Math.cos(angle)];
}

/** Page direction at `angle` (counter-clockwise from up) in a plane: wall (up = +Y) or floor (up = +Z). */
export function pageDirection(angle: number, plane: 'wall' | 'floor'): Vec3 {
  const [right, up] = pageVector(angle);
  return plane === 'wall' ? [-right, up, 0] : [-right, 0, up];
}

/** Hand fills: 0–2 wall plane, 3–5 floor plane; palm, side, back as the signer sees the hand. */
export function handPlane(fill: number): { plane: 'wall' | 'floor'; seen: 'palm' | 'side' | 'back' } {
  return { plane: fill < 3 ? 'wall' : 'floor', seen: (['palm', 'side', 'back'] as const)[fill % 3]! };
}

/**
 * Finger direction and palm normal of a hand symbol.
 * Wall plane: seeing the palm, it faces the signer (−Z); the back, it faces forward (+Z). Floor plane,
 * seen from above: palm up (+Y) or down (−Y). Side view: the palm faces the other half of the glyph
 * (S10010's filled back is on its right): for an unmirrored glyph the palm faces the page's left.
 * Example: handOrientation(0, 0) → { finger: [0, 1, 0], palm: [0, 0, -1] }
 *
 * The index-thumb hinge group (HINGED_ASIDE, e.g. S1f0 = ASL G), drawn with the fingers out of the
 * square's side, in the wall plane: the glyph shows where the fingers go, bent 90° at the knuckles, and the fill which
 * way their pads face. S1f000 is the G: index and thumb toward the signer's left, pads toward the
 * signer. A finger bent 90° toward the palm points along the palm normal and its pads face back
 * toward the wrist, so the hand (wrist to knuckles) points opposite the pads and the palm faces where
 * the fingers go. In the floor plane the square's up stays the knuckles' direction and the hinged
 * fingers hang along the palm (S1f051, the ASL Q, points down); side fills keep the plain reading.
 */
export function handOrientation(fill: number, rotation: number, base?: number): { finger: Vec3; palm: Vec3 } {
  const { plane, seen } = handPlane(fill);
  const { angle, mirrored } = pageAngle(rotation);
  const finger = pageDirection(angle, plane);
  const view: Vec3 = plane === 'wall' ? [0, 0, 1] : [0, -1, 0]; // the signer's line of sight
  let palm: Vec3;
  if (seen === 'palm') palm = [-view[0], -view[1], -view[2]];
  else if (seen === 'back') palm = [...view];
  else {
    // Page-left of the finger direction, in the plane: 90° counter-clockwise as the signer sees it.
    const left = pageDirection(angle + Math.PI / 2, plane);
    palm = mirrored ? [-left[0], -left[1], -left[2]] : left;
  }
  if (base !== undefined && HINGED_ASIDE.has(base) && plane === 'wall' && seen !== 'side') {
    // Drawn to the glyph's page-left (page-right when mirrored): 90° counter-clockwise of its up.
    const left = pageDirection(angle + Math.PI / 2, plane);
    const drawn: Vec3 = mirrored ? [-left[0], -left[1], -left[2]] : left;
    return { finger: unit([-palm[0], -palm[1], -palm[2]]), palm: unit(drawn) };
  }
  return { finger: unit(finger), palm: unit(palm) };
}

/** The in-plane left of a direction as the signer sees the plane (the plane normal × direction). */
export function planeLeft(direction: Readonly<Vec3>, normalTowardSigner: Readonly<Vec3>): Vec3 {
  return unit(cross(normalTowardSigner, direction));
}
