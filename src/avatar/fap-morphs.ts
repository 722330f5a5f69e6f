// FAPs → morph target weights and FAP-driven joints, from a profile (public/avatars/<name>.json
// "faps", "fapCombine", "fapJoints", "morphTargets"). Pure, shared by the three.js binding and the
// exporters.
//
// FAP 1 (viseme) and FAP 2 (expression) go through tables/viseme-expression-arkit.ts, limited to the
// morphs the profile's morphTargets names. ISO/IEC 14496-2 weighs the two visemes of a frame by
// viseme_blend (select1 · blend/63 + select2 · (1 − blend/63)) and superimposes the two expressions,
// each at intensity/63; and where high-level (FAP 1, 2) and low-level FAPs move the same part of the
// face the low-level FAPs have priority (Tekalp & Ostermann, "Face and 2-D mesh animation in
// MPEG-4", Signal Processing: Image Communication 15, 2000, §3.1). Here "the same part" is one morph:
// a morph that a low-level FAP with a non-zero value moves in this frame takes the low-level weight,
// the others the viseme + expression weight. A masked FAP at 0 does not take priority, so a clip whose
// face symbols mask the jaw for the whole clip still mouths between them.
import type { FapJoint } from '../kinematics/joint-drivers.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import { FAP_COUNT } from '../mpeg4/clip.ts';
import { EXPRESSION_STRIDE, VISEME_STRIDE } from '../../tables/fap.ts';
import { EXPRESSION_MORPHS, VISEME_MORPHS } from '../../tables/viseme-expression-arkit.ts';
import type { AvatarProfile, ProfileFapSide } from './profile.ts';

export interface FapMorphs {
  /** Morph target names, index = slot. */
  names: string[];
  /** Per FAP: its column (id − 1) and the morph slots it moves per FAP unit, by sign of the value. */
  faps: { column: number; positive: { slot: number; perUnit: number }[]; negative: { slot: number; perUnit: number }[] }[];
  /** Per viseme_select value (0–14): the morph slots it moves at full strength. */
  visemes: MorphSet[];
  /** Per expression_select value (0–6): the morph slots it moves at intensity 63. */
  expressions: MorphSet[];
  /** Scratch per slot for frameMorphWeightsInto: viseme + expression weight, low-level FAP drives it. */
  high: Float64Array;
  lowDriven: Uint8Array;
}

type MorphSet = { slot: number; weight: number }[];

/** The profile's FAP → morph table with morph names numbered. */
export function fapMorphs(profile: AvatarProfile): FapMorphs {
  const names: string[] = [];
  const slotOf = (name: string) => {
    let i = names.indexOf(name);
    if (i < 0) {
      i = names.length;
      names.push(name);
    }
    return i;
  };
  const list = profile.faps ?? [];
  const faps = list.map((f) => {
    const side = (s: ProfileFapSide) => Object.entries(s[0]?.morphs ?? {}).map(([m, perUnit]) => ({ slot: slotOf(m), perUnit }));
    return { column: f.fap - 1, positive: side(f.positive), negative: side(f.negative) };
  });
  // A profile without a morphTargets list (older profiles) takes every unit of the table.
  const carried = profile.morphTargets?.names;
  const has = (m: string) => !carried || carried.includes(m);
  const set = (table: Readonly<Record<number, Readonly<Record<string, number>>>>, count: number): MorphSet[] =>
    Array.from({ length: count }, (_, id) =>
      Object.entries(table[id] ?? {})
        .filter(([m]) => has(m))
        .map(([m, weight]) => ({ slot: slotOf(m), weight })),
    );
  const visemes = set(VISEME_MORPHS, 15);
  const expressions = set(EXPRESSION_MORPHS, 7);
  return { names, faps, visemes, expressions, high: new Float64Array(names.length), lowDriven: new Uint8Array(names.length) };
}

/**
 * Morph weights of one face row (FAP id i at row[offset + i − 1], FAPU) into out (one per name): the
 * side the value's sign picks, |value| · weight per unit, the largest contribution where FAPs share
 * a morph (profile.fapCombine), clamped to [0, 1].
 */
export function morphWeightsInto(table: FapMorphs, row: ArrayLike<number>, mask: ArrayLike<number>, out: Float64Array | Float32Array, driven?: Uint8Array, offset = 0): void {
  out.fill(0);
  driven?.fill(0);
  for (const f of table.faps) {
    if (!mask[f.column]) continue;
    const v = row[offset + f.column] ?? 0;
    if (v === 0) continue;
    const a = Math.abs(v);
    for (const m of v > 0 ? f.positive : f.negative) {
      const c = a * m.perUnit;
      if (driven) driven[m.slot] = 1;
      if (c > out[m.slot]!) out[m.slot] = c;
    }
  }
  for (let i = 0; i < out.length; i++) if (out[i]! > 1) out[i] = 1;
}

/** One face frame's FAP 1/2 fields read for weighting: the clip's tracks and masks. */
type FaceFrameSource = Pick<FbaClip, 'fap' | 'fapMask' | 'visemes' | 'expressions'>;

function addSet(sets: readonly MorphSet[], id: number, scale: number, into: Float64Array): void {
  if (!(scale > 0)) return;
  for (const m of sets[id] ?? []) into[m.slot] = into[m.slot]! + m.weight * scale;
}

/**
 * Morph weights of frame `frame` of a clip into out (one per name): the low-level FAPs as in
 * morphWeightsInto, the viseme and expression of the frame (when FAP 1 / FAP 2 are masked and the
 * frame sends them, select1 ≥ 0) summed into the morphs no low-level FAP moves (see the top), clamped
 * to [0, 1]. Out-of-range select values move nothing; blend and intensities are clamped to 0–63.
 */
export function frameMorphWeightsInto(table: FapMorphs, clip: FaceFrameSource, frame: number, out: Float64Array | Float32Array): void {
  // Rows read at their offsets, not as subarrays: the player calls this every frame and allocates nothing.
  morphWeightsInto(table, clip.fap, clip.fapMask, out, table.lowDriven, frame * FAP_COUNT);
  const high = table.high;
  high.fill(0);
  let any = false;
  const v = clip.fapMask[0] ? clip.visemes : undefined;
  const vo = frame * VISEME_STRIDE;
  if (v && v.length >= vo + VISEME_STRIDE && v[vo]! >= 0) {
    const blend = Math.min(63, Math.max(0, v[vo + 2]!)) / 63;
    addSet(table.visemes, v[vo]!, blend, high);
    addSet(table.visemes, v[vo + 1]!, 1 - blend, high);
    any = true;
  }
  const e = clip.fapMask[1] ? clip.expressions : undefined;
  const eo = frame * EXPRESSION_STRIDE;
  if (e && e.length >= eo + EXPRESSION_STRIDE && e[eo]! >= 0) {
    addSet(table.expressions, e[eo]!, Math.min(63, Math.max(0, e[eo + 1]!)) / 63, high);
    addSet(table.expressions, e[eo + 2]!, Math.min(63, Math.max(0, e[eo + 3]!)) / 63, high);
    any = true;
  }
  if (!any) return;
  for (let i = 0; i < out.length; i++) if (!table.lowDriven[i]) out[i] = Math.min(1, high[i]!);
}

/** The profile's FAP-driven joints (eyeballs, head), axes normalised; `joint` as the profile names it. */
export function fapJoints(profile: AvatarProfile): FapJoint[] {
  const list = profile.fapJoints ?? [];
  return list.map((fj) => {
    const n = Math.hypot(...fj.axis) || 1;
    return { column: fj.fap - 1, joint: fj.joint, axis: [fj.axis[0] / n, fj.axis[1] / n, fj.axis[2] / n] };
  });
}
