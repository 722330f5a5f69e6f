// The one walk up a joint's parents (upTheChain), by name and by skeleton index, and what is built on
// it: isBelow, ancestry.
import { describe, expect, it } from 'vitest';
import { ancestry, chainDepth, isBelow, jointParent, upTheChain, type Skeleton } from '../../../src/kinematics/skeleton.ts';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

const s = DEFAULT_SKELETON;
const at = (name: string) => s.joints.findIndex((j) => j.name === name);
// A small tree: 0 root; 1, 2 its children; 3 under 1; 4 under 3.
const tree: Skeleton = { joints: [-1, 0, 0, 1, 3].map((parent, i) => ({ name: `j${i}` as Skeleton['joints'][0]['name'], parent, center: [0, 0, 0] })), sites: [] };

describe('upTheChain', () => {
  it('by index: reaches the root, index 0', () => {
    expect(upTheChain(4, jointParent(tree), (i) => i === 0)).toBe(0);
    expect(upTheChain(4, jointParent(tree), (i) => i === 2)).toBeNull();
    const seen: number[] = [];
    upTheChain(4, jointParent(tree), (i) => (seen.push(i), false));
    expect(seen).toEqual([4, 3, 1, 0]);
  });

  it("by name: nearest first, and '' or null ends the walk", () => {
    const parent: Record<string, string | null> = { c: 'b', b: 'a', a: null, d: '' };
    const seen: string[] = [];
    expect(upTheChain<string>('c', (n) => parent[n], (n) => (seen.push(n), n === 'a'))).toBe('a');
    expect(seen).toEqual(['c', 'b', 'a']);
    expect(upTheChain<string>('d', (n) => parent[n], (n) => n === '')).toBeNull();
    expect(upTheChain<string>('', (n) => parent[n], () => true)).toBeNull();
    expect(chainDepth('c', (n) => parent[n])).toBe(3);
  });
});

describe('isBelow', () => {
  it('a finger is below its wrist and the root; a joint is not below itself, nor below another branch', () => {
    expect(isBelow(s, at('r_index3'), at('r_wrist'))).toBe(true);
    expect(isBelow(s, at('r_index3'), 0)).toBe(true);
    expect(isBelow(s, at('r_wrist'), at('r_wrist'))).toBe(false);
    expect(isBelow(s, at('r_wrist'), at('r_index3'))).toBe(false);
    expect(isBelow(s, at('l_index3'), at('r_wrist'))).toBe(false);
    expect(isBelow(tree, 4, 1)).toBe(true);
    expect(isBelow(tree, 2, 1)).toBe(false);
  });
});

describe('ancestry', () => {
  it('the joints and all their ancestors, once each, parents first', () => {
    expect(ancestry(tree, [4])).toEqual([0, 1, 3, 4]);
    expect(ancestry(tree, [4, 2, 3])).toEqual([0, 1, 2, 3, 4]);
    const arm = ancestry(s, [at('r_wrist')]);
    expect(arm[0]).toBe(0);
    expect(arm.at(-1)).toBe(at('r_wrist'));
    for (const j of arm.slice(1)) expect(arm).toContain(s.joints[j]!.parent);
    expect(arm).toContain(at('r_shoulder'));
    expect(arm).not.toContain(at('l_shoulder'));
  });
});
