// VRML97 export: a self-contained .wrl with an H-Anim 1.1 humanoid (the spec's Humanoid, Joint,
// Segment and Site PROTOs, hanim_ DEF names), one TimeSensor lasting the clip, an
// OrientationInterpolator per animated joint, the face as CoordinateInterpolators over only the
// vertices that move, and a TouchSensor on the avatar that starts the animation (paper, section 3).
//
// VRML97 has no skinning, so the skinned mesh is split into per-joint segments: every triangle goes
// whole to the joint with the largest skin weight summed over its three corners. Rigid triangles keep
// the mesh's own vertex positions. Where a vertex's skin weights span several joints, a bent joint
// would move its copies in neighbouring segments apart; so the triangles touching a vertex that
// linear blend skinning moves more than SEAM_EPSILON off its segment's rigid motion are keyed
// instead: a CoordinateInterpolator per such seam shape sets their points to the skinned positions
// in the segment's frame (the face's "only the vertices that move", for the body), at the frames
// linear interpolation needs (SEAM_TOLERANCE). The seams stay closed within 1 mm while the avatar
// signs (tests/unit/export/vrml-seams.test.ts), and at rest the surface is exactly the avatar's.
import type { FbaClip } from '../mpeg4/clip.ts';
import { avatarData, type AvatarData, type AvatarLike, type MeshPart } from './avatar-data.ts';
import { checkFace, facePositionsAt, movingVertices } from './face.ts';
import { jointTransformsAt, poseTrack, progressOver, TRANSFORM_SIZE, type OnProgress, type PoseTrack } from './pose.ts';

export interface VrmlOptions {
  /** Which face vertices the CoordinateInterpolators key: only those that move (default) or every
   * vertex of the face meshes, as the paper's player did (for size comparisons). */
  faceVertices?: 'moving' | 'all';
  /** Seam vertices: keyed where skinning moves them off their segment (default), or left rigid with
   * their segment so bent joints open the seams (for size comparisons). */
  seams?: 'keyed' | 'rigid';
  /** Title for WorldInfo (the signs' glosses). */
  title?: string;
  /** Progress 0–1: frames sampled, parts split, joints and face frames written (see OnProgress). */
  onProgress?: OnProgress;
}

/** Formats a number with at most `digits` decimals, no trailing zeros, no "-0". */
export function num(x: number, digits: number): string {
  const s = x.toFixed(digits);
  if (s.indexOf('.') < 0) return s === '-0' ? '0' : s;
  let end = s.length;
  while (s.charCodeAt(end - 1) === 48) end--;
  if (s.charCodeAt(end - 1) === 46) end--;
  const out = s.slice(0, end);
  return out === '-0' ? '0' : out;
}

const POS = 4; // decimals for positions, metres (0.1 mm)
const DIR = 3; // decimals for normals and colours
const ANG = 5; // decimals for axis components and angles (radians): 1e-5 rad ≈ 0.0006°

/** VRML SFRotation "x y z angle" of a unit quaternion (x, y, z, w). */
export function sfRotation(q: ArrayLike<number>): string {
  let [x, y, z, w] = [q[0]!, q[1]!, q[2]!, q[3]!];
  if (w < 0) [x, y, z, w] = [-x, -y, -z, -w];
  const s = Math.hypot(x, y, z);
  if (s < 1e-9) return '0 0 1 0';
  const angle = 2 * Math.atan2(s, w);
  return `${num(x / s, ANG)} ${num(y / s, ANG)} ${num(z / s, ANG)} ${num(angle, ANG)}`;
}

/** Linear 0–1 colour channel to sRGB (VRML browsers show colours as given, uncorrected). */
export const srgb = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);

/** A VRML string literal (quotes and backslashes escaped, control characters dropped). */
export const vrmlString = (s: string) => `"${s.replace(/[\u0000-\u001f]/g, ' ').replace(/["\\]/g, (c) => `\\${c}`)}"`;

// The H-Anim 1.1 PROTO declarations (h-anim.org, VRML97 binding), fields as the spec lists them.
const PROTOS = `PROTO Humanoid [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f center 0 0 0
  exposedField MFNode humanoidBody [ ]
  exposedField MFString info [ ]
  exposedField MFNode joints [ ]
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFNode segments [ ]
  exposedField MFNode sites [ ]
  exposedField SFVec3f translation 0 0 0
  exposedField SFString version "1.1"
  exposedField MFNode viewpoints [ ]
] {
  Transform {
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    center IS center
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
    children [
      Group { children IS viewpoints }
      Group { children IS humanoidBody }
    ]
  }
}
PROTO Joint [
  exposedField SFVec3f center 0 0 0
  exposedField MFNode children [ ]
  exposedField MFFloat llimit [ ]
  exposedField SFRotation limitOrientation 0 0 1 0
  exposedField SFString name ""
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField MFFloat stiffness [ 0 0 0 ]
  exposedField SFVec3f translation 0 0 0
  exposedField MFFloat ulimit [ ]
  exposedField MFInt32 skinCoordIndex [ ]
  exposedField MFFloat skinCoordWeight [ ]
  exposedField MFNode displacers [ ]
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Transform {
    addChildren IS addChildren
    removeChildren IS removeChildren
    center IS center
    children IS children
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
  }
}
PROTO Segment [
  field SFVec3f bboxCenter 0 0 0
  field SFVec3f bboxSize -1 -1 -1
  exposedField SFVec3f centerOfMass 0 0 0
  exposedField MFNode children [ ]
  exposedField SFNode coord NULL
  exposedField MFNode displacers [ ]
  exposedField SFFloat mass 0
  exposedField MFFloat momentsOfInertia [ 0 0 0 0 0 0 0 0 0 ]
  exposedField SFString name ""
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
] {
  Group {
    addChildren IS addChildren
    removeChildren IS removeChildren
    bboxCenter IS bboxCenter
    bboxSize IS bboxSize
    children IS children
  }
}
PROTO Site [
  eventIn MFNode addChildren
  eventIn MFNode removeChildren
  exposedField MFNode children [ ]
  exposedField SFString name ""
  exposedField SFVec3f center 0 0 0
  exposedField SFRotation rotation 0 0 1 0
  exposedField SFVec3f scale 1 1 1
  exposedField SFRotation scaleOrientation 0 0 1 0
  exposedField SFVec3f translation 0 0 0
] {
  Transform {
    addChildren IS addChildren
    removeChildren IS removeChildren
    center IS center
    children IS children
    rotation IS rotation
    scale IS scale
    scaleOrientation IS scaleOrientation
    translation IS translation
  }
}
`;

/** One shape: some of a part's triangles (indices into the part's vertices). */
interface Piece {
  part: MeshPart;
  triangles: number[];
  /** Index of the keyed coordinates (face or seam) driving it, −1 for rigid pieces. */
  keyed: number;
}

/** A piece whose points are keyed over time: its vertices in compact order, moved by the face's morph
 * targets (face pieces) and skinned in its joint's frame (see skinnedInSegment). */
interface Keyed {
  part: MeshPart;
  vertices: number[];
  /** The skeleton joint whose Segment holds it. */
  joint: number;
  /** True for a face piece: its points add the morph targets and the browser recomputes normals. */
  face: boolean;
  /** DEF names of its Coordinate and CoordinateInterpolator. */
  coord: string;
  name: string;
  /** Per vertex (compact order), 1 where it is skinned; a seam piece's other vertices stay where the
   * joint carries them, exactly as in the rigid triangles they share (null: all skinned). */
  skinned: Uint8Array | null;
}

/** The joint a set of triangles moves with: the largest skin weight summed over their corners. */
function dominantJoint(part: MeshPart, triangles: Iterable<number>, jointCount: number, scratch: Float64Array): number {
  scratch.fill(0, 0, jointCount);
  for (const t of triangles) {
    for (let c = 0; c < 3; c++) {
      const v = part.indices[t * 3 + c]!;
      for (let k = 0; k < 4; k++) scratch[part.joints[v * 4 + k]!]! += part.weights[v * 4 + k]!;
    }
  }
  let best = 0;
  for (let j = 1; j < jointCount; j++) if (scratch[j]! > scratch[best]!) best = j;
  return best;
}

/** A seam vertex is keyed in a segment when, at some frame, linear blend skinning puts it more than
 * this far from where the segment's rigid joint would carry it, metres. A vertex left rigid in two
 * segments is then within 2 × 0.2 mm of itself across the seam (plus the 0.1 mm grid of the points);
 * blends that move a vertex less (skin weights spread along a bone, joints that barely turn) add
 * nothing to the file. Measured on the sentence of bench/export-size.ts: 0.35 mm writes 1 % less,
 * 0.1 mm 9 % more. */
export const SEAM_EPSILON = 0.0002;

/**
 * Where vertex v of a part (default-pose position p, metres, morphs already added) is at the frame of
 * `transforms` (jointTransformsAt), in joint s's default-pose frame, by linear blend skinning:
 * p + Rsᵀ·Σₖ wₖ·(Gₖ·p − Gs·p) over its joints k ≠ s. Exactly p for skin all on s. Writes 3 numbers at
 * out[o]; returns the length of the blend's offset from s's rigid motion (metres).
 */
function skinnedInSegment(part: MeshPart, v: number, p: ArrayLike<number>, transforms: Float64Array, s: number, out: Float32Array | null, o: number): number {
  let dx = 0, dy = 0, dz = 0;
  const S = s * TRANSFORM_SIZE;
  for (let k = 0; k < 4; k++) {
    const w = part.weights[v * 4 + k]!;
    const j = part.joints[v * 4 + k]!;
    if (w === 0 || j === s) continue;
    // w·(Gⱼ − Gs)·p (written out: this runs per seam vertex and frame)
    const J = j * TRANSFORM_SIZE, t = transforms, x = p[0]!, y = p[1]!, z = p[2]!;
    dx += w * ((t[J]! - t[S]!) * x + (t[J + 3]! - t[S + 3]!) * y + (t[J + 6]! - t[S + 6]!) * z + t[J + 9]! - t[S + 9]!);
    dy += w * ((t[J + 1]! - t[S + 1]!) * x + (t[J + 4]! - t[S + 4]!) * y + (t[J + 7]! - t[S + 7]!) * z + t[J + 10]! - t[S + 10]!);
    dz += w * ((t[J + 2]! - t[S + 2]!) * x + (t[J + 5]! - t[S + 5]!) * y + (t[J + 8]! - t[S + 8]!) * z + t[J + 11]! - t[S + 11]!);
  }
  if (out) {
    // Rsᵀ·d: the offset in the segment's frame (columns of Rs dotted with d).
    for (let r = 0; r < 3; r++) out[o + r] = p[r]! + transforms[S + r * 3]! * dx + transforms[S + r * 3 + 1]! * dy + transforms[S + r * 3 + 2]! * dz;
  }
  return Math.hypot(dx, dy, dz);
}

/** How far the seam points may stray from their skinned place between the keys the file keeps,
 * metres: linear interpolation of the kept keys reproduces every frame within it (with
 * SEAM_EPSILON and the 0.1 mm grid still under the 1 mm a seam may open). */
export const SEAM_TOLERANCE = 0.00025;

/** Longest run of frames between two kept seam keys (bounds the work per frame: 64 frames, 2.6 s at 25 fps). */
const MAX_KEY_SPAN = 64;

/**
 * Keeps only the frames of a point track that linear interpolation needs: fed frame by frame
 * (add(f, points), then end()), it calls keep(f, points) for the first frame, for each frame where a
 * straight line from the last kept frame would miss some intermediate frame's point by more than
 * `tolerance` (metres), at least every MAX_KEY_SPAN frames, and for the last frame. Holds only the
 * frames since the last kept one. Example: points moving at constant speed keep the first and last
 * frame (and every 64th); a held run keeps its ends.
 */
export function linearKeys(size: number, tolerance: number, keep: (f: number, points: Float32Array) => void) {
  let run: { f: number; p: Float32Array }[] = [];
  const fits = (): boolean => {
    const a = run[0]!, b = run.at(-1)!;
    for (let i = 1; i < run.length - 1; i++) {
      const u = (run[i]!.f - a.f) / (b.f - a.f);
      const p = run[i]!.p;
      for (let k = 0; k < size; k += 3) {
        const dx = a.p[k]! + (b.p[k]! - a.p[k]!) * u - p[k]!;
        const dy = a.p[k + 1]! + (b.p[k + 1]! - a.p[k + 1]!) * u - p[k + 1]!;
        const dz = a.p[k + 2]! + (b.p[k + 2]! - a.p[k + 2]!) * u - p[k + 2]!;
        if (dx * dx + dy * dy + dz * dz > tolerance * tolerance) return false;
      }
    }
    return true;
  };
  return {
    add(f: number, p: Float32Array) {
      if (!run.length) keep(f, p);
      run.push({ f, p });
      if (run.length > 2 && !fits()) {
        // The frame before this one ends the line: keep it and start the next line there.
        const last = run[run.length - 2]!;
        keep(last.f, last.p);
        run = run.slice(-2);
      }
      if (run.length > MAX_KEY_SPAN) {
        keep(f, p);
        run = [run.at(-1)!];
      }
    },
    end() {
      const last = run.at(-1);
      if (last && run.length > 1) keep(last.f, last.p);
      run = [];
    },
  };
}

/** Positions of a keyed piece's vertices at a frame (3 per vertex, in its joint's frame). */
function keyedPositionsAt(piece: Keyed, track: PoseTrack, f: number, transforms: Float64Array, out: Float32Array<ArrayBuffer>): Float32Array {
  if (piece.face) facePositionsAt(piece.part, track, piece.vertices, f, out);
  const source = piece.face ? out : null;
  for (let i = 0; i < piece.vertices.length; i++) {
    const v = piece.vertices[i]!;
    const p = source ? source.subarray(i * 3, i * 3 + 3) : piece.part.positions.subarray(v * 3, v * 3 + 3);
    if (!piece.skinned || piece.skinned[i]) skinnedInSegment(piece.part, v, p, transforms, piece.joint, out, i * 3);
    else out.set(p, i * 3);
  }
  return out;
}

/** The exported vertex list of a piece: used vertices in first-use order, old → new index. */
function compact(part: MeshPart, triangles: readonly number[]): { vertices: number[]; index: Map<number, number> } {
  const index = new Map<number, number>();
  const vertices: number[] = [];
  for (const t of triangles) {
    for (let c = 0; c < 3; c++) {
      const v = part.indices[t * 3 + c]!;
      if (!index.has(v)) {
        index.set(v, vertices.length);
        vertices.push(v);
      }
    }
  }
  return { vertices, index };
}

function points(values: ArrayLike<number>, vertices: readonly number[], digits: number): string {
  const out = new Array<string>(vertices.length);
  for (let i = 0; i < vertices.length; i++) {
    const v = vertices[i]!;
    out[i] = `${num(values[v * 3]!, digits)} ${num(values[v * 3 + 1]!, digits)} ${num(values[v * 3 + 2]!, digits)}`;
  }
  return out.join(', ');
}

/** A piece as a Shape; a keyed piece's points are given (its vertices at the first frame, in compact order). */
function shape(piece: Piece, coordDef: string | null, keyedPoints: Float32Array | null, browserNormals: boolean): string {
  const { part, triangles } = piece;
  const { vertices, index } = compact(part, triangles);
  const faces = triangles.map((t) => `${index.get(part.indices[t * 3]!)} ${index.get(part.indices[t * 3 + 1]!)} ${index.get(part.indices[t * 3 + 2]!)} -1`).join(' ');
  const [r, g, b] = part.color.map(srgb) as [number, number, number];
  const transparency = part.opacity < 1 ? ` transparency ${num(1 - part.opacity, DIR)}` : '';
  const point = keyedPoints ? points(keyedPoints, vertices.map((_, i) => i), POS) : points(part.positions, vertices, POS);
  const coord = `coord ${coordDef ? `DEF ${coordDef} ` : ''}Coordinate { point [ ${point} ] }`;
  // A face piece's normals would stay those of the neutral face: the browser recomputes them from the
  // moving points. Seam pieces keep the mesh's normals, turning with their segment: where they meet
  // the rigid triangles of their segment the shading stays continuous (normals recomputed per shape
  // would show each keyed patch's outline).
  const normal = part.normals && !browserNormals ? ` normal Normal { vector [ ${points(part.normals, vertices, DIR)} ] }` : '';
  // Vertex colours (skin tones, eyes) replace the material's diffuse colour, as VRML97 specifies.
  const color = part.colors ? ` color Color { color [ ${points(part.colors.map(srgb), vertices, DIR)} ] }` : '';
  return `Shape { appearance Appearance { material Material { diffuseColor ${num(r, DIR)} ${num(g, DIR)} ${num(b, DIR)}${transparency} } } geometry IndexedFaceSet { solid FALSE creaseAngle 1.2 ${coord}${normal}${color} coordIndex [ ${faces} ] } }`;
}

/** Keys 0…1 for the clip's frames, frame f at f / (frames − 1). */
function keys(track: PoseTrack): string[] {
  const last = Math.max(1, track.frameCount - 1);
  return Array.from({ length: track.frameCount }, (_, f) => num(f / last, 6));
}

/**
 * Drops the inner keys of runs of equal values (as written): linear interpolation between the run's
 * ends gives the same value, so the file plays the same with fewer keys. Example: values a a a b →
 * keys 0, 2, 3.
 */
export function withoutHeldKeys(key: readonly string[], values: readonly string[]): { key: string[]; values: string[] } {
  const k: string[] = [];
  const v: string[] = [];
  for (let f = 0; f < values.length; f++) {
    if (f > 0 && f < values.length - 1 && values[f] === values[f - 1] && values[f] === values[f + 1]) continue;
    k.push(key[f]!);
    v.push(values[f]!);
  }
  return { key: k, values: v };
}

/** The TimeSensor's cycle: the clip from its first to its last frame, seconds (one frame for one). */
export const cycleSeconds = (track: { frameCount: number; frameRate: number }) => Math.max(1, track.frameCount - 1) / track.frameRate;

/** DEF name of a joint, site or segment: the H-Anim 1.1 convention, hanim_ + name. */
const def = (name: string) => `hanim_${name.replace(/[^A-Za-z0-9_]/g, '_')}`;

/**
 * The clip on the avatar as a VRML97 world. Throws ExportError for an empty clip, one longer than an
 * hour, or face animation for an avatar without a face.
 * Example: exportVrml(clip, await loadAvatar(glb, ada)).startsWith('#VRML V2.0 utf8') → true
 */
export function exportVrml(clip: FbaClip, avatar: AvatarLike, options: VrmlOptions = {}): string {
  const data: AvatarData = avatarData(avatar);
  // Units of work: the track's frames, the seams' frames, the parts split, the joints'
  // interpolators, the keyed pieces' frames.
  const F = clip?.frameCount ?? 0;
  const J = data.skeleton.joints.length;
  const tick = progressOver(options.onProgress, 3 * F + data.parts.length + J);
  const track = poseTrack(clip, data, tick);
  checkFace(clip, data, track);
  const { skeleton } = data;
  const mode = options.faceVertices ?? 'moving';
  const transforms = new Float64Array(J * TRANSFORM_SIZE);

  // Every triangle goes whole to its dominant joint; the face's moving triangles to their own pieces.
  const scratch = new Float64Array(J);
  const split = data.parts.map((part) => {
    const moving = track.faceMoves ? movingVertices(part, track) : null;
    const faceTriangles: number[] = [];
    const triangleCount = part.indices.length / 3;
    const jointOf = new Int32Array(triangleCount).fill(-1);
    for (let t = 0; t < triangleCount; t++) {
      if (moving && (mode === 'all' ? moving.any : [0, 1, 2].some((c) => moving.moves[part.indices[t * 3 + c]!]))) faceTriangles.push(t);
      else jointOf[t] = dominantJoint(part, [t], J, scratch);
    }
    // Seam candidates: (vertex, joint) corners of rigid triangles whose vertex has skin on another
    // joint, as v · J + joint; `moves` is set when the candidate is keyed.
    const candidates = new Map<number, number>();
    for (let t = 0; t < triangleCount; t++) {
      const s = jointOf[t]!;
      if (s < 0 || options.seams === 'rigid') continue;
      for (let c = 0; c < 3; c++) {
        const v = part.indices[t * 3 + c]!;
        for (let k = 0; k < 4; k++) if (part.weights[v * 4 + k]! > 0 && part.joints[v * 4 + k] !== s && !candidates.has(v * J + s)) candidates.set(v * J + s, candidates.size);
      }
    }
    return { part, faceTriangles, jointOf, candidates, moves: new Uint8Array(candidates.size), pairs: Int32Array.from(candidates.keys()) };
  });
  // A candidate is keyed when the blend moves it off its segment's rigid motion at some frame.
  let done = F;
  for (let f = 0; f < F; f++) {
    jointTransformsAt(track, skeleton, f, transforms);
    for (const { part, moves, pairs } of split) {
      for (let i = 0; i < pairs.length; i++) {
        if (moves[i]) continue;
        const v = Math.floor(pairs[i]! / J);
        const p = part.positions.subarray(v * 3, v * 3 + 3);
        if (skinnedInSegment(part, v, p, transforms, pairs[i]! - v * J, null, 0) > SEAM_EPSILON) moves[i] = 1;
      }
    }
    tick(++done);
  }

  // Per joint, its pieces: rigid triangles as they are, seam and face triangles keyed.
  const pieces: Piece[][] = skeleton.joints.map(() => []);
  const keyed: Keyed[] = [];
  const addKeyed = (part: MeshPart, triangles: number[], joint: number, skinnedVertex: ((v: number) => boolean) | null) => {
    const k = keyed.length;
    const face = !skinnedVertex;
    const n = keyed.filter((x) => x.face === face).length;
    const kind = face ? 'face' : 'seam';
    const { vertices } = compact(part, triangles);
    const skinned = skinnedVertex ? Uint8Array.from(vertices, (v) => (skinnedVertex(v) ? 1 : 0)) : null;
    keyed.push({ part, vertices, joint, face, coord: `${kind}_coord_${n}`, name: `${kind}_${n}`, skinned });
    pieces[joint]!.push({ part, triangles, keyed: k });
  };
  for (const { part, faceTriangles, jointOf, candidates, moves: keyedCandidate } of split) {
    /** Whether vertex v is keyed in joint s's segment. */
    const keyedIn = (v: number, s: number) => keyedCandidate[candidates.get(v * J + s) ?? -1] === 1;
    const rigid = new Map<number, number[]>();
    const seam = new Map<number, number[]>();
    jointOf.forEach((s, t) => {
      if (s < 0) return;
      const moves = [0, 1, 2].some((c) => keyedIn(part.indices[t * 3 + c]!, s));
      const byJoint = moves ? seam : rigid;
      let list = byJoint.get(s);
      if (!list) byJoint.set(s, (list = []));
      list.push(t);
    });
    for (const [j, triangles] of rigid) pieces[j]!.push({ part, triangles, keyed: -1 });
    for (const [j, triangles] of seam) addKeyed(part, triangles, j, (v) => keyedIn(v, j));
    if (faceTriangles.length) addKeyed(part, faceTriangles, dominantJoint(part, faceTriangles, J, scratch), null);
    tick(++done);
  }

  const children = new Map<number, number[]>();
  skeleton.joints.forEach((joint, i) => {
    if (joint.parent >= 0) children.set(joint.parent, [...(children.get(joint.parent) ?? []), i]);
  });
  const sitesOf = new Map<number, number[]>();
  skeleton.sites.forEach((s, i) => sitesOf.set(s.parent, [...(sitesOf.get(s.parent) ?? []), i]));

  const segmentDefs: string[] = [];
  const jointDef = (i: number) => def(skeleton.joints[i]!.name);
  const first = (i: number) => track.rotations.subarray(i * 4, i * 4 + 4);
  const firstTransforms = jointTransformsAt(track, skeleton, 0);
  const out: string[] = [];
  const writeJoint = (i: number, indent: string) => {
    const joint = skeleton.joints[i]!;
    const c = joint.center;
    out.push(`${indent}DEF ${jointDef(i)} Joint {\n${indent}  name "${joint.name}"\n${indent}  center ${num(c[0], POS)} ${num(c[1], POS)} ${num(c[2], POS)}\n`);
    const rotation = sfRotation(first(i));
    if (rotation !== '0 0 1 0') out.push(`${indent}  rotation ${rotation}\n`);
    out.push(`${indent}  children [\n`);
    const list = pieces[i]!;
    if (list.length) {
      const segment = `${joint.name}_segment`;
      segmentDefs.push(def(segment));
      out.push(`${indent}    DEF ${def(segment)} Segment {\n${indent}      name "${segment}"\n${indent}      children [\n`);
      for (const piece of list) {
        const k = piece.keyed >= 0 ? keyed[piece.keyed]! : null;
        out.push(`${indent}        ${shape(piece, k?.coord ?? null, k ? keyedPositionsAt(k, track, 0, firstTransforms, new Float32Array(k.vertices.length * 3)) : null, k?.face ?? false)}\n`);
      }
      out.push(`${indent}      ]\n${indent}    }\n`);
    }
    for (const s of sitesOf.get(i) ?? []) {
      const site = skeleton.sites[s]!;
      const p = site.position;
      out.push(`${indent}    DEF ${def(site.name)} Site { name "${site.name}" translation ${num(p[0], POS)} ${num(p[1], POS)} ${num(p[2], POS)} }\n`);
    }
    for (const child of children.get(i) ?? []) writeJoint(child, `${indent}    `);
    out.push(`${indent}  ]\n${indent}}\n`);
  };

  const title = options.title ?? data.name;
  const seconds = cycleSeconds(track);
  const head = skeleton.joints.find((j) => j.name === 'skullbase')?.center ?? [0, 1.5, 0];
  out.push('#VRML V2.0 utf8\n');
  out.push(`# ${title.replace(/[\r\n]/g, ' ')}: ${track.frameCount} frames at ${track.frameRate} fps, H-Anim 1.1 humanoid "${data.name}". Click the avatar to play.\n`);
  out.push(PROTOS);
  out.push(`WorldInfo { title ${vrmlString(title)} info [ "MPEG-4 FBA clip exported as H-Anim 1.1 VRML97" "frames ${track.frameCount}" "frameRate ${track.frameRate}" ] }\n`);
  out.push('NavigationInfo { type [ "EXAMINE" "ANY" ] headlight TRUE }\n');
  out.push(`Viewpoint { description "front" position 0 ${num(head[1] * 0.8, 3)} ${num(head[1] * 1.6, 3)} }\n`);
  out.push('Background { skyColor [ 0.85 0.87 0.89 ] }\n');
  out.push(`Group {\n  children [\n    DEF hanim_touch TouchSensor { }\n    DEF ${def(data.name)} Humanoid {\n      name ${vrmlString(data.name)}\n      version "1.1"\n      humanoidBody [\n`);
  const root = skeleton.joints.findIndex((j) => j.parent < 0);
  writeJoint(root, '        ');
  out.push('      ]\n');
  out.push(`      joints [ ${skeleton.joints.map((_, i) => `USE ${jointDef(i)}`).join(' ')} ]\n`);
  if (segmentDefs.length) out.push(`      segments [ ${segmentDefs.map((d) => `USE ${d}`).join(' ')} ]\n`);
  if (skeleton.sites.length) out.push(`      sites [ ${skeleton.sites.map((s) => `USE ${def(s.name)}`).join(' ')} ]\n`);
  out.push('    }\n  ]\n}\n');

  // Animation: one clock, its fraction to every interpolator.
  out.push(`DEF hanim_clock TimeSensor { cycleInterval ${num(seconds, 6)} loop FALSE }\n`);
  const key = keys(track);
  const routes: string[] = ['ROUTE hanim_touch.touchTime TO hanim_clock.set_startTime'];
  for (let i = 0; i < J; i++) {
    tick(++done);
    if (!track.animated[i]) continue;
    const values = new Array<string>(track.frameCount);
    for (let f = 0; f < track.frameCount; f++) values[f] = sfRotation(track.rotations.subarray((f * J + i) * 4, (f * J + i) * 4 + 4));
    const name = `rot_${skeleton.joints[i]!.name}`;
    const kept = withoutHeldKeys(key, values);
    out.push(`DEF ${name} OrientationInterpolator { key [ ${kept.key.join(' ')} ] keyValue [ ${kept.values.join(', ')} ] }\n`);
    routes.push(`ROUTE hanim_clock.fraction_changed TO ${name}.set_fraction`, `ROUTE ${name}.value_changed TO ${jointDef(i)}.set_rotation`);
  }
  if (track.translation && root >= 0) {
    const t = track.translation;
    const values = new Array<string>(track.frameCount);
    for (let f = 0; f < track.frameCount; f++) values[f] = `${num(t[f * 3]!, POS)} ${num(t[f * 3 + 1]!, POS)} ${num(t[f * 3 + 2]!, POS)}`;
    const kept = withoutHeldKeys(key, values);
    out.push(`DEF move_HumanoidRoot PositionInterpolator { key [ ${kept.key.join(' ')} ] keyValue [ ${kept.values.join(', ')} ] }\n`);
    routes.push('ROUTE hanim_clock.fraction_changed TO move_HumanoidRoot.set_fraction', `ROUTE move_HumanoidRoot.value_changed TO ${jointDef(root)}.set_translation`);
  }
  // The keyed pieces' points, frame by frame (one skeleton pose per frame for all of them): the
  // face's at every frame (held runs dropped), the seams' at the frames linear interpolation needs.
  const local = keyed.map((k) => k.vertices.map((_, n) => n));
  const frames = keyed.map(() => ({ key: [] as string[], values: [] as string[] }));
  const seamKeys = keyed.map((k, i) => (k.face ? null : linearKeys(k.vertices.length * 3, SEAM_TOLERANCE, (f, p) => {
    frames[i]!.key.push(key[f]!);
    frames[i]!.values.push(points(p, local[i]!, POS));
  })));
  for (let f = 0; f < track.frameCount; f++) {
    jointTransformsAt(track, skeleton, f, transforms);
    keyed.forEach((k, i) => {
      const p = keyedPositionsAt(k, track, f, transforms, new Float32Array(k.vertices.length * 3));
      if (seamKeys[i]) seamKeys[i]!.add(f, p);
      else {
        frames[i]!.key.push(key[f]!);
        frames[i]!.values.push(points(p, local[i]!, POS));
      }
    });
    tick(++done);
  }
  keyed.forEach((k, i) => {
    seamKeys[i]?.end();
    const kept = k.face ? withoutHeldKeys(frames[i]!.key, frames[i]!.values) : frames[i]!;
    out.push(`DEF ${k.name} CoordinateInterpolator { key [ ${kept.key.join(' ')} ] keyValue [ ${kept.values.join(',\n  ')} ] }\n`);
    routes.push(`ROUTE hanim_clock.fraction_changed TO ${k.name}.set_fraction`, `ROUTE ${k.name}.value_changed TO ${k.coord}.set_point`);
  });
  out.push(`${routes.join('\n')}\n`);
  tick(Infinity);
  return out.join('');
}
