// restLandmarks' top of the head: read off the bind positions when skinning moves nothing, else by
// skinning every vertex — always bit for bit what three's precise Box3 of the drawn meshes gives.
import { Box3 } from 'three';
import { afterEach, describe, expect, it } from 'vitest';
import { restLandmarks } from '../../../src/player/stage.ts';
import { AVATARS, avatar, pose } from '../avatar/helpers.ts';

describe('restLandmarks top', () => {
  afterEach(async () => {
    for (const name of AVATARS) (await avatar(name)).reset();
  });

  for (const name of AVATARS) {
    it(`${name}: at rest, the top of the drawn meshes`, async () => {
      const a = await avatar(name);
      a.reset();
      const precise = new Box3().setFromObject(a.scene, true).max.y;
      expect(restLandmarks(a).top).toBe(precise);
    });

    it(`${name}: posed (an arm raised over the head), the skinned meshes' top`, async () => {
      const a = await avatar(name);
      a.applyFrame(pose({ r_shoulder_flexion: 180 }), 0);
      const precise = new Box3().setFromObject(a.scene, true).max.y;
      const rest = new Box3();
      a.reset();
      rest.setFromObject(a.scene, true);
      a.applyFrame(pose({ r_shoulder_flexion: 180 }), 0);
      expect(precise - rest.max.y).toBeGreaterThan(0.1); // the hand is above the head
      expect(restLandmarks(a).top).toBe(precise);
    });
  }
});
