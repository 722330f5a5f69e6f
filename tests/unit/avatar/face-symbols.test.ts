// Every head and face symbol the synthesis animates is visible: synthesized as a sign of its own and
// posed on the avatar in Node, it moves the skin (or eyeballs) of its part of the face — measured as
// vertex displacement, not as a non-zero FAP value.
import { describe, expect, it } from 'vitest';
import { FACE_SYMBOLS, type FaceSymbolRow } from '../../../src/interpret/face-variants.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { AVATARS, avatar, profileOf } from './helpers.ts';
import { displacement, region, type Region } from './face-helpers.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';

/** The part of the face a base moves, by the table's base ranges; [site names, radius in m]. */
export function partOf(base: number): { part: string; sites: string[]; radius: number } {
  if (base <= 0x309) return { part: 'head', sites: ['nose_tip'], radius: 0.1 };
  if (base <= 0x313) return { part: 'eyebrows', sites: ['l_eye', 'r_eye'], radius: 0.03 };
  if (base <= 0x320) return { part: 'eyes', sites: ['l_eye', 'r_eye'], radius: 0.02 };
  if (base <= 0x329) return { part: 'gaze', sites: ['l_eye', 'r_eye'], radius: 0.015 };
  if (base <= 0x330) return { part: 'cheeks', sites: ['l_cheek', 'r_cheek', 'mouth'], radius: 0.035 };
  if (base <= 0x334) return { part: 'nose', sites: ['nose_tip'], radius: 0.03 };
  if (base <= 0x33a) return { part: 'breath', sites: ['mouth', 'nose_tip'], radius: 0.035 };
  if (base <= 0x358) return { part: 'mouth', sites: ['mouth'], radius: 0.035 };
  if (base <= 0x360) return { part: 'tongue', sites: ['mouth'], radius: 0.035 };
  if (base <= 0x367) return { part: 'teeth', sites: ['mouth'], radius: 0.035 };
  if (base <= 0x369) return { part: 'jaw', sites: ['mouth', 'chin'], radius: 0.035 };
  return { part: 'face', sites: ['nose_tip'], radius: 0.1 };
}

/** Rotation measured per base: 0, except the floor-plane gaze, whose rotation 0 looks forward into
 * the distance — the resting gaze, by design no motion; rotation 4 (back toward the signer) looks down. */
const ROTATION: Readonly<Record<number, number>> = { 0x324: 4, 0x325: 4 };

/** The symbol alone in a sign box (fill 0), synthesized. */
export function faceClip(base: number) {
  return synthesize(parseNotation(`M518x518S${base.toString(16)}0${(ROTATION[base] ?? 0).toString(16)}482x482`).signs);
}

const ANIMATED = FACE_SYMBOLS.filter((r) => r.status === 'animated');
const hex = (r: FaceSymbolRow) => `S${r.base.toString(16)} ${r.name}`;

describe.each(AVATARS)('%s', (name) => {
  const site = (s: string): Vec3 => profileOf(name).sites.find((x) => x.name === s)!.position;
  it(`each of the ${ANIMATED.length} animated head and face bases moves its part of the face by more than 1 mm`, async () => {
    const a = await avatar(name);
    const regions = new Map<string, Region>();
    const moved: Record<string, number> = {};
    for (const row of ANIMATED) {
      const p = partOf(row.base);
      const key = `${p.part}`;
      let r = regions.get(key);
      if (!r) {
        r = { verts: p.sites.flatMap((s) => region(a, site(s), p.radius).verts) };
        regions.set(key, r);
      }
      const clip = faceClip(row.base);
      let max = 0;
      for (let f = 0; f < clip.frameCount; f++) max = Math.max(max, displacement(a, r, clip, f).max);
      moved[hex(row)] = Math.round(max * 1e4) / 10; // mm
    }
    const still = Object.entries(moved).filter(([, mm]) => mm <= 1);
    expect(still, JSON.stringify(moved)).toEqual([]);
  }, 120_000);
});
