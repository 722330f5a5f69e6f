// How far the compact avatars (scripts/avatars/compress.mjs) are from the meshes the Python build wrote.
// Usage: npx tsx scripts/avatars/check-compact.mjs <dir of full glbs> <dir of compact glbs> [name ...]
// (tsx: it loads the compact files with the app's own loader, src/avatar/load.ts.)
// Prints per avatar: raw and gzip bytes of the full build and of the compact glb (what the first draw
// needs) and its <name>.morphs.bin (the face, attached after), decode time in Node (GLTFLoader.parse of
// the whole avatar, median of 7 runs), and the largest vertex error in mm — at rest, posed (shoulders,
// elbows, wrists, fingers, head turned), and the error of every morph target's displacement at weight 1
// — and of normals in degrees. The compact avatar is loaded as the app loads it: the glb alone, bound,
// then the morph targets attached from the .bin (LoadOptions.morphsAfter).
// Exits 1 when a position error exceeds LIMIT_MM (what the avatar tests can notice is ≥ 0.1 mm), when
// the glb itself holds morph target data or cannot be drawn without the .bin, or when the compact
// avatar (its streams decoded) has gltf-validator errors.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { NodeIO } from '@gltf-transform/core';
import { EXTMeshoptCompression, KHRMeshQuantization } from '@gltf-transform/extensions';
import { MeshoptDecoder as MeshoptDecoderNpm } from 'meshoptimizer';
import validator from 'gltf-validator';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { loadAvatar, morphsLoaded } from '../../src/avatar/load.ts';
import { deferTargets, embedBuffers, externalUris, readGlb } from '../../src/avatar/glb.ts';

const LIMIT_MM = 0.1;
const [fullDir, compactDir, ...only] = process.argv.slice(2);
if (!fullDir || !compactDir) throw new Error('usage: npx tsx scripts/avatars/check-compact.mjs <full dir> <compact dir> [name ...]');
const names = only.length ? only : fs.readdirSync(compactDir).filter((f) => f.endsWith('.glb')).map((f) => f.slice(0, -4));

const parse = (bytes) => new Promise((res, rej) => {
  const ab = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  new GLTFLoader().setMeshoptDecoder(MeshoptDecoder).parse(ab, '', res, rej);
});

async function decodeMs(bytes) {
  const t = [];
  for (let i = 0; i < 7; i++) {
    const t0 = performance.now();
    await parse(bytes);
    t.push(performance.now() - t0);
  }
  return t.sort((a, b) => a - b)[3];
}

const meshes = (gltf) => {
  const out = [];
  gltf.scene.traverse((o) => { if (o.isMesh) out.push(o); });
  return out;
};

/** A pose that bends every limb the signing uses (local rotations; the rest is identity). */
const POSE = {
  r_shoulder: [1, 0, 0.3, -1.2], r_elbow: [1, 0, 0, -1.4], r_radiocarpal: [0, 0, 1, 0.6],
  l_shoulder: [0, 0, 1, -0.9], l_elbow: [0, 1, 0, 1.0], l_radiocarpal: [1, 0, 0, 0.5],
  skullbase: [0, 1, 0, 0.4], vc4: [1, 0, 0, 0.2],
  ...Object.fromEntries(['l', 'r'].flatMap((s) => [2, 3, 4, 5].flatMap((n) => [
    [`${s}_metacarpophalangeal_${n}`, [0, 0, 1, s === 'l' ? 0.9 : -0.9]],
    [`${s}_carpal_proximal_interphalangeal_${n}`, [0, 0, 1, s === 'l' ? 1.1 : -1.1]],
  ]))),
};

function setPose(gltf, on) {
  for (const [j, [x, y, z, a]] of Object.entries(POSE)) {
    const o = gltf.scene.getObjectByName(j);
    if (o) o.quaternion.setFromAxisAngle(new THREE.Vector3(x, y, z).normalize(), on ? a : 0);
  }
  gltf.scene.updateMatrixWorld(true);
}

const world = (mesh, i) => mesh.getVertexPosition(i, new THREE.Vector3()).applyMatrix4(mesh.matrixWorld);

/** For each compact vertex, the full-mesh vertex at the same rest position (the build reorders them). */
function match(full, compact) {
  const cell = 1e-3;
  const key = (v) => `${Math.round(v.x / cell)},${Math.round(v.y / cell)},${Math.round(v.z / cell)}`;
  const grid = new Map();
  const fp = full.geometry.attributes.position;
  for (let i = 0; i < fp.count; i++) {
    const v = new THREE.Vector3().fromBufferAttribute(fp, i);
    const k = key(v);
    if (!grid.has(k)) grid.set(k, []);
    grid.get(k).push(i);
  }
  const cp = compact.geometry.attributes.position;
  const fn = full.geometry.attributes.normal, cn = compact.geometry.attributes.normal;
  const out = new Int32Array(cp.count);
  const v = new THREE.Vector3(), w = new THREE.Vector3(), n = new THREE.Vector3(), m = new THREE.Vector3();
  for (let i = 0; i < cp.count; i++) {
    v.fromBufferAttribute(cp, i);
    n.fromBufferAttribute(cn, i);
    let best = -1, bestD = Infinity;
    for (let dx = -1; dx <= 1; dx++) for (let dy = -1; dy <= 1; dy++) for (let dz = -1; dz <= 1; dz++) {
      const k = `${Math.round(v.x / cell) + dx},${Math.round(v.y / cell) + dy},${Math.round(v.z / cell) + dz}`;
      for (const j of grid.get(k) ?? []) {
        // Vertices at one position with different normals (creases) are told apart by the normal:
        // 0.1 mm of distance weighs as much as a normal turned by 90°.
        const d = w.fromBufferAttribute(fp, j).distanceTo(v) + 1e-4 * (1 - m.fromBufferAttribute(fn, j).dot(n));
        if (d < bestD) { bestD = d; best = j; }
      }
    }
    if (best < 0) throw new Error(`${compact.name}: vertex ${i} has no counterpart within 1 mm`);
    out[i] = best;
  }
  return out;
}

/**
 * gltf-validator errors of the compact file with its meshopt streams decoded: the validator does not
 * read EXT_meshopt_compression, so on the compact file it checks the JSON only; decoded, it checks the
 * quantized data too (weight sums, morph min/max, normals' length).
 */
async function decodedErrors(bytes) {
  await MeshoptDecoderNpm.ready;
  const io = new NodeIO().registerExtensions([EXTMeshoptCompression, KHRMeshQuantization]).registerDependencies({ 'meshopt.decoder': MeshoptDecoderNpm });
  const doc = await io.readBinary(new Uint8Array(bytes));
  doc.getRoot().listExtensionsUsed().find((e) => e.extensionName === 'EXT_meshopt_compression').dispose();
  const report = await validator.validateBytes(await io.writeBinary(doc), { maxIssues: 20 });
  return report.issues.messages.filter((m) => m.severity === 0).map((m) => `${m.code} ${m.pointer}`);
}

/** Problems of the split: the glb must draw alone and hold no morph target data (all in the .bin). */
function splitProblems(glb) {
  const split = deferTargets(glb);
  if (!split) return ['the glb cannot be drawn without its external files, or keeps its morph targets in itself'];
  const { json } = readGlb(split.glb); // the targets left are those whose data is in the glb
  const inGlb = (json.meshes ?? []).flatMap((m) => m.primitives.flatMap((p) => (p.targets ?? []).flatMap((t) => Object.values(t))));
  return inGlb.length ? [`${inGlb.length} morph target accessors kept in the glb`] : [];
}

let failed = false;
for (const name of names) {
  const fullBytes = fs.readFileSync(path.join(fullDir, `${name}.glb`));
  const glb = fs.readFileSync(path.join(compactDir, `${name}.glb`));
  const uris = externalUris(readGlb(glb).json);
  const files = Object.fromEntries(uris.map((u) => [u, fs.readFileSync(path.join(compactDir, u))]));
  const compactBytes = embedBuffers(glb, files);
  const gz = (b) => zlib.gzipSync(b, { level: 9 }).byteLength;
  const profile = JSON.parse(fs.readFileSync(path.join(compactDir, `${name}.json`), 'utf8'));
  const avatar = await loadAvatar(glb, profile, { file: (u) => files[u], morphsAfter: Promise.resolve() });
  await morphsLoaded(avatar);
  const [full, compact] = [await parse(fullBytes), { scene: avatar.scene }];
  const fm = meshes(full), cm = meshes(compact);
  if (fm.length !== cm.length) throw new Error(`${name}: ${fm.length} vs ${cm.length} primitives`);
  const pairs = fm.map((f, k) => ({ f, c: cm[k], map: match(f, cm[k]) }));
  const err = { rest: 0, posed: 0, morph: 0, normalDeg: 0 };
  for (const on of [false, true]) {
    setPose(full, on);
    setPose(compact, on);
    for (const { f, c, map } of pairs) for (let i = 0; i < map.length; i++) {
      const e = world(f, map[i]).distanceTo(world(c, i)) * 1000;
      if (on) err.posed = Math.max(err.posed, e); else err.rest = Math.max(err.rest, e);
    }
  }
  setPose(full, false);
  setPose(compact, false);
  for (const { f, c, map } of pairs) {
    const fn = f.geometry.attributes.normal, cn = c.geometry.attributes.normal;
    const a = new THREE.Vector3(), b = new THREE.Vector3();
    for (let i = 0; i < map.length; i++) {
      const deg = (a.fromBufferAttribute(fn, map[i]).normalize().angleTo(b.fromBufferAttribute(cn, i).normalize()) * 180) / Math.PI;
      err.normalDeg = Math.max(err.normalDeg, deg);
    }
    const fMorph = f.geometry.morphAttributes.position ?? [], cMorph = c.geometry.morphAttributes.position ?? [];
    for (let t = 0; t < fMorph.length; t++) for (let i = 0; i < map.length; i++) {
      const d = a.fromBufferAttribute(fMorph[t], map[i]).distanceTo(b.fromBufferAttribute(cMorph[t], i)) * 1000;
      err.morph = Math.max(err.morph, d);
    }
  }
  const [fullMs, compactMs] = [await decodeMs(fullBytes), await decodeMs(compactBytes)];
  const sizes = [[`${name}.glb`, glb], ...Object.entries(files)].map(([f, b]) => `${f} ${b.byteLength} B raw / ${gz(b)} B gzip`).join(' + ');
  console.log(`${name}: ${fullBytes.byteLength} B raw / ${gz(fullBytes)} B gzip → ${sizes} (total ${gz(glb) + Object.values(files).reduce((s, b) => s + gz(b), 0)} B gzip);`
    + ` decode ${fullMs.toFixed(1)} → ${compactMs.toFixed(1)} ms;`
    + ` max error: rest ${err.rest.toFixed(4)} mm, posed ${err.posed.toFixed(4)} mm, morph delta ${err.morph.toFixed(4)} mm, normal ${err.normalDeg.toFixed(2)}°`);
  const errors = await decodedErrors(compactBytes);
  console.log(`${name}: gltf-validator on the decoded compact avatar (glb and .bin): ${errors.length} errors ${errors.join(', ')}`);
  const split = splitProblems(glb);
  console.log(`${name}: the glb draws alone, its morph targets all in ${uris.join(', ') || '(none)'}: ${split.length ? split.join('; ') : 'yes'}`);
  if (Math.max(err.rest, err.posed, err.morph) > LIMIT_MM) console.error(`${name}: a position error exceeds ${LIMIT_MM} mm`);
  if (Math.max(err.rest, err.posed, err.morph) > LIMIT_MM || errors.length || split.length) failed = true;
}
if (failed) process.exit(1);
