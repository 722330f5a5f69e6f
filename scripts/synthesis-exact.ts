/**
 * Whether this tree synthesizes exactly what a baseline checkout does, over the whole SignPuddle ASL
 * dictionary (../shared/data): every sign alone (slerp transitions), every `linearEvery`-th sign
 * alone with linear transitions, and runs of three dictionary signs as one sentence (one in
 * `sentenceEvery`), also as fingerspelled letters: frame counts, spans, diagnostics and every BAP
 * and FAP value and mask value compared exactly (Int32 for Int32). The check for a change meant to make synthesis faster without
 * changing its output; prints the differences found (and exits 1), not a test.
 *
 *   npx tsx scripts/synthesis-exact.ts /path/to/baseline-checkout [sign limit]
 */
import { baselineAndDictionary } from './baseline-checkout.ts';
import { synthesize, type SynthesisOptions } from '../src/keyframes/synthesize.ts';
import type { FbaClip } from '../src/mpeg4/clip.ts';
import type { Sign } from '../src/notation/types.ts';

const { base, baseRoot, entries } = await baselineAndDictionary('synthesis-exact.ts');
const linearEvery = 5;
const sentenceEvery = 50;

/** The first difference between two clips, or undefined when they are the same. */
function difference(a: FbaClip, b: FbaClip): string | undefined {
  if (a.frameCount !== b.frameCount) return `frames ${a.frameCount} → ${b.frameCount}`;
  for (const key of ['bap', 'fap', 'bapMask', 'fapMask'] as const) {
    const x = a[key];
    const y = b[key];
    if (x.length !== y.length) return `${key} length ${x.length} → ${y.length}`;
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return `${key}[${i}] ${x[i]} → ${y[i]}`;
  }
  const was = JSON.stringify([a.spans, a.diagnostics, a.frameRate]);
  const now = JSON.stringify([b.spans, b.diagnostics, b.frameRate]);
  return was === now ? undefined : `spans/diagnostics ${was.slice(0, 200)} → ${now.slice(0, 200)}`;
}

let clips = 0;
let values = 0;
const differences: string[] = [];
const check = (label: string, signs: readonly Sign[], options?: SynthesisOptions) => {
  const was = base.synthesize(signs, options);
  const now = synthesize(signs, options);
  clips++;
  values += was.bap.length + was.fap.length;
  const d = difference(was, now);
  if (d) differences.push(`${label}: ${d}`);
};
entries.forEach(({ id, sign }, i) => {
  check(`sign ${id}`, [sign]);
  if (i % linearEvery === 0) check(`sign ${id} (linear)`, [sign], { interpolation: 'linear' });
  if (i % sentenceEvery === 0 && i + 2 < entries.length) {
    const run = [sign, entries[i + 1]!.sign, entries[i + 2]!.sign];
    check(`signs ${id}…${entries[i + 2]!.id}`, run);
    // The same run fingerspelled: each sign made at the spelling place, held 12 frames.
    check(`signs ${id}…${entries[i + 2]!.id} (letters)`, run, { roles: ['letter', 'letter', 'letter'], holds: [12, 12, 12] });
  }
});
console.log(`${entries.length} signs: ${clips} clips, ${values} BAP and FAP values compared with ${baseRoot}; ${differences.length} clips differ`);
for (const d of differences.slice(0, 20)) console.log(`  ${d}`);
process.exit(differences.length === 0 ? 0 : 1);
