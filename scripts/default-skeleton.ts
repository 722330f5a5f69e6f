// Writes src/kinematics/default-skeleton.ts from public/avatars/ada.json: the joint layout synthesis aims
// with when the caller gives no avatar. (Assets in public/ cannot be imported by the bundle, and the
// pure core needs the numbers in the Worker and in Node alike. It is derived from an asset, typed as
// the Skeleton it is, so it lives beside that type in src/, not in tables/.) Run after rebuilding the avatars;
// tests/unit/keyframes/default-skeleton.test.ts fails when the two disagree.
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { skeletonFromProfile, type AvatarProfile } from '../src/avatar/profile.ts';

const root = resolve(import.meta.dirname, '..');
const profile = JSON.parse(readFileSync(resolve(root, 'public/avatars/ada.json'), 'utf8')) as AvatarProfile;
const skeleton = skeletonFromProfile(profile);
const text = `/**
 * The default skeleton: the H-Anim joints (1.1 names, parent index, centre) and sites of the bundled
 * avatar "ada" in the default pose, humanoid frame (+X her left, +Y up, +Z forward), metres.
 * Source: public/avatars/ada.json, written by scripts/default-skeleton.ts (do not edit by hand).
 * Format: the Skeleton type — joints { name, parent (index, −1 for the root), center }, parents first;
 * sites { name, parent (joint index), position, normal (outward unit surface normal), twist (the share of
 * their joint's twist the skin under them takes, for sites on the forearm and upper arm) }.
 */
import type { Skeleton } from './skeleton.ts';

export const DEFAULT_SKELETON: Skeleton = ${JSON.stringify(skeleton, null, 1).replace(/\n\s*/g, ' ')};
`;
writeFileSync(resolve(root, 'src/kinematics/default-skeleton.ts'), text);
console.log(`src/kinematics/default-skeleton.ts: ${skeleton.joints.length} joints, ${skeleton.sites.length} sites`);
