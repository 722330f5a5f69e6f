// Every one of the 652 ISWA bases is either animated or listed as deliberately not animated, with the
// reason — walked over the whole symbol set, not a handful of favourites.
import { describe, expect, it } from 'vitest';
import { FIRST_BASE, LAST_BASE, isValidKey, symbolKey, validFills } from '../../../src/notation/iswa.ts';
import type { Sign, SignSymbol } from '../../../src/notation/types.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { handshapeValues, isHandshapeBase } from '../../../src/interpret/handshape.ts';
import { handOrientation } from '../../../src/interpret/orientation.ts';
import { dot } from '../../../src/kinematics/vec.ts';
import { FACE_SYMBOLS } from '../../../src/interpret/face-variants.ts';
import { interpretSign } from '../../../src/interpret/interpret.ts';
import { landmarks } from '../../../src/interpret/space.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

const symbol = (key: string, x: number, y: number): SignSymbol => ({ key, base: parseInt(key.slice(1, 4), 16), fill: Number(key[4]), rotation: parseInt(key[5]!, 16), x, y });
const HAND = symbol('S15a00', 490, 480);
const HEAD = symbol('S2ff00', 482, 440);
const sign = (...symbols: SignSymbol[]): Sign => ({ lane: 'M', max: [540, 540], symbols });
/** The valid forms of a base, fill-major: the first is the base's plain form. */
const forms = (base: number) => validFills(base).flatMap((fill) => Array.from({ length: 16 }, (_, r) => symbolKey(base, fill, r)).filter(isValidKey));
const sameClip = (a: ReturnType<typeof synthesize>, b: ReturnType<typeof synthesize>) => a.frameCount === b.frameCount && a.bap.every((v, i) => v === b.bap[i]) && a.fap.every((v, i) => v === b.fap[i]);

describe('coverage of the ISWA symbol set', () => {
  it('every hand base has a hand shape, and every valid fill and rotation an orientation', () => {
    let forms = 0;
    for (let base = 0x100; base <= 0x204; base++) {
      expect(isHandshapeBase(base)).toBe(true);
      expect(handshapeValues(base)).toBeDefined();
      for (let fill = 0; fill < 6; fill++)
        for (let rotation = 0; rotation < 16; rotation++) {
          if (!isValidKey(symbolKey(base, fill, rotation))) continue;
          const { finger, palm } = handOrientation(fill, rotation);
          expect(Math.abs(dot(finger, palm))).toBeLessThan(1e-9); // a real hand frame
          forms++;
        }
    }
    expect(forms).toBe(24_464); // every valid hand symbol of ISWA 2010 (261 bases)
  });

  it('every other base changes the animation, is read as a place, or is reported as not animated, with its reason', () => {
    const plain = synthesize([sign(HEAD, HAND)], { holdFrames: 0 });
    const silent: string[] = [];
    const notAnimated = new Map<string, string>();
    const neutral: string[] = []; // face parts at rest (eyes open, mouth closed): FAPs held at 0 on purpose
    const places: string[] = []; // head circle, rim, face parts that name a place, limbs: where the hands go
    let animated = 0;
    for (let base = FIRST_BASE; base <= LAST_BASE; base++) {
      if (isHandshapeBase(base)) continue;
      // A base counts as animated when one of its forms changes the clip (a level shoulder line,
      // rotation 0 of S36D, is the neutral reference; its slanted forms move the shoulders).
      const [key] = forms(base);
      let moved = false;
      let reason: string | undefined;
      let place = false;
      for (const form of forms(base).slice(0, 8)) {
        const written = sign(HEAD, HAND, symbol(form, 500, 505));
        if (interpretSign(written, landmarks(DEFAULT_SKELETON)).places.some((p) => p.key === form)) {
          place = true;
          break;
        }
        const clip = synthesize([written], { holdFrames: 0 });
        reason = clip.diagnostics.find((d) => d.code === 'synth.not-animated' && d.sign === 0 && d.message.startsWith(`${form} not animated`))?.message.split('not animated: ')[1];
        if (reason || !sameClip(clip, plain)) {
          moved = !reason;
          break;
        }
      }
      if (place) places.push(key!);
      else if (reason) notAnimated.set(key!, reason);
      else if (moved) animated++;
      else if (FACE_SYMBOLS.find((r) => r.base === base)?.status === 'neutral') neutral.push(key!);
      else silent.push(key!);
    }
    console.log(`read as places: ${places.join(' ')}`);
    console.log(`animated ${animated} bases; neutral face parts ${neutral.length} (${neutral.join(' ')}); not animated ${notAnimated.size}:`);
    for (const [key, why] of notAnimated) console.log(`  ${key}: ${why}`);
    expect(silent).toEqual([]);
    for (const why of notAnimated.values()) expect(why.length).toBeGreaterThan(10);
  });
});
