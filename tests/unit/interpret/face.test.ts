import { describe, expect, it } from 'vitest';
import { faceKeyframes, type ParamKeyframe } from '../../../src/interpret/face.ts';
import type { SignSymbol } from '../../../src/notation/types.ts';
import { HEAD_BAPS } from '../../../tables/face-symbols.ts';
import { FACE_SYMBOLS } from '../../../src/interpret/face-variants.ts';
import { variantKey } from '../../../src/interpret/symbol-variants.ts';
import { FAPS, type FapUnit } from '../../../tables/fap.ts';
import { BAPS } from '../../../tables/bap.ts';
import { BASE_NAMES, baseNames, hasShared, readShared } from '../notation/shared-data.ts';

function sym(key: string, x = 490, y = 480): SignSymbol {
  return { key, base: parseInt(key.slice(1, 4), 16), fill: parseInt(key.slice(4, 5), 16), rotation: parseInt(key.slice(5, 6), 16), x, y };
}
function keyOf(base: number, fill: number, rotation: number): string {
  return `S${base.toString(16)}${fill.toString(16)}${rotation.toString(16)}`;
}
function nonzero(kfs: readonly ParamKeyframe[]): boolean {
  return kfs.some((k) => [...k.fap.values(), ...k.bap.values()].some((v) => v !== 0));
}
/** The value of a parameter at the key frame where it is largest in magnitude. */
function peak(m: readonly Map<number, number>[], id: number): number {
  let best = 0;
  for (const f of m) {
    const v = f.get(id) ?? 0;
    if (Math.abs(v) > Math.abs(best)) best = v;
  }
  return best;
}
const faps = (r: { keyframes: ParamKeyframe[] }) => r.keyframes.map((k) => k.fap);
const baps = (r: { keyframes: ParamKeyframe[] }) => r.keyframes.map((k) => k.bap);
const one = (key: string, x?: number) => faceKeyframes([sym(key, x)]);

const FAP_BY_ID = new Map<number, (typeof FAPS)[number]>(FAPS.map((f) => [f.id, f]));
const BAP_IDS = new Set<number>(BAPS.map((b) => b.id));
const HEAD_BAP_IDS = new Set<number>(Object.values(HEAD_BAPS));
/** Sane magnitudes per FAPU (a face stays a face): eyelids up to fully closed, jaw up to a yawn. */
const LIMIT: Record<FapUnit, number> = { IRISD: 1100, ES: 200, ENS: 200, MNS: 1500, MW: 700, AU: 40000 };

describe('face table covers S2FF–S36C', () => {
  it('has exactly one row per base, in order', () => {
    expect(FACE_SYMBOLS.map((r) => r.base)).toEqual(Array.from({ length: 0x36c - 0x2ff + 1 }, (_, i) => 0x2ff + i));
  });

  it('only the head and body places are not animated as the face, and each says why', () => {
    // These symbols mark where on the head a hand is or touches (head circle and rim, forehead and
    // nose contact, ears, neck, hair): places for the hands, not movements of the face.
    const PLACES = new Set([0x2ff, 0x300, 0x312, 0x330, 0x332, 0x36a, 0x36b]);
    const not = FACE_SYMBOLS.filter((r) => r.status === 'not-animated');
    expect(not.filter((r) => !PLACES.has(r.base)).map((r) => `S${r.base.toString(16)} ${r.name}`)).toEqual([]);
    for (const r of not) expect(r.reading.length, r.name).toBeGreaterThan(40);
  });

  it('every variant of every row: FAP ids exist, not 1–2, integer values within the unit’s sane range', () => {
    const bad: string[] = [];
    for (const r of FACE_SYMBOLS)
      for (const v of r.variants.values())
        for (const f of v.frames) {
          for (const [k, val] of Object.entries(f.fap)) {
            const fap = FAP_BY_ID.get(Number(k));
            const at = `S${r.base.toString(16)} FAP ${k} = ${val}`;
            if (!fap || !fap.unit || Number(k) <= 2) bad.push(`${at}: not a FAP with a unit`);
            else if (!Number.isInteger(val)) bad.push(`${at}: not an integer`);
            else if (Math.abs(val) > LIMIT[fap.unit]) bad.push(`${at}: beyond ${LIMIT[fap.unit]} ${fap.unit}`);
            else if (fap.direction === 'uni' && val < 0) bad.push(`${at}: negative unidirectional`);
          }
          for (const [k, val] of Object.entries(f.bap ?? {})) {
            const at = `S${r.base.toString(16)} BAP ${k} = ${val}`;
            if (!BAP_IDS.has(Number(k)) || !HEAD_BAP_IDS.has(Number(k))) bad.push(`${at}: not a head/neck BAP`);
            else if (!Number.isInteger(val) || Math.abs(val) > 40000) bad.push(`${at}: not an integer within ±0.4 rad`);
          }
        }
    expect(bad).toEqual([]);
  });
});

const VALID = 'iswa2010_valid_fills_rotations.json';
describe.skipIf(!hasShared(VALID))('every valid fill and rotation of S2FF–S36C (ISWA 2010)', () => {
  const valid = hasShared(VALID) ? (JSON.parse(readShared(VALID)) as Record<string, { fills: number[]; rotations: number[] }>) : {};
  for (const row of FACE_SYMBOLS) {
    const v = valid[row.base.toString(16)];
    it(`S${row.base.toString(16)} ${row.name}: ${row.status}`, () => {
      expect(v).toBeDefined();
      if (!v) return;
      for (const f of v.fills)
        for (const r of v.rotations) {
          const key = keyOf(row.base, f, r);
          const res = one(key);
          expect(res.notes, key).toEqual([]);
          if (row.status === 'not-animated') {
            expect(res.notAnimated).toEqual([{ key, reason: row.reading }]);
            expect(res.keyframes).toEqual([]);
          } else if (row.status === 'neutral') {
            expect(res.keyframes.length, key).toBeGreaterThanOrEqual(1);
            expect(res.keyframes[0]?.fap.size, key).toBeGreaterThan(0);
            expect(nonzero(res.keyframes), key).toBe(false);
          } else {
            expect(res.notAnimated, key).toEqual([]);
            expect(nonzero(res.keyframes), key).toBe(true);
          }
        }
    });
  }
});

describe.skipIf(!hasShared(BASE_NAMES))('row names are the ISWA 2010 / Unicode names', () => {
  it('matches every base', () => {
    const names = baseNames();
    for (const r of FACE_SYMBOLS) expect(r.name, r.base.toString(16)).toBe(names.get(r.base));
  });
});

describe('names → behaviour', () => {
  it('EYEBROWS STRAIGHT UP raises FAP 31–36 in their positive direction "up"; DOWN lowers them', () => {
    const up = faps(one('S30a00'));
    const down = faps(one('S30c00'));
    for (const id of [31, 32, 33, 34, 35, 36]) {
      expect(FAP_BY_ID.get(id)?.positive).toBe('up');
      expect(peak(up, id)).toBeGreaterThan(0);
      expect(peak(down, id)).toBeLessThan(0);
    }
  });

  it('fill picks the side: eyebrows fill 1 = right (FAP 32/34/36 only), fill 2 = left, fill 3 both without head', () => {
    const right = faps(one('S30a10'))[0];
    const left = faps(one('S30a20'))[0];
    expect([...(right?.keys() ?? [])].sort((a, b) => a - b)).toEqual([32, 34, 36]);
    expect([...(left?.keys() ?? [])].sort((a, b) => a - b)).toEqual([31, 33, 35]);
    expect(faps(one('S30a30'))[0]?.size).toBe(6);
    expect([...(faps(one('S30a40'))[0]?.keys() ?? [])].sort((a, b) => a - b)).toEqual([32, 34, 36]);
  });

  it('DREAMY EYEBROWS UP NEUTRAL raises the inner brow, NEUTRAL UP the outer', () => {
    const a = faps(one('S30f00'));
    const b = faps(one('S31000'));
    expect(peak(a, 31)).toBeGreaterThan(peak(a, 35));
    expect(peak(b, 35)).toBeGreaterThan(peak(b, 31));
  });

  it('MOUTH OPEN OVAL opens the jaw (FAP 3 > 0); yawn opens it further', () => {
    expect(peak(faps(one('S34700')), 3)).toBeGreaterThan(300);
    expect(peak(faps(one('S34900')), 3)).toBeGreaterThan(peak(faps(one('S34700')), 3));
  });

  it('MOUTH SMILE raises the mouth corners, MOUTH FROWN lowers them', () => {
    expect(peak(faps(one('S33e00')), 12)).toBeGreaterThan(0);
    expect(peak(faps(one('S33e00')), 13)).toBeGreaterThan(0);
    expect(peak(faps(one('S34100')), 12)).toBeLessThan(0);
  });

  it('MOUTH KISS pushes the lips forward and narrows the mouth', () => {
    const k = faps(one('S34d00'));
    expect(peak(k, 16)).toBeGreaterThan(0);
    expect(peak(k, 6)).toBeLessThan(0);
  });

  it('EYE BLINK SINGLE is open → closed → open; EYES CLOSED holds closed; EYES WIDE OPEN raises the lids', () => {
    const blink = faps(one('S31700'));
    expect(blink.map((f) => f.get(19))).toEqual([0, 1024, 0]);
    expect(blink.map((f) => f.get(20))).toEqual([0, 1024, 0]);
    expect(peak(faps(one('S31600')), 19)).toBe(1024);
    expect(peak(faps(one('S31a00')), 19)).toBeLessThan(0);
    expect(faps(one('S31800')).length).toBe(7);
  });

  it('EYE BLINK fill 1 blinks the right eye only; fill 4 (one eye) takes its side from its x position', () => {
    const right = faps(one('S31710'));
    expect(peak(right, 20)).toBe(1024);
    expect(right.every((f) => !f.has(19))).toBe(true);
    expect(peak(faps(one('S31740', 515)), 20)).toBe(1024);
    expect(faps(one('S31740', 515)).every((f) => !f.has(19))).toBe(true);
    expect(peak(faps(one('S31740', 470)), 19)).toBe(1024);
    // relative to a head circle when there is one
    const withHead = faceKeyframes([sym('S2ff00', 600, 450), sym('S31740', 595, 470)]);
    expect(peak(faps(withHead), 19)).toBe(1024);
  });

  it('EYES SQUEEZED closes the upper and raises the lower lids', () => {
    const f = faps(one('S31500'));
    expect(peak(f, 19)).toBeGreaterThan(900);
    expect(peak(f, 21)).toBeGreaterThan(0);
  });

  it('EYEGAZE-WALLPLANE STRAIGHT: rotation 2 looks left (yaw +), 6 right (yaw −), 0 up (pitch −), 4 down', () => {
    expect(peak(faps(one('S32102')), 23)).toBeGreaterThan(0);
    expect(peak(faps(one('S32102')), 24)).toBeGreaterThan(0);
    expect(peak(faps(one('S32106')), 23)).toBeLessThan(0);
    expect(peak(faps(one('S32100')), 25)).toBeLessThan(0);
    expect(peak(faps(one('S32104')), 25)).toBeGreaterThan(0);
    // floor plane back toward the signer looks down more than forward
    expect(peak(faps(one('S32404')), 25)).toBeGreaterThan(peak(faps(one('S32400')), 25));
    // double moves twice, alternating goes back and forth
    expect(faps(one('S32200')).length).toBe(4);
    const alt = faps(one('S32302')).map((f) => f.get(23) ?? 0);
    expect(Math.max(...alt)).toBeGreaterThan(0);
    expect(Math.min(...alt)).toBeLessThan(0);
  });

  it('CHEEKS PUFFED puffs both cheeks outward; fill 3 the right, fill 4 the left; SUCKED draws them in', () => {
    expect(peak(faps(one('S32a00')), 39)).toBeGreaterThan(0);
    expect(peak(faps(one('S32a00')), 40)).toBeGreaterThan(0);
    expect(faps(one('S32a30'))[0]?.has(39)).toBe(false);
    expect(faps(one('S32a40'))[0]?.has(40)).toBe(false);
    expect(peak(faps(one('S32c00')), 39)).toBeLessThan(0);
  });

  it('TONGUE CENTRE STICKING OUT thrusts the tongue; TONGUE STICKING OUT FAR to the right shifts it right', () => {
    expect(peak(faps(one('S35f00')), 45)).toBeGreaterThan(0);
    expect(peak(faps(one('S35906')), 43)).toBeGreaterThan(0);
    expect(peak(faps(one('S35902')), 43)).toBeLessThan(0);
    expect(peak(faps(one('S35900')), 44)).toBeGreaterThan(0);
  });

  it('jaw: down opens, sideways shifts; floor plane forward thrusts', () => {
    expect(peak(faps(one('S36840')), 3)).toBeGreaterThan(0);
    expect(peak(faps(one('S36806')), 15)).toBeGreaterThan(0);
    expect(peak(faps(one('S36900')), 14)).toBeGreaterThan(0);
  });

  it('HEAD TILT: rotation 0 (left) and 1 (right) give opposite skullbase roll; left is negative (roll + leans right)', () => {
    const left = peak(baps(one('S30200')), HEAD_BAPS.skullbaseRoll);
    const right = peak(baps(one('S30201')), HEAD_BAPS.skullbaseRoll);
    expect(left).toBeLessThan(0);
    expect(right).toBeGreaterThan(0);
    expect(left).toBe(-right);
    expect(Math.sign(peak(baps(one('S30700')), HEAD_BAPS.skullbaseRoll))).toBe(-Math.sign(peak(baps(one('S30701')), HEAD_BAPS.skullbaseRoll)));
    expect(BAPS.find((b) => b.id === HEAD_BAPS.skullbaseRoll)?.positive).toMatch(/right/);
  });

  it('HEAD MOVEMENT-WALLPLANE STRAIGHT: up tilts the head back, down forward; fill 2 goes back and forth', () => {
    expect(peak(baps(one('S30100')), HEAD_BAPS.skullbaseTilt)).toBeLessThan(0);
    expect(peak(baps(one('S30104')), HEAD_BAPS.skullbaseTilt)).toBeGreaterThan(0);
    const nod = baps(one('S30124')).map((f) => f.get(HEAD_BAPS.skullbaseTilt) ?? 0);
    expect(nod.length).toBe(4);
    expect(Math.max(...nod)).toBeGreaterThan(0);
    expect(Math.min(...nod)).toBeLessThan(0);
    expect(baps(one('S30130')).length).toBe(6);
  });

  it('HEAD MOVEMENT-FLOORPLANE CURVE turns the head: rotation 0 left (torsion +), 2 right', () => {
    expect(peak(baps(one('S30500')), HEAD_BAPS.skullbaseTorsion)).toBeGreaterThan(0);
    expect(peak(baps(one('S30502')), HEAD_BAPS.skullbaseTorsion)).toBeLessThan(0);
  });

  it('FACE DIRECTION NOSE UP OR DOWN: rotation 0 nose up, 4 nose down; mirrored rotations turn the other way', () => {
    expect(peak(baps(one('S30800')), HEAD_BAPS.skullbaseTilt)).toBeLessThan(0);
    expect(peak(baps(one('S30804')), HEAD_BAPS.skullbaseTilt)).toBeGreaterThan(0);
    expect(Math.sign(peak(baps(one('S30801')), HEAD_BAPS.skullbaseTorsion))).toBe(-Math.sign(peak(baps(one('S30809')), HEAD_BAPS.skullbaseTorsion)));
  });
});

describe('combining symbols (paper §2.3)', () => {
  it('eyebrows + mouth drive different FAPs and merge into the same key frame', () => {
    const r = faceKeyframes([sym('S30a00'), sym('S34700')]);
    expect(r.keyframes.length).toBe(1);
    const f = r.keyframes[0]?.fap;
    expect(f?.get(31)).toBeGreaterThan(0);
    expect(f?.get(3)).toBeGreaterThan(0);
    expect(r.notes).toEqual([]);
  });

  it('a symbol with more key frames stretches the others, which hold their value', () => {
    const r = faceKeyframes([sym('S33e00'), sym('S31700')]);
    expect(r.keyframes.length).toBe(3);
    for (const k of r.keyframes) expect(k.fap.get(12)).toBeGreaterThan(0);
    expect(r.keyframes.map((k) => k.fap.get(19))).toEqual([0, 1024, 0]);
  });

  it('head movement BAPs and facial FAPs combine', () => {
    const r = faceKeyframes([sym('S30124'), sym('S30a00')]);
    expect(r.keyframes.length).toBe(4);
    expect(r.keyframes.every((k) => (k.fap.get(31) ?? 0) > 0)).toBe(true);
    expect(r.keyframes.some((k) => (k.bap.get(HEAD_BAPS.skullbaseTilt) ?? 0) !== 0)).toBe(true);
  });

  it('two symbols driving the same FAP: the later wins, with a note', () => {
    const r = faceKeyframes([sym('S34700'), sym('S34900')]);
    expect(r.keyframes[0]?.fap.get(3)).toBe(peak(faps(one('S34900')), 3));
    expect(r.notes.some((n) => n.includes('S34900') && n.includes('FAP 3'))).toBe(true);
  });

  it('not-animated symbols are listed, others in the sign still animate; non-face symbols are ignored', () => {
    const r = faceKeyframes([sym('S2ff00'), sym('S14c20'), sym('S30a00'), sym('S33000')]);
    expect(r.notAnimated.map((n) => n.key)).toEqual(['S2ff00', 'S33000']);
    expect(r.keyframes[0]?.fap.get(31)).toBeGreaterThan(0);
    expect(faceKeyframes([]).keyframes).toEqual([]);
  });

  it('an undefined fill/rotation falls back with a note instead of failing', () => {
    const r = one('S33ef0');
    expect(nonzero(r.keyframes)).toBe(true);
    expect(variantKey(15, 0)).toBe(240);
    expect(r.notes.length).toBe(1);
  });
});
