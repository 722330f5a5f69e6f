import { readFileSync } from 'node:fs';
import { expect, it } from 'vitest';
import { skeletonFromProfile, type AvatarProfile } from '../../../src/avatar/profile.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

it('the default skeleton is the bundled avatar ada\'s (rerun scripts/default-skeleton.ts after an avatar build)', () => {
  const profile = JSON.parse(readFileSync('public/avatars/ada.json', 'utf8')) as AvatarProfile;
  // Compared as JSON, the form the table is written in (so −0 reads as 0).
  expect(DEFAULT_SKELETON).toEqual(JSON.parse(JSON.stringify(skeletonFromProfile(profile))));
});
