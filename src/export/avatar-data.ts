// The avatar as plain data for the exporters: the H-Anim skeleton, and its meshes in the default pose
// (humanoid frame, metres) with skin weights mapped onto skeleton joints and morph targets as
// position deltas. Read from a bound avatar's scene by shape (no three.js import), so the same data
// can be posted to the Worker, where the exporters run.
import type { AvatarProfile } from '../avatar/profile.ts';
import { skeletonFromProfile } from '../avatar/profile.ts';
import { upTheChain, type Skeleton } from '../kinematics/skeleton.ts';

/** One drawable part: a triangle list with one material. */
export interface MeshPart {
  /** Name of the mesh it came from. */
  name: string;
  /** x, y, z per vertex: humanoid frame, metres, default pose. */
  positions: Float32Array;
  /** Unit normals per vertex, default pose; null when the mesh has none. */
  normals: Float32Array | null;
  /** Linear RGB 0–1 per vertex (the material's colour times its vertex colours); null when the
   * material has one colour. */
  colors: Float32Array | null;
  /** Triangles, three vertex indices each. */
  indices: Uint32Array;
  /** Four skeleton joint indices per vertex (index into AvatarData.skeleton.joints). */
  joints: Uint16Array;
  /** Four skin weights per vertex, summing to 1. */
  weights: Float32Array;
  /** Base colour, linear RGB 0–1, and opacity 0–1. */
  color: [number, number, number];
  opacity: number;
  /** Morph targets by name: position deltas (metres) per vertex. */
  morphs: { name: string; deltas: Float32Array }[];
}

export interface AvatarData {
  name: string;
  profile: AvatarProfile;
  skeleton: Skeleton;
  parts: MeshPart[];
}

/** A three.js BufferAttribute or InterleavedBufferAttribute (getComponent reads through strides and
 * normalisation). */
interface Attribute {
  count: number;
  getComponent(index: number, component: number): number;
}

// The slice of three.js objects read here (structural, so this module imports no three.js).
interface SceneObject {
  name: string;
  parent: SceneObject | null;
  children: SceneObject[];
  matrixWorld: { elements: ArrayLike<number> };
  isMesh?: boolean;
  isSkinnedMesh?: boolean;
  geometry?: {
    index: { array: ArrayLike<number> } | null;
    attributes: Record<string, Attribute | undefined>;
    morphAttributes: Record<string, Attribute[] | undefined>;
    morphTargetsRelative?: boolean;
  };
  morphTargetDictionary?: Record<string, number>;
  material?: SceneMaterial | SceneMaterial[];
  skeleton?: { bones: SceneObject[] };
}

interface SceneMaterial {
  color?: { r: number; g: number; b: number };
  opacity?: number;
  vertexColors?: boolean;
}

/** What the exporters accept: a bound avatar (loadAvatar) or its data. */
export interface AvatarLike {
  readonly profile: AvatarProfile;
  readonly skeleton?: Skeleton;
  readonly scene?: unknown;
  reset?(): void;
  readonly parts?: MeshPart[];
  readonly name?: string;
}

type M4 = ArrayLike<number>;

function multiply(a: M4, b: M4): Float64Array {
  const out = new Float64Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    let s = 0;
    for (let k = 0; k < 4; k++) s += a[k * 4 + r]! * b[c * 4 + k]!;
    out[c * 4 + r] = s;
  }
  return out;
}

/** Inverse of an affine column-major 4×4 matrix. */
function invertAffine(m: M4): Float64Array {
  const [a, b, c, , d, e, f, , g, h, i] = [m[0]!, m[1]!, m[2]!, 0, m[4]!, m[5]!, m[6]!, 0, m[8]!, m[9]!, m[10]!];
  const det = a * (e * i - f * h) - d * (b * i - c * h) + g * (b * f - c * e);
  const s = 1 / det;
  const r = [(e * i - f * h) * s, (c * h - b * i) * s, (b * f - c * e) * s, (f * g - d * i) * s, (a * i - c * g) * s, (c * d - a * f) * s, (d * h - e * g) * s, (b * g - a * h) * s, (a * e - b * d) * s];
  const t = [m[12]!, m[13]!, m[14]!];
  const out = new Float64Array(16);
  out.set([r[0]!, r[1]!, r[2]!, 0, r[3]!, r[4]!, r[5]!, 0, r[6]!, r[7]!, r[8]!, 0], 0);
  for (let row = 0; row < 3; row++) out[12 + row] = -(out[row]! * t[0]! + out[4 + row]! * t[1]! + out[8 + row]! * t[2]!);
  out[15] = 1;
  return out;
}

/** Value of attribute item i, component k, as a float. */
const component = (attr: Attribute, i: number, k: number): number => attr.getComponent(i, k);

/**
 * The exporters' view of an avatar. A bound avatar is reset to its default pose and read; AvatarData
 * passes through. Example: avatarData(await loadAvatar(glb, ada)).parts.length → 14 (ada's primitives).
 */
export function avatarData(avatar: AvatarLike): AvatarData {
  if (avatar.parts) return avatar as AvatarData;
  const scene = avatar.scene as SceneObject | undefined;
  if (!scene) throw new Error('avatar has neither a scene nor mesh data');
  avatar.reset?.();
  const profile = avatar.profile;
  const skeleton = avatar.skeleton ?? skeletonFromProfile(profile);
  const jointIndex = new Map(skeleton.joints.map((j, i) => [j.name as string, i]));
  // glTF node name → skeleton joint: the profile joint's H-Anim name, or its nearest H-Anim ancestor
  // (twist helpers move with the joint above them).
  const byNode = new Map(profile.joints.map((j) => [j.node, j]));
  const byName = new Map(profile.joints.map((j) => [j.name, j]));
  const hanim11 = (name: string) => byName.get(name)?.hanim11;
  const jointOfNode = (node: SceneObject | null): number => {
    for (let at = node; at; at = at.parent) {
      const found = upTheChain(byNode.get(at.name)?.name, (n) => byName.get(n)?.parent, (n) => jointIndex.has(hanim11(n) ?? ''));
      if (found) return jointIndex.get(hanim11(found)!)!;
    }
    return 0;
  };
  const rootInv = invertAffine(scene.matrixWorld.elements);
  const parts: MeshPart[] = [];
  const visit = (o: SceneObject) => {
    if (o.isMesh && o.geometry?.attributes.position) parts.push(readMesh(o, multiply(rootInv, o.matrixWorld.elements), jointOfNode));
    for (const c of o.children) visit(c);
  };
  visit(scene);
  return { name: avatar.name ?? profile.name, profile, skeleton, parts };
}

function readMesh(mesh: SceneObject, m: Float64Array, jointOfNode: (n: SceneObject | null) => number): MeshPart {
  const g = mesh.geometry!;
  const pos = g.attributes.position!;
  const n = pos.count;
  const positions = new Float32Array(n * 3);
  const normals = g.attributes.normal ? new Float32Array(n * 3) : null;
  for (let i = 0; i < n; i++) {
    const x = component(pos, i, 0), y = component(pos, i, 1), z = component(pos, i, 2);
    for (let r = 0; r < 3; r++) positions[i * 3 + r] = m[r]! * x + m[4 + r]! * y + m[8 + r]! * z + m[12 + r]!;
    if (normals) {
      const nx = component(g.attributes.normal!, i, 0), ny = component(g.attributes.normal!, i, 1), nz = component(g.attributes.normal!, i, 2);
      // Rigid transforms only (the avatars' meshes are placed, never sheared): rotate the normal.
      let a = m[0]! * nx + m[4]! * ny + m[8]! * nz, b = m[1]! * nx + m[5]! * ny + m[9]! * nz, c = m[2]! * nx + m[6]! * ny + m[10]! * nz;
      const l = Math.hypot(a, b, c) || 1;
      a /= l; b /= l; c /= l;
      normals[i * 3] = a; normals[i * 3 + 1] = b; normals[i * 3 + 2] = c;
    }
  }
  const indices = g.index ? Uint32Array.from(g.index.array) : Uint32Array.from({ length: n }, (_, i) => i);
  const joints = new Uint16Array(n * 4);
  const weights = new Float32Array(n * 4);
  const skinIndex = g.attributes.skinIndex;
  const skinWeight = g.attributes.skinWeight;
  const bones = mesh.isSkinnedMesh ? mesh.skeleton?.bones : undefined;
  const boneJoint = bones?.map((b) => jointOfNode(b));
  const rigid = jointOfNode(mesh);
  const merged = new Map<number, number>();
  for (let i = 0; i < n; i++) {
    merged.clear();
    if (skinIndex && skinWeight && boneJoint) {
      // Several bones can map to one skeleton joint (twist helpers): their weights add up.
      for (let k = 0; k < 4; k++) {
        const w = component(skinWeight, i, k);
        if (w <= 0) continue;
        const j = boneJoint[component(skinIndex, i, k)] ?? rigid;
        merged.set(j, (merged.get(j) ?? 0) + w);
      }
    }
    if (merged.size === 0) merged.set(rigid, 1);
    let sum = 0;
    for (const w of merged.values()) sum += w;
    let k = 0;
    for (const [j, w] of merged) {
      joints[i * 4 + k] = j;
      weights[i * 4 + k] = w / sum;
      k++;
    }
  }
  const morphs: MeshPart['morphs'] = [];
  const morphPositions = g.morphAttributes.position;
  if (morphPositions && mesh.morphTargetDictionary) {
    for (const [name, k] of Object.entries(mesh.morphTargetDictionary)) {
      const attr = morphPositions[k];
      if (!attr) continue;
      const deltas = new Float32Array(n * 3);
      for (let i = 0; i < n; i++) {
        const dx = component(attr, i, 0), dy = component(attr, i, 1), dz = component(attr, i, 2);
        const ox = g.morphTargetsRelative === false ? component(pos, i, 0) : 0;
        const oy = g.morphTargetsRelative === false ? component(pos, i, 1) : 0;
        const oz = g.morphTargetsRelative === false ? component(pos, i, 2) : 0;
        for (let r = 0; r < 3; r++) deltas[i * 3 + r] = m[r]! * (dx - ox) + m[4 + r]! * (dy - oy) + m[8 + r]! * (dz - oz);
      }
      morphs.push({ name, deltas });
    }
  }
  const material = Array.isArray(mesh.material) ? mesh.material[0] : mesh.material;
  const color: [number, number, number] = material?.color ? [material.color.r, material.color.g, material.color.b] : [0.8, 0.8, 0.8];
  const vertexColor = material?.vertexColors ? g.attributes.color : undefined;
  let colors: Float32Array | null = null;
  if (vertexColor) {
    colors = new Float32Array(n * 3);
    for (let i = 0; i < n; i++) for (let k = 0; k < 3; k++) colors[i * 3 + k] = color[k]! * component(vertexColor, i, k);
  }
  return { name: mesh.name, positions, normals, colors, indices, joints, weights, color, opacity: material?.opacity ?? 1, morphs };
}
