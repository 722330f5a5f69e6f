// hand-closure.ts in steps: a fit can run in slices (the Worker's idle time) and be finished by
// whoever asks next; either way its values are those of a fit run at once.
import { describe, expect, it } from 'vitest';
import { fitSteps, fittedHandshape } from '../../../src/keyframes/hand-closure.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

const fresh = () => structuredClone(DEFAULT_SKELETON);
// A ring (thumb on the little finger), a thumb placed across the fist, a flat hand.
const SHAPES = [0x187, 0x203, 0x15a] as const;

describe('fits in steps', () => {
  it('a fit begun in steps and finished by fittedHandshape has the values of one run at once', () => {
    const skeleton = fresh();
    for (const base of SHAPES) {
      const steps = fitSteps(skeleton, base, 'r');
      for (let i = 0; i < 5; i++) expect(steps.next().done).toBe(false); // the calibration and the fit begun
      const finished = fittedHandshape(skeleton, base, 'r');
      expect(finished).toEqual(fittedHandshape(fresh(), base, 'r'));
      // The steps begun see the answer the request made: one more step ends them with it, no refit.
      expect(steps.next()).toEqual({ done: true, value: finished });
      expect(fittedHandshape(skeleton, base, 'r')).toBe(finished);
    }
  });

  it('two runs of steps on one shape share its work: together they take the steps of one', () => {
    const count = (steps: ReturnType<typeof fitSteps>) => {
      let n = 1;
      while (!steps.next().done) n++;
      return n;
    };
    const alone = count(fitSteps(fresh(), 0x187, 'l'));
    const skeleton = fresh();
    const runs = [fitSteps(skeleton, 0x187, 'l'), fitSteps(skeleton, 0x187, 'l')];
    let taken = 0;
    for (let turn = 0; ; turn++) {
      taken++;
      if (runs[turn % 2]!.next().done) break;
    }
    expect(taken).toBe(alone);
    const answer = fittedHandshape(skeleton, 0x187, 'l');
    expect(answer).toEqual(fittedHandshape(fresh(), 0x187, 'l'));
    expect(runs[taken % 2]!.next()).toEqual({ done: true, value: answer });
  });

  it('a base that is not a hand has no fit and takes no step', () => {
    expect(fitSteps(fresh(), 0x2ff, 'r').next()).toEqual({ done: true, value: undefined });
    expect(fittedHandshape(fresh(), 0x2ff, 'r')).toBeUndefined();
  });
});
