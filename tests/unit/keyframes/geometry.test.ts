// Fidelity measured on the posed avatar: synthesize, apply the frame to the real glTF avatar (three.js
// scene graph in Node), and check where hands, fingers and palms are.
import { beforeAll, describe, expect, it } from 'vitest';
import { parseNotation } from '../../../src/notation/index.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import { distance, dot, sub, unit, type Vec3 } from '../../../src/kinematics/vec.ts';
import { avatar } from '../avatar/helpers.ts';

let ada: Avatar;
beforeAll(async () => {
  ada = await avatar('ada');
});

const clipOf = (fsw: string): FbaClip => {
  const parsed = parseNotation(fsw);
  expect(parsed.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  return synthesize(parsed.signs, { skeleton: ada.skeleton, holdFrames: 0 });
};
const pose = (clip: FbaClip, frame: number) => {
  ada.reset();
  ada.applyFrame(clip, frame);
};
const at = (name: string) => ada.jointPosition(name);
const fingerDir = (side: 'l' | 'r') => unit(sub(at(`${side}_middle_distal_tip`), at(`${side}_wrist`)));
const first = (clip: FbaClip) => clip.spans[0]!.start;
const last = (clip: FbaClip) => clip.spans[0]!.end - 1;

describe('palm facing and finger direction follow the hand symbol', () => {
  const cases: [string, string, Vec3, Vec3][] = [
    // key, what the signer sees, palm normal, finger direction (humanoid frame)
    ['S15a00', 'palm, fingers up: palm toward the signer', [0, 0, -1], [0, 1, 0]],
    ['S15a20', 'back of the hand: palm forward', [0, 0, 1], [0, 1, 0]],
    ['S15a30', 'floor plane, palm seen from above: palm up, fingers forward', [0, 1, 0], [0, 0, 1]],
    ['S15a50', 'floor plane, back seen: palm down', [0, -1, 0], [0, 0, 1]],
    ['S15a02', 'palm seen, turned 90° counter-clockwise: fingers to the left', [0, 0, -1], [1, 0, 0]],
    ['S15a10', 'side view: palm toward the left (the midline)', [1, 0, 0], [0, 1, 0]],
  ];
  for (const [key, what, palm, finger] of cases) {
    it(`${key}: ${what}`, () => {
      const clip = clipOf(`M520x520${key}490x480`);
      pose(clip, first(clip));
      expect(dot(ada.palmNormal('r'), palm)).toBeGreaterThan(0.8);
      expect(dot(fingerDir('r'), finger)).toBeGreaterThan(0.75);
    });
  }

  it('every rotation turns the hand by 45° steps, counter-clockwise as the signer sees it (palm and side views)', () => {
    // Short of 10°, with the reason; nothing else may be.
    const allowed: Record<string, string> = {
      S15a17: 'side view, fingers up and out to the right from in front of the midline with the palm up toward it: the forearm cannot point that way from there (the elbow would have to be across the body), so the wrist bends to its limit and stays ~25° short',
    };
    const off: string[] = [];
    for (const fill of [0, 1, 2]) {
      for (let r = 0; r < 8; r++) {
        const key = `S15a${fill}${r}`;
        const clip = clipOf(`M520x520${key}490x480`);
        pose(clip, first(clip));
        const a = (r * Math.PI) / 4;
        const wanted: Vec3 = [Math.sin(a), Math.cos(a), 0];
        const got = fingerDir('r');
        const angle = (Math.acos(Math.max(-1, Math.min(1, dot(unit([got[0], got[1], 0]), wanted)))) * 180) / Math.PI;
        if (angle > (allowed[key] ? 30 : 10)) off.push(`${key} ${angle.toFixed(0)}°`);
      }
    }
    // The fingers straight down in front of the body (S15a05, S15a15) take the forearm's full
    // pronation with the shoulder turned in, as a real arm does: no longer allowed off.
    expect(off).toEqual([]);
  });

  it('a mirrored symbol on the left of the page is the left hand, mirrored in shape and place', () => {
    const clip = clipOf('M540x520S15a00510x480S15a08460x480');
    pose(clip, first(clip));
    expect(at('l_palm')[0]).toBeGreaterThan(at('r_palm')[0]);
    expect(dot(ada.palmNormal('l'), [0, 0, -1])).toBeGreaterThan(0.8);
    expect(dot(ada.palmNormal('r'), [0, 0, -1])).toBeGreaterThan(0.8);
    expect(at('l_palm')[1]).toBeGreaterThan(at('l_hip')[1]); // raised into signing space
  });
});

describe('hand shapes on the avatar', () => {
  it('a flat hand (S15a) has straight fingers; a fist (S203) curls them into the palm', () => {
    let clip = clipOf('M520x520S15a00490x480');
    pose(clip, first(clip));
    const straight = distance(at('r_index_distal_tip'), at('r_index1')) / (distance(at('r_index1'), at('r_index2')) + distance(at('r_index2'), at('r_index3')) + distance(at('r_index3'), at('r_index_distal_tip')));
    expect(straight).toBeGreaterThan(0.97);
    const length = (f: string) => distance(at(`r_${f}_distal_tip`), at(`r_${f}1`));
    const open = { index: length('index'), middle: length('middle') };
    clip = clipOf('M520x520S20300490x480');
    pose(clip, first(clip));
    // Curled: each fingertip comes back to its knuckle, well under half the stretched finger's length,
    // the first phalanx folded over to the palm side.
    for (const f of ['index', 'middle'] as const) {
      expect(length(f)).toBeLessThan(open[f] * 0.45);
      expect(dot(unit(sub(at(`r_${f}2`), at(`r_${f}1`))), ada.palmNormal('r'))).toBeGreaterThan(0.8);
    }
  });
});

describe('contact hand shapes: the thumb tip meets a finger tip', () => {
  // S1ce, CIRCLE MIDDLE RING LITTLE (the F hand): index and thumb close a ring.
  // S176 (the O hand): every finger rounds onto the thumb.
  for (const [key, finger] of [['S1ce00', 'index'], ['S17600', 'index']] as const) {
    it(`${key}: thumb tip and ${finger} tip touch`, () => {
      const clip = clipOf(`M520x520${key}490x480`);
      pose(clip, first(clip));
      const gap = distance(at('r_thumb_distal_tip'), at(`r_${finger}_distal_tip`));
      console.log(`${key}: thumb–${finger} tip distance ${(gap * 1000).toFixed(1)} mm`);
      expect(gap).toBeLessThan(0.015);
    });
  }
});

describe('finger movements and timing marks', () => {
  it('a squeeze (S216) closes the fingers during the movement and opens them again', () => {
    const clip = clipOf('M530x540S15a00490x480S21600510x500');
    const { start, end } = clip.spans[0]!;
    const flexion = (f: number) => clip.bap[f * 186 + 162 - 1]!; // r_index1_flexion
    const middle = Math.floor((start + end) / 2);
    expect(flexion(middle)).toBeGreaterThan(flexion(start) + 30_000);
    expect(Math.abs(flexion(end - 1) - flexion(start))).toBeLessThan(10_000);
  });

  it('simultaneous alternating (S2FC): the two hands move in opposite phase', () => {
    const clip = clipOf('M540x540S15a00510x480S15a08460x480S22f20480x520S2fc00490x460');
    const { start, end } = clip.spans[0]!;
    pose(clip, start);
    const r0 = at('r_palm')[1];
    const l0 = at('l_palm')[1];
    pose(clip, start + Math.round((end - start) / 4));
    const dr = at('r_palm')[1] - r0;
    const dl = at('l_palm')[1] - l0;
    expect(Math.abs(dr - dl)).toBeGreaterThan(0.02);
  });

  it('tense (S2F9) moves quickly and stops hard; gradual (S2FE) at an even speed', () => {
    const travelled = (mark: string) => {
      const clip = clipOf(`M530x540S15a00490x480S22c00500x520${mark}`);
      const { start, end } = clip.spans[0]!;
      pose(clip, start);
      const a = at('r_palm')[1];
      pose(clip, start + Math.round((end - start - 1) / 4));
      const quarter = at('r_palm')[1] - a;
      pose(clip, end - 1);
      return quarter / (at('r_palm')[1] - a);
    };
    expect(travelled('S2f900520x470')).toBeGreaterThan(travelled('S2fe00520x470') + 0.15);
    expect(travelled('S2fe00520x470')).toBeGreaterThan(0.18);
  });
});

describe('movement arrows move the hand that way', () => {
  const moved = (fsw: string, side: 'l' | 'r' = 'r') => {
    const clip = clipOf(fsw);
    pose(clip, first(clip));
    const a = at(`${side}_palm`);
    pose(clip, last(clip));
    return sub(at(`${side}_palm`), a);
  };
  it('a wall-plane arrow up (S22a00) moves the hand up', () => {
    const d = moved('M520x540S15a00490x480S22a00500x520');
    expect(d[1]).toBeGreaterThan(0.03);
    expect(Math.abs(d[0]) + Math.abs(d[2])).toBeLessThan(d[1]);
  });
  it('a wall-plane arrow to the left (S22a02) moves the hand to the signer\'s left (+X)', () => {
    const d = moved('M520x540S15a00490x480S22a02500x520');
    expect(d[0]).toBeGreaterThan(0.03);
  });
  it('a floor-plane arrow up the page (S26500) moves the hand forward', () => {
    const d = moved('M520x540S15a30490x480S26500500x520');
    expect(d[2]).toBeGreaterThan(0.03);
  });
  it('a diagonal arrow away (S25500) moves the hand forward and up', () => {
    const d = moved('M520x540S15a00490x480S25500500x520');
    expect(d[2]).toBeGreaterThan(0.02);
    expect(d[1]).toBeGreaterThan(0.02);
  });
  it('a left-hand arrow (fill 1) moves the left hand, not the right', () => {
    const clip = clipOf('M540x540S15a00510x480S15a08460x480S22a10470x520');
    pose(clip, first(clip));
    const l0 = at('l_palm');
    const r0 = at('r_palm');
    pose(clip, last(clip));
    expect(at('l_palm')[1] - l0[1]).toBeGreaterThan(0.03);
    expect(distance(at('r_palm'), r0)).toBeLessThan(0.01);
  });
  it('a circle (S2e300) is a curve: the hand leaves the straight line and comes back', () => {
    const clip = clipOf('M540x540S15a00490x480S2e300500x515');
    pose(clip, first(clip));
    const a = at('r_palm');
    let far = 0;
    for (let f = first(clip); f <= last(clip); f++) {
      pose(clip, f);
      far = Math.max(far, distance(at('r_palm'), a));
    }
    pose(clip, last(clip));
    expect(far).toBeGreaterThan(0.05);
    expect(distance(at('r_palm'), a)).toBeLessThan(0.02);
  });
});

describe('contact: the hand really touches (inverse kinematics)', () => {
  const closest = (clip: FbaClip, side: 'l' | 'r', target: () => Vec3) => {
    let best = Infinity;
    for (let f = first(clip); f <= last(clip); f++) {
      pose(clip, f);
      for (const p of ['thumb', 'index', 'middle', 'ring', 'pinky']) best = Math.min(best, distance(at(`${side}_${p}_distal_tip`), target()));
      best = Math.min(best, distance(at(`${side}_palm`), target()));
    }
    return best;
  };
  it('ASL "father": the thumb of the open hand touches the forehead', () => {
    const clip = clipOf('AS14c20S20600S30007M539x518S30007482x483S14c20516x468S20600491x471');
    const miss = closest(clip, 'r', () => at('forehead'));
    console.log(`father: closest hand point to the forehead ${(miss * 1000).toFixed(1)} mm`);
    expect(miss).toBeLessThan(0.015);
  });
  it('a flat hand touching the chin (S20500 under the mouth)', () => {
    const clip = clipOf('M530x540S2ff00482x483S15a00500x515S20500495x510');
    const miss = closest(clip, 'r', () => at('chin'));
    console.log(`chin: closest hand point to the chin ${(miss * 1000).toFixed(1)} mm`);
    expect(miss).toBeLessThan(0.015);
  });
  it('a movement that ends in a touch arrives at the place touched, without a jump', () => {
    const clip = clipOf('M530x560S2ff00482x483S15a00500x535S22a00505x522S20500495x512');
    const miss = closest(clip, 'r', () => at('chin'));
    let jump = 0;
    pose(clip, first(clip));
    let before = at('r_palm');
    for (let f = first(clip) + 1; f <= last(clip); f++) {
      pose(clip, f);
      jump = Math.max(jump, distance(at('r_palm'), before));
      before = at('r_palm');
    }
    console.log(`arrow to chin: contact ${(miss * 1000).toFixed(1)} mm, largest step between frames ${(jump * 1000).toFixed(1)} mm`);
    expect(miss).toBeLessThan(0.015);
    expect(jump).toBeLessThan(0.035);
  });

  it('hand to hand: the right hand touches the left palm', () => {
    const clip = clipOf('M540x540S15a50485x485S15a30470x505S20500490x478');
    const miss = closest(clip, 'r', () => at('l_palm'));
    console.log(`hands: closest right-hand point to the left palm ${(miss * 1000).toFixed(1)} mm`);
    expect(miss).toBeLessThan(0.02);
  });
});

describe('location in signing space', () => {
  it('a hand drawn beside the head is at head height; one drawn below it is at chest height', () => {
    let clip = clipOf('M540x520S2ff00482x483S15a00520x480');
    pose(clip, first(clip));
    expect(Math.abs(at('r_palm')[1] - at('nose_tip')[1])).toBeLessThan(0.08);
    clip = clipOf('M540x580S2ff00482x483S15a00500x545');
    pose(clip, first(clip));
    expect(at('r_palm')[1]).toBeLessThan(at('chin')[1] - 0.1);
    expect(at('r_palm')[1]).toBeGreaterThan(at('navel')[1] - 0.05);
  });

  it('a hand drawn just outside the head circle, at its top (ASL "hello"), is at the forehead, not above the head', () => {
    const clip = clipOf('M546x519S2ff00482x483S15a20500x462S26500524x448');
    pose(clip, first(clip));
    expect(Math.abs(at('r_palm')[1] - at('forehead')[1])).toBeLessThan(0.06);
  });
});
