// The VRML97 export's seams while the avatar signs: the file is read back (its Joint tree, Segment
// shapes, interpolators and routes), every vertex is placed in the world as a VRML browser places it
// (joint transforms down the chain × the shape's points, keyed points where an interpolator sets them)
// and compared with the avatar's skinned mesh posed by linear blend skinning of the same joint
// rotations. A seam edge is an edge of the avatar's mesh whose two triangles went to different
// shapes (different segments, or a segment's rigid and keyed triangles): its two copies must stay
// together as the elbow, wrist, fingers and neck bend.
import { describe, expect, it } from 'vitest';
import { avatarData, type AvatarData } from '../../../src/export/avatar-data.ts';
import { exportVrml } from '../../../src/export/vrml.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { createClip } from '../../../src/mpeg4/create-clip.ts';
import { BAP_COUNT, type FbaClip } from '../../../src/mpeg4/clip.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { mul, rotate, slerp, type Quat } from '../../../src/kinematics/quat.ts';
import { type Vec3 } from '../../../src/kinematics/vec.ts';
import { LEXICON_ASE } from '../../../tables/lexicon-ase.ts';
import { avatar, AVATARS } from '../avatar/helpers.ts';
import { interpolator, quatOf } from './wrl.ts';

/** ASL signs that bend what seams cross: sorry (fist rubbing the chest: elbow bent, fingers closed),
 * yes (fist nodding at the wrist), no (fingers snapping onto the thumb), thank you (fingertips from
 * the chin: elbow, wrist). */
const SIGNS = ['sorry', 'yes', 'no', 'thank you'];

/** The signs' body motion after one frame of the default pose (all BAPs 0), so that at fraction 0
 * every point in the file is the avatar's own default-pose vertex: the reader pairs the file's
 * triangles with the avatar's by those positions. Body only: the face's morphs would move points at
 * fraction 0. */
function signingClip(): FbaClip {
  const fsw = SIGNS.map((g) => LEXICON_ASE.find((row) => row[0].includes(g))![1]).join(' ');
  const signed = synthesize(parseNotation(fsw).signs);
  const clip = createClip(signed.frameCount + 1, signed.frameRate);
  clip.bap.set(signed.bap, BAP_COUNT);
  clip.bapMask.set(signed.bapMask);
  return clip;
}

interface Shape {
  joint: string;
  rest: number[];
  coordIndex: number[];
  coordDef: string | null;
}

interface Joint {
  name: string;
  parent: string | null;
  center: Vec3;
}

const numbers = (s: string) => s.trim().split(/[\s,]+/).filter(Boolean).map(Number);

/** The Joint tree (nesting by indentation, as the file is written) and the Shapes inside each Joint's Segment. */
function readWorld(wrl: string): { joints: Joint[]; shapes: Shape[] } {
  const joints: Joint[] = [];
  const shapes: Shape[] = [];
  const stack: { name: string; indent: string }[] = [];
  for (const line of wrl.split('\n')) {
    const open = /^(\s*)DEF hanim_(\w+) Joint \{$/.exec(line);
    if (open) {
      joints.push({ name: open[2]!, parent: stack.at(-1)?.name ?? null, center: [0, 0, 0] });
      stack.push({ name: open[2]!, indent: open[1]! });
      continue;
    }
    const top = stack.at(-1);
    if (!top) continue;
    const center = /^\s*center (\S+) (\S+) (\S+)$/.exec(line);
    if (center && line.startsWith(`${top.indent}  center`)) joints.at(-1)!.center = [Number(center[1]), Number(center[2]), Number(center[3])];
    const shape = /coord (?:DEF (\w+) )?Coordinate \{ point \[ ([^\]]*) \] \}.*?coordIndex \[ ([^\]]*) \]/.exec(line);
    if (shape) shapes.push({ joint: top.name, coordDef: shape[1] ?? null, rest: numbers(shape[2]!), coordIndex: numbers(shape[3]!) });
    if (line === `${top.indent}}`) stack.pop();
  }
  return { joints, shapes };
}

/** An interpolator's value at fraction t (VRML97: linear between keys, rotations along the great arc). */
function valueAt(interp: { key: number[]; values: number[][] }, t: number, rotation: boolean): number[] {
  const { key, values } = interp;
  let i = 0;
  while (i < key.length - 2 && key[i + 1]! < t) i++;
  const u = key.length < 2 ? 0 : Math.min(1, Math.max(0, (t - key[i]!) / (key[i + 1]! - key[i]!)));
  const a = values[i]!, b = values[Math.min(i + 1, key.length - 1)]!;
  if (rotation) return [...slerp(quatOf(a), quatOf(b), u)];
  return a.map((x, k) => x + (b[k]! - x) * u);
}

/** A rigid transform: rotation quaternion, then translation. */
interface Rigid { q: Quat; t: Vec3 }
const apply = (g: Rigid, p: Readonly<Vec3>): Vec3 => { const r = rotate(g.q, p); return [r[0] + g.t[0], r[1] + g.t[1], r[2] + g.t[2]]; };
const dist = (a: Readonly<Vec3>, b: Readonly<Vec3>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

type Interp = { key: number[]; values: number[][] };

/** World transforms of the file's joints at fraction t: each Joint a Transform about its centre,
 * turned by its OrientationInterpolator (rot_ + name; joints without one stay unturned). */
function jointWorld(joints: Joint[], rot: Map<string, Interp>, move: Interp | null, t: number): Map<string, Rigid> {
  const out = new Map<string, Rigid>();
  for (const j of joints) {
    const r = rot.get(j.name);
    const q: Quat = r ? (valueAt(r, t, true) as Quat) : [0, 0, 0, 1];
    // Local: x → translation + c + R·(x − c).
    const rc = rotate(q, j.center);
    const local: Rigid = { q, t: [j.center[0] - rc[0], j.center[1] - rc[1], j.center[2] - rc[2]] };
    if (!j.parent && move) {
      const m = valueAt(move, t, false);
      local.t = [local.t[0] + m[0]!, local.t[1] + m[1]!, local.t[2] + m[2]!];
    }
    const parent = j.parent ? out.get(j.parent)! : null;
    out.set(j.name, parent ? { q: mul(parent.q, local.q), t: apply(parent, local.t) } : local);
  }
  return out;
}

const key3 = (p: ArrayLike<number>, o: number) => [0, 1, 2].map((k) => Number(p[o + k]!.toFixed(4)).toFixed(4)).join(' ');

/** One exported triangle per source triangle: which shape, and its three points' indices there. */
function pairTriangles(data: AvatarData, shapes: Shape[]): { shape: number; corners: number[] }[][] {
  const byRest = new Map<string, { shape: number; corners: number[] }[]>();
  shapes.forEach((s, i) => {
    for (let k = 0; k < s.coordIndex.length; k += 4) {
      const corners = s.coordIndex.slice(k, k + 3);
      const key = corners.map((c) => key3(s.rest, c * 3)).join(' | ');
      byRest.set(key, [...(byRest.get(key) ?? []), { shape: i, corners }]);
    }
  });
  return data.parts.map((part) => {
    const out: { shape: number; corners: number[] }[] = [];
    for (let t = 0; t < part.indices.length; t += 3) {
      const key = [0, 1, 2].map((c) => key3(part.positions, part.indices[t + c]! * 3)).join(' | ');
      const hit = byRest.get(key)?.pop();
      if (!hit) throw new Error(`triangle ${t / 3} of ${part.name} is not in the file at rest`);
      out.push(hit);
    }
    return out;
  });
}

interface SeamReport {
  /** Largest distance between the two copies of a seam edge's end, metres, and where; atFrames:
   * the same at the clip's frames only (not halfway between). */
  gap: number;
  atFrames: number;
  at: string;
  /** Largest distance of a seam vertex's copy from the skinned mesh, metres. */
  fromSkin: number;
  /** Largest distance of any vertex from the skinned mesh (every 8th frame), metres. */
  surface: number;
  seamEdges: number;
  keyedShapes: number;
}

/** Seam gaps of a VRML export at every key frame of its clock. */
function seamGaps(wrl: string, data: AvatarData, frames: number): SeamReport {
  const { joints, shapes } = readWorld(wrl);
  const pairs = pairTriangles(data, shapes);
  const rot = new Map<string, Interp>();
  for (const j of joints) {
    const r = interpolator(wrl, `rot_${j.name}`);
    if (r) rot.set(j.name, r);
  }
  const move = interpolator(wrl, 'move_HumanoidRoot');
  const coordInterp = new Map<string, Interp>();
  for (const m of wrl.matchAll(/ROUTE (\w+)\.value_changed TO (\w+)\.set_point/g)) coordInterp.set(m[2]!, interpolator(wrl, m[1]!)!);
  // Seam edges: each mesh edge with its two triangles in different joints' segments.
  const seams: { part: number; a: number; b: number; t1: number; t2: number }[] = [];
  data.parts.forEach((part, p) => {
    const edges = new Map<string, number>();
    for (let t = 0; t < part.indices.length / 3; t++) {
      for (let c = 0; c < 3; c++) {
        const a = part.indices[t * 3 + c]!, b = part.indices[t * 3 + ((c + 1) % 3)]!;
        const key = a < b ? `${a} ${b}` : `${b} ${a}`;
        const other = edges.get(key);
        if (other === undefined) edges.set(key, t);
        else if (pairs[p]![other]!.shape !== pairs[p]![t]!.shape) seams.push({ part: p, a, b, t1: other, t2: t });
      }
    }
  });
  const names = data.skeleton.joints.map((j) => j.name as string);
  let gap = 0, at = '', fromSkin = 0, surface = 0, atFrames = 0;
  // Every frame and halfway between frames (where the browser interpolates joints and points alike).
  for (let h = 0; h < 2 * frames - 1; h++) {
    const f = h / 2;
    const t = f / (frames - 1);
    const world = jointWorld(joints, rot, move, t);
    const points = shapes.map((s) => (s.coordDef && coordInterp.has(s.coordDef) ? valueAt(coordInterp.get(s.coordDef)!, t, false) : s.rest));
    const placed = (shape: number, i: number): Vec3 => apply(world.get(shapes[shape]!.joint)!, [points[shape]![i * 3]!, points[shape]![i * 3 + 1]!, points[shape]![i * 3 + 2]!]);
    // Linear blend skinning of an avatar vertex under the same joint rotations.
    const skinned = (part: AvatarData['parts'][number], v: number): Vec3 => {
      const x: Vec3 = [part.positions[v * 3]!, part.positions[v * 3 + 1]!, part.positions[v * 3 + 2]!];
      const skin: Vec3 = [0, 0, 0];
      for (let k = 0; k < 4; k++) {
        const w = part.weights[v * 4 + k]!;
        if (w === 0) continue;
        const y = apply(world.get(names[part.joints[v * 4 + k]!]!)!, x);
        for (let r = 0; r < 3; r++) skin[r] = skin[r]! + w * y[r]!;
      }
      return skin;
    };
    for (const s of seams) {
      const part = data.parts[s.part]!;
      const e1 = pairs[s.part]![s.t1]!, e2 = pairs[s.part]![s.t2]!;
      for (const v of [s.a, s.b]) {
        const corner = (e: { corners: number[] }, t: number) => e.corners[[0, 1, 2].find((c) => part.indices[t * 3 + c] === v)!]!;
        const p1 = placed(e1.shape, corner(e1, s.t1)), p2 = placed(e2.shape, corner(e2, s.t2));
        const d = dist(p1, p2);
        if (h % 2 === 0) atFrames = Math.max(atFrames, d);
        if (d > gap) [gap, at] = [d, `${part.name} vertex ${v} between ${shapes[e1.shape]!.joint} and ${shapes[e2.shape]!.joint} at frame ${f}`];
        const skin = skinned(part, v);
        fromSkin = Math.max(fromSkin, dist(p1, skin), dist(p2, skin));
      }
    }
    // The whole surface, every vertex of every triangle, at every 8th frame.
    if (h % 16 === 0) {
      data.parts.forEach((part, p) => {
        pairs[p]!.forEach((e, t) => {
          for (let c = 0; c < 3; c++) surface = Math.max(surface, dist(placed(e.shape, e.corners[c]!), skinned(part, part.indices[t * 3 + c]!)));
        });
      });
    }
  }
  return { gap, atFrames, at, fromSkin, surface, seamEdges: seams.length, keyedShapes: shapes.filter((s) => s.coordDef?.startsWith('seam_')).length };
}

describe.each(AVATARS)('VRML seams of %s while signing sorry, yes, no, thank you', (name) => {
  it('stay closed: every seam edge\'s two copies within 1 mm at every frame, on the skinned mesh; rigid segments open them by centimetres', async () => {
    const data = avatarData(await avatar(name));
    const clip = signingClip();
    const rigid = seamGaps(exportVrml(clip, data, { seams: 'rigid' }), data, clip.frameCount);
    const keyed = seamGaps(exportVrml(clip, data), data, clip.frameCount);
    console.log(`${name}: ${keyed.seamEdges} seam edges over ${clip.frameCount} frames; rigid segments: gap ${(rigid.gap * 1000).toFixed(1)} mm (${rigid.at}), off the skin ${(rigid.fromSkin * 1000).toFixed(1)} mm (surface ${(rigid.surface * 1000).toFixed(1)} mm); keyed seams (${keyed.keyedShapes} shapes): gap ${(keyed.gap * 1000).toFixed(2)} mm (at frames ${(keyed.atFrames * 1000).toFixed(2)} mm) (${keyed.at}), off the skin ${(keyed.fromSkin * 1000).toFixed(2)} mm (surface ${(keyed.surface * 1000).toFixed(2)} mm)`);
    expect(rigid.seamEdges).toBeGreaterThan(100);
    // Without the seam track, bent joints tear the mesh open (the cases the fix is for).
    expect(rigid.gap).toBeGreaterThan(0.01);
    // With it, at the clip's frames: a vertex left rigid is within SEAM_EPSILON (0.2 mm) of the skin,
    // a keyed one within SEAM_TOLERANCE (0.25 mm) between its kept keys, and the points sit on a
    // 0.1 mm grid (≤ 0.09 mm each): two copies ≤ 0.63 mm apart. Halfway between frames the browser
    // turns the joints along the great arc but moves keyed points in a straight line, adding a little
    // more where a joint turns fast: every sample of both avatars stays under 1 mm (0.77 mm measured).
    expect(keyed.gap, keyed.at).toBeLessThan(0.001);
    expect(keyed.fromSkin).toBeLessThan(0.001);
    expect(keyed.surface).toBeLessThan(0.001);
    // Two exports read back at 417 samples each: some 25 s per avatar on one core.
  }, 180_000);
});
