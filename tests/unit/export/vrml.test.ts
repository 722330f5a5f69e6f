import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { exportVrml, linearKeys, withoutHeldKeys } from '../../../src/export/vrml.ts';
import { ExportError } from '../../../src/export/pose.ts';
import { avatarData } from '../../../src/export/avatar-data.ts';
import { JOINT_BAPS, jointRotation } from '../../../src/kinematics/bap-rotation.ts';
import { createClip } from '../../../src/mpeg4/create-clip.ts';
import { parseNotation } from '../../../src/notation/index.ts';
import { synthesize } from '../../../src/keyframes/synthesize.ts';
import { avatar } from '../avatar/helpers.ts';
import { deg, tinyAvatar, tinyClip } from './tiny.ts';
import { angle, interpolator, quatOf, triangles } from './wrl.ts';

const GOLDEN = 'tests/fixtures/export/tiny.wrl';

/** The source mesh's triangles in the reader's form (0.1 mm grid). */
function sourceTriangles(parts: { positions: Float32Array; indices: Uint32Array }[]): string[] {
  return parts.flatMap((p) => {
    const out: string[] = [];
    for (let t = 0; t < p.indices.length; t += 3) {
      out.push([0, 1, 2].map((c) => { const v = p.indices[t + c]!; return [0, 1, 2].map((k) => Number(p.positions[v * 3 + k]!.toFixed(4)).toFixed(4)).join(' '); }).join(' | '));
    }
    return out;
  });
}

describe('exportVrml on a hand-made avatar', () => {
  const wrl = exportVrml(tinyClip(), tinyAvatar());

  it('matches the golden file', () => {
    if (process.env.UPDATE_GOLDEN || !existsSync(GOLDEN)) writeFileSync(GOLDEN, wrl);
    expect(wrl).toBe(readFileSync(GOLDEN, 'utf8'));
  });

  it('is an H-Anim 1.1 world: the four PROTOs, hanim_ joints, segments and sites, a TouchSensor that starts one TimeSensor', () => {
    expect(wrl.startsWith('#VRML V2.0 utf8\n')).toBe(true);
    for (const proto of ['Humanoid', 'Joint', 'Segment', 'Site']) expect(wrl).toContain(`PROTO ${proto} [`);
    expect(wrl).toContain('DEF hanim_HumanoidRoot Joint {');
    expect(wrl).toContain('DEF hanim_l_elbow Joint {');
    expect(wrl).toContain('DEF hanim_l_index_distal_tip Site {');
    expect(wrl).toContain('ROUTE hanim_touch.touchTime TO hanim_clock.set_startTime');
    expect(wrl.match(/TimeSensor/g)).toHaveLength(1);
    // 3 frames at 10 fps: 0.2 s from the first frame to the last.
    expect(wrl).toContain('DEF hanim_clock TimeSensor { cycleInterval 0.2 loop FALSE }');
  });

  it('keys each animated joint with the clip\'s rotation (BAP → joint rotation) at every frame', () => {
    const clip = tinyClip();
    for (const joint of ['l_shoulder', 'l_elbow'] as const) {
      const interp = interpolator(wrl, `rot_${joint}`)!;
      expect(interp.key).toEqual([0, 0.5, 1]);
      interp.values.forEach((v, f) => {
        const expected = jointRotation(clip.bap, f * 186, JOINT_BAPS.get(joint)!);
        expect(angle(quatOf(v), expected)).toBeLessThan(1e-4);
      });
      expect(wrl).toContain(`ROUTE rot_${joint}.value_changed TO hanim_${joint}.set_rotation`);
    }
    expect(interpolator(wrl, 'rot_HumanoidRoot')).toBeNull(); // the root never turns
  });

  it('splits the mesh by dominant joint, every triangle once, seams closed at rest', () => {
    expect(triangles(wrl).sort()).toEqual(sourceTriangles(tinyAvatar().parts).sort());
    // The seam triangles (weights 0.5/0.5 on two corners, 1 on the third) go to the upper arm's joint
    // for the two touching the shoulder row, to the forearm's for the two touching the wrist row.
    const shoulder = /DEF hanim_l_shoulder_segment Segment \{[^]*?coordIndex \[ ([^\]]*) \]/.exec(wrl)![1]!;
    expect(shoulder.match(/-1/g)).toHaveLength(2);
  });

  it('keys only the face vertices that move (the bottom row and the triangles touching it)', () => {
    const face = interpolator(wrl, 'face_0')!;
    expect(face.values[0]).toHaveLength(4 * 3); // vertices 0–3 of the face quad strip, not 4 and 5
    // Frame 2: open_jaw 1000 MNS × 0.001 weight per unit → jawOpen 1 → bottom row 2 cm down.
    const bottomY = face.values[2]!.filter((_, i) => i % 3 === 1);
    expect(bottomY.sort()).toEqual([1.48, 1.48, 1.6, 1.6]);
    const all = exportVrml(tinyClip(), tinyAvatar(), { faceVertices: 'all' });
    expect(interpolator(all, 'face_0')!.values[0]).toHaveLength(6 * 3);
    expect(wrl).toContain('ROUTE face_0.value_changed TO face_coord_0.set_point');
  });

  it('drops the inner keys of held values, so the file plays the same with fewer keys', () => {
    expect(withoutHeldKeys(['0', '0.25', '0.5', '0.75', '1'], ['a', 'a', 'a', 'b', 'b'])).toEqual({ key: ['0', '0.5', '0.75', '1'], values: ['a', 'a', 'b', 'b'] });
    const clip = createClip(5, 10);
    clip.bapMask[31] = 1;
    [0, 0, 0, 45, 45].forEach((d, f) => (clip.bap[f * 186 + 31] = deg(d)));
    const rot = interpolator(exportVrml(clip, tinyAvatar()), 'rot_l_shoulder')!;
    expect(rot.key).toEqual([0, 0.5, 0.75, 1]);
  });

  it('keeps the seam keys linear interpolation needs: the ends of a straight run, the corner of a bend, every 64th frame', () => {
    const kept = (track: number[][], tolerance: number) => {
      const out: number[] = [];
      const keys = linearKeys(3, tolerance, (f) => out.push(f));
      track.forEach((p, f) => keys.add(f, Float32Array.from(p)));
      keys.end();
      return out;
    };
    // A point moving 1 mm per frame along x for 10 frames, then along y.
    const bend = Array.from({ length: 20 }, (_, f) => (f < 10 ? [f * 0.001, 0, 0] : [0.009, (f - 9) * 0.001, 0]));
    expect(kept(bend.slice(0, 10), 1e-4)).toEqual([0, 9]);
    expect(kept(bend, 1e-4)).toEqual([0, 9, 19]);
    // A loose tolerance (1 cm) cuts the corner: the straight line 0 → 19 misses frame 9 by 6.7 mm.
    expect(kept(bend, 0.01)).toEqual([0, 19]);
    expect(kept(Array.from({ length: 200 }, () => [0, 0, 0]), 1e-4)).toEqual([0, 64, 128, 192, 199]);
    expect(kept([[1, 2, 3]], 1e-4)).toEqual([0]);
  });

  it('refuses bad input with a message: empty clip, longer than an hour, a face on an avatar without one', () => {
    expect(() => exportVrml(createClip(0, 25), tinyAvatar())).toThrow(/empty/);
    expect(() => exportVrml(createClip(3601 * 25, 25), tinyAvatar())).toThrow(ExportError);
    expect(() => exportVrml(createClip(3601 * 25, 25), tinyAvatar())).toThrow(/longer than an hour/);
    expect(() => exportVrml(tinyClip(), tinyAvatar(false))).toThrow(/has no face/);
    const body = tinyClip();
    body.fapMask.fill(0);
    expect(exportVrml(body, tinyAvatar(false))).toContain('rot_l_shoulder');
  });
});

describe('exportVrml on ada', () => {
  it('keeps every triangle of the avatar once, and keys far fewer face vertices than the face has', async () => {
    const a = await avatar('ada');
    const { signs } = parseNotation('M540x540S15a00490x480S22a00500x520S30a00482x482');
    const clip = synthesize(signs);
    const data = avatarData(a);
    const wrl = exportVrml(clip, data);
    expect(triangles(wrl).length).toBe(sourceTriangles(data.parts).length);
    const keyed = (text: string) => [...text.matchAll(/DEF (face_\d+) CoordinateInterpolator/g)].reduce((n, m) => n + interpolator(text, m[1]!)!.values[0]!.length / 3, 0);
    const all = exportVrml(clip, data, { faceVertices: 'all' });
    expect(keyed(wrl)).toBeGreaterThan(0);
    expect(keyed(wrl)).toBeLessThan(keyed(all) / 2);
  });
});
