// The last step of the avatar build (scripts/avatars/build.sh): makes the compact glb the app fetches.
// Usage: node scripts/avatars/compress.mjs <in.glb> <out.glb>   (also writes <out>.morphs.bin beside it)
//
// What it does, and why (issue 13: a smaller avatar download; the avatar tests hold):
// - Vertices reordered for the index codec (meshopt reorder), which also shortens every attribute stream.
//   The profile's informational `faps[].measured.vertex` indices refer to the build's order (.cache/avatars/full).
// - Bind-pose POSITIONs stay FLOAT, rounded to a POSITION_STEP grid (2^-14 m: error ≤ 0.031 mm per axis),
//   so their low mantissa bits are zero and compress. KHR_mesh_quantization's integer positions need a
//   dequantization scale, which glTF puts into the inverse bind matrices of a skinned mesh: every reader of
//   the bind-pose geometry (the glTF/VRML/X3D exporters, the tests that measure vertices) would then see
//   positions in a unit cube.
// - Morph POSITION deltas (metres, |d| < 1) → normalized SHORT (KHR_mesh_quantization), step 1/32767 m =
//   0.031 mm, no scale needed; dense, because EXT_meshopt_compression stores runs of zeros in almost
//   nothing (sparse accessors it cannot compress).
// - WEIGHTS_0 → normalized UNSIGNED_SHORT on a WEIGHT_BITS grid summing to exactly 1 (8-bit weights move
//   bent elbows and knuckles by up to 0.8 mm; 12 bits by < 0.01 mm).
// - NORMAL → 8-bit octahedral (the meshopt FILTER method; KHR_mesh_quantization), ≤ ~1.2° off.
// - Every bufferView compressed with EXT_meshopt_compression; three's MeshoptDecoder (src/avatar/load.ts
//   gltfLoader()) decodes it. Node tree, names, extras (sites) and materials are kept as built; there are
//   no textures. scripts/avatars/check-compact.mjs measures the error against the full build.
// - The morph target deltas (the face, ~115 KB gzip of ~310: not needed to draw the rest pose) go into a
//   second glTF buffer, the external file `<name>.morphs.bin` beside the glb (buffers[1].uri). The glb
//   and that file are one standard glTF asset (any glTF reader given both loads the full avatar); the
//   app draws the avatar from the glb alone and attaches the face once the .bin arrives
//   (src/avatar/load.ts, LoadOptions.morphsAfter). gltf-transform writes no GLB with two buffers, so
//   the GLB container is assembled here (glTF 2.0 §4.4: the BIN chunk is buffers[0], which has no uri).
import { NodeIO, PropertyType } from '@gltf-transform/core';
import { EXTMeshoptCompression, KHRMeshQuantization } from '@gltf-transform/extensions';
import { dedup, prune, reorder } from '@gltf-transform/functions';
import { MeshoptEncoder } from 'meshoptimizer';
import fs from 'node:fs';
import path from 'node:path';

const POSITION_STEP = 2 ** -14; // metres: 0.061 mm, a 15-bit grid over the 1.8 m height
const WEIGHT_BITS = 12;

/** Rounds bind-pose positions to the grid (exact in float32 for |x| < 256 m). */
function roundPositions(accessor) {
  const a = accessor.getArray().slice();
  for (let i = 0; i < a.length; i++) a[i] = Math.round(a[i] / POSITION_STEP) * POSITION_STEP;
  accessor.setArray(a);
}

/** Morph deltas (metres) as normalized int16. */
function quantizeDeltas(accessor) {
  const src = accessor.getArray();
  const dst = new Int16Array(src.length);
  for (let i = 0; i < src.length; i++) {
    if (Math.abs(src[i]) >= 1) throw new Error(`morph delta ${src[i]} m does not fit a normalized short`);
    dst[i] = Math.round(src[i] * 32767);
  }
  accessor.setArray(dst).setNormalized(true).setSparse(false);
}

/**
 * Skin weights → normalized uint16 on a WEIGHT_BITS grid (the low bits zero, so they compress), each
 * vertex summing to exactly 65535: the largest weight takes the remainder.
 */
function quantizeWeights(accessor) {
  const src = accessor.getArray();
  const dst = new Uint16Array(src.length);
  const step = 2 ** (16 - WEIGHT_BITS);
  const levels = 65535 / step; // not an integer: weights round to multiples of step
  for (let v = 0; v < src.length; v += 4) {
    let sum = 0, big = v;
    for (let k = v; k < v + 4; k++) sum += src[k];
    for (let k = v; k < v + 4; k++) {
      dst[k] = Math.round((src[k] / sum) * levels) * step;
      if (src[k] > src[big]) big = k;
    }
    let others = 0;
    for (let k = v; k < v + 4; k++) if (k !== big) others += dst[k];
    dst[big] = 65535 - others;
  }
  accessor.setArray(dst).setNormalized(true);
}

/** GLB 2.0 bytes from glTF JSON whose buffers[0] is `bin` (its uri dropped); chunks padded to 4 bytes. */
function glbOf(json, bin) {
  const text = Buffer.from(JSON.stringify(json));
  const jsonChunk = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const binChunk = Buffer.concat([bin, Buffer.alloc((4 - (bin.length % 4)) % 4)]);
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + jsonChunk.length + 8 + binChunk.length, 8);
  const chunk = (type, body) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(body.length, 0);
    h.writeUInt32LE(type, 4);
    return [h, body];
  };
  return Buffer.concat([header, ...chunk(0x4e4f534a, jsonChunk), ...chunk(0x004e4942, binChunk)]);
}

/**
 * The compact avatar: `{ glb, morphsUri, morphs }` — the glb (everything but the morph deltas) and
 * the bytes of its external buffer `morphsUri` (`<name>.morphs.bin`, the deltas).
 */
export async function compress(input, name) {
  await MeshoptEncoder.ready;
  const io = new NodeIO().registerExtensions([EXTMeshoptCompression, KHRMeshQuantization]).registerDependencies({ 'meshopt.encoder': MeshoptEncoder });
  const doc = await io.readBinary(new Uint8Array(input));
  const root = doc.getRoot();
  // Vertices in the order the index codec compresses best (fewer bytes for every attribute too).
  await doc.transform(reorder({ encoder: MeshoptEncoder, target: 'size' }));
  const positions = new Set();
  const deltas = new Set();
  const weights = new Set();
  for (const mesh of root.listMeshes()) for (const prim of mesh.listPrimitives()) {
    positions.add(prim.getAttribute('POSITION'));
    if (prim.getAttribute('WEIGHTS_0')) weights.add(prim.getAttribute('WEIGHTS_0'));
    for (const t of prim.listTargets()) for (const s of t.listSemantics()) {
      if (s !== 'POSITION') throw new Error(`unexpected morph attribute ${s}`);
      deltas.add(t.getAttribute(s));
    }
  }
  for (const p of positions) roundPositions(p);
  for (const d of deltas) quantizeDeltas(d);
  for (const w of weights) quantizeWeights(w);
  // reorder() leaves the old accessors behind; identical ones (all-zero targets) are stored once.
  await doc.transform(
    prune({ propertyTypes: [PropertyType.ACCESSOR], keepAttributes: true, keepIndices: true, keepLeaves: true }),
    dedup({ propertyTypes: [PropertyType.ACCESSOR] }),
  );
  const morphsUri = `${name}.morphs.bin`;
  const morphBuffer = doc.createBuffer('morphs').setURI(morphsUri);
  for (const d of root.listAccessors()) if (onlyMorphTargetData(d)) d.setBuffer(morphBuffer);
  doc.createExtension(KHRMeshQuantization).setRequired(true);
  doc.createExtension(EXTMeshoptCompression).setRequired(true).setEncoderOptions({ method: EXTMeshoptCompression.EncoderMethod.FILTER });
  const { json, resources } = await io.writeJSON(doc, { format: 'GLTF', basename: name });
  const [main, morphs] = json.buffers;
  if (morphs?.uri !== morphsUri || !main?.uri) throw new Error('expected the main buffer first, then the morph deltas');
  const bin = Buffer.from(resources[main.uri]);
  delete main.uri;
  return { glb: glbOf(json, bin), morphsUri, morphs: Buffer.from(resources[morphsUri]) };
}

/** True for an accessor that only morph targets use. */
function onlyMorphTargetData(accessor) {
  const parents = accessor.listParents().filter((p) => p.propertyType !== PropertyType.ROOT);
  return parents.length > 0 && parents.every((p) => p.propertyType === PropertyType.PRIMITIVE_TARGET);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const [input, output] = process.argv.slice(2);
  if (!input || !output) throw new Error('usage: node scripts/avatars/compress.mjs <in.glb> <out.glb>');
  const out = await compress(fs.readFileSync(input), path.basename(output, '.glb'));
  fs.writeFileSync(output, out.glb);
  fs.writeFileSync(path.join(path.dirname(output), out.morphsUri), out.morphs);
  console.log(`${output}: ${fs.statSync(input).size} → ${out.glb.byteLength} bytes + ${out.morphsUri} ${out.morphs.byteLength} bytes`);
}


