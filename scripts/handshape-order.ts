/**
 * Writes tables/handshape-order.ts: the hand shapes (base and side) that the SignPuddle ASL
 * dictionary's signs ask synthesis to fit, most signs first — the order in which the engine's Worker
 * fits them in its idle time (src/engine/warm-up.ts). A sign counts once per shape and side, its
 * hands read as synthesis reads them (interpretSign on the default skeleton's landmarks; a hand's
 * later shapes count too).
 *
 *   npx tsx scripts/handshape-order.ts            (reads ../shared/data/sgn4.spml)
 *
 * tests/unit/engine/handshape-order.test.ts checks the table against the dictionary.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseSpml, type Sign } from '../src/notation/index.ts';
import { interpretSign } from '../src/interpret/interpret.ts';
import { landmarks } from '../src/interpret/space.ts';
import type { HandPlan } from '../src/interpret/plan.ts';
import { DEFAULT_SKELETON } from '../src/kinematics/default-skeleton.ts';

export interface ShapeCount {
  base: number;
  side: 'r' | 'l';
  /** Signs that use it. */
  n: number;
}

/** The shapes and sides these signs use, most signs first; ties by base, then right before left. */
export function handshapeOrder(signs: readonly Sign[]): ShapeCount[] {
  const body = landmarks(DEFAULT_SKELETON);
  const counts = new Map<string, number>();
  for (const sign of signs) {
    const plan = interpretSign(sign, body);
    const here = new Set<string>();
    for (const hand of Object.values(plan.hands) as HandPlan[]) for (const shape of [hand, ...hand.then]) here.add(`${shape.base} ${hand.side}`);
    for (const key of here) counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  return [...counts]
    .map(([key, n]) => ({ base: Number(key.split(' ')[0]), side: key.split(' ')[1] as 'r' | 'l', n }))
    .sort((a, b) => b.n - a.n || a.base - b.base || (a.side === 'r' ? -1 : 1));
}

/** The signs of a SignPuddle SPML file. */
export const spmlSigns = (text: string): Sign[] => parseSpml(text).entries.flatMap((e) => (e.sign ? [e.sign] : []));

function write(): void {
  const entries = spmlSigns(readFileSync(resolve(import.meta.dirname, '../../shared/data/sgn4.spml'), 'utf8'));
  const rows = handshapeOrder(entries);
  const lines = [];
  for (let i = 0; i < rows.length; i += 8) lines.push(`  ${rows.slice(i, i + 8).map((r) => `[0x${r.base.toString(16)}, '${r.side}', ${r.n}]`).join(', ')},`);
  writeFileSync(
    resolve(import.meta.dirname, '../tables/handshape-order.ts'),
    `/**
 * The hand shapes the engine's Worker fits to the avatar in its idle time, in this order
 * (src/engine/warm-up.ts): every base and side the SignPuddle ASL dictionary's signs use, the one
 * used by the most signs first.
 *
 * Source: sgn4.spml (SignPuddle ASL, ${entries.length} signs), counted by scripts/handshape-order.ts (do not edit by
 * hand): a sign counts once per shape and side, its hands read as synthesis reads them.
 *
 * Row: the base (S100–S204), the side, the number of signs that use it (units: signs).
 */
export const HANDSHAPE_ORDER: readonly (readonly [base: number, side: 'r' | 'l', signs: number])[] = [
${lines.join('\n')}
];
`,
  );
  console.log(`${rows.length} shapes and sides from ${entries.length} signs`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) write();
