/**
 * What the scripts that compare this tree's synthesis with a baseline checkout's (arm-deviation.ts,
 * synthesis-exact.ts) start from: the baseline's synthesize, loaded from the checkout named on the
 * command line, and the SignPuddle ASL dictionary's signs (../shared/data), up to an optional limit.
 * Exits with the usage line (2) without a checkout, and says so (0) without the dictionary.
 */
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSpml } from '../src/notation/index.ts';
import type { synthesize } from '../src/keyframes/synthesize.ts';

export async function baselineAndDictionary(script: string) {
  const [baseRoot, limitArg] = process.argv.slice(2);
  const data = resolve(import.meta.dirname, '../../shared/data/sgn4.spml');
  if (!baseRoot || !existsSync(resolve(baseRoot, 'src/keyframes/synthesize.ts'))) {
    console.log(`usage: ${script} <baseline checkout> [sign limit]`);
    process.exit(2);
  }
  if (!existsSync(data)) {
    console.log(`no ${data}: nothing to check`);
    process.exit(0);
  }
  const base = (await import(resolve(baseRoot, 'src/keyframes/synthesize.ts'))) as { synthesize: typeof synthesize };
  const entries = parseSpml(readFileSync(data, 'utf8')).entries.flatMap((e) => (e.sign ? [{ id: e.id, sign: e.sign }] : [])).slice(0, Number(limitArg ?? Infinity));
  return { base, baseRoot, entries };
}
