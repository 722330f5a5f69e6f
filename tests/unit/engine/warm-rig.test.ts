// The Worker keeps its rig warm: every request brings a fresh structured clone of the avatar's
// skeleton, and synthesize caches its rig per skeleton object, so the handler must pass the first
// copy it saw of an equal skeleton (src/engine/handlers.ts warm()).
import { describe, expect, it, vi } from 'vitest';
import { DEFAULT_SKELETON } from '../../../src/kinematics/default-skeleton.ts';

const seen: unknown[] = [];
vi.mock('../../../src/keyframes/synthesize.ts', async (original) => {
  const real = await original<typeof import('../../../src/keyframes/synthesize.ts')>();
  return { ...real, synthesize: (signs: Parameters<typeof real.synthesize>[0], options?: Parameters<typeof real.synthesize>[1]) => (seen.push(options?.skeleton), real.synthesize(signs, options)) };
});
const { handle } = await import('../../../src/engine/handlers.ts');

describe('warm rig', () => {
  it('equal skeletons from separate requests reach synthesize as one object; another skeleton as its own', () => {
    const signs = handle({ id: 1, op: 'parse', input: 'M518x529S14c20481x471S27106503x489' });
    if (!signs.ok) throw new Error(signs.error);
    const parsed = signs.output as { signs: unknown[] };
    const request = (skeleton: unknown, id: number) => handle({ id, op: 'synthesize', input: structuredClone({ signs: parsed.signs, options: { skeleton } }) });
    const taller = structuredClone(DEFAULT_SKELETON);
    taller.joints[1]!.center = [taller.joints[1]!.center[0], taller.joints[1]!.center[1] + 0.05, taller.joints[1]!.center[2]];
    for (const [i, skeleton] of [DEFAULT_SKELETON, DEFAULT_SKELETON, taller, DEFAULT_SKELETON].entries()) expect(request(skeleton, i + 2).ok).toBe(true);
    expect(seen).toHaveLength(4);
    expect(seen[1]).toBe(seen[0]);
    expect(seen[3]).toBe(seen[0]);
    expect(seen[2]).not.toBe(seen[0]);
    expect(seen[2]).toEqual(taller);
  });
});
