// The Worker's idle time, spent fitting hand shapes before a sign asks for them. A shape's first fit
// on an avatar (src/keyframes/hand-closure.ts: the thumb closed on a finger or placed on the fist,
// once per shape, side and skeleton) cost a new sign 10–100 ms in a cold Worker; after the first
// clip the Worker fits the shapes the dictionary uses, the most used first, in slices of a few ms
// between requests — so the shapes of what a visitor types or links next are fitted already, and a
// request that comes meanwhile waits for one slice at most.
import { fitSteps, type Steps } from '../keyframes/hand-closure.ts';
import { HANDSHAPE_ORDER } from '../../tables/handshape-order.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';

/** ms of fitting per slice of idle time (a slice ends after the step that passes it; steps are one
 * sweep of a search, ~0.05 ms warm): what a request arriving meanwhile may wait. */
export const SLICE_MS = 3;

/** Every shape and side of tables/handshape-order.ts fitted on this skeleton, in that order, in
 * steps; shapes fitted already (by a request) take no step. */
export function* warmUpSteps(skeleton: Skeleton): Steps<void> {
  for (const [base, side] of HANDSHAPE_ORDER) yield* fitSteps(skeleton, base, side);
}

export interface IdleFitting {
  /** After a request that synthesized on `skeleton`: fit its shapes in the idle time from now on
   * (another skeleton than before starts its own warm-up; a finished one has nothing to do). */
  after(skeleton: Skeleton): void;
}

/**
 * Slices of warm-up on the latest skeleton, each handed to `schedule` (the Worker posts them as
 * background tasks: a request's message runs first) and each ended once `now()` has passed
 * SLICE_MS from its start. A warm-up that ends leaves a performance measure `engine warm-up` in the
 * Worker's timeline, from its first request to its last slice, detail.slices how many it took.
 */
export function idleFitting(schedule: (slice: () => void) => void, now: () => number = () => performance.now()): IdleFitting {
  let skeleton: Skeleton | undefined;
  let steps: Steps<void> | undefined;
  let scheduled = false;
  let began = 0;
  let slices = 0;
  const slice = () => {
    scheduled = false;
    if (!steps) return;
    slices++;
    const end = now() + SLICE_MS;
    do {
      if (steps.next().done) {
        steps = undefined;
        performance.clearMeasures('engine warm-up');
        performance.measure('engine warm-up', { start: began, end: now(), detail: { slices } });
        return;
      }
    } while (now() < end);
    scheduled = true;
    schedule(slice);
  };
  return {
    after(next) {
      if (next !== skeleton) {
        skeleton = next;
        steps = warmUpSteps(next);
        began = now();
        slices = 0;
      }
      if (steps && !scheduled) {
        scheduled = true;
        schedule(slice);
      }
    },
  };
}
