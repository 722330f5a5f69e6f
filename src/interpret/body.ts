// Trunk and limb symbols (S36D–S37E) of one sign box → BAP key frames from tables/body-symbols.ts
// (expanded by ./body-variants.ts)
// (shoulder raise, torso lean, bend, twist, tilt from the hips). Several symbols merge as face symbols
// do (src/interpret/face.ts): the longest symbol sets the key-frame count, shorter ones hold their last
// key frame, a BAP driven by two symbols is taken from the later one with a note.
import type { SignSymbol } from '../notation/types.ts';
import { BODY_RANGE } from '../../tables/body-symbols.ts';
import { BODY_SYMBOLS, type BodySymbolRow } from './body-variants.ts';
import { mergeTracks, symbolTracks, type NotAnimated } from './face.ts';

export interface BodyResult {
  keyframes: { bap: Map<number, number> }[];
  notAnimated: NotAnimated[];
  notes: string[];
}

const ROWS: ReadonlyMap<number, BodySymbolRow> = new Map(BODY_SYMBOLS.map((r) => [r.base, r]));

export function isBodyBase(base: number): boolean {
  return base >= BODY_RANGE.first && base <= BODY_RANGE.last;
}

/** BAP key frames of the trunk and limb symbols of one sign; other symbols are ignored. */
export function bodyKeyframes(symbols: readonly SignSymbol[]): BodyResult {
  const { tracks, notAnimated, notes } = symbolTracks(symbols, isBodyBase, ROWS, 'body', (sym, frames) => ({ key: sym.key, fap: [], bap: [...frames] }));
  return { keyframes: mergeTracks(tracks, notes).map((k) => ({ bap: k.bap })), notAnimated, notes };
}
