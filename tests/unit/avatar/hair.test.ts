// The hair of the committed avatars has no see-through gaps (issue 10: thin light lines beside ada's face and
// neck). ada's long hair is the MakeHuman hair helper (ribbons from the crown); the build closes the cracks
// between neighbouring ribbons and tucks their open edges onto the painted scalp (emit_glb.hair_cards).
import { describe, it, expect, beforeAll } from 'vitest';
import * as THREE from 'three';
import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { gltfLoader } from '../../../src/avatar/load.ts';
import { AVATARS, glbBytes } from './helpers.ts';

function load(name: string): Promise<GLTF> {
  const buf = glbBytes(name);
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength) as ArrayBuffer;
  return new Promise((res, rej) => gltfLoader().parse(ab, '', res, rej));
}

/** Triangles of a material (bind-pose positions), over every mesh; vertices welded by position (the build
 * splits a material into a body and a morphing head primitive, which duplicates the shared vertices). */
function triangles(gltf: GLTF, material: string): { pos: THREE.Vector3[]; tris: [number, number, number][] } {
  const pos: THREE.Vector3[] = [];
  const ids = new Map<string, number>();
  const tris: [number, number, number][] = [];
  gltf.scene.traverse((o) => {
    const m = o as THREE.Mesh;
    if (!m.isMesh || (m.material as THREE.Material).name !== material) return;
    const a = m.geometry.attributes.position as THREE.BufferAttribute;
    const index = m.geometry.index!;
    const id = (i: number) => {
      const v = new THREE.Vector3().fromBufferAttribute(a, i);
      const key = `${v.x.toFixed(5)},${v.y.toFixed(5)},${v.z.toFixed(5)}`;
      let k = ids.get(key);
      if (k === undefined) {
        k = pos.length;
        ids.set(key, k);
        pos.push(v);
      }
      return k;
    };
    for (let i = 0; i < index.count; i += 3) tris.push([id(index.getX(i)), id(index.getX(i + 1)), id(index.getX(i + 2))]);
  });
  return { pos, tris };
}

/** Edges used by one triangle only. */
function openEdges(tris: [number, number, number][]): [number, number][] {
  const uses = new Map<string, number>();
  for (const t of tris) for (let i = 0; i < 3; i++) {
    const a = Math.min(t[i]!, t[(i + 1) % 3]!), b = Math.max(t[i]!, t[(i + 1) % 3]!);
    uses.set(`${a},${b}`, (uses.get(`${a},${b}`) ?? 0) + 1);
  }
  return [...uses].filter(([, n]) => n === 1).map(([k]) => k.split(',').map(Number) as [number, number]);
}

/** Connected components of triangles (shared welded vertices): component id per vertex. */
function components(n: number, tris: [number, number, number][]): number[] {
  const parent = Array.from({ length: n }, (_, i) => i);
  const find = (a: number): number => (parent[a] === a ? a : (parent[a] = find(parent[a]!)));
  for (const [a, b, c] of tris) {
    parent[find(b)] = find(a);
    parent[find(c)] = find(a);
  }
  return parent.map((_, i) => find(i));
}

describe.each(AVATARS)('hair of %s', (name) => {
  let gltf: GLTF;
  // hair cards: hair triangles not connected to the skin (the painted scalp shares its hairline with the skin)
  let cards: { pos: THREE.Vector3[]; tris: [number, number, number][]; scalp: THREE.Triangle[] };
  beforeAll(async () => {
    gltf = await load(name);
    gltf.scene.updateMatrixWorld(true);
    const hair = triangles(gltf, 'hair');
    const skin = triangles(gltf, 'skin');
    const skinAt = new Set(skin.pos.map((v) => `${v.x.toFixed(5)},${v.y.toFixed(5)},${v.z.toFixed(5)}`));
    const comp = components(hair.pos.length, hair.tris);
    const scalpComps = new Set(hair.pos.flatMap((v, i) => (skinAt.has(`${v.x.toFixed(5)},${v.y.toFixed(5)},${v.z.toFixed(5)}`) ? [comp[i]!] : [])));
    const onScalp = (t: [number, number, number]) => scalpComps.has(comp[t[0]]!);
    cards = {
      pos: hair.pos,
      tris: hair.tris.filter((t) => !onScalp(t)),
      scalp: hair.tris.filter(onScalp).map(([a, b, c]) => new THREE.Triangle(hair.pos[a], hair.pos[b], hair.pos[c])),
    };
  });

  it('has the painted scalp; ada also has hair cards, ben none', () => {
    expect(cards.scalp.length).toBeGreaterThan(500);
    if (name === 'ada') expect(cards.tris.length).toBeGreaterThan(100);
    else expect(cards.tris).toEqual([]);
  });

  it('has no cracks: no two open edges of the hair cards run side by side within 8 mm', () => {
    const { pos, tris } = cards;
    const edges = openEdges(tris);
    const mid = edges.map(([a, b]) => pos[a]!.clone().add(pos[b]!).multiplyScalar(0.5));
    const dir = edges.map(([a, b]) => pos[b]!.clone().sub(pos[a]!).normalize());
    const cracks: string[] = [];
    for (let i = 0; i < edges.length; i++) {
      for (let j = i + 1; j < edges.length; j++) {
        const shared = edges[i]!.some((v) => edges[j]!.includes(v));
        if (shared || Math.abs(dir[i]!.dot(dir[j]!)) < 0.7) continue;
        if (mid[i]!.distanceTo(mid[j]!) < 0.008) cracks.push(mid[i]!.toArray().map((x) => x.toFixed(3)).join(','));
      }
    }
    expect(cracks).toEqual([]);
  });

  it('lays the open edges of the hair cards over the head onto the scalp (nothing to see through under them)', () => {
    const skull = gltf.scene.getObjectByName('skullbase')!.getWorldPosition(new THREE.Vector3());
    const q = new THREE.Vector3();
    const loose: string[] = [];
    for (const [a, b] of openEdges(cards.tris)) {
      for (const v of [cards.pos[a]!, cards.pos[b]!]) {
        if (v.y < skull.y) continue; // below the skull base the hair hangs free over the back
        let best = Infinity;
        for (const t of cards.scalp) best = Math.min(best, t.closestPointToPoint(v, q).distanceTo(v));
        if (best > 0.003) loose.push(`${v.toArray().map((x) => x.toFixed(3)).join(',')} (${(best * 1000).toFixed(0)} mm)`);
      }
    }
    expect(loose).toEqual([]);
  });
});
