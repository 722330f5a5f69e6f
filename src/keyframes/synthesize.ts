// synthesize(): SignWriting signs → one MPEG-4 FBA clip. Pure TypeScript; runs in the Worker and in Node.
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Diagnostic } from '../diagnostic.ts';
import type { Sign } from '../notation/types.ts';
import { interpretSign } from '../interpret/interpret.ts';
import { landmarks } from '../interpret/space.ts';
import { placeLetter, type SignRole } from '../interpret/fingerspelling-place.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import { DEFAULT_SKELETON } from '../kinematics/default-skeleton.ts';
import { assemble, partFrames, type Part, type SentenceOptions } from './sentence.ts';
import { signFrames } from './sign-frames.ts';
import { makeRig, type Rig } from './rig.ts';
import { handRotation, solveArm } from './arm-ik.ts';
import { IDENTITY } from '../kinematics/quat.ts';
import { forwardKinematics } from '../kinematics/skeleton.ts';
import type { TurnMiss } from '../interpret/fingerspelling-place.ts';
import { addMouthing, type MouthingOptions } from '../interpret/mouthing.ts';

export interface SynthesisOptions extends Partial<SentenceOptions> {
  /** The avatar's joint layout (from its profile); default: the bundled avatar ada's. */
  skeleton?: Skeleton;
  /** The paper's P: frames per key-frame segment and unit of duration. Default 10. */
  multiplier?: number;
  /** Per sign (by index), how it is used: 'letter' is a fingerspelled letter, made at the spelling
   * place beside the signing shoulder (held per `holds`); default 'sign', placed as written. */
  roles?: readonly (SignRole | undefined)[];
  /** When given, the signs' glosses are mouthed as a viseme track (src/interpret/mouthing.ts). */
  mouthing?: MouthingOptions;
}

const rigs = new WeakMap<Skeleton, Rig>();

/** Most frames in one clip: an hour at 25 frames/s, ~91 MB of BAP and FAP rows (1,016 bytes a
 * frame). Signs past it are left out with a diagnostic, so no text costs more time or memory. */
export const MAX_CLIP_FRAMES = 90_000;

/** The arm solver's answer to "can the hand turn as written there?", from the rest pose. */
function turnMissOf(rig: Rig): TurnMiss {
  const rest = forwardKinematics(rig.skeleton, rig.skeleton.joints.map(() => IDENTITY));
  return (hand, at) => {
    const chain = rig.chains[hand.side];
    return solveArm(chain, rest, rig.palms[hand.side].offset, at, handRotation(chain, hand.finger, hand.palm)).turnMiss;
  };
}

/**
 * Example: synthesize(parseNotation('M518x529S14c20481x471S27106503x489').signs)
 *   → { frameRate: 25, frameCount: 59, spans: [{ sign: 0, start: 9, end: 29 }], … }
 */
export function synthesize(signs: readonly Sign[], options: SynthesisOptions = {}): FbaClip {
  const skeleton = options.skeleton ?? DEFAULT_SKELETON;
  let rig = rigs.get(skeleton);
  if (!rig) {
    rig = makeRig(skeleton, landmarks(skeleton));
    rigs.set(skeleton, rig);
  }
  const multiplier = options.multiplier ?? 10;
  const sentence: SentenceOptions = {
    frameRate: options.frameRate ?? 25,
    transitionFrames: options.transitionFrames ?? 8,
    holdFrames: options.holdFrames ?? 6,
    interpolation: options.interpolation ?? 'slerp',
    ...(options.holds ? { holds: options.holds } : {}),
  };
  const diagnostics: Diagnostic[] = [];
  const parts: Part[] = [];
  const turnMiss = options.roles?.includes('letter') ? turnMissOf(rig) : undefined;
  // Frames of the parts counted so far (the closing transition and neutral frame come on top).
  let clipFrames = 1;
  let counted = 0;
  let cut = -1;
  /** Counts the parts the last sign gave; when they would pass MAX_CLIP_FRAMES they are dropped
   * and the clip ends before that sign. */
  const fits = (sign: number): boolean => {
    const added = parts.slice(counted).reduce((n, p) => n + partFrames(p, sentence), 0);
    if (clipFrames + added > MAX_CLIP_FRAMES) {
      parts.length = counted;
      cut = sign;
      return false;
    }
    clipFrames += added;
    counted = parts.length;
    return true;
  };
  signs.forEach((sign, index) => {
    if (cut !== -1 || !fits(index - 1)) return;
    try {
      const read = interpretSign(sign, rig.body);
      const plan = options.roles?.[index] === 'letter' ? placeLetter(read, rig.body, turnMiss) : read;
      if (plan.pause !== undefined && Object.keys(plan.hands).length === 0) {
        parts.push({ kind: 'pause', sign: index, seconds: plan.pause });
        return;
      }
      const frames = signFrames(plan, rig, multiplier, index);
      diagnostics.push(...frames.diagnostics);
      parts.push({ kind: 'sign', sign: index, frames });
      // Punctuation written inside a sign box still pauses after the sign.
      if (plan.pause !== undefined) parts.push({ kind: 'pause', sign: index, seconds: plan.pause });
    } catch (error) {
      // One sign that fails must not cost the rest of the clip.
      diagnostics.push({ severity: 'error', code: 'synth.failed', sign: index, message: `could not be animated: ${error instanceof Error ? error.message : String(error)}` });
    }
  });
  if (cut === -1) fits(signs.length - 1);
  if (cut !== -1) {
    diagnostics.push({
      severity: 'error',
      code: 'synth.too-long',
      message: `the clip would pass ${MAX_CLIP_FRAMES} frames (${Math.round(MAX_CLIP_FRAMES / sentence.frameRate / 60)} minutes); signs ${cut + 1}–${signs.length} are not animated`,
    });
  }
  const clip = assemble(parts, rig, sentence, diagnostics);
  if (options.mouthing) addMouthing(clip, signs, options.mouthing, options.roles);
  return clip;
}
