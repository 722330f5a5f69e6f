// sentence.ts alone: assemble() puts sign frames between neutral frames with blended transitions,
// holds and pauses. Each transition frame is checked value by value against the rule written out
// here: every BAP column linearly from the row before to the target (eased with slerp), then each
// joint that turns on either side slerped and written back; FAPs linearly.
import { describe, expect, it } from 'vitest';
import { assemble, type Part, type SentenceOptions } from '../../../src/keyframes/sentence.ts';
import type { SignFrames } from '../../../src/keyframes/sign-frames.ts';
import { JOINT_BAPS, jointRotation, writeJointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { slerp } from '../../../src/kinematics/quat.ts';
import { smoothstep } from '../../../src/kinematics/vec.ts';
import { BAP_COUNT, FAP_COUNT } from '../../../src/mpeg4/clip.ts';
import { rig, skeleton } from './sign-parts.ts';

const column = (joint: string, axis: 'x' | 'y' | 'z') => JOINT_BAPS.get(joint as never)!.column[axis];
/** A BAP column of a joint the avatar lacks (blended linearly, never slerped). */
const missing = [...JOINT_BAPS.values()].find((b) => !skeleton.joints.some((j) => j.name === b.joint))!;
const SHOULDER_Z = column('r_shoulder', 'z');
const ELBOW_X = column('r_elbow', 'x');
const LACKING = missing.column.x >= 0 ? missing.column.x : missing.column.y >= 0 ? missing.column.y : missing.column.z;
const TRANSLATION = 180; // HumanoidRoot_tr_vertical (id 181), millimetres

/** A sign of `frames` frames with these BAP and FAP values (column → value), each frame's a little
 * more than the one before. */
function sign(index: number, frames: number, baps: Record<number, number>, faps: Record<number, number>): Part {
  const bap = new Int32Array(frames * BAP_COUNT);
  const fap = new Int32Array(frames * FAP_COUNT);
  for (let f = 0; f < frames; f++) {
    for (const [c, v] of Object.entries(baps)) bap[f * BAP_COUNT + Number(c)] = v + 100 * f;
    for (const [c, v] of Object.entries(faps)) fap[f * FAP_COUNT + Number(c)] = v + f;
  }
  const signFrames: SignFrames = { bap, fap, frames, contactMiss: Number.NaN, contacts: [], diagnostics: [] };
  return { kind: 'sign', sign: index, frames: signFrames };
}

// Equal at the end of the first and the start of the second: ELBOW_X, TRANSLATION, 7 and FAP 20.
const first = sign(0, 2, { [SHOULDER_Z]: 60000, [ELBOW_X]: -90100, [LACKING]: 3000, [TRANSLATION]: -80, 7: -95 }, { 3: 400, 10: -250, 20: 76 });
const second = sign(1, 3, { [SHOULDER_Z]: -30000, [ELBOW_X]: -90000, [LACKING]: -1000, [TRANSLATION]: 20, 7: 5 }, { 3: 100, 11: 90, 20: 77 });
const options = (interpolation: SentenceOptions['interpolation']): SentenceOptions => ({ frameRate: 25, transitionFrames: 4, holdFrames: 2, interpolation });

/** Row f of a clip's values. */
const row = (values: Int32Array, stride: number, f: number) => values.subarray(f * stride, (f + 1) * stride);

/** The transition frame blended at u from row a to row b, as the rule says. */
function expectedBap(a: Int32Array, b: Int32Array, u: number, mode: SentenceOptions['interpolation']): Int32Array {
  const e = mode === 'slerp' ? smoothstep(u) : u;
  const out = new Int32Array(BAP_COUNT);
  for (let c = 0; c < BAP_COUNT; c++) out[c] = Math.round(a[c]! + (b[c]! - a[c]!) * e);
  if (mode === 'slerp') {
    for (const d of rig.driven) {
      const still = (r: Int32Array) => [d.baps.column.x, d.baps.column.y, d.baps.column.z].every((k) => k < 0 || r[k] === 0);
      if (still(a) && still(b)) continue;
      writeJointRotation(slerp(jointRotation(a, 0, d.baps), jointRotation(b, 0, d.baps), e), d.baps, out, 0);
    }
  }
  return out;
}

describe('assemble', () => {
  for (const mode of ['slerp', 'linear'] as const) {
    it(`${mode}: every transition frame is the blend of the row before and the target, BAPs and FAPs value by value`, () => {
      const clip = assemble([first, second], rig, options(mode), []);
      const T = 4;
      const [a, b] = clip.spans;
      expect(clip.frameCount).toBe(1 + (T + 2 + 2) + (T + 3 + 2) + T + 1);
      // Transitions: neutral → first sign, first sign (held) → second, second (held) → neutral.
      const transitions = [
        { from: 0, to: a!.start },
        { from: a!.end + 1, to: b!.start },
        { from: b!.end + 1, to: clip.frameCount - 1 },
      ];
      let blended = 0;
      for (const { from, to } of transitions) {
        expect(to - from).toBe(T + 1);
        for (let i = 1; i <= T; i++) {
          const u = i / (T + 1);
          expect(row(clip.bap, BAP_COUNT, from + i)).toEqual(expectedBap(row(clip.bap, BAP_COUNT, from), row(clip.bap, BAP_COUNT, to), u, mode));
          const fa = row(clip.fap, FAP_COUNT, from);
          const fb = row(clip.fap, FAP_COUNT, to);
          expect(row(clip.fap, FAP_COUNT, from + i)).toEqual(Int32Array.from(fa, (v, c) => Math.round(v + (fb[c]! - v) * u)));
          blended++;
        }
      }
      expect(blended).toBe(3 * T);
      // The blend moves what differs and keeps what is equal at both ends.
      const mid = a!.end + 1 + 2;
      expect(clip.bap[mid * BAP_COUNT + SHOULDER_Z]).not.toBe(60000);
      expect(clip.bap[mid * BAP_COUNT + SHOULDER_Z]).not.toBe(-30000);
      expect(clip.bap[mid * BAP_COUNT + TRANSLATION]).toBe(20);
      expect(clip.bap[mid * BAP_COUNT + 7]).toBe(5);
      expect(clip.bap[mid * BAP_COUNT + ELBOW_X]).toBe(-90000);
      expect(clip.fap[mid * FAP_COUNT + 20]).toBe(77);
      expect(clip.fap[mid * FAP_COUNT + 11]).toBeGreaterThan(0);
    });
  }

  it('holds repeat the last frame of a sign; a pause repeats the frame before it', () => {
    const pause: Part = { kind: 'pause', sign: 1, seconds: 0.12 };
    const clip = assemble([first, pause, second], rig, options('slerp'), []);
    const [a] = clip.spans;
    const last = row(clip.bap, BAP_COUNT, a!.end - 1);
    for (let f = a!.end; f < a!.end + 2 + 3; f++) {
      expect(row(clip.bap, BAP_COUNT, f)).toEqual(last);
      expect(row(clip.fap, FAP_COUNT, f)).toEqual(row(clip.fap, FAP_COUNT, a!.end - 1));
    }
    expect(clip.spans[1]!.start).toBe(a!.end + 2 + 3 + 4);
  });

  it('the masks mark the columns that move somewhere in the clip', () => {
    const clip = assemble([first, second], rig, options('slerp'), []);
    for (let c = 0; c < BAP_COUNT; c++) expect(clip.bapMask[c]).toBe(clip.bap.some((_, i) => i % BAP_COUNT === c && clip.bap[i] !== 0) ? 1 : 0);
    expect([...clip.fapMask].flatMap((m, c) => (m ? [c] : []))).toEqual([3, 10, 11, 20]);
  });
});
