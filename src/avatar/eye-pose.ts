// The binding's FAP-driven joints: the profile's eyeball and head FAPs (profile.fapJoints, read by
// src/avatar/fap-morphs.ts) turned into rotations that multiply in after a frame's BAPs (step 2 of
// src/avatar/binding.ts). Set up once per avatar; a frame allocates nothing.
import { Quaternion, Vector3 } from 'three';
import { HANIM_JOINTS, type HAnimJointName } from '../../tables/hanim-joints.ts';
import { FAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import type { BoundNodes } from './bound-nodes.ts';
import { fapJoints } from './fap-morphs.ts';
import type { AvatarProfile } from './profile.ts';

/** FAP angle unit: 1e-5 rad (ISO/IEC 14496-2 AU). */
const AU = 1e-5;
const ISO_TO_11 = new Map<string, HAnimJointName>(Object.entries(HANIM_JOINTS).map(([k, v]) => [v.iso, k as HAnimJointName]));
// Scratch: one frame allocates nothing.
const q = new Quaternion();

export interface EyePose {
  /** FAP-driven joint rotations whose joint is not bound: those FAPs move nothing. */
  readonly missing: { fap: number; joint: string }[];
  /** Multiplies each driven joint's frame rotation (BoundNode.w) by its FAP rotations. */
  apply(clip: FbaClip, frame: number): void;
}

export function bindEyes(bound: BoundNodes, profile: AvatarProfile): EyePose {
  const { nodes, nodeIndex, byHanim } = bound;
  const missing: EyePose['missing'] = [];
  const list: { column: number; target: number; axis: Vector3 }[] = [];
  for (const fj of fapJoints(profile)) {
    const h = ISO_TO_11.get(fj.joint) ?? (fj.joint in HANIM_JOINTS ? (fj.joint as HAnimJointName) : undefined);
    const target = h ? byHanim.get(h) : nodeIndex.get(fj.joint);
    if (target === undefined) {
      missing.push({ fap: fj.column + 1, joint: fj.joint });
      continue;
    }
    list.push({ column: fj.column, target, axis: new Vector3(...fj.axis) });
  }
  return {
    missing,
    apply(clip, frame) {
      const fbase = frame * FAP_COUNT;
      for (const fj of list) {
        if (!clip.fapMask[fj.column]) continue;
        const v = clip.fap[fbase + fj.column] ?? 0;
        if (v === 0) continue;
        nodes[fj.target]!.w.multiply(q.setFromAxisAngle(fj.axis, v * AU));
      }
    },
  };
}
