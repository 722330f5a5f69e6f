// The binding's face morphs: a frame's FAPs as morph target weights (src/avatar/fap-morphs.ts, per
// profile.faps and profile.fapCombine) written into every mesh of the scene that has those targets
// (step 5 of src/avatar/binding.ts). Set up once per avatar; a frame allocates nothing.
import type { Mesh, Object3D } from 'three';
import type { FbaClip } from '../mpeg4/clip.ts';
import { fapMorphs, frameMorphWeightsInto } from './fap-morphs.ts';
import type { AvatarProfile } from './profile.ts';

interface MorphSlot {
  mesh: Mesh;
  /** influence index per morph slot (−1 where the mesh lacks the target) */
  index: Int32Array;
}

export interface MorphPose {
  /** Morph targets the profile's mapping moves that no mesh of the scene has. */
  readonly missing: string[];
  /** The frame's morph weights on every mesh. */
  apply(clip: FbaClip, frame: number): void;
  /** Neutral face: every weight 0. */
  reset(): void;
}

export function bindMorphs(scene: Object3D, profile: AvatarProfile): MorphPose {
  const table = fapMorphs(profile);
  const names = table.names;
  const weights = new Float64Array(names.length);
  const meshes: MorphSlot[] = [];
  scene.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || !mesh.morphTargetDictionary || !mesh.morphTargetInfluences) return;
    const index = new Int32Array(names.length).fill(-1);
    let any = false;
    names.forEach((n, i) => {
      const k = mesh.morphTargetDictionary![n];
      if (k !== undefined) {
        index[i] = k;
        any = true;
      }
    });
    if (any) meshes.push({ mesh, index });
  });
  return {
    missing: names.filter((_, i) => !meshes.some((m) => m.index[i]! >= 0)),
    apply(clip, frame) {
      frameMorphWeightsInto(table, clip, frame, weights);
      for (const m of meshes) {
        const inf = m.mesh.morphTargetInfluences!;
        for (let i = 0; i < m.index.length; i++) {
          const k = m.index[i]!;
          if (k >= 0) inf[k] = weights[i]!;
        }
      }
    },
    reset() {
      weights.fill(0);
      for (const m of meshes) m.mesh.morphTargetInfluences!.fill(0);
    },
  };
}
