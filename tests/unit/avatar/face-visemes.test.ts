// FAP 1 (viseme) and FAP 2 (expression) shown on the bundled avatars: the posed skin moves, the
// visemes differ where they should, blend and intensity weigh as ISO/IEC 14496-2 says, and low-level
// FAPs keep priority on the morphs they move.
import { describe, expect, it } from 'vitest';
import { AVATARS, avatar, pose, profileOf } from './helpers.ts';
import { displacement, nearestPosed, region } from './face-helpers.ts';
import { fapMorphs, frameMorphWeightsInto } from '../../../src/avatar/fap-morphs.ts';
import { EXPRESSIONS, VISEMES } from '../../../tables/fap.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';

function viseme(s1: number, s2 = 0, blend = 63, low: Parameters<typeof pose>[1] = {}): FbaClip {
  const clip = pose({}, low);
  clip.fapMask[0] = 1;
  clip.visemes = Int32Array.of(s1, s2, blend, 0);
  return clip;
}
function expression(s1: number, i1: number, s2 = 0, i2 = 0): FbaClip {
  const clip = pose({});
  clip.fapMask[1] = 1;
  clip.expressions = Int32Array.of(s1, i1, s2, i2, 0, 0);
  return clip;
}
const site = (name: (typeof AVATARS)[number], s: string): Vec3 => profileOf(name).sites.find((x) => x.name === s)!.position;

describe.each(AVATARS)('%s', (name) => {
  it('every viseme 1–14 moves the lips and jaw by more than 2 mm; viseme 0 and an unsent frame move nothing', async () => {
    const a = await avatar(name);
    const mouth = region(a, site(name, 'mouth'), 0.035);
    for (const [key, v] of Object.entries(VISEMES)) {
      const d = displacement(a, mouth, viseme(v.id)).max;
      if (v.id === 0) expect(d, key).toBe(0);
      else expect(d, key).toBeGreaterThan(0.002);
    }
    expect(displacement(a, mouth, viseme(-1, 10)).max).toBe(0);
  });

  it('visemes differ as the mouth does: A: opens the jaw more than p_b_m, U rounds the corners inward, I spreads them', async () => {
    const a = await avatar(name);
    const mouth = region(a, site(name, 'mouth'), 0.05);
    const chin = site(name, 'lower_lip');
    const drop = (s: number) => nearestPosed(a, mouth, chin, null).y - nearestPosed(a, mouth, chin, viseme(s)).y;
    expect(drop(VISEMES.a.id) - drop(VISEMES.p_b_m.id)).toBeGreaterThan(0.005);
    const width = (s: number | null) =>
      nearestPosed(a, mouth, site(name, 'l_mouth_corner'), s === null ? null : viseme(s)).x - nearestPosed(a, mouth, site(name, 'r_mouth_corner'), s === null ? null : viseme(s)).x;
    const rest = width(null);
    expect(width(VISEMES.u.id)).toBeLessThan(rest - 0.002);
    expect(width(VISEMES.i.id)).toBeGreaterThan(rest + 0.001);
  });

  it('every expression 1–6 at intensity 63 moves the face by more than 2 mm; surprise raises the brows, sadness lowers the mouth corners', async () => {
    const a = await avatar(name);
    const face = region(a, site(name, 'nose_tip'), 0.09);
    for (const [key, e] of Object.entries(EXPRESSIONS)) expect(displacement(a, face, expression(e.id, 63)).max, key).toBeGreaterThan(0.002);
    const brow = site(name, 'forehead');
    const browAt: Vec3 = [0.03, brow[1] - 0.025, brow[2]];
    expect(nearestPosed(a, face, browAt, expression(EXPRESSIONS.surprise.id, 63)).y - nearestPosed(a, face, browAt, null).y).toBeGreaterThan(0.001);
    const corner = site(name, 'l_mouth_corner');
    expect(nearestPosed(a, face, corner, expression(EXPRESSIONS.sadness.id, 63)).y - nearestPosed(a, face, corner, null).y).toBeLessThan(-0.001);
  });
});

describe('frameMorphWeightsInto (ada profile)', () => {
  const table = fapMorphs(profileOf('ada'));
  const weights = (clip: FbaClip) => {
    const out = new Float64Array(table.names.length);
    frameMorphWeightsInto(table, clip, 0, out);
    return (m: string) => out[table.names.indexOf(m)]!;
  };

  it('viseme_blend weighs select1 by blend/63 and select2 by the rest', () => {
    const a = VISEMES.a.id;
    const u = VISEMES.u.id;
    expect(weights(viseme(a, u, 63))('jawOpen')).toBeCloseTo(0.55, 6);
    expect(weights(viseme(a, u, 0))('jawOpen')).toBeCloseTo(0.12, 6);
    expect(weights(viseme(a, u, 21))('jawOpen')).toBeCloseTo(0.55 / 3 + (0.12 * 2) / 3, 6);
    expect(weights(viseme(a, u, 21))('mouthPucker')).toBeCloseTo((0.7 * 2) / 3, 6);
  });

  it('two expressions superimpose, each at intensity/63; out-of-range selects move nothing', () => {
    const w = weights(expression(EXPRESSIONS.joy.id, 63, EXPRESSIONS.surprise.id, 21));
    expect(w('mouthSmileLeft')).toBeCloseTo(0.9, 6);
    expect(w('browOuterUpLeft')).toBeCloseTo(0.3, 6);
    expect(w('jawOpen')).toBeCloseTo(0.1 + 0.45 / 3, 6);
    const none = weights(expression(9, 63));
    expect(table.names.every((m) => none(m) === 0)).toBe(true);
  });

  it('a low-level FAP moving a morph has priority over the viseme on it; the viseme keeps the others', () => {
    const w = weights(viseme(VISEMES.a.id, 0, 63, { open_jaw: 200 }));
    const jawPerUnit = profileOf('ada').faps!.find((f) => f.fap === 3)!.positive[0]!.morphs.jawOpen!;
    expect(w('jawOpen')).toBeCloseTo(200 * jawPerUnit, 6);
    expect(w('mouthLowerDownLeft')).toBeCloseTo(0.3, 6);
    // A masked FAP at 0 is not a motion: the viseme shows.
    expect(weights(viseme(VISEMES.a.id, 0, 63, { open_jaw: 0 }))('jawOpen')).toBeCloseTo(0.55, 6);
  });
});
