import { describe, expect, it } from 'vitest';
import { bodyKeyframes } from '../../../src/interpret/body.ts';
import type { SignSymbol } from '../../../src/notation/types.ts';
import { BODY_BAPS, SPINE_JOINTS } from '../../../tables/body-symbols.ts';
import { BODY_SYMBOLS } from '../../../src/interpret/body-variants.ts';
import { variantKey } from '../../../src/interpret/symbol-variants.ts';
import { BAPS } from '../../../tables/bap.ts';
import { BASE_NAMES, baseNames, hasShared, readShared } from '../notation/shared-data.ts';

function sym(key: string, x = 490, y = 520): SignSymbol {
  return { key, base: parseInt(key.slice(1, 4), 16), fill: parseInt(key.slice(4, 5), 16), rotation: parseInt(key.slice(5, 6), 16), x, y };
}
function keyOf(base: number, fill: number, rotation: number): string {
  return `S${base.toString(16)}${fill.toString(16)}${rotation.toString(16)}`;
}
const one = (key: string) => bodyKeyframes([sym(key)]).keyframes.map((k) => k.bap);
function peak(m: readonly Map<number, number>[], id: number): number {
  let best = 0;
  for (const f of m) {
    const v = f.get(id) ?? 0;
    if (Math.abs(v) > Math.abs(best)) best = v;
  }
  return best;
}
/** Peak of the summed spine BAPs of one axis. */
function spinePeak(m: readonly Map<number, number>[], axis: 'tilt' | 'torsion' | 'roll'): number {
  let best = 0;
  for (const f of m) {
    let s = 0;
    for (const j of Object.values(SPINE_JOINTS)) s += f.get(j[axis]) ?? 0;
    if (Math.abs(s) > Math.abs(best)) best = s;
  }
  return best;
}
const K = BODY_BAPS;
const BAP_BY_ID = new Map<number, (typeof BAPS)[number]>(BAPS.map((b) => [b.id, b]));

describe('body table covers S36D–S37E', () => {
  it('has exactly one row per base, in order', () => {
    expect(BODY_SYMBOLS.map((r) => r.base)).toEqual(Array.from({ length: 0x37e - 0x36d + 1 }, (_, i) => 0x36d + i));
  });

  it('trunk symbols S36D–S375 are animated; limb symbols S376–S37E are not, with a reason', () => {
    for (const r of BODY_SYMBOLS) {
      expect(r.status, r.name).toBe(r.base <= 0x375 ? 'animated' : 'not-animated');
      if (r.status === 'not-animated') expect(r.reading.length).toBeGreaterThan(40);
    }
  });

  it('BAP ids exist, are angles, values are integers within ±0.6 rad', () => {
    for (const r of BODY_SYMBOLS)
      for (const frames of r.variants.values())
        for (const f of frames)
          for (const [k, v] of Object.entries(f)) {
            const bap = BAP_BY_ID.get(Number(k));
            expect(bap, `S${r.base.toString(16)} BAP ${k}`).toBeDefined();
            expect(bap?.unit).toBe('angle');
            expect(Number.isInteger(v)).toBe(true);
            expect(Math.abs(v)).toBeLessThanOrEqual(60000);
          }
  });

  it('only the level shoulder line of S36D is an explicit neutral posture', () => {
    for (const r of BODY_SYMBOLS) {
      if (r.base !== 0x36d) expect(r.neutralKeys.size, r.name).toBe(0);
      for (const k of r.neutralKeys) expect([0, 2]).toContain(k % 4);
    }
  });

  it('the BAP meanings used match tables/bap.ts', () => {
    expect(BAP_BY_ID.get(K.rSternoclavicularAbduct)?.positive).toMatch(/rises/);
    expect(BAP_BY_ID.get(K.lSternoclavicularAbduct)?.positive).toMatch(/rises/);
    expect(BAP_BY_ID.get(K.rootTilt)?.positive).toMatch(/forward/);
    expect(BAP_BY_ID.get(SPINE_JOINTS.vt6.torsion)?.positive).toMatch(/left/);
    expect(BAP_BY_ID.get(SPINE_JOINTS.vl5.roll)?.positive).toMatch(/right/);
  });
});

const VALID = 'iswa2010_valid_fills_rotations.json';
describe.skipIf(!hasShared(VALID))('every valid fill and rotation of S36D–S37E (ISWA 2010)', () => {
  const valid = hasShared(VALID) ? (JSON.parse(readShared(VALID)) as Record<string, { fills: number[]; rotations: number[] }>) : {};
  for (const row of BODY_SYMBOLS) {
    it(`S${row.base.toString(16)} ${row.name}: ${row.status}`, () => {
      const v = valid[row.base.toString(16)];
      expect(v).toBeDefined();
      if (!v) return;
      for (const f of v.fills)
        for (const r of v.rotations) {
          const key = keyOf(row.base, f, r);
          const res = bodyKeyframes([sym(key)]);
          expect(res.notes).toEqual([]);
          if (row.status === 'not-animated') {
            expect(res.notAnimated).toEqual([{ key, reason: row.reading }]);
            continue;
          }
          expect(res.keyframes.length, key).toBeGreaterThanOrEqual(1);
          const moves = res.keyframes.some((k) => [...k.bap.values()].some((x) => x !== 0));
          expect(moves || row.neutralKeys.has(variantKey(f, r)), key).toBe(true);
        }
    });
  }
});

describe.skipIf(!hasShared(BASE_NAMES))('row names are the ISWA 2010 / Unicode names', () => {
  it('matches every base', () => {
    const names = baseNames();
    for (const r of BODY_SYMBOLS) expect(r.name, r.base.toString(16)).toBe(names.get(r.base));
  });
});

describe('names → behaviour', () => {
  it('SHOULDER HIP POSITIONS: fill 0 raises both shoulders, fill 1 one (rotation 0 right, 3 left), fill 2 lowers one', () => {
    const both = one('S36e00');
    expect(peak(both, K.lSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(both, K.rSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(one('S36e03'), K.rSternoclavicularAbduct)).toBeLessThan(0);
    expect(peak(one('S36e10'), K.rSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(one('S36e10').every((f) => !f.has(K.lSternoclavicularAbduct))).toBe(true);
    expect(peak(one('S36e13'), K.lSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(one('S36e20'), K.rSternoclavicularAbduct)).toBeLessThan(0);
  });

  it('SHOULDER HIP SPINE: level line is neutral, rotation 1 right shoulder higher, 3 left', () => {
    expect(one('S36d00').every((f) => [...f.values()].every((v) => v === 0))).toBe(true);
    expect(peak(one('S36d01'), K.rSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(one('S36d03'), K.lSternoclavicularAbduct)).toBeGreaterThan(0);
  });

  it('WALLPLANE SHOULDER MOVE: rotation 0 raises the right shoulder, 8 the left, 4 lowers the right; fill 1 twice', () => {
    expect(peak(one('S36f00'), K.rSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(one('S36f08'), K.lSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(peak(one('S36f04'), K.rSternoclavicularAbduct)).toBeLessThan(0);
    expect(one('S36f10').length).toBe(4);
  });

  it('FLOORPLANE SHOULDER MOVE: the right shoulder forward protracts it (rotate −) and turns the trunk left', () => {
    const f = one('S37000');
    expect(peak(f, K.rSternoclavicularRotate)).toBeLessThan(0);
    expect(spinePeak(f, 'torsion')).toBeGreaterThan(0);
    expect(peak(one('S37008'), K.lSternoclavicularRotate)).toBeLessThan(0);
  });

  it('SHOULDER TILTING FROM WAIST: right shoulder down leans right, left shoulder down leans left', () => {
    expect(spinePeak(one('S37104'), 'roll')).toBeGreaterThan(0);
    expect(spinePeak(one('S3710c'), 'roll')).toBeLessThan(0);
  });

  it('TORSO STRETCH up extends the spine (tilt −), down slumps (tilt +); CURVED BEND left/right leans opposite ways', () => {
    expect(spinePeak(one('S37200'), 'tilt')).toBeLessThan(0);
    expect(spinePeak(one('S37202'), 'tilt')).toBeGreaterThan(0);
    expect(spinePeak(one('S37300'), 'roll')).toBeLessThan(0);
    expect(spinePeak(one('S37302'), 'roll')).toBeGreaterThan(0);
    expect(spinePeak(one('S37301'), 'tilt')).toBeGreaterThan(0);
  });

  it('TORSO TWISTING: rotation 0 twists left (torsion +), 2 right; 1 twists and comes back', () => {
    expect(spinePeak(one('S37400'), 'torsion')).toBeGreaterThan(0);
    expect(spinePeak(one('S37402'), 'torsion')).toBeLessThan(0);
    const back = one('S37401');
    expect(back.length).toBe(3);
    expect([...(back[2]?.values() ?? [])].every((v) => v === 0)).toBe(true);
  });

  it('UPPER BODY TILTING FROM HIP JOINTS: forward tilts the root forward and counter-rotates the pelvis so the legs stay', () => {
    const f = one('S37500');
    const tilt = peak(f, K.rootTilt);
    expect(tilt).toBeGreaterThan(0);
    expect(peak(f, K.sacroiliacTilt)).toBe(-tilt);
    expect(peak(one('S37502'), K.rootRoll)).toBeLessThan(0);
    expect(peak(one('S37506'), K.rootRoll)).toBeGreaterThan(0);
    expect(peak(one('S37504'), K.rootTilt)).toBeLessThan(0);
  });

  it('limb symbols are listed as not animated', () => {
    const r = bodyKeyframes([sym('S37600'), sym('S37e00')]);
    expect(r.notAnimated.map((n) => n.key)).toEqual(['S37600', 'S37e00']);
    expect(r.keyframes).toEqual([]);
  });
});

describe('combining body symbols', () => {
  it('shoulder raise + torso twist merge into the same key frames; the raise is held while the twist moves', () => {
    const r = bodyKeyframes([sym('S36e10'), sym('S37401')]);
    expect(r.keyframes.length).toBe(3);
    for (const k of r.keyframes) expect(k.bap.get(K.rSternoclavicularAbduct)).toBeGreaterThan(0);
    expect(r.keyframes.some((k) => (k.bap.get(SPINE_JOINTS.vt6.torsion) ?? 0) > 0)).toBe(true);
    expect(r.notes).toEqual([]);
  });

  it('two symbols driving the same BAP: the later wins, with a note', () => {
    const r = bodyKeyframes([sym('S36e00'), sym('S36e20')]);
    expect(r.keyframes[0]?.bap.get(K.rSternoclavicularAbduct)).toBeLessThan(0);
    expect(r.notes.length).toBeGreaterThan(0);
  });

  it('ignores non-body symbols', () => {
    expect(bodyKeyframes([sym('S14c20'), sym('S30a00')]).keyframes).toEqual([]);
  });
});
