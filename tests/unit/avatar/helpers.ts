// Shared by the avatar binding tests: load our avatars in Node and build one-frame clips.
import { readFileSync } from 'node:fs';
import { BAPS, type BapName } from '../../../tables/bap.ts';
import { FAPS, type FapName } from '../../../tables/fap.ts';
import { loadAvatar } from '../../../src/avatar/load.ts';
import { embedBuffers, externalUris, readGlb } from '../../../src/avatar/glb.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import type { AvatarProfile } from '../../../src/avatar/profile.ts';
import { createClip } from '../../../src/mpeg4/create-clip.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import type { Vec3 } from '../../../src/kinematics/vec.ts';

export const AVATARS = ['ada', 'ben'] as const;
export type AvatarName = (typeof AVATARS)[number];

/** A file beside the avatars (the glb names its morph file `<name>.morphs.bin` by uri): LoadOptions.file. */
export function avatarFile(uri: string): Uint8Array {
  return new Uint8Array(readFileSync(`public/avatars/${uri}`));
}

/** The whole avatar as one GLB: the committed glb with the files it names (its face morphs) embedded. */
export function glbBytes(name: AvatarName | string): Uint8Array {
  const glb = new Uint8Array(readFileSync(`public/avatars/${name}.glb`));
  return embedBuffers(glb, Object.fromEntries(externalUris(readGlb(glb).json).map((uri) => [uri, avatarFile(uri)])));
}

export function profileOf(name: AvatarName): AvatarProfile {
  return JSON.parse(readFileSync(`public/avatars/${name}.json`, 'utf8')) as AvatarProfile;
}

const cache = new Map<AvatarName, Promise<Avatar>>();
/** One bound avatar per name, shared by the tests of a file (call reset() before posing). */
export function avatar(name: AvatarName): Promise<Avatar> {
  let a = cache.get(name);
  if (!a) {
    a = loadAvatar(glbBytes(name), profileOf(name));
    cache.set(name, a);
  }
  return a;
}

const BAP_ID = new Map<string, number>(BAPS.map((b) => [b.name, b.id]));
const FAP_ID = new Map<string, number>(FAPS.map((f) => [f.name, f.id]));

/** Degrees → BAP angle units (1e-5 rad). */
export const deg = (d: number) => Math.round((d * Math.PI) / 180 / 1e-5);

/**
 * A one-frame clip: BAPs by name in degrees (translations 181–183 in mm), FAPs by name in their units.
 */
export function pose(baps: Partial<Record<BapName, number>>, faps: Partial<Record<FapName, number>> = {}): FbaClip {
  const clip = createClip(1, 25);
  for (const [name, value] of Object.entries(baps)) {
    const id = BAP_ID.get(name);
    if (!id) throw new Error(name);
    const bap = BAPS[id - 1]!;
    clip.bap[id - 1] = bap.unit === 'mm' ? Math.round(value!) : deg(value!);
    clip.bapMask[id - 1] = 1;
  }
  for (const [name, value] of Object.entries(faps)) {
    const id = FAP_ID.get(name);
    if (!id) throw new Error(name);
    clip.fap[id - 1] = Math.round(value!);
    clip.fapMask[id - 1] = 1;
  }
  return clip;
}

/** Positions of names after applying a pose (the avatar is reset first). */
export function measure(a: Avatar, clip: FbaClip | null, names: string[]): Record<string, Vec3> {
  a.reset();
  if (clip) a.applyFrame(clip, 0);
  return Object.fromEntries(names.map((n) => [n, a.jointPosition(n)]));
}

export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const dist = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
