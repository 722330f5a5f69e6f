// The binding report: what the profile names that the scene lacks is listed, not skipped silently.
// Each avatar's glb is read, then a joint node renamed, a site node and a morph target removed, an
// eyeball renamed and an extra bone added; the report names each, and the untouched avatar's is empty
// but for the spine and foot joints our avatars fold on purpose.
import { describe, expect, it } from 'vitest';
import { Bone, type Mesh } from 'three';
import { bindScene, parseGlb } from '../../../src/avatar/load.ts';
import { fapMorphs } from '../../../src/avatar/fap-morphs.ts';
import { AVATARS, avatar, glbBytes, profileOf } from './helpers.ts';

describe.each(AVATARS)('%s', (name) => {
  it('binds everything the profile names: nothing missing, only the joints it folds on purpose', async () => {
    const { report } = await avatar(name);
    expect(report.missingJoints).toEqual([]);
    expect(report.missingSites).toEqual([]);
    expect(report.missingMorphs).toEqual([]);
    expect(report.missingFapJoints).toEqual([]);
    expect(report.unmappedBones).toEqual([]);
    // ada and ben have the lumbar, thoracic and cervical joints every other one, and no tarsal joints.
    expect(report.folded).toEqual(expect.arrayContaining(['vl4', 'vt12', 'vc6', 'l_subtalar', 'r_midtarsal']));
    expect(report.folded).not.toContain('l_index3');
    expect(report.dropped).toEqual(['l_metatarsal', 'r_metatarsal']);
  });

  it('names a renamed joint, a removed site, a removed morph target, an unbound eyeball and an extra bone', async () => {
    const profile = profileOf(name);
    const { scene } = await parseGlb(glbBytes(name));
    const index3 = profile.joints.find((j) => j.hanim11 === 'l_index3')!;
    const eye = profile.joints.find((j) => j.hanim11 === 'l_eyeball_joint')!;
    const palm = profile.sites.find((s) => s.name === 'r_palm')!;
    scene.getObjectByName(index3.node)!.name = 'renamed_index3';
    scene.getObjectByName(eye.node)!.name = 'renamed_eye';
    const palmNode = scene.getObjectByName(palm.node)!;
    palmNode.parent!.remove(palmNode);
    const morph = fapMorphs(profile).names[0]!;
    scene.traverse((o) => {
      const m = o as Mesh;
      if (m.isMesh && m.morphTargetDictionary) delete m.morphTargetDictionary[morph];
    });
    const extra = new Bone();
    extra.name = 'extra_bone';
    scene.add(extra);

    const { report } = bindScene(scene, profile);
    // In profile order.
    expect(report.missingJoints).toEqual(profile.joints.filter((j) => j === index3 || j === eye).map((j) => ({ joint: j.name, node: j.node })));
    expect(report.missingSites).toEqual([{ site: 'r_palm', node: palm.node }]);
    expect(report.missingMorphs).toEqual([morph]);
    // FAP 23 (yaw) and 25 (pitch) turn the left eyeball.
    expect(report.missingFapJoints).toEqual([
      { fap: 23, joint: 'l_eyeball_joint' },
      { fap: 25, joint: 'l_eyeball_joint' },
    ]);
    expect(report.folded).toContain('l_index3');
    expect(report.unmappedBones).toContain('extra_bone');
  });
});
