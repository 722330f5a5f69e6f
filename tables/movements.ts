/**
 * Movement symbols S205–S2FE: contact, finger movements, arrows and circles, dynamics and timing.
 *
 * Source: written by the team from the ISWA 2010 symbol names (the Unicode 8 SignWriting names: plane
 * WALLPLANE / FLOORPLANE / DIAGONAL, shape STRAIGHT, CURVE QUARTER / HALF / THREE-QUARTER, HUMP, LOOP,
 * WAVE, ZIGZAG, PEAKS, BOX, CORNER, CHECK, BEND, CROSS, ROTATION, ARM / WRIST / FINGER CIRCLE, SHAKING,
 * SPIRAL, size SMALL … LARGEST, count SINGLE / DOUBLE / TRIPLE, ALTERNATING, HITTING FRONT WALL / CHEST /
 * CEILING / FLOOR) and from the glyphs (rotation 0 of an arrow points up the page; rotations 1–7 turn
 * counter-clockwise in 45° steps, 8–f are the mirrored glyph turned clockwise). The paper
 * (Papadogiorgaki et al.) gives the rule N = k·D·P and +2 / +4 frames for single / double contact;
 * k, the number of key-frame segments of a movement, is ours: one per straight stroke, one per quarter
 * turn of a curve, four per full circle.
 * tests/unit/notation/iswa-categories.test.ts checks the movement bases' groups against the names file;
 * tests/unit/keyframes/paths.test.ts samples every row's path (each starts where the hand is).
 *
 * Row format: MOVEMENT_SHAPES and CONTACT_KINDS, name → what the shape or kind does; MOVEMENTS, CONTACTS
 * and DYNAMICS, [base, descriptor]. Sizes are path extents: small 4 cm, medium 8 cm, large 14 cm,
 * largest 22 cm (MOVEMENT_SIZES). `arc` in degrees. `hits`: the curve bends out of its plane into the
 * named surface (front wall = away from the signer, chest, ceiling, floor).
 */

export const MOVEMENT_SIZES = { small: 0.04, medium: 0.08, large: 0.14, largest: 0.22 } as const;
export type MovementSize = keyof typeof MOVEMENT_SIZES;

/**
 * Every movement shape the rows name, and what a shape says beyond its path. `fingers`: the fingers
 * move (squeeze, flick, hinge …), not the hand, so the movement acts on every hand present whatever
 * arrow fill is drawn. Each shape's path is one sampler of src/keyframes/paths.ts (`SAMPLERS`, keyed
 * by these names: a shape without one does not compile).
 */
export const MOVEMENT_SHAPES = {
  squeeze: { fingers: true },
  flick: { fingers: true },
  'squeeze-flick': { fingers: true },
  hinge: { fingers: true },
  scissors: { fingers: true },
  'finger-contact': { fingers: true },
  straight: { fingers: false },
  arrowhead: { fingers: false },
  'wrist-flex': { fingers: false },
  cross: { fingers: false },
  'curved-cross': { fingers: false },
  bend: { fingers: false },
  corner: { fingers: false },
  check: { fingers: false },
  box: { fingers: false },
  zigzag: { fingers: false },
  peaks: { fingers: false },
  curve: { fingers: false },
  'curve-then-straight': { fingers: false },
  hump: { fingers: false },
  loop: { fingers: false },
  wave: { fingers: false },
  rotation: { fingers: false },
  shaking: { fingers: false },
  'arm-circle': { fingers: false },
  'wrist-circle': { fingers: false },
  'finger-circles': { fingers: false },
  'travel-rotation': { fingers: false },
  spiral: { fingers: false },
} as const satisfies Readonly<Record<string, { readonly fingers: boolean }>>;

export type MovementShape = keyof typeof MOVEMENT_SHAPES;

export type MovementPlane = 'wall' | 'floor' | 'diagonal-away' | 'diagonal-towards';

export interface MovementRow {
  readonly shape: MovementShape;
  readonly plane: MovementPlane;
  readonly size: MovementSize;
  /** Repetitions the symbol shows (double, triple, multiple). */
  readonly count: number;
  /** Key-frame segments of one performance (the paper's k). 0: modifies the arrow it is drawn on. */
  readonly k: number;
  readonly arc?: number;
  readonly hits?: 'front-wall' | 'chest' | 'ceiling' | 'floor';
  readonly rotationPlane?: 'wall' | 'floor';
  /** The two hands take turns. */
  readonly alternating?: boolean;
  /** Drawn between the hands: both hands move toward or away from each other. */
  readonly between?: boolean;
}

export const MOVEMENTS: ReadonlyMap<number, MovementRow> = new Map<number, MovementRow>([
  [0x216, { shape: 'squeeze', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x217, { shape: 'squeeze', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x218, { shape: 'squeeze', plane: 'wall', size: 'large', count: 2, k: 4 }],
  [0x219, { shape: 'squeeze', plane: 'wall', size: 'small', count: 2, k: 4 }],
  [0x21a, { shape: 'squeeze', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x21b, { shape: 'flick', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x21c, { shape: 'flick', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x21d, { shape: 'flick', plane: 'wall', size: 'large', count: 2, k: 4 }],
  [0x21e, { shape: 'flick', plane: 'wall', size: 'small', count: 2, k: 4 }],
  [0x21f, { shape: 'flick', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x220, { shape: 'squeeze-flick', plane: 'wall', size: 'medium', count: 1, k: 2, alternating: true }],
  [0x221, { shape: 'hinge', plane: 'wall', size: 'large', count: 2, k: 4 }],
  [0x222, { shape: 'hinge', plane: 'wall', size: 'small', count: 2, k: 4 }],
  [0x223, { shape: 'hinge', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x224, { shape: 'hinge', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x225, { shape: 'hinge', plane: 'wall', size: 'large', count: 2, k: 4, alternating: true }],
  [0x226, { shape: 'hinge', plane: 'wall', size: 'small', count: 2, k: 4, alternating: true }],
  [0x227, { shape: 'scissors', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x228, { shape: 'finger-contact', plane: 'wall', size: 'medium', count: 1, k: 1 }],
  [0x229, { shape: 'finger-contact', plane: 'floor', size: 'medium', count: 1, k: 1 }],
  [0x22a, { shape: 'straight', plane: 'wall', size: 'small', count: 1, k: 1 }],
  [0x22b, { shape: 'straight', plane: 'wall', size: 'medium', count: 1, k: 1 }],
  [0x22c, { shape: 'straight', plane: 'wall', size: 'large', count: 1, k: 1 }],
  [0x22d, { shape: 'straight', plane: 'wall', size: 'largest', count: 1, k: 1 }],
  [0x22e, { shape: 'wrist-flex', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x22f, { shape: 'straight', plane: 'wall', size: 'medium', count: 2, k: 2 }],
  [0x230, { shape: 'wrist-flex', plane: 'wall', size: 'medium', count: 2, k: 4 }],
  [0x231, { shape: 'straight', plane: 'wall', size: 'medium', count: 2, k: 2, alternating: true }],
  [0x232, { shape: 'wrist-flex', plane: 'wall', size: 'medium', count: 2, k: 4, alternating: true }],
  [0x233, { shape: 'cross', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x234, { shape: 'straight', plane: 'wall', size: 'medium', count: 3, k: 3 }],
  [0x235, { shape: 'wrist-flex', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x236, { shape: 'straight', plane: 'wall', size: 'medium', count: 3, k: 3, alternating: true }],
  [0x237, { shape: 'wrist-flex', plane: 'wall', size: 'medium', count: 3, k: 6, alternating: true }],
  [0x238, { shape: 'bend', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x239, { shape: 'bend', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x23a, { shape: 'bend', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x23b, { shape: 'corner', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x23c, { shape: 'corner', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x23d, { shape: 'corner', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x23e, { shape: 'corner', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x23f, { shape: 'check', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x240, { shape: 'check', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x241, { shape: 'check', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x242, { shape: 'box', plane: 'wall', size: 'small', count: 1, k: 4 }],
  [0x243, { shape: 'box', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x244, { shape: 'box', plane: 'wall', size: 'large', count: 1, k: 4 }],
  [0x245, { shape: 'zigzag', plane: 'wall', size: 'small', count: 1, k: 3 }],
  [0x246, { shape: 'zigzag', plane: 'wall', size: 'medium', count: 1, k: 3 }],
  [0x247, { shape: 'zigzag', plane: 'wall', size: 'large', count: 1, k: 3 }],
  [0x248, { shape: 'peaks', plane: 'wall', size: 'small', count: 1, k: 4 }],
  [0x249, { shape: 'peaks', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x24a, { shape: 'peaks', plane: 'wall', size: 'large', count: 1, k: 4 }],
  [0x24b, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 1, k: 4, rotationPlane: 'wall' }],
  [0x24c, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 2, k: 8, rotationPlane: 'wall' }],
  [0x24d, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 1, k: 4, rotationPlane: 'wall', alternating: true }],
  [0x24e, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 1, k: 4, rotationPlane: 'floor' }],
  [0x24f, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 2, k: 8, rotationPlane: 'floor' }],
  [0x250, { shape: 'travel-rotation', plane: 'wall', size: 'medium', count: 1, k: 4, rotationPlane: 'floor', alternating: true }],
  [0x251, { shape: 'shaking', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x252, { shape: 'spiral', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x253, { shape: 'spiral', plane: 'wall', size: 'medium', count: 2, k: 8 }],
  [0x254, { shape: 'spiral', plane: 'wall', size: 'medium', count: 3, k: 12 }],
  [0x255, { shape: 'straight', plane: 'diagonal-away', size: 'small', count: 1, k: 1 }],
  [0x256, { shape: 'straight', plane: 'diagonal-away', size: 'medium', count: 1, k: 1 }],
  [0x257, { shape: 'straight', plane: 'diagonal-away', size: 'large', count: 1, k: 1 }],
  [0x258, { shape: 'straight', plane: 'diagonal-away', size: 'largest', count: 1, k: 1 }],
  [0x259, { shape: 'straight', plane: 'diagonal-towards', size: 'small', count: 1, k: 1 }],
  [0x25a, { shape: 'straight', plane: 'diagonal-towards', size: 'medium', count: 1, k: 1 }],
  [0x25b, { shape: 'straight', plane: 'diagonal-towards', size: 'large', count: 1, k: 1 }],
  [0x25c, { shape: 'straight', plane: 'diagonal-towards', size: 'largest', count: 1, k: 1 }],
  [0x25d, { shape: 'straight', plane: 'diagonal-away', size: 'small', count: 1, k: 1, between: true }],
  [0x25e, { shape: 'straight', plane: 'diagonal-away', size: 'medium', count: 1, k: 1, between: true }],
  [0x25f, { shape: 'straight', plane: 'diagonal-away', size: 'large', count: 1, k: 1, between: true }],
  [0x260, { shape: 'straight', plane: 'diagonal-away', size: 'largest', count: 1, k: 1, between: true }],
  [0x261, { shape: 'straight', plane: 'diagonal-towards', size: 'small', count: 1, k: 1, between: true }],
  [0x262, { shape: 'straight', plane: 'diagonal-towards', size: 'medium', count: 1, k: 1, between: true }],
  [0x263, { shape: 'straight', plane: 'diagonal-towards', size: 'large', count: 1, k: 1, between: true }],
  [0x264, { shape: 'straight', plane: 'diagonal-towards', size: 'largest', count: 1, k: 1, between: true }],
  [0x265, { shape: 'straight', plane: 'floor', size: 'small', count: 1, k: 1 }],
  [0x266, { shape: 'straight', plane: 'floor', size: 'medium', count: 1, k: 1 }],
  [0x267, { shape: 'straight', plane: 'floor', size: 'large', count: 1, k: 1 }],
  [0x268, { shape: 'straight', plane: 'floor', size: 'largest', count: 1, k: 1 }],
  [0x269, { shape: 'wrist-flex', plane: 'floor', size: 'medium', count: 1, k: 2 }],
  [0x26a, { shape: 'straight', plane: 'floor', size: 'medium', count: 2, k: 2 }],
  [0x26b, { shape: 'wrist-flex', plane: 'floor', size: 'medium', count: 2, k: 4 }],
  [0x26c, { shape: 'straight', plane: 'floor', size: 'medium', count: 2, k: 2, alternating: true }],
  [0x26d, { shape: 'wrist-flex', plane: 'floor', size: 'medium', count: 2, k: 4, alternating: true }],
  [0x26e, { shape: 'cross', plane: 'floor', size: 'medium', count: 1, k: 2 }],
  [0x26f, { shape: 'straight', plane: 'floor', size: 'medium', count: 3, k: 3 }],
  [0x270, { shape: 'wrist-flex', plane: 'floor', size: 'medium', count: 3, k: 6 }],
  [0x271, { shape: 'straight', plane: 'floor', size: 'medium', count: 3, k: 3, alternating: true }],
  [0x272, { shape: 'wrist-flex', plane: 'floor', size: 'medium', count: 3, k: 6, alternating: true }],
  [0x273, { shape: 'bend', plane: 'floor', size: 'medium', count: 1, k: 2 }],
  [0x274, { shape: 'corner', plane: 'floor', size: 'small', count: 1, k: 2 }],
  [0x275, { shape: 'corner', plane: 'floor', size: 'medium', count: 1, k: 2 }],
  [0x276, { shape: 'corner', plane: 'floor', size: 'large', count: 1, k: 2 }],
  [0x277, { shape: 'check', plane: 'floor', size: 'medium', count: 1, k: 2 }],
  [0x278, { shape: 'box', plane: 'floor', size: 'small', count: 1, k: 4 }],
  [0x279, { shape: 'box', plane: 'floor', size: 'medium', count: 1, k: 4 }],
  [0x27a, { shape: 'box', plane: 'floor', size: 'large', count: 1, k: 4 }],
  [0x27b, { shape: 'zigzag', plane: 'floor', size: 'small', count: 1, k: 3 }],
  [0x27c, { shape: 'zigzag', plane: 'floor', size: 'medium', count: 1, k: 3 }],
  [0x27d, { shape: 'zigzag', plane: 'floor', size: 'large', count: 1, k: 3 }],
  [0x27e, { shape: 'peaks', plane: 'floor', size: 'small', count: 1, k: 4 }],
  [0x27f, { shape: 'peaks', plane: 'floor', size: 'medium', count: 1, k: 4 }],
  [0x280, { shape: 'peaks', plane: 'floor', size: 'large', count: 1, k: 4 }],
  [0x281, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 1, k: 4, rotationPlane: 'floor' }],
  [0x282, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 2, k: 8, rotationPlane: 'floor' }],
  [0x283, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 1, k: 4, rotationPlane: 'floor', alternating: true }],
  [0x284, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 1, k: 4, rotationPlane: 'wall' }],
  [0x285, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 2, k: 8, rotationPlane: 'wall' }],
  [0x286, { shape: 'travel-rotation', plane: 'floor', size: 'medium', count: 1, k: 4, rotationPlane: 'wall', alternating: true }],
  [0x287, { shape: 'shaking', plane: 'floor', size: 'medium', count: 1, k: 4 }],
  [0x288, { shape: 'curve', plane: 'wall', size: 'small', count: 1, k: 1, arc: 90 }],
  [0x289, { shape: 'curve', plane: 'wall', size: 'medium', count: 1, k: 1, arc: 90 }],
  [0x28a, { shape: 'curve', plane: 'wall', size: 'large', count: 1, k: 1, arc: 90 }],
  [0x28b, { shape: 'curve', plane: 'wall', size: 'largest', count: 1, k: 1, arc: 90 }],
  [0x28c, { shape: 'curve', plane: 'wall', size: 'small', count: 1, k: 2, arc: 180 }],
  [0x28d, { shape: 'curve', plane: 'wall', size: 'medium', count: 1, k: 2, arc: 180 }],
  [0x28e, { shape: 'curve', plane: 'wall', size: 'large', count: 1, k: 2, arc: 180 }],
  [0x28f, { shape: 'curve', plane: 'wall', size: 'largest', count: 1, k: 2, arc: 180 }],
  [0x290, { shape: 'curve', plane: 'wall', size: 'small', count: 1, k: 3, arc: 270 }],
  [0x291, { shape: 'curve', plane: 'wall', size: 'medium', count: 1, k: 3, arc: 270 }],
  [0x292, { shape: 'hump', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x293, { shape: 'hump', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x294, { shape: 'hump', plane: 'wall', size: 'large', count: 1, k: 2 }],
  [0x295, { shape: 'loop', plane: 'wall', size: 'small', count: 1, k: 3 }],
  [0x296, { shape: 'loop', plane: 'wall', size: 'medium', count: 1, k: 3 }],
  [0x297, { shape: 'loop', plane: 'wall', size: 'large', count: 1, k: 3 }],
  [0x298, { shape: 'loop', plane: 'wall', size: 'small', count: 2, k: 6 }],
  [0x299, { shape: 'wave', plane: 'wall', size: 'small', count: 2, k: 4 }],
  [0x29a, { shape: 'wave', plane: 'wall', size: 'medium', count: 2, k: 4 }],
  [0x29b, { shape: 'wave', plane: 'wall', size: 'large', count: 2, k: 4 }],
  [0x29c, { shape: 'wave', plane: 'wall', size: 'small', count: 3, k: 6 }],
  [0x29d, { shape: 'wave', plane: 'wall', size: 'medium', count: 3, k: 6 }],
  [0x29e, { shape: 'wave', plane: 'wall', size: 'large', count: 3, k: 6 }],
  [0x29f, { shape: 'curve-then-straight', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x2a0, { shape: 'curved-cross', plane: 'wall', size: 'small', count: 1, k: 2 }],
  [0x2a1, { shape: 'curved-cross', plane: 'wall', size: 'medium', count: 1, k: 2 }],
  [0x2a2, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x2a3, { shape: 'rotation', plane: 'wall', size: 'medium', count: 2, k: 8 }],
  [0x2a4, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4, alternating: true }],
  [0x2a5, { shape: 'shaking', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x2a6, { shape: 'curve', plane: 'wall', size: 'medium', count: 1, k: 1, arc: 90, hits: 'front-wall' }],
  [0x2a7, { shape: 'hump', plane: 'wall', size: 'medium', count: 1, k: 2, hits: 'front-wall' }],
  [0x2a8, { shape: 'loop', plane: 'wall', size: 'medium', count: 1, k: 3, hits: 'front-wall' }],
  [0x2a9, { shape: 'wave', plane: 'wall', size: 'medium', count: 2, k: 4, hits: 'front-wall' }],
  [0x2aa, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4, hits: 'front-wall' }],
  [0x2ab, { shape: 'rotation', plane: 'wall', size: 'medium', count: 2, k: 8, hits: 'front-wall' }],
  [0x2ac, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4, hits: 'front-wall', alternating: true }],
  [0x2ad, { shape: 'curve', plane: 'wall', size: 'medium', count: 1, k: 1, arc: 90, hits: 'chest' }],
  [0x2ae, { shape: 'hump', plane: 'wall', size: 'medium', count: 1, k: 2, hits: 'chest' }],
  [0x2af, { shape: 'loop', plane: 'wall', size: 'medium', count: 1, k: 3, hits: 'chest' }],
  [0x2b0, { shape: 'wave', plane: 'wall', size: 'medium', count: 2, k: 4, hits: 'chest' }],
  [0x2b1, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4, hits: 'chest' }],
  [0x2b2, { shape: 'rotation', plane: 'wall', size: 'medium', count: 2, k: 8, hits: 'chest' }],
  [0x2b3, { shape: 'rotation', plane: 'wall', size: 'medium', count: 1, k: 4, hits: 'chest', alternating: true }],
  [0x2b4, { shape: 'wave', plane: 'wall', size: 'small', count: 2, k: 4 }],
  [0x2b5, { shape: 'wave', plane: 'wall', size: 'medium', count: 2, k: 4 }],
  [0x2b6, { shape: 'wave', plane: 'wall', size: 'large', count: 2, k: 4 }],
  [0x2b7, { shape: 'curve', plane: 'floor', size: 'small', count: 1, k: 1, arc: 90, hits: 'ceiling' }],
  [0x2b8, { shape: 'curve', plane: 'floor', size: 'large', count: 1, k: 1, arc: 90, hits: 'ceiling' }],
  [0x2b9, { shape: 'hump', plane: 'floor', size: 'small', count: 2, k: 4, hits: 'ceiling' }],
  [0x2ba, { shape: 'hump', plane: 'floor', size: 'large', count: 2, k: 4, hits: 'ceiling' }],
  [0x2bb, { shape: 'hump', plane: 'floor', size: 'small', count: 3, k: 6, hits: 'ceiling' }],
  [0x2bc, { shape: 'hump', plane: 'floor', size: 'large', count: 3, k: 6, hits: 'ceiling' }],
  [0x2bd, { shape: 'loop', plane: 'floor', size: 'small', count: 1, k: 3, hits: 'ceiling' }],
  [0x2be, { shape: 'loop', plane: 'floor', size: 'large', count: 1, k: 3, hits: 'ceiling' }],
  [0x2bf, { shape: 'loop', plane: 'floor', size: 'small', count: 2, k: 6, hits: 'ceiling' }],
  [0x2c0, { shape: 'loop', plane: 'floor', size: 'large', count: 2, k: 6, hits: 'ceiling' }],
  [0x2c1, { shape: 'wave', plane: 'floor', size: 'small', count: 2, k: 4, hits: 'ceiling' }],
  [0x2c2, { shape: 'wave', plane: 'floor', size: 'large', count: 2, k: 4, hits: 'ceiling' }],
  [0x2c3, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'ceiling' }],
  [0x2c4, { shape: 'rotation', plane: 'floor', size: 'medium', count: 2, k: 8, hits: 'ceiling' }],
  [0x2c5, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'ceiling', alternating: true }],
  [0x2c6, { shape: 'curve', plane: 'floor', size: 'small', count: 1, k: 1, arc: 90, hits: 'floor' }],
  [0x2c7, { shape: 'curve', plane: 'floor', size: 'large', count: 1, k: 1, arc: 90, hits: 'floor' }],
  [0x2c8, { shape: 'hump', plane: 'floor', size: 'small', count: 2, k: 4, hits: 'floor' }],
  [0x2c9, { shape: 'hump', plane: 'floor', size: 'large', count: 2, k: 4, hits: 'floor' }],
  [0x2ca, { shape: 'hump', plane: 'floor', size: 'small', count: 3, k: 6, hits: 'floor' }],
  [0x2cb, { shape: 'hump', plane: 'floor', size: 'large', count: 3, k: 6, hits: 'floor' }],
  [0x2cc, { shape: 'loop', plane: 'floor', size: 'small', count: 1, k: 3, hits: 'floor' }],
  [0x2cd, { shape: 'loop', plane: 'floor', size: 'large', count: 1, k: 3, hits: 'floor' }],
  [0x2ce, { shape: 'loop', plane: 'floor', size: 'small', count: 2, k: 6, hits: 'floor' }],
  [0x2cf, { shape: 'loop', plane: 'floor', size: 'large', count: 2, k: 6, hits: 'floor' }],
  [0x2d0, { shape: 'wave', plane: 'floor', size: 'small', count: 2, k: 4, hits: 'floor' }],
  [0x2d1, { shape: 'wave', plane: 'floor', size: 'large', count: 2, k: 4, hits: 'floor' }],
  [0x2d2, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'floor' }],
  [0x2d3, { shape: 'rotation', plane: 'floor', size: 'medium', count: 2, k: 8, hits: 'floor' }],
  [0x2d4, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'floor', alternating: true }],
  [0x2d5, { shape: 'curve', plane: 'floor', size: 'small', count: 1, k: 2, arc: 120 }],
  [0x2d6, { shape: 'curve', plane: 'floor', size: 'medium', count: 1, k: 2, arc: 120 }],
  [0x2d7, { shape: 'curve', plane: 'floor', size: 'large', count: 1, k: 2, arc: 120 }],
  [0x2d8, { shape: 'curve', plane: 'floor', size: 'largest', count: 1, k: 2, arc: 120 }],
  [0x2d9, { shape: 'curve', plane: 'floor', size: 'medium', count: 2, k: 2, arc: 120 }],
  [0x2da, { shape: 'hump', plane: 'floor', size: 'small', count: 1, k: 2 }],
  [0x2db, { shape: 'loop', plane: 'floor', size: 'small', count: 1, k: 3 }],
  [0x2dc, { shape: 'wave', plane: 'floor', size: 'medium', count: 2, k: 4 }],
  [0x2dd, { shape: 'wave', plane: 'floor', size: 'small', count: 2, k: 4 }],
  [0x2de, { shape: 'wave', plane: 'floor', size: 'large', count: 2, k: 4 }],
  [0x2df, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4 }],
  [0x2e0, { shape: 'rotation', plane: 'floor', size: 'medium', count: 2, k: 8 }],
  [0x2e1, { shape: 'rotation', plane: 'floor', size: 'medium', count: 1, k: 4, alternating: true }],
  [0x2e2, { shape: 'shaking', plane: 'floor', size: 'medium', count: 1, k: 4 }],
  [0x2e3, { shape: 'arm-circle', plane: 'wall', size: 'small', count: 1, k: 4 }],
  [0x2e4, { shape: 'arm-circle', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x2e5, { shape: 'arm-circle', plane: 'wall', size: 'small', count: 2, k: 8 }],
  [0x2e6, { shape: 'arm-circle', plane: 'wall', size: 'medium', count: 2, k: 8 }],
  [0x2e7, { shape: 'arm-circle', plane: 'floor', size: 'small', count: 1, k: 4, hits: 'front-wall' }],
  [0x2e8, { shape: 'arm-circle', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'front-wall' }],
  [0x2e9, { shape: 'arm-circle', plane: 'floor', size: 'large', count: 1, k: 4, hits: 'front-wall' }],
  [0x2ea, { shape: 'arm-circle', plane: 'floor', size: 'small', count: 2, k: 8, hits: 'front-wall' }],
  [0x2eb, { shape: 'arm-circle', plane: 'floor', size: 'medium', count: 2, k: 8, hits: 'front-wall' }],
  [0x2ec, { shape: 'arm-circle', plane: 'floor', size: 'large', count: 2, k: 8, hits: 'front-wall' }],
  [0x2ed, { shape: 'wrist-circle', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x2ee, { shape: 'wrist-circle', plane: 'wall', size: 'medium', count: 2, k: 8 }],
  [0x2ef, { shape: 'wrist-circle', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'front-wall' }],
  [0x2f0, { shape: 'wrist-circle', plane: 'floor', size: 'medium', count: 2, k: 8, hits: 'front-wall' }],
  [0x2f1, { shape: 'finger-circles', plane: 'wall', size: 'medium', count: 1, k: 4 }],
  [0x2f2, { shape: 'finger-circles', plane: 'wall', size: 'medium', count: 2, k: 8 }],
  [0x2f3, { shape: 'finger-circles', plane: 'floor', size: 'medium', count: 1, k: 4, hits: 'front-wall' }],
  [0x2f4, { shape: 'finger-circles', plane: 'floor', size: 'medium', count: 2, k: 8, hits: 'front-wall' }],
  [0x2f5, { shape: 'arrowhead', plane: 'wall', size: 'small', count: 1, k: 0 }],
  [0x2f6, { shape: 'arrowhead', plane: 'wall', size: 'large', count: 1, k: 0 }],
]);

/**
 * Every contact kind the rows name, and how it touches. `slides`: the hand keeps touching while it
 * moves along the skin (brush, rub), the movement's part into or out of the surface dropped; the
 * others stand off and touch once or twice (src/keyframes/hand-progress.ts).
 */
export const CONTACT_KINDS = {
  touch: { slides: false },
  grasp: { slides: false },
  strike: { slides: false },
  brush: { slides: true },
  rub: { slides: true },
  surface: { slides: false },
} as const satisfies Readonly<Record<string, { readonly slides: boolean }>>;

export type ContactKind = keyof typeof CONTACT_KINDS;

export interface ContactRow {
  readonly kind: ContactKind;
  /** single: one contact (+2 frames); multiple: repeated (+4 frames, the paper's double contact). */
  readonly count: 'single' | 'multiple';
  /** Drawn between the hands (or fingers): contact between two parts of the hands. */
  readonly between: boolean;
}

/** Contact symbols S205–S215. */
export const CONTACTS: ReadonlyMap<number, ContactRow> = new Map<number, ContactRow>([
  [0x205, { kind: 'touch', count: 'single', between: false }],
  [0x206, { kind: 'touch', count: 'multiple', between: false }],
  [0x207, { kind: 'touch', count: 'single', between: true }],
  [0x208, { kind: 'grasp', count: 'single', between: false }],
  [0x209, { kind: 'grasp', count: 'multiple', between: false }],
  [0x20a, { kind: 'grasp', count: 'single', between: true }],
  [0x20b, { kind: 'strike', count: 'single', between: false }],
  [0x20c, { kind: 'strike', count: 'multiple', between: false }],
  [0x20d, { kind: 'strike', count: 'single', between: true }],
  [0x20e, { kind: 'brush', count: 'single', between: false }],
  [0x20f, { kind: 'brush', count: 'multiple', between: false }],
  [0x210, { kind: 'brush', count: 'single', between: true }],
  [0x211, { kind: 'rub', count: 'single', between: false }],
  [0x212, { kind: 'rub', count: 'multiple', between: false }],
  [0x213, { kind: 'rub', count: 'single', between: true }],
  [0x214, { kind: 'surface', count: 'single', between: false }],
  [0x215, { kind: 'surface', count: 'single', between: true }],
]);

/** What a dynamics or timing symbol says about its sign's movements (read in src/interpret/interpret.ts). */
export type DynamicsMeaning = 'fast' | 'slow' | 'tense' | 'relaxed' | 'simultaneous' | 'simultaneous-alternating' | 'every-other-time' | 'gradual';

/** Dynamics and timing S2F7–S2FE. `duration` is the paper's D where the symbol sets it. */
export const DYNAMICS: ReadonlyMap<number, { readonly meaning: DynamicsMeaning; readonly duration?: 1 | 2 | 3 }> = new Map([
  [0x2f7, { meaning: 'fast', duration: 1 }],
  [0x2f8, { meaning: 'slow', duration: 3 }],
  [0x2f9, { meaning: 'tense' }],
  [0x2fa, { meaning: 'relaxed' }],
  [0x2fb, { meaning: 'simultaneous' }],
  [0x2fc, { meaning: 'simultaneous-alternating' }],
  [0x2fd, { meaning: 'every-other-time' }],
  [0x2fe, { meaning: 'gradual' }],
] as const);
