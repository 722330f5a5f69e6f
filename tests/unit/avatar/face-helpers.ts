// Shared by the face tests: how far the posed skin moves in a region of the face, in Node.
import { Vector3, type SkinnedMesh } from 'three';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';

/** Vertices of the avatar's skinned meshes (skin, eyeballs, teeth, tongue) within radius (m) of a
 * point at rest, world frame. */
export interface Region {
  verts: { mesh: SkinnedMesh; index: number; rest: Vector3 }[];
}

export function region(a: Avatar, centre: Vec3, radius: number): Region {
  a.reset();
  const c = new Vector3(...centre);
  const verts: Region['verts'] = [];
  a.scene.traverse((o) => {
    const mesh = o as SkinnedMesh;
    if (!mesh.isSkinnedMesh) return;
    const n = mesh.geometry.attributes.position!.count;
    for (let i = 0; i < n; i++) {
      const p = mesh.getVertexPosition(i, new Vector3()).applyMatrix4(mesh.matrixWorld);
      if (p.distanceTo(c) < radius) verts.push({ mesh, index: i, rest: p });
    }
  });
  return { verts };
}

/** Largest and mean displacement (m) of the region's vertices under frame 0 of clip. */
export function displacement(a: Avatar, r: Region, clip: FbaClip, frame = 0): { max: number; mean: number } {
  a.reset();
  a.applyFrame(clip, frame);
  const p = new Vector3();
  let max = 0;
  let sum = 0;
  for (const v of r.verts) {
    const d = v.mesh.getVertexPosition(v.index, p).applyMatrix4(v.mesh.matrixWorld).distanceTo(v.rest);
    sum += d;
    if (d > max) max = d;
  }
  return { max, mean: r.verts.length ? sum / r.verts.length : 0 };
}

/** Posed world position of the region vertex nearest to a point at rest. */
export function nearestPosed(a: Avatar, r: Region, at: Vec3, clip: FbaClip | null, frame = 0): Vector3 {
  const c = new Vector3(...at);
  let best = r.verts[0]!;
  for (const v of r.verts) if (v.rest.distanceTo(c) < best.rest.distanceTo(c)) best = v;
  a.reset();
  if (clip) a.applyFrame(clip, frame);
  return best.mesh.getVertexPosition(best.index, new Vector3()).applyMatrix4(best.mesh.matrixWorld);
}
