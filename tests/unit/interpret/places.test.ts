// Hands that do not touch are placed from the page with the same reading the contacts use
// (src/interpret/space.ts handPlace over tables/body-places.ts): drawn beside the head circle at the
// level of the forehead, mouth or chin, the palm is held at that height beside or in front of that
// part of the face, off the skin; drawn under the head, in front of the chest, or beside the
// shoulder when drawn out to the side. Measured on the bundled avatar ada posed by the synthesized
// clip (its own joints and skin sites), at the sign's first frame. Units: metres, humanoid frame
// (+x the signer's left, +y up, +z forward).
import { beforeAll, describe, expect, it } from 'vitest';
import { parseNotation, parseSpml } from '../../../src/notation/index.ts';
import type { Sign } from '../../../src/notation/types.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import { distance, scale, add, sub, type Vec3 } from '../../../src/kinematics/vec.ts';
import { avatar } from '../avatar/helpers.ts';
import { interpretSign } from '../../../src/interpret/interpret.ts';
import { landmarks } from '../../../src/interpret/space.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';
import { hasShared, readShared } from '../notation/shared-data.ts';

const SPML = 'sgn4.spml';
/** How far the palm may be from the written height, metres. */
const HEIGHT = 0.03;

let ada: Avatar;
beforeAll(async () => {
  ada = await avatar('ada');
});
const at = (name: string): Vec3 => ada.jointPosition(name);

/** The palm of `side` at the sign's first frame (the hand at its written place, before any movement). */
function palmAtStart(signs: Sign[], side: 'l' | 'r'): Vec3 {
  const clip = synthesize(signs, { skeleton: ada.skeleton, holdFrames: 0 });
  ada.reset();
  ada.applyFrame(clip, clip.spans[0]!.start);
  return at(`${side}_palm`);
}

/** A point inside the head (between the ears) and one inside the chest, for "off the skin". */
const headCentre = () => scale(add(at('l_tragion'), at('r_tragion')), 0.5);
const chestCentre = () => sub(at('sternum'), [0, 0, 0.1]);

interface Case {
  id: number;
  what: string;
  side: 'l' | 'r';
  /** The site whose height the palm is held at. */
  height: string;
  /** Where across: 'beside' = further out to the hand's side than `across`; 'front' = within 4 cm of it in x. */
  across: 'beside' | 'front';
  acrossSite: string;
  /** The skin the palm is held off, and the inside point it must be further from. */
  skin: string;
  inside: () => Vec3;
}

const CASES: Case[] = [
  { id: 2919, what: 'HELLO (salute): flat hand beside the upper right of the head circle', side: 'r', height: 'forehead', across: 'beside', acrossSite: 'r_temple', skin: 'r_temple', inside: headCentre },
  { id: 11271, what: 'BOY: flat O beside the head at brow height', side: 'r', height: 'forehead', across: 'beside', acrossSite: 'r_temple', skin: 'r_temple', inside: headCentre },
  { id: 9697, what: 'HAWAII: H hand beside the head circle at mouth height', side: 'r', height: 'mouth', across: 'beside', acrossSite: 'r_mouth_corner', skin: 'r_mouth_corner', inside: headCentre },
  { id: 2943, what: 'WRONG: Y hand on the lower face (chin)', side: 'r', height: 'chin', across: 'front', acrossSite: 'chin', skin: 'chin', inside: headCentre },
  { id: 3566, what: 'OLD: fist drawn in the floor plane just under the circle (its page height is depth, not height): palm at the chin', side: 'r', height: 'chin', across: 'front', acrossSite: 'chin', skin: 'chin', inside: headCentre },
  { id: 6977, what: 'a V name sign drawn out to the lower right, under the shoulder: in front of the right chest at sternum height', side: 'r', height: 'sternum', across: 'front', acrossSite: 'r_shoulder_top', skin: 'sternum', inside: chestCentre },
];

function check(palm: Vec3, k: Omit<Case, 'id'>, label: string) {
  const out = k.side === 'r' ? -1 : 1; // the hand's own side is −x for the right hand
  console.log(`${label}: palm ${palm.map((c) => c.toFixed(3)).join(', ')}; ${k.height} height ${at(k.height)[1].toFixed(3)}`);
  expect(Math.abs(palm[1] - at(k.height)[1]), `${label}: palm height against the ${k.height}`).toBeLessThan(HEIGHT);
  if (k.across === 'beside') expect(out * (palm[0] - at(k.acrossSite)[0]), `${label}: palm out beside the ${k.acrossSite}`).toBeGreaterThan(0);
  else expect(Math.abs(palm[0] - at(k.acrossSite)[0]), `${label}: palm in front of the ${k.acrossSite}`).toBeLessThan(0.04);
  // Off the skin: further from the inside of the head or chest than the skin place is, by 1 cm.
  expect(distance(palm, k.inside()), `${label}: palm off the skin at the ${k.skin}`).toBeGreaterThan(distance(at(k.skin), k.inside()) + 0.01);
}

const dictionary = hasShared(SPML) ? new Map(parseSpml(readShared(SPML)).entries.flatMap((e) => (e.sign ? [[e.id, e.sign] as const] : []))) : undefined;

describe.skipIf(!dictionary)('hands without contact on real ASL dictionary signs are held at the written place', () => {
  if (!dictionary) console.log(`places: ../shared/data/${SPML} not found; real-sign place tests skipped`);
  for (const k of CASES) {
    it(`entry ${k.id}, ${k.what}`, () => {
      const sign = dictionary!.get(String(k.id));
      expect(sign, `entry ${k.id} in ${SPML}`).toBeDefined();
      expect(sign!.symbols.some((s) => s.base >= 0x205 && s.base <= 0x216), `entry ${k.id} has no contact`).toBe(false);
      check(palmAtStart([sign!], k.side), k, `entry ${k.id}`);
    });
  }
});

/** The sign's first frame posed on ada: where `joint` of the right hand is. */
function startOf(fsw: string, joint: string): Vec3 {
  const parsed = parseNotation(fsw);
  expect(parsed.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  palmAtStart(parsed.signs, 'r');
  return at(joint);
}

describe('a hand pushed out below the chin’s height is placed by the glyph’s top edge, which faces the face', () => {
  // ASL THANK YOU: flat hand S15a00 (12 × 27 units) under the head circle S2ff00 with its top edge,
  // the fingertips, over the circle between mouth and chin; no contact star, arrow forward-down.
  const THANK_YOU = 'M540x542S2ff00482x483S33e00482x483S15a00494x512S26500518x498';
  it('THANK YOU: the fingertips at the lips and chin, the palm below the chin — not the fingertips at the forehead', () => {
    const tip = startOf(THANK_YOU, 'r_middle_distal_tip');
    const palm = at('r_palm');
    const [chin, mouth, nose] = [at('chin'), at('mouth'), at('nose_tip')];
    console.log(`THANK YOU: fingertip ${tip.map((c) => c.toFixed(3))}, palm ${palm.map((c) => c.toFixed(3))}; chin ${chin[1].toFixed(3)}, mouth ${mouth[1].toFixed(3)}, nose ${nose[1].toFixed(3)}`);
    // As the reader sees it (the face's plane): within 3 cm of the chin–mouth line, below the nose.
    const h = Math.min(mouth[1], Math.max(chin[1], tip[1]));
    expect(Math.hypot(tip[0] - chin[0], tip[1] - h), 'fingertip against the chin and lips, seen from the front').toBeLessThan(0.03);
    expect(tip[1], 'fingertip below the nose').toBeLessThan(nose[1]);
    // In front of the lips, off the skin (5 cm along its normal) but not further than a hand away.
    expect(tip[2] - mouth[2]).toBeGreaterThan(0.01);
    expect(tip[2] - mouth[2]).toBeLessThan(0.09);
    expect(palm[1], 'palm below the chin').toBeLessThan(chin[1] - 0.04);
  });
  it.skipIf(!dictionary)('beside and below the chin too: CANDY’s index (entry 2557, drawn lower right of the circle) has its tip beside the mouth, not the eye', () => {
    palmAtStart([dictionary!.get('2557')!], 'r');
    const tip = at('r_index_distal_tip');
    console.log(`CANDY: index tip ${tip.map((c) => c.toFixed(3))}; mouth ${at('mouth')[1].toFixed(3)}, r_eye ${at('r_eye')[1].toFixed(3)}`);
    expect(Math.abs(tip[1] - at('mouth')[1]), 'index tip at the mouth’s height').toBeLessThan(HEIGHT);
    expect(-(tip[0] - at('r_mouth_corner')[0]), 'beside the mouth corner, on the right').toBeGreaterThan(0);
  });
  it('a hand with a contact star by it is read at its glyph centre (the star says where and with which part it touches)', () => {
    const body = landmarks(DEFAULT_SKELETON);
    const plan = (fsw: string) => interpretSign(parseNotation(fsw).signs[0]!, body);
    const held = plan(THANK_YOU).hands.r!.at;
    const touching = plan('M540x542S2ff00482x483S15a00494x512S20500501x503S26500518x498');
    expect(touching.contacts.map((c) => c.hand)).toEqual(['r']);
    expect(Math.abs(touching.hands.r!.at[1] - body.chin[1]), 'palm at the chin, like a star').toBeLessThan(0.005);
    expect(held[1], 'held off the skin: the palm a hand lower').toBeLessThan(body.chin[1] - 0.05);
  });
  it('a flat hand drawn fingers up just above the circle is not moved: its palm at the forehead, as beside the upper head', () => {
    const palm = startOf('M540x542S2ff00482x483S15a00494x459', 'r_palm');
    expect(Math.abs(palm[1] - at('forehead')[1]), 'palm at the forehead height').toBeLessThan(HEIGHT);
  });
  it('a fist drawn fingers up under the circle holds its top (the knuckles), not its centre, at the chin: palm lower than the flat hand’s by less than a hand', () => {
    const fist = startOf('M540x542S2ff00482x483S20300495x512', 'r_palm');
    const flat = startOf('M540x542S2ff00482x483S15a00494x512', 'r_palm');
    expect(fist[1], 'fist palm above the flat hand’s').toBeGreaterThan(flat[1] + 0.03);
    expect(fist[1], 'fist palm below the chin').toBeLessThan(at('chin')[1]);
  });
});

describe('hands without contact drawn around the head circle (S2ff00 at 482,483; radius 18)', () => {
  const fsw = (hand: string) => {
    const parsed = parseNotation(`M560x620S2ff00482x483${hand}`);
    expect(parsed.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    return parsed.signs;
  };
  // A flat hand glyph S15a00 is 15 × 30 units: its centre is (x + 7, y + 15).
  const beside = (v: number) => `S15a00${Math.round(500 + 1.45 * 18 - 7)}x${Math.round(501 + v * 18 - 15)}`;
  const levels: [string, number, string][] = [
    ['eye level', -0.15, 'r_eye'],
    ['nose level', 0.1, 'nose_tip'],
    ['mouth level', 0.5, 'mouth'],
    ['chin level', 0.9, 'chin'],
  ];
  for (const [what, v, height] of levels) {
    it(`a hand beside the circle at ${what} is held at the ${height}'s height, beside the face`, () => {
      check(palmAtStart(fsw(beside(v)), 'r'), { what, side: 'r', height, across: 'beside', acrossSite: height === 'mouth' ? 'r_mouth_corner' : height === 'chin' ? 'chin' : height, skin: height, inside: headCentre }, what);
    });
  }
  it('the same hand mirrored to the left of the circle is the left hand, held at the same height on the left', () => {
    const right = palmAtStart(fsw(beside(0.5)), 'r');
    const left = palmAtStart(fsw(`S15a08${Math.round(500 - 1.45 * 18 - 7)}x${Math.round(501 + 0.5 * 18 - 15)}`), 'l');
    expect(Math.abs(left[1] - right[1])).toBeLessThan(0.01);
    expect(Math.abs(left[0] + right[0])).toBeLessThan(0.02);
  });
  it('a hand drawn under the head at chest level is in front of the chest; further down, in front of the stomach', () => {
    const chest = palmAtStart(fsw(`S15a00493x${Math.round(501 + 2.5 * 18 - 15)}`), 'r');
    check(chest, { what: 'chest', side: 'r', height: 'sternum', across: 'front', acrossSite: 'sternum', skin: 'sternum', inside: chestCentre }, 'chest');
    const stomach = palmAtStart(fsw(`S15a00493x${Math.round(501 + 3.6 * 18 - 15)}`), 'r');
    check(stomach, { what: 'stomach', side: 'r', height: 'stomach', across: 'front', acrossSite: 'stomach', skin: 'stomach', inside: () => sub(at('stomach'), [0, 0, 0.1]) }, 'stomach');
  });
  it('a hand drawn out to the side at shoulder level is beside the shoulder, further out when drawn further out', () => {
    const near = palmAtStart(fsw(`S15a00${Math.round(500 + 2.2 * 18 - 7)}x${Math.round(501 + 1.9 * 18 - 15)}`), 'r');
    const far = palmAtStart(fsw(`S15a00${Math.round(500 + 3.2 * 18 - 7)}x${Math.round(501 + 1.9 * 18 - 15)}`), 'r');
    console.log(`shoulder: near ${near.map((c) => c.toFixed(3))}, far ${far.map((c) => c.toFixed(3))}, r_shoulder_top ${at('r_shoulder_top').map((c) => c.toFixed(3))}`);
    // Straight in front of the shoulder the elbow would have to fold past its limit: the palm stops
    // short, toward the middle (5.7 cm across from the shoulder top measured); drawn further out it
    // reaches its place (within 1 cm).
    expect(Math.abs(near[0] - at('r_shoulder_top')[0])).toBeLessThan(0.06);
    expect(Math.abs(near[1] - at('r_shoulder_top')[1])).toBeLessThan(HEIGHT);
    expect(far[0]).toBeLessThan(near[0] - 0.05);
  });
});
