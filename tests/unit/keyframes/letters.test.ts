// The bundled manual alphabets as the avatar signs them, measured on the posed glTF avatars: the
// palm faces as the fill says and the hand points as the rotation says (for a fist, its knuckles),
// on the right hand and, mirrored, on the left; fingers lie together or apart as the symbol says;
// fingerspelled letters are made beside the signing shoulder and follow one another there.
import { beforeAll, describe, expect, it } from 'vitest';
import { parseNotation } from '../../../src/notation/index.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { handOrientation } from '../../../src/interpret/orientation.ts';
import { fingerspell } from '../../../src/dictionary/fingerspell.ts';
import { ALPHABETS } from '../../../src/dictionary/bundled.ts';
import { FINGERS_TOGETHER } from '../../../src/keyframes/hand-closure.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import { ALPHABET_ASE, type AlphabetRow } from '../../../tables/alphabet-ase.ts';
import { ALPHABET_GSS } from '../../../tables/alphabet-gss.ts';
import { add, distance, dot, scale, sub, unit, type Vec3 } from '../../../src/kinematics/vec.ts';
import { avatar, AVATARS, type AvatarName } from '../avatar/helpers.ts';

const avatars = {} as Record<AvatarName, Avatar>;
beforeAll(async () => {
  for (const name of AVATARS) avatars[name] = await avatar(name);
});

const letters = (rows: readonly AlphabetRow[]) => rows.filter(([c]) => !/\d/.test(c));
const HAND = /S(1[0-9a-f]{2}|20[0-4])([0-5])([0-9a-f])/;
const degrees = (a: Vec3, b: Vec3) => (Math.acos(Math.max(-1, Math.min(1, dot(unit(a), unit(b))))) * 180) / Math.PI;

function spelled(a: Avatar, fsw: string): FbaClip {
  const clip = synthesize(parseNotation(fsw).signs, { skeleton: a.skeleton, holdFrames: 0, roles: ['letter'] });
  expect(clip.spans, `${fsw}: ${clip.diagnostics.map((d) => d.message).join('; ')}`).toHaveLength(1);
  return clip;
}

/** The hand's long axis: wrist to the middle knuckle (for a fist, where the knuckles point). */
const handAxis = (a: Avatar, side: 'l' | 'r') => unit(sub(a.jointPosition(`${side}_middle1`), a.jointPosition(`${side}_wrist`)));

/** Palm and axis errors (degrees) of a letter's hand as posed at the first frame of its sign. */
function orientationError(a: Avatar, fsw: string, side: 'l' | 'r'): { palm: number; axis: number } {
  const clip = spelled(a, fsw);
  const [, base, fill, rotation] = fsw.match(HAND)!;
  const want = handOrientation(Number(fill), parseInt(rotation!, 16), parseInt(base!, 16));
  a.reset();
  a.applyFrame(clip, clip.spans[0]!.start);
  return { palm: degrees(a.palmNormal(side), want.palm), axis: degrees(handAxis(a, side), want.finger) };
}

/** A letter's hand symbol alone, mirrored and drawn left of the centre: the same letter on the left hand. */
function leftHanded(fsw: string): string {
  const [key, base, fill, rotation] = fsw.match(HAND)!;
  void key;
  const r = parseInt(rotation!, 16);
  return `M500x515S${base}${fill}${((r + 8) % 16).toString(16)}470x485`;
}

/** Palm and axis within this of what the symbol writes, degrees. */
const TOLERANCE = 10;
const FINGERS_ALL = ['index', 'middle', 'ring', 'pinky'] as const;

describe('orientation of every letter: the palm as the fill says, the hand (a fist\'s knuckles) as the rotation says', () => {
  for (const name of AVATARS) {
    for (const [language, rows] of [['ASL', ALPHABET_ASE], ['GSL', ALPHABET_GSS]] as const) {
      it(`${name}, ${language}, right hand: palm normal and hand axis within ${TOLERANCE}°`, () => {
        const off: string[] = [];
        for (const [char, fsw] of letters(rows)) {
          const e = orientationError(avatars[name], fsw, 'r');
          if (e.palm > TOLERANCE || e.axis > TOLERANCE) off.push(`${char} palm ${e.palm.toFixed(0)}° axis ${e.axis.toFixed(0)}°`);
        }
        expect(off).toEqual([]);
      });
    }
    it(`${name}, ASL mirrored onto the left hand: palm normal and hand axis within ${TOLERANCE}°`, () => {
      const off: string[] = [];
      for (const [char, fsw] of letters(ALPHABET_ASE)) {
        const e = orientationError(avatars[name], leftHanded(fsw), 'l');
        if (e.palm > TOLERANCE || e.axis > TOLERANCE) off.push(`${char} palm ${e.palm.toFixed(0)}° axis ${e.axis.toFixed(0)}°`);
      }
      expect(off).toEqual([]);
    });
  }

  it('fist letters A, S, E, T are upright with the palm toward the viewer (away from the signer), knuckles up', () => {
    const a = avatars.ada;
    for (const char of ['a', 's', 'e', 't']) {
      const fsw = ALPHABET_ASE.find(([c]) => c === char)![1];
      a.reset();
      a.applyFrame(spelled(a, fsw), spelled(a, fsw).spans[0]!.start);
      expect(dot(a.palmNormal('r'), [0, 0, 1]), char).toBeGreaterThan(0.95);
      expect(dot(handAxis(a, 'r'), [0, 1, 0]), char).toBeGreaterThan(0.95);
    }
  });
});

describe('hinged fingers go where the glyph draws them', () => {
  /** Direction from the index knuckle to its fingertip once the letter is posed. */
  const indexDirection = (a: Avatar, fsw: string, side: 'l' | 'r') => {
    const clip = spelled(a, fsw);
    a.reset();
    a.applyFrame(clip, clip.spans[0]!.start);
    return unit(sub(a.jointPosition(`${side}_index_distal_tip`), a.jointPosition(`${side}_index1`)));
  };
  const G = ALPHABET_ASE.find(([c]) => c === 'g')![1];
  const Q = ALPHABET_ASE.find(([c]) => c === 'q')![1];
  // The index is bent 90° at the knuckle; the glyph S1f000 draws it going left from the square (the
  // signer's left, +X, for the right hand; mirrored, the signer's right for the left hand). 25°: the
  // avatars' index stands about 14° toward the thumb at rest and its tip curls about 14° further to
  // meet the thumb's pad (measured 19.8° on ben, 21.7° on ada); the old reading was 90° off.
  const WITHIN = 25;
  for (const name of AVATARS) {
    it(`${name}, G: the index points to the signer's left on the right hand, within ${WITHIN}°`, () => {
      expect(degrees(indexDirection(avatars[name], G, 'r'), [1, 0, 0])).toBeLessThan(WITHIN);
    });
    it(`${name}, G mirrored: the index points to the signer's right on the left hand, within ${WITHIN}°`, () => {
      expect(degrees(indexDirection(avatars[name], leftHanded(G), 'l'), [-1, 0, 0])).toBeLessThan(WITHIN);
    });
    it(`${name}, Q (floor plane, seen from above): the hinged index hangs down, within ${WITHIN}°`, () => {
      expect(degrees(indexDirection(avatars[name], Q, 'r'), [0, -1, 0])).toBeLessThan(WITHIN);
    });
  }
});

describe('fingers together where the symbol is flat or conjoined, apart where it is spread', () => {
  /** Distance from a fingertip to the bone line (knuckle to tip) of the finger beside it, metres. */
  function gap(a: Avatar, finger: string, beside: string): number {
    const line = [1, 2, 3].map((j) => a.jointPosition(`r_${beside}${j}`)).concat([a.jointPosition(`r_${beside}_distal_tip`)]);
    const tip = a.jointPosition(`r_${finger}_distal_tip`);
    let best = Infinity;
    for (let i = 0; i + 1 < line.length; i++) {
      const ab = sub(line[i + 1]!, line[i]!);
      const t = Math.max(0, Math.min(1, dot(sub(tip, line[i]!), ab) / dot(ab, ab)));
      best = Math.min(best, distance(tip, add(line[i]!, scale(ab, t))));
    }
    return best;
  }
  const PAIRS = { im: ['index', 'middle'], rm: ['ring', 'middle'], pr: ['pinky', 'ring'] } as const;
  const posed = (a: Avatar, fsw: string) => {
    const clip = spelled(a, fsw);
    a.reset();
    a.applyFrame(clip, clip.spans[0]!.start);
  };
  // [letter, fsw, pairs that lie together, pairs that are spread]
  const cases: [string, string, (keyof typeof PAIRS)[], (keyof typeof PAIRS)[]][] = [
    ['B', ALPHABET_ASE[1]![1], ['im', 'rm', 'pr'], []],
    ['U', 'M508x523S11520492x477', ['im'], []],
    ['H', 'M523x508S11502477x493', ['im'], []],
    ['V', 'M507x523S10e20493x477', [], ['im']],
    ['W', 'M509x522S18620491x478', [], ['im', 'rm']],
    ['5', 'M515x516S14c20485x484', [], ['im', 'rm', 'pr']],
  ];
  for (const name of AVATARS) {
    for (const [letter, fsw, together, spread] of cases) {
      it(`${name}, ${letter}: ${together.length ? `${together.join(', ')} within 1.2 cm` : ''}${spread.length ? `${spread.join(', ')} more than 2.2 cm apart` : ''}`, () => {
        const a = avatars[name];
        posed(a, fsw);
        for (const p of together) expect(gap(a, PAIRS[p][0], PAIRS[p][1]), `${letter} ${p}`).toBeLessThanOrEqual(0.012);
        for (const p of spread) expect(gap(a, PAIRS[p][0], PAIRS[p][1]), `${letter} ${p}`).toBeGreaterThan(0.022);
      });
    }
  }
  it('the fit aims conjoined fingertips at the thickness of an end phalanx', () => expect(FINGERS_TOGETHER).toBeLessThan(0.012));
});

describe('the thumb where the symbol puts it', () => {
  const frame = (a: Avatar) => {
    const n = a.palmNormal('r');
    const axis = handAxis(a, 'r');
    const radial = unit(sub(a.jointPosition('r_index1'), a.jointPosition('r_pinky1')));
    return { n, axis, radial };
  };
  const posed = (a: Avatar, char: string) => {
    const fsw = ALPHABET_ASE.find(([c]) => c === char)![1];
    const clip = spelled(a, fsw);
    a.reset();
    a.applyFrame(clip, clip.spans[0]!.start);
    return a.jointPosition('r_thumb_distal_tip');
  };
  const at = (a: Avatar, n: string) => a.jointPosition(`r_${n}`);
  /** Distance from a point to a finger's bone line (knuckle to tip). */
  const toFinger = (a: Avatar, p: Vec3, f: string) => {
    const line = [1, 2, 3].map((j) => at(a, `${f}${j}`)).concat([at(a, `${f}_distal_tip`)]);
    let best = Infinity;
    for (let i = 0; i + 1 < line.length; i++) {
      const ab = sub(line[i + 1]!, line[i]!);
      const t = Math.max(0, Math.min(1, dot(sub(p, line[i]!), ab) / dot(ab, ab)));
      best = Math.min(best, distance(p, add(line[i]!, scale(ab, t))));
    }
    return best;
  };
  for (const name of AVATARS) {
    it(`${name}, A: the thumb straight up along the side of the fist, its tip beside the index knuckle`, () => {
      const a = avatars[name];
      const tip = posed(a, 'a');
      const { axis, radial } = frame(a);
      const knuckle = at(a, 'index1');
      // Within half a palm's length (wrist to middle knuckle) of the index knuckle: hands differ in size.
      expect(distance(tip, knuckle)).toBeLessThan(0.5 * distance(at(a, 'wrist'), at(a, 'middle1')));
      expect(dot(sub(tip, knuckle), radial), 'on the thumb side of the index').toBeGreaterThan(0.005);
      expect(dot(sub(tip, at(a, 'thumb2')), axis) / distance(tip, at(a, 'thumb2')), 'pointing up the hand').toBeGreaterThan(0.7);
    });
    it(`${name}, S: the thumb tip across the front of the middle phalanges`, () => {
      const a = avatars[name];
      const tip = posed(a, 's');
      const { n } = frame(a);
      const phalanx = scale(add(at(a, 'middle2'), at(a, 'middle3')), 0.5);
      expect(distance(tip, phalanx)).toBeLessThan(0.025);
      expect(dot(sub(tip, phalanx), n), 'in front of the fingers').toBeGreaterThan(0.004);
    });
    it(`${name}, E: the thumb tucked under the bent fingertips`, () => {
      const a = avatars[name];
      const tip = posed(a, 'e');
      const { axis } = frame(a);
      const tips = scale(add(at(a, 'middle_distal_tip'), at(a, 'ring_distal_tip')), 0.5);
      expect(distance(tip, tips)).toBeLessThan(0.025);
      expect(dot(sub(tips, tip), axis), 'below the tips').toBeGreaterThan(0.003);
    });
    for (const [char, pair] of [['t', ['index', 'middle']], ['n', ['middle', 'ring']], ['m', ['ring', 'pinky']]] as const) {
      it(`${name}, ${char.toUpperCase()}: the thumb tip between ${pair[0]} and ${pair[1]}`, () => {
        const a = avatars[name];
        const tip = posed(a, char);
        for (const f of pair) expect(toFinger(a, tip, f), f).toBeLessThan(0.02);
        const others = FINGERS_ALL.filter((f) => !pair.includes(f as never));
        const nearest = Math.min(...pair.map((f) => toFinger(a, tip, f)));
        for (const f of others) expect(toFinger(a, tip, f), `${f} is farther`).toBeGreaterThan(nearest);
      });
    }
  }
});

describe('letters pointing down hang the hand rather than lift the elbow', () => {
  // GSL letters written pointing down (rotation 4): Γ Λ Μ Ν Π. Before: wrist 15.6 cm and elbow 18.5 cm
  // above the shoulder joint on ada, where the upright letters have the wrist 4.9 cm above it and the
  // elbow below it. A signer drops the hand and bends the wrist.
  const DOWN = ['γ', 'λ', 'μ', 'ν', 'π'];
  const pose = (a: Avatar, char: string) => {
    const clip = spelled(a, ALPHABET_GSS.find(([c]) => c === char)![1]);
    a.reset();
    a.applyFrame(clip, clip.spans[0]!.start);
    return { shoulder: a.jointPosition('r_shoulder'), elbow: a.jointPosition('r_elbow'), wrist: a.jointPosition('r_wrist') };
  };
  for (const name of AVATARS) {
    it(`${name}, ${DOWN.join(' ')}: the elbow at most 8 cm above the shoulder, the wrist no higher than the upright α's`, () => {
      const a = avatars[name];
      const upright = pose(a, 'α').wrist[1];
      for (const char of DOWN) {
        const { shoulder, elbow, wrist } = pose(a, char);
        expect(elbow[1] - shoulder[1], `${char} elbow above the shoulder`).toBeLessThan(0.08);
        expect(wrist[1], `${char} wrist`).toBeLessThanOrEqual(upright + 0.005);
      }
    });
  }
});

describe('fingerspelling in place', () => {
  const word = 'cab';
  const HOLD = 9; // frames: the viewer's letter hold
  const spell = (a: Avatar, roles: boolean) => {
    const letters = fingerspell(word, ALPHABETS.get('ase')!, { hold: { frames: HOLD } }).letters;
    const signs = letters.flatMap((l) => parseNotation(l.fsw).signs);
    return synthesize(signs, { skeleton: a.skeleton, holds: letters.map((l) => l.holdFrames), ...(roles ? { roles: letters.map(() => 'letter' as const) } : {}) });
  };
  for (const name of AVATARS) {
    it(`${name}, "${word}": each letter's palm beside the right shoulder between shoulder and chin height, in front`, () => {
      const a = avatars[name];
      const clip = spell(a, true);
      expect(clip.spans).toHaveLength(word.length);
      a.reset();
      const shoulder = a.jointPosition('r_shoulder_top');
      const chin = a.jointPosition('chin');
      for (const span of clip.spans) {
        a.reset();
        a.applyFrame(clip, span.start);
        const palm = a.jointPosition('r_palm');
        expect(Math.abs(palm[0] - shoulder[0]), 'beside the shoulder (x)').toBeLessThan(0.06);
        expect(palm[1], 'above the shoulder top').toBeGreaterThan(shoulder[1]);
        expect(palm[1], 'below the chin').toBeLessThan(chin[1]);
        expect(palm[2], 'in front of the chin').toBeGreaterThan(chin[2] + 0.05);
      }
    });

    it(`${name}, "${word}": each letter held for the letter hold, and the hand never drops toward rest between letters`, () => {
      const a = avatars[name];
      const clip = spell(a, true);
      a.reset();
      const shoulder = a.jointPosition('r_shoulder_top');
      const first = clip.spans[0]!.start;
      const last = clip.spans[clip.spans.length - 1]!.end - 1 + HOLD;
      for (let f = first; f <= last; f++) {
        a.reset();
        a.applyFrame(clip, f);
        expect(a.jointPosition('r_palm')[1], `frame ${f}`).toBeGreaterThan(shoulder[1] - 0.02);
      }
      for (const span of clip.spans) {
        const row = (f: number) => clip.bap.subarray(f * 186, (f + 1) * 186);
        for (let f = span.end; f < span.end + HOLD; f++) expect(Array.from(row(f)), `held at frame ${f}`).toEqual(Array.from(row(span.end - 1)));
      }
    });

    it(`${name}: the same letters as dictionary signs (no role) stay where the page puts them, in front of the chest`, () => {
      const a = avatars[name];
      const clip = spell(a, false);
      a.reset();
      const shoulder = a.jointPosition('r_shoulder_top');
      a.applyFrame(clip, clip.spans[0]!.start);
      expect(a.jointPosition('r_palm')[1]).toBeLessThan(shoulder[1]);
    });
  }
});
