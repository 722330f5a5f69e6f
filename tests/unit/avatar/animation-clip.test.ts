// fbaAnimationClip: an AnimationMixer playing the adapter's clip on a second copy of the avatar shows
// the pose Avatar.applyFrame shows (every bound node's rotation and position, every morph
// influence) at each frame's time; a mis-named or time-shifted track is caught by the same check.
import { describe, expect, it } from 'vitest';
import { AnimationClip, AnimationMixer, InterpolateDiscrete, LoopOnce, type KeyframeTrack, type Mesh, type Object3D } from 'three';
import { fbaAnimationClip } from '../../../src/avatar/animation-clip.ts';
import type { Avatar } from '../../../src/avatar/binding.ts';
import { loadAvatar } from '../../../src/avatar/load.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import type { FbaClip } from '../../../src/mpeg4/clip.ts';
import { parseNotation } from '../../../src/notation/parse.ts';
import { AVATARS, avatar, glbBytes, profileOf, type AvatarName } from './helpers.ts';

/** Two signs: a hand moving and brushing (S14c20, S27106), and one with the mouth and eyebrows. */
const TEXT = 'M518x529S14c20481x471S27106503x489 M525x535S2ff00482x483S33b00482x483S30c00482x483S15a40495x480';

/** The synthesized clip, with the HumanoidRoot moved (BAPs 181–183, mm) so the position track is exercised. */
function signingClip(): FbaClip {
  const clip = synthesize(parseNotation(TEXT).signs);
  for (let c = 180; c < 183; c++) {
    clip.bapMask[c] = 1;
    for (let f = 0; f < clip.frameCount; f++) clip.bap[f * 186 + c] = Math.round(40 * Math.sin(f / 7 + c));
  }
  return clip;
}

interface State {
  quaternions: number[][];
  positions: number[][];
  morphs: number[];
}

function state(a: Avatar): State {
  const nodes = a.profile.joints.map((j) => a.scene.getObjectByName(j.node)).filter((n): n is Object3D => !!n);
  const morphs: number[] = [];
  a.scene.traverse((o) => {
    const m = o as Mesh;
    if (m.isMesh && m.morphTargetInfluences) morphs.push(...m.morphTargetInfluences);
  });
  return { quaternions: nodes.map((n) => n.quaternion.toArray()), positions: nodes.map((n) => n.position.toArray()), morphs };
}

function maxDifference(x: State, y: State): number {
  let d = 0;
  const each = (p: number[], q: number[]) => p.forEach((v, i) => (d = Math.max(d, Math.abs(v - q[i]!))));
  // q and −q are the same rotation: slerp between keys whose dot product is negative may give either.
  x.quaternions.forEach((q, i) => {
    const p = y.quaternions[i]!;
    each(q[0]! * p[0]! + q[1]! * p[1]! + q[2]! * p[2]! + q[3]! * p[3]! < 0 ? q.map((v) => -v) : q, p);
  });
  x.positions.forEach((p, i) => each(p, y.positions[i]!));
  each(x.morphs, y.morphs);
  return d;
}

/** The largest difference over every frame f between the mixer playing `animation` on `mixed` at
 * (f + within) / frameRate seconds and the binding posing frame f. */
function worstFrame(bound: Avatar, mixed: Avatar, clip: FbaClip, animation: AnimationClip, within = 0): { difference: number; morphMax: number } {
  const mixer = new AnimationMixer(mixed.scene);
  const action = mixer.clipAction(animation);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  let difference = 0;
  let morphMax = 0;
  for (let f = 0; f < clip.frameCount; f++) {
    mixer.setTime((f + within) / clip.frameRate);
    bound.applyFrame(clip, f);
    const b = state(bound);
    difference = Math.max(difference, maxDifference(state(mixed), b));
    morphMax = Math.max(morphMax, ...b.morphs);
  }
  mixer.stopAllAction();
  mixer.uncacheRoot(mixed.scene);
  bound.reset();
  mixed.reset();
  return { difference, morphMax };
}

const withTracks = (animation: AnimationClip, tracks: KeyframeTrack[]) => new AnimationClip(animation.name, -1, tracks);

/** The bound avatar at rest, a second copy for the mixer, the signing clip and its adapted AnimationClip. */
async function adapted(name: AvatarName) {
  const bound = await avatar(name);
  const mixed = await loadAvatar(glbBytes(name), profileOf(name));
  const clip = signingClip();
  bound.reset();
  return { bound, mixed, clip, animation: fbaAnimationClip(bound, clip) };
}

describe.each(AVATARS)('%s', (name) => {
  it('an AnimationMixer playing the adapted clip gives the binding’s bone quaternions, root position and morph weights at every frame', async () => {
    const { bound, mixed, clip, animation } = await adapted(name);
    expect(animation.tracks.some((t) => t.name.endsWith('.position'))).toBe(true);
    expect(animation.tracks.filter((t) => t.name.includes('.morphTargetInfluences[')).length).toBeGreaterThan(0);
    const { difference, morphMax } = worstFrame(bound, mixed, clip, animation);
    expect(difference).toBeLessThan(1e-6);
    expect(morphMax).toBeGreaterThan(0.05); // the face really moves in this clip

    // Discrete keys: the player's behaviour, frame f held until the next, so half way through it too.
    const discrete = fbaAnimationClip(bound, clip, { interpolation: InterpolateDiscrete });
    expect(worstFrame(bound, mixed, clip, discrete, 0.5).difference).toBeLessThan(1e-6);
    expect(worstFrame(bound, mixed, clip, animation, 0.5).difference).toBeGreaterThan(1e-3); // linear keys blend there
  });

  it('the check catches a track naming the wrong bone, a shifted track and a wrong morph', async () => {
    const { bound, mixed, clip, animation } = await adapted(name);
    const elbow = (side: 'l' | 'r') => `${profileOf(name).joints.find((j) => j.hanim11 === `${side}_elbow`)!.node}.quaternion`;

    const swapped = animation.tracks.map((t) => {
      const c = t.clone();
      if (t.name === elbow('l')) c.name = elbow('r');
      else if (t.name === elbow('r')) c.name = elbow('l');
      return c;
    });
    expect(worstFrame(bound, mixed, clip, withTracks(animation, swapped)).difference).toBeGreaterThan(1e-3);

    const shifted = animation.tracks.map((t) => (t.name === elbow('r') ? t.clone().shift(1 / clip.frameRate) : t.clone()));
    expect(worstFrame(bound, mixed, clip, withTracks(animation, shifted)).difference).toBeGreaterThan(1e-3);

    const morphTracks = animation.tracks.filter((t) => t.name.includes('.morphTargetInfluences['));
    const moving = morphTracks.find((t) => Math.max(...t.values) > 0.05)!;
    const still = morphTracks.find((t) => t.name.split('[')[0] === moving.name.split('[')[0] && Math.max(...t.values) === 0)!;
    const misnamedMorph = animation.tracks.filter((t) => t !== moving).map((t) => t.clone());
    misnamedMorph.push(Object.assign(moving.clone(), { name: still.name }));
    misnamedMorph.splice(misnamedMorph.findIndex((t) => t.name === still.name), 1);
    expect(worstFrame(bound, mixed, clip, withTracks(animation, misnamedMorph)).difference).toBeGreaterThan(0.05);
  });
});
