// The GLB container (glTF 2.0 binary): a JSON chunk and an optional BIN chunk. Pure byte handling,
// so Node tests can rename nodes and the loader can drop textures before three.js parses the file.

/** A GLB split into its glTF JSON and its binary chunk. */
export interface GlbParts {
  json: GltfJson;
  bin: Uint8Array | null;
}

/** The parts of the glTF JSON this project touches; everything else is passed through. */
export interface GltfJson {
  asset: { version: string; [k: string]: unknown };
  nodes?: GltfNode[];
  scenes?: { name?: string; nodes?: number[] }[];
  scene?: number;
  materials?: Record<string, unknown>[];
  images?: unknown[];
  textures?: unknown[];
  samplers?: unknown[];
  extensions?: Record<string, unknown>;
  extensionsUsed?: string[];
  [k: string]: unknown;
}

export interface GltfNode {
  name?: string;
  children?: number[];
  translation?: [number, number, number];
  rotation?: [number, number, number, number];
  scale?: [number, number, number];
  mesh?: number;
  skin?: number;
  [k: string]: unknown;
}

const MAGIC = 0x46546c67; // 'glTF'
const JSON_CHUNK = 0x4e4f534a;
const BIN_CHUNK = 0x004e4942;

function bytesOf(glb: ArrayBuffer | Uint8Array): Uint8Array {
  return glb instanceof Uint8Array ? glb : new Uint8Array(glb);
}

/** Splits a GLB. Throws on a file that is not GLB version 2. */
export function readGlb(glb: ArrayBuffer | Uint8Array): GlbParts {
  const bytes = bytesOf(glb);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength < 20 || view.getUint32(0, true) !== MAGIC || view.getUint32(4, true) !== 2) {
    throw new Error('not a GLB 2.0 file');
  }
  let json: GltfJson | null = null;
  let bin: Uint8Array | null = null;
  for (let at = 12; at + 8 <= bytes.byteLength; ) {
    const length = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const body = bytes.subarray(at + 8, at + 8 + length);
    if (type === JSON_CHUNK) json = JSON.parse(new TextDecoder().decode(body)) as GltfJson;
    else if (type === BIN_CHUNK && !bin) bin = body;
    at += 8 + length;
  }
  if (!json) throw new Error('GLB without a JSON chunk');
  return { json, bin };
}

/** Joins glTF JSON and binary chunk into a GLB (chunks padded to 4 bytes as the format requires). */
export function writeGlb(parts: GlbParts): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(parts.json));
  const jsonLength = (text.byteLength + 3) & ~3;
  const binLength = parts.bin ? (parts.bin.byteLength + 3) & ~3 : 0;
  const total = 12 + 8 + jsonLength + (parts.bin ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, JSON_CHUNK, true);
  out.set(text, 20);
  out.fill(0x20, 20 + text.byteLength, 20 + jsonLength);
  if (parts.bin) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, BIN_CHUNK, true);
    out.set(parts.bin, at + 8);
  }
  return out;
}

/** The GLB without images, textures and samplers, and materials without texture references. */
export function withoutTextures(glb: ArrayBuffer | Uint8Array): Uint8Array {
  const parts = readGlb(glb);
  const { json } = parts;
  if (!json.images?.length && !json.textures?.length) return bytesOf(glb);
  delete json.images;
  delete json.textures;
  delete json.samplers;
  const strip = (o: Record<string, unknown>) => {
    for (const key of Object.keys(o)) {
      if (key.endsWith('Texture')) delete o[key];
      else if (o[key] && typeof o[key] === 'object' && !Array.isArray(o[key])) strip(o[key] as Record<string, unknown>);
    }
  };
  for (const m of json.materials ?? []) strip(m);
  return writeGlb(parts);
}

// External buffers. The committed avatars keep their morph target deltas in a second glTF buffer, the
// file `<name>.morphs.bin` beside the glb (scripts/avatars/compress.mjs), so the first draw needs only
// the glb. These functions let a reader take the glb alone (deferTargets) or glb and files as one
// GLB (embedBuffers).

interface BufferViewJson {
  buffer: number;
  byteOffset?: number;
  extensions?: { EXT_meshopt_compression?: { buffer: number; byteOffset?: number } };
}
interface AccessorJson {
  bufferView?: number;
  sparse?: { indices: { bufferView: number }; values: { bufferView: number } };
}
type Attributes = Record<string, number>;
interface PrimitiveJson {
  attributes: Attributes;
  indices?: number;
  targets?: Attributes[];
}
interface MeshJson {
  primitives: PrimitiveJson[];
  weights?: number[];
  extras?: { targetNames?: unknown };
}

const isExternal = (b: { uri?: string } | undefined) => typeof b?.uri === 'string' && !b.uri.startsWith('data:');

/** The uris of the buffers kept in other files (data: URIs excluded), in buffer order. */
export function externalUris(json: GltfJson): string[] {
  return ((json.buffers ?? []) as { uri?: string }[]).filter(isExternal).map((b) => b.uri!);
}

/**
 * The GLB with the external buffers `files` names (uri → bytes) moved into its BIN chunk, so a
 * reader given only this GLB has all of it. Buffers not named stay as they are. Throws when a file
 * is shorter than the buffer the glTF declares.
 */
export function embedBuffers(glb: ArrayBuffer | Uint8Array, files: Readonly<Record<string, Uint8Array>>): Uint8Array {
  const { json, bin } = readGlb(glb);
  const old = (json.buffers ?? []) as { uri?: string; byteLength: number }[];
  const chunks: Uint8Array[] = [];
  let length = 0;
  /** Appends bytes on a 16-byte boundary (every accessor's component alignment) and says where. */
  const place = (bytes: Uint8Array) => {
    const at = (length + 15) & ~15;
    if (at > length) chunks.push(new Uint8Array(at - length));
    chunks.push(bytes);
    length = at + bytes.byteLength;
    return at;
  };
  const where: { buffer: number; offset: number }[] = [];
  const kept: unknown[] = [];
  old.forEach((b, i) => {
    const bytes = i === 0 && b.uri === undefined ? (bin ?? new Uint8Array(0)) : b.uri !== undefined ? files[b.uri] : undefined;
    if (!bytes) {
      kept.push(b);
      where.push({ buffer: kept.length, offset: 0 });
      return;
    }
    if (bytes.byteLength < b.byteLength) throw new Error(`${b.uri ?? 'GLB BIN chunk'}: ${bytes.byteLength} bytes, the glTF declares ${b.byteLength}`);
    where.push({ buffer: 0, offset: place(bytes.subarray(0, b.byteLength)) });
  });
  json.buffers = [{ byteLength: length }, ...kept];
  for (const view of (json.bufferViews ?? []) as BufferViewJson[]) {
    for (const ref of [view, view.extensions?.EXT_meshopt_compression]) {
      if (!ref) continue;
      const w = where[ref.buffer]!;
      ref.buffer = w.buffer;
      if (w.offset) ref.byteOffset = (ref.byteOffset ?? 0) + w.offset;
    }
  }
  const out = new Uint8Array(length);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.byteLength;
  }
  return writeGlb({ json, bin: out });
}

/** A primitive whose morph targets were taken out of the glb by deferTargets. */
export interface DeferredTargets {
  mesh: number;
  primitive: number;
  /** The primitive's `targets` as the glTF has them (accessor indices by attribute). */
  targets: Attributes[];
  /** extras.targetNames, else the target indices as strings (three's default names). */
  names: string[];
  /** The mesh's default weights, else zeros. */
  weights: number[];
}

/**
 * The GLB without the morph targets whose data lies in external buffers, and what was taken out;
 * null when none does, or when anything else (vertices, indices, skins, animations, images) needs
 * an external buffer too, so the glb cannot be drawn alone.
 */
export function deferTargets(glb: ArrayBuffer | Uint8Array): { glb: Uint8Array; deferred: DeferredTargets[] } | null {
  const parts = readGlb(glb);
  const { json } = parts;
  const buffers = (json.buffers ?? []) as { uri?: string }[];
  const views = (json.bufferViews ?? []) as BufferViewJson[];
  const accessors = (json.accessors ?? []) as AccessorJson[];
  const viewExternal = (v: number | undefined) => {
    const view = v === undefined ? undefined : views[v];
    return !!view && (isExternal(buffers[view.buffer]) || isExternal(buffers[view.extensions?.EXT_meshopt_compression?.buffer ?? -1]));
  };
  const external = (a: number | undefined) => {
    const acc = a === undefined ? undefined : accessors[a];
    return !!acc && (viewExternal(acc.bufferView) || viewExternal(acc.sparse?.indices.bufferView) || viewExternal(acc.sparse?.values.bufferView));
  };
  const deferred: DeferredTargets[] = [];
  const meshes = (json.meshes ?? []) as MeshJson[];
  meshes.forEach((mesh, m) =>
    mesh.primitives.forEach((prim, p) => {
      if (!prim.targets?.some((t) => Object.values(t).some(external))) return;
      const names = Array.isArray(mesh.extras?.targetNames) ? (mesh.extras.targetNames as unknown[]).map(String) : [];
      deferred.push({
        mesh: m,
        primitive: p,
        targets: prim.targets,
        names: prim.targets.map((_, i) => names[i] ?? String(i)),
        weights: prim.targets.map((_, i) => mesh.weights?.[i] ?? 0),
      });
    }),
  );
  if (!deferred.length) return null;
  for (const d of deferred) delete meshes[d.mesh]!.primitives[d.primitive]!.targets;
  for (const mesh of meshes) if (mesh.primitives.every((p) => !p.targets)) delete mesh.weights;
  const used = [
    ...meshes.flatMap((mesh) => mesh.primitives.flatMap((p) => [...Object.values(p.attributes), p.indices, ...(p.targets ?? []).flatMap((t) => Object.values(t))])),
    ...((json.skins ?? []) as { inverseBindMatrices?: number }[]).map((s) => s.inverseBindMatrices),
    ...((json.animations ?? []) as { samplers: { input: number; output: number }[] }[]).flatMap((a) => a.samplers.flatMap((s) => [s.input, s.output])),
  ];
  if (used.some(external) || ((json.images ?? []) as { bufferView?: number }[]).some((i) => viewExternal(i.bufferView))) return null;
  return { glb: writeGlb(parts), deferred };
}
