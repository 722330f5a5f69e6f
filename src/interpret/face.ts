// Head and face symbols (S2FF–S36C) of one sign box → FAP key frames (plus head/neck BAP key frames),
// the paper's §2.3: each symbol's key frames come from a predefined lookup table
// (tables/face-symbols.ts, expanded by ./face-variants.ts); several symbols driving different FAPs are merged into the same key frames.
//
// Merging rules:
// - key frame i of the result takes key frame i of every symbol; a symbol with fewer key frames holds its
//   last one (the longest symbol sets the count, the others are stretched by holding);
// - a parameter driven by two symbols is taken from the later symbol in the sign (for all its key
//   frames), and a note says so;
// - a parameter a symbol leaves out of some key frame holds its previous value in that symbol (0 before
//   its first appearance);
// - unidirectional FAPs (open_jaw, thrust_jaw, lift cheeks, tongue roll) are clamped to ≥ 0.
import type { SignSymbol } from '../notation/types.ts';
import { FACE_RANGE, type ParamFrame } from '../../tables/face-symbols.ts';
import { FACE_SYMBOLS, FAP_SIDE, type FaceSymbolRow } from './face-variants.ts';
import { variantKey } from './symbol-variants.ts';
import { FAPS } from '../../tables/fap.ts';

export interface ParamKeyframe {
  fap: Map<number, number>;
  bap: Map<number, number>;
}

export interface NotAnimated {
  /** The symbol's key, e.g. 'S2ff00'. */
  key: string;
  reason: string;
}

export interface FaceResult {
  keyframes: ParamKeyframe[];
  notAnimated: NotAnimated[];
  /** Merging remarks: which symbol overrode which parameter, fallbacks for undefined fills/rotations. */
  notes: string[];
}

const ROWS: ReadonlyMap<number, FaceSymbolRow> = new Map(FACE_SYMBOLS.map((r) => [r.base, r]));
const UNI_FAPS: ReadonlySet<number> = new Set(FAPS.filter((f) => f.direction === 'uni').map((f) => f.id));

/** Approximate half width of a small face-part glyph (one eye, one cheek) and of the head circle, FSW px. */
const PART_HALF_WIDTH = 8;
const HEAD_HALF_WIDTH = 18;

export function isFaceBase(base: number): boolean {
  return base >= FACE_RANGE.first && base <= FACE_RANGE.last;
}

/** One symbol's key frames, as sparse FAP and BAP maps. */
export interface Track {
  key: string;
  fap: ParamFrame[];
  bap: ParamFrame[];
}

/**
 * Which side a one-sided glyph without head circle stands for: right of the face centre = the signer's
 * right (page right = signer's right). Face centre: a head circle S2FF in the same sign, else the sign
 * box centre x = 500.
 */
function sideFromPosition(sym: SignSymbol, all: readonly SignSymbol[]): 'l' | 'r' {
  const head = all.find((s) => s.base === 0x2ff);
  const centre = head ? head.x + HEAD_HALF_WIDTH : 500;
  return sym.x + PART_HALF_WIDTH >= centre ? 'r' : 'l';
}

function keepSide(frame: ParamFrame, side: 'l' | 'r'): ParamFrame {
  const out: Record<number, number> = {};
  for (const [k, v] of Object.entries(frame)) {
    const s = FAP_SIDE.get(Number(k));
    if (s === undefined || s === side) out[Number(k)] = v;
  }
  return out;
}

/**
 * Merge per-symbol tracks into key frames (see the rules at the top). `kind` names the parameter family
 * in notes ('FAP' or 'BAP').
 */
export function mergeTracks(tracks: readonly Track[], notes: string[]): ParamKeyframe[] {
  const n = tracks.reduce((m, t) => Math.max(m, t.fap.length, t.bap.length), 0);
  const merged: ParamKeyframe[] = Array.from({ length: n }, () => ({ fap: new Map<number, number>(), bap: new Map<number, number>() }));
  for (const family of ['fap', 'bap'] as const) {
    // owner: parameter id → index of the last track driving it
    const owner = new Map<number, number>();
    tracks.forEach((t, ti) => {
      const ids = new Set<number>();
      for (const f of t[family]) for (const id of Object.keys(f)) ids.add(Number(id));
      for (const id of ids) {
        const prev = owner.get(id);
        if (prev !== undefined && prev !== ti) {
          const p = tracks[prev];
          notes.push(`${t.key} overrides ${family.toUpperCase()} ${id} of ${p ? p.key : '?'} (both drive it; the later symbol wins)`);
        }
        owner.set(id, ti);
      }
    });
    for (const [id, ti] of owner) {
      const frames = tracks[ti]?.[family] ?? [];
      let held = 0;
      for (let i = 0; i < n; i++) {
        const f = frames[Math.min(i, frames.length - 1)];
        const v = f?.[id];
        if (v !== undefined) held = v;
        const out = family === 'fap' && UNI_FAPS.has(id) ? Math.max(0, held) : held;
        merged[i]?.[family].set(id, out);
      }
    }
  }
  return merged;
}

/** Face or body rows by base, each with its fill × rotation variants. */
type SymbolRows<V> = ReadonlyMap<number, { readonly status: string; readonly reading: string; readonly variants: ReadonlyMap<number, V> }>;

/**
 * The variant a symbol reads in its row (`rows` keyed by base) for its fill and rotation, shared by
 * the face and body readers. A base without a row, a not-animated row, or no variant at all goes to
 * notAnimated; a fill and rotation the row lacks falls back to fill 0 rotation 0, with a note.
 */
function symbolVariant<V>(
  sym: SignSymbol,
  rows: SymbolRows<V>,
  table: 'face' | 'body',
  notAnimated: NotAnimated[],
  notes: string[],
): V | undefined {
  const row = rows.get(sym.base);
  if (!row) {
    notAnimated.push({ key: sym.key, reason: `base not in the ${table} table` });
    return undefined;
  }
  if (row.status === 'not-animated') {
    notAnimated.push({ key: sym.key, reason: row.reading });
    return undefined;
  }
  let variant = row.variants.get(variantKey(sym.fill, sym.rotation));
  if (!variant) {
    variant = row.variants.get(variantKey(0, 0));
    notes.push(`${sym.key}: fill ${sym.fill} rotation ${sym.rotation} not in the table, read as fill 0 rotation 0`);
  }
  if (!variant) notAnimated.push({ key: sym.key, reason: 'no table entry for this fill and rotation' });
  return variant;
}

/** The tracks of the symbols of one sign that `isBase` takes, each made by `track` from the variant
 * its row (symbolVariant) gives it; shared by the face and body readers. */
export function symbolTracks<V>(
  symbols: readonly SignSymbol[],
  isBase: (base: number) => boolean,
  rows: SymbolRows<V>,
  table: 'face' | 'body',
  track: (sym: SignSymbol, variant: V) => Track,
): { tracks: Track[]; notAnimated: NotAnimated[]; notes: string[] } {
  const notAnimated: NotAnimated[] = [];
  const notes: string[] = [];
  const tracks: Track[] = [];
  for (const sym of symbols) {
    if (!isBase(sym.base)) continue;
    const variant = symbolVariant(sym, rows, table, notAnimated, notes);
    if (variant) tracks.push(track(sym, variant));
  }
  return { tracks, notAnimated, notes };
}

/** FAP (and head BAP) key frames of the head and face symbols of one sign; other symbols are ignored. */
export function faceKeyframes(symbols: readonly SignSymbol[]): FaceResult {
  const { tracks, notAnimated, notes } = symbolTracks(symbols, isFaceBase, ROWS, 'face', (sym, variant) => {
    let fap = variant.frames.map((f) => f.fap);
    if (variant.side === 'position') {
      const side = sideFromPosition(sym, symbols);
      fap = fap.map((f) => keepSide(f, side));
    }
    const bap = variant.frames.flatMap((f) => (f.bap ? [f.bap] : []));
    return { key: sym.key, fap: fap.some((f) => Object.keys(f).length > 0) ? fap : [], bap };
  });
  return { keyframes: mergeTracks(tracks, notes), notAnimated, notes };
}
