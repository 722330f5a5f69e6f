// The committed avatars in two files (issue 13): `<name>.glb` draws the body at rest alone and holds
// no morph target data; `<name>.morphs.bin` (its second glTF buffer) holds every morph target. The
// app loads the glb, draws it, and attaches the face when the .bin arrives (LoadOptions.morphsAfter).
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { Mesh } from 'three';
import { loadAvatar, morphsLoaded } from '../../../src/avatar/load.ts';
import { deferTargets, embedBuffers, externalUris, readGlb } from '../../../src/avatar/glb.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import { AVATARS, avatar, avatarFile, pose, profileOf } from './helpers.ts';
import { displacement, region } from './face-helpers.ts';

const glbOnly = (name: string) => new Uint8Array(readFileSync(`public/avatars/${name}.glb`));

function morphMeshes(a: Avatar): Mesh[] {
  const out: Mesh[] = [];
  a.scene.traverse((o) => {
    if ((o as Mesh).isMesh && (o as Mesh).morphTargetDictionary) out.push(o as Mesh);
  });
  return out;
}

/** A promise and the function that resolves it. */
function gate(): { open: () => void; opened: Promise<void> } {
  let open!: () => void;
  return { opened: new Promise<void>((r) => (open = r)), open };
}

describe.each(AVATARS)('%s', (name) => {
  it('keeps every morph target in <name>.morphs.bin: the glb alone carries none and draws without it', () => {
    const glb = glbOnly(name);
    expect(externalUris(readGlb(glb).json)).toEqual([`${name}.morphs.bin`]);
    const split = deferTargets(glb);
    expect(split, 'the glb can be drawn without its external file').not.toBeNull();
    const left = ((readGlb(split!.glb).json.meshes ?? []) as { primitives: { targets?: unknown[] }[] }[]).flatMap((m) => m.primitives.filter((p) => p.targets));
    expect(left, 'primitives whose morph targets live in the glb itself').toEqual([]);
    expect(split!.deferred.map((d) => d.targets.length)).toEqual(split!.deferred.map(() => profileOf(name).morphTargets!.names!.length));
  });

  it('binds and poses from the glb alone; the face moves once the morphs arrive, as from the whole file', async () => {
    const { open, opened } = gate();
    const asked: string[] = [];
    const file = (uri: string) => (asked.push(uri), avatarFile(uri));
    const early = await loadAvatar(glbOnly(name), profileOf(name), { file, morphsAfter: opened });
    expect(asked, 'no morph file asked for before morphsAfter settles').toEqual([]);
    // The binding knows the targets (nothing reported missing) but the meshes have no deltas yet.
    expect(early.report.missingMorphs).toEqual([]);
    expect(morphMeshes(early).length).toBeGreaterThan(0);
    for (const m of morphMeshes(early)) expect(m.geometry.morphAttributes.position).toBeUndefined();
    const jaw = pose({}, { open_jaw: 600 });
    const mouth = region(early, profileOf(name).sites.find((s) => s.name === 'mouth')!.position, 0.05);
    expect(displacement(early, mouth, jaw).max, 'no face motion before the morphs are in').toBe(0);

    open();
    await morphsLoaded(early);
    expect(asked).toEqual([`${name}.morphs.bin`]);
    const whole = await avatar(name); // loaded from glb and .bin embedded in one GLB
    const [a, b] = [morphMeshes(early), morphMeshes(whole)];
    expect(a.map((m) => m.morphTargetDictionary)).toEqual(b.map((m) => m.morphTargetDictionary));
    a.forEach((m, k) => {
      const got = m.geometry.morphAttributes.position!, want = b[k]!.geometry.morphAttributes.position!;
      expect(got.length).toBe(want.length);
      // Same values in the same order (a loop: expect().toEqual on 348 arrays of ~10^4 shorts takes seconds).
      const differing = got.filter((attr, t) => attr.array.length !== want[t]!.array.length || attr.array.some((v, i) => v !== want[t]!.array[i]));
      expect(differing.length, `${m.name}: targets whose deltas differ`).toBe(0);
    });
    // No pop at rest: with the morphs in, the neutral face is where it was drawn before they came.
    expect(displacement(early, mouth, pose({}, {})).max, 'rest face moved by the morphs arriving').toBe(0);
    const moved = displacement(early, mouth, jaw).max;
    expect(moved).toBeGreaterThan(0.002);
    expect(moved).toBe(displacement(whole, region(whole, profileOf(name).sites.find((s) => s.name === 'mouth')!.position, 0.05), jaw).max);
  });
});

describe('files a glb names', () => {
  it('are required: loading without a way to read them says which file', async () => {
    await expect(loadAvatar(glbOnly('ada'), profileOf('ada'))).rejects.toThrow('ada.morphs.bin');
  });

  it('a morph file that does not arrive fails morphsLoaded, not the avatar', async () => {
    const a = await loadAvatar(glbOnly('ada'), profileOf('ada'), { file: () => Promise.reject(new Error('HTTP 404')), morphsAfter: Promise.resolve() });
    expect(a.report.missingMorphs).toEqual([]);
    await expect(morphsLoaded(a)).rejects.toThrow('HTTP 404');
  });

  it('a truncated file is refused', () => {
    expect(() => embedBuffers(glbOnly('ada'), { 'ada.morphs.bin': avatarFile('ada.morphs.bin').subarray(0, 1000) })).toThrow('1000 bytes');
  });
});
