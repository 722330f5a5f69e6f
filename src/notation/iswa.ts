import { ISWA_CATEGORIES, type IswaCategory, type IswaGroup } from '../../tables/iswa-categories.ts';
import { ISWA_VALIDITY } from '../../tables/iswa-validity.ts';

export const FIRST_BASE = 0x100;
export const LAST_BASE = 0x38b;

/** Bit masks per base (index base − 0x100): bit f set when fill f exists, bit r when rotation r does. */
const fillMask = new Uint8Array(LAST_BASE - FIRST_BASE + 1);
const rotationMask = new Uint16Array(LAST_BASE - FIRST_BASE + 1);
for (const [first, last, fills, rotations] of ISWA_VALIDITY) {
  let f = 0;
  for (const d of fills) f |= 1 << parseInt(d, 16);
  let r = 0;
  for (const d of rotations) r |= 1 << parseInt(d, 16);
  for (let b = first; b <= last; b++) {
    fillMask[b - FIRST_BASE] = f;
    rotationMask[b - FIRST_BASE] = r;
  }
}

export interface KeyParts {
  base: number;
  fill: number;
  rotation: number;
}

/** The symbol key grammar, one pattern per character: `S`, base 1xx–3xx (hex), fill 0–5, rotation 0–f. */
const KEY_GRAMMAR = [/S/, /[123]/, /[0-9a-f]/, /[0-9a-f]/, /[0-5]/, /[0-9a-f]/] as const;

/** How many leading characters of `text` follow the key grammar: 6 for a key, else where it breaks.
 * @example keyPrefixLength('S14c60') // → 4 (fill 6 is not a fill) */
export function keyPrefixLength(text: string): number {
  let i = 0;
  while (i < KEY_GRAMMAR.length && i < text.length && KEY_GRAMMAR[i]!.test(text[i]!)) i++;
  return i;
}

/** Splits a key without checking it is one of the valid ISWA symbols.
 * @example splitKey('S14c20') // → { base: 0x14c, fill: 2, rotation: 0 }
 * @example splitKey('S14c60') // → undefined (fill 6 is not a fill) */
export function splitKey(key: string): KeyParts | undefined {
  if (key.length !== KEY_GRAMMAR.length || keyPrefixLength(key) !== KEY_GRAMMAR.length) return undefined;
  return { base: parseInt(key.slice(1, 4), 16), fill: parseInt(key[4]!, 16), rotation: parseInt(key[5]!, 16) };
}

/** The key of a base, fill and rotation.
 * @example symbolKey(0x14c, 2, 0) // → 'S14c20' */
export function symbolKey(base: number, fill: number, rotation: number): string {
  return `S${base.toString(16)}${fill.toString(16)}${rotation.toString(16)}`;
}

/** Why a key is not one of the 37,811 ISWA 2010 symbols, or undefined when it is one.
 * @example keyProblem('S14c20') // → undefined
 * @example keyProblem('S2ff40') // → 'base S2ff has fills 0–3, not 4' */
export function keyProblem(key: string): string | undefined {
  const parts = splitKey(key);
  if (!parts) return `'${key}' is not a symbol key (S + base 100–38b + fill 0–5 + rotation 0–f)`;
  const { base, fill, rotation } = parts;
  if (base < FIRST_BASE || base > LAST_BASE) return `base S${base.toString(16)} is outside S100–S38b`;
  const i = base - FIRST_BASE;
  const name = `S${base.toString(16)}`;
  if (!(fillMask[i]! & (1 << fill))) return `base ${name} has fills ${describe(fillMask[i]!)}, not ${fill}`;
  if (!(rotationMask[i]! & (1 << rotation))) {
    return `base ${name} has rotations ${describe(rotationMask[i]!)}, not ${rotation.toString(16)}`;
  }
  return undefined;
}

/** The valid fills of a base (empty outside S100–S38b).
 * @example validFills(0x2ff) // → [0, 1, 2, 3] */
export function validFills(base: number): number[] {
  const mask = fillMask[base - FIRST_BASE] ?? 0;
  const fills: number[] = [];
  for (let f = 0; f < 6; f++) if (mask & (1 << f)) fills.push(f);
  return fills;
}

/** @example isValidKey('S38700') // → true */
export function isValidKey(key: string): boolean {
  return keyProblem(key) === undefined;
}

/** Lists the set bits of a mask as hex digits, contiguous runs as ranges: 0b1111 → '0–3'. */
function describe(mask: number): string {
  const digits: number[] = [];
  for (let b = 0; b < 16; b++) if (mask & (1 << b)) digits.push(b);
  const contiguous = digits.every((d, k) => d === digits[0]! + k);
  const hex = digits.map((d) => d.toString(16));
  return contiguous && hex.length > 2 ? `${hex[0]}–${hex.at(-1)}` : hex.join(',');
}

export interface Classification {
  category: IswaCategory;
  group: IswaGroup;
  /** ISWA category-group id, e.g. '01-05'. */
  iswa: string;
}

/** Category and group of a base symbol (undefined outside S100–S38b).
 * @example classify(0x14c) // → { category: 'hand', group: 'five-fingers', iswa: '01-05' }
 * @example classify(0x2ff) // → { category: 'head', group: 'head', iswa: '04-01' } */
export function classify(base: number): Classification | undefined {
  for (const [first, last, category, group, iswa] of ISWA_CATEGORIES) {
    if (base >= first && base <= last) return { category, group, iswa };
  }
  return undefined;
}
