// A clip sampled as the exporters need it: per frame, each skeleton joint's local rotation (the
// H-Anim Joint rotation: rests are identity, axes the humanoid axes), the root's translation and
// the face's morph weights. The same folding and FAP tables as the app's binding.
import { BAPS, BAP_UNITS } from '../../tables/bap.ts';
import { HANIM_JOINTS, type HAnimJointName } from '../../tables/hanim-joints.ts';
import { fapJoints, fapMorphs, frameMorphWeightsInto } from '../avatar/fap-morphs.ts';
import { driverRotation, jointDrivers, withFapRotation } from '../kinematics/joint-drivers.ts';
import { BAP_COUNT, FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import type { AvatarData } from './avatar-data.ts';

/** Longest clip an exporter writes, seconds (an hour: longer is a runaway input, not a sentence). */
export const MAX_EXPORT_SECONDS = 3600;

/** An export that cannot be written; the message says why, for the person who asked. */
export class ExportError extends Error {
  override name = 'ExportError';
}

/** Throws ExportError for clips no file should be written from. */
export function checkClip(clip: FbaClip): void {
  if (!clip || !(clip.frameCount > 0)) throw new ExportError('the animation is empty: there are no frames to export');
  if (!(clip.frameRate > 0) || !Number.isFinite(clip.frameRate)) throw new ExportError(`the frame rate ${clip.frameRate} is not a positive number`);
  const seconds = clip.frameCount / clip.frameRate;
  if (seconds > MAX_EXPORT_SECONDS) throw new ExportError(`the animation lasts ${Math.round(seconds)} s, longer than an hour: not exported`);
  if (clip.bap.length !== clip.frameCount * BAP_COUNT || clip.fap.length !== clip.frameCount * FAP_COUNT) {
    throw new ExportError(`the animation's tables do not match its ${clip.frameCount} frames`);
  }
}

/** Progress of an export, a fraction 0–1. Exporters call it between batches (a frame of the track,
 * a mesh part, a joint's interpolator), throttled to 1 % steps, and with 1 when done. An exception
 * thrown from it stops the export there (no file): a caller's way to cancel between batches. */
export type OnProgress = (fraction: number) => void;

/** A throttled reporter over `total` units of work: tick(done) forwards done / total once it has grown
 * by 1 % since the last report (at most 101 calls), and always the end (done ≥ total).
 * Example: const tick = progressOver(onProgress, 200); tick(2) → onProgress(0.01); tick(3) → nothing */
export function progressOver(onProgress: OnProgress | undefined, total: number): (done: number) => void {
  let last = 0;
  return (done) => {
    if (!onProgress) return;
    const fraction = total > 0 ? Math.min(1, Math.max(0, done / total)) : 1;
    if (fraction >= 1 ? last < 1 : fraction - last >= 0.01) {
      last = fraction;
      onProgress(fraction);
    }
  };
}

export interface PoseTrack {
  frameCount: number;
  frameRate: number;
  /** frameCount × joints × 4: local rotation quaternions (x, y, z, w) per skeleton joint. */
  rotations: Float64Array;
  /** Per skeleton joint: true when some frame turns it. */
  animated: boolean[];
  /** frameCount × 3: HumanoidRoot translation from the rest (metres); null when the clip has none. */
  translation: Float64Array | null;
  /** Morph target names of the face, and frameCount × names weights 0–1. */
  morphNames: string[];
  morphWeights: Float32Array;
  /** True when the clip moves the face (some FAP with a morph or joint it drives is non-zero). */
  faceMoves: boolean;
}

const TRANSLATIONS = BAPS.filter((b) => b.unit === 'mm').map((b) => ({ column: b.id - 1, axis: b.axis, sign: b.sign as number }));
const AXIS_INDEX = { x: 0, y: 1, z: 2 } as const;
const ISO_TO_11 = new Map<string, string>(Object.entries(HANIM_JOINTS).map(([k, v]) => [v.iso, k]));

/** Samples a clip on an avatar's skeleton. Throws ExportError for a clip checkClip refuses.
 * `tick` is told each frame done (f + 1): the first frameCount units of an exporter's progress. */
export function poseTrack(clip: FbaClip, avatar: AvatarData, tick?: (done: number) => void): PoseTrack {
  checkClip(clip);
  const { skeleton, profile } = avatar;
  const n = skeleton.joints.length;
  const index = new Map(skeleton.joints.map((j, i) => [j.name as string, i]));
  const { drivers } = jointDrivers(new Set(skeleton.joints.map((j) => j.name as HAnimJointName)));
  const byJoint = drivers.map((d) => ({ d, i: index.get(d.joint)! }));
  const faceJoints = fapJoints(profile)
    .map((fj) => ({ fj, i: index.get(ISO_TO_11.get(fj.joint) ?? fj.joint) }))
    .filter((x): x is { fj: (typeof x)['fj']; i: number } => x.i !== undefined);
  const morphs = fapMorphs(profile);
  const F = clip.frameCount;
  const rotations = new Float64Array(F * n * 4);
  const animated = new Array<boolean>(n).fill(false);
  const row = new Int32Array(BAP_COUNT);
  const hasTranslation = TRANSLATIONS.some((t) => clip.bapMask[t.column]);
  const translation = hasTranslation ? new Float64Array(F * 3) : null;
  const morphWeights = new Float32Array(F * morphs.names.length);
  let faceMoves = false;
  for (let f = 0; f < F; f++) {
    for (let i = 0; i < BAP_COUNT; i++) row[i] = clip.bapMask[i] ? clip.bap[f * BAP_COUNT + i]! : 0;
    const face = clip.fap.subarray(f * FAP_COUNT, (f + 1) * FAP_COUNT);
    const at = f * n * 4;
    for (let j = 0; j < n; j++) rotations[at + j * 4 + 3] = 1;
    for (const { d, i } of byJoint) rotations.set(driverRotation(row, d), at + i * 4);
    for (const { fj, i } of faceJoints) {
      const q = withFapRotation(rotations.subarray(at + i * 4, at + i * 4 + 4) as unknown as [number, number, number, number], face, clip.fapMask, [fj]);
      rotations.set(q, at + i * 4);
    }
    for (let j = 0; j < n; j++) if (Math.abs(rotations[at + j * 4 + 3]!) < 1 - 1e-12) animated[j] = true;
    if (translation) {
      for (const t of TRANSLATIONS) {
        const k = f * 3 + AXIS_INDEX[t.axis];
        if (clip.bapMask[t.column]) translation[k] = translation[k]! + t.sign * row[t.column]! * BAP_UNITS.mm.step;
      }
    }
    const weights = morphWeights.subarray(f * morphs.names.length, (f + 1) * morphs.names.length);
    frameMorphWeightsInto(morphs, clip, f, weights);
    if (!faceMoves && weights.some((w) => w > 0)) faceMoves = true;
    tick?.(f + 1);
  }
  return { frameCount: F, frameRate: clip.frameRate, rotations, animated, translation, morphNames: morphs.names, morphWeights, faceMoves };
}

/** True when the clip sends any FAP (face animation) at all. */
export function clipHasFace(clip: FbaClip): boolean {
  for (let i = 2; i < FAP_COUNT; i++) {
    if (!clip.fapMask[i]) continue;
    for (let f = 0; f < clip.frameCount; f++) if (clip.fap[f * FAP_COUNT + i] !== 0) return true;
  }
  return false;
}

/** File name from sign glosses: lower case, words joined by '-', safe characters only; "signs" when none.
 * Example: exportName(['Hello', 'you'], 'wrl') → 'hello-you.wrl' */
export function exportName(glosses: readonly (string | undefined)[], extension: string): string {
  const words = glosses
    .map((g) => (g ?? '').normalize('NFKD').replace(/[\u0300-\u036f]/g, '').toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-+|-+$/g, ''))
    .filter(Boolean);
  const stem = words.join('-').slice(0, 80).replace(/-+$/, '') || 'signs';
  return `${stem}.${extension}`;
}

/** Numbers per joint in jointTransformsAt: a 3×3 rotation (column-major) then a translation. */
export const TRANSFORM_SIZE = 12;

/**
 * World transforms of every skeleton joint at frame f, composed as the H-Anim Joint nesting composes
 * them (each Joint a Transform about its default-pose centre c: x → c + R·(x − c), the root also
 * translated): a default-pose point x of skin that moves with joint j is at R·x + t, metres.
 * These are also the skinning matrices of the exporters' skins (default pose = bind pose).
 * Example: at a frame where nothing turns, every transform is the identity.
 */
export function jointTransformsAt(track: PoseTrack, skeleton: Skeleton, f: number, out = new Float64Array(skeleton.joints.length * TRANSFORM_SIZE)): Float64Array {
  const n = skeleton.joints.length;
  for (let j = 0; j < n; j++) {
    const q = track.rotations.subarray((f * n + j) * 4, (f * n + j) * 4 + 4);
    const [x, y, z, w] = [q[0]!, q[1]!, q[2]!, q[3]!];
    // Local rotation matrix L (column-major) of the unit quaternion.
    const L = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)];
    const { center: c, parent } = skeleton.joints[j]!;
    // Local translation c − L·c (plus the root's own translation).
    const lt = [0, 1, 2].map((r) => c[r]! - (L[r]! * c[0] + L[3 + r]! * c[1] + L[6 + r]! * c[2]));
    if (parent < 0 && track.translation) for (let r = 0; r < 3; r++) lt[r] = lt[r]! + track.translation[f * 3 + r]!;
    const o = j * TRANSFORM_SIZE;
    if (parent < 0) {
      for (let k = 0; k < 9; k++) out[o + k] = L[k]!;
      for (let r = 0; r < 3; r++) out[o + 9 + r] = lt[r]!;
      continue;
    }
    // Parent world ∘ local: R = Rp·L, t = Rp·lt + tp (parents come before children).
    const p = parent * TRANSFORM_SIZE;
    for (let col = 0; col < 3; col++) for (let r = 0; r < 3; r++) out[o + col * 3 + r] = out[p + r]! * L[col * 3]! + out[p + 3 + r]! * L[col * 3 + 1]! + out[p + 6 + r]! * L[col * 3 + 2]!;
    for (let r = 0; r < 3; r++) out[o + 9 + r] = out[p + r]! * lt[0]! + out[p + 3 + r]! * lt[1]! + out[p + 6 + r]! * lt[2]! + out[p + 9 + r]!;
  }
  return out;
}
