import type { Diagnostic } from '../diagnostic.ts';

/** One SignWriting symbol placed in a sign box. FSW coordinates: top-left corner of the symbol,
 * x to the right, y down, the sign box centred on (500, 500). */
export interface SignSymbol {
  /** ISWA key, e.g. 'S14c20' (base 0x14c, fill 2, rotation 0). */
  key: string;
  /** Base symbol number, 0x100–0x38b. */
  base: number;
  /** Fill 0–5. */
  fill: number;
  /** Rotation 0–15; 8–15 are the mirrored (flopped) forms. */
  rotation: number;
  x: number;
  y: number;
}

export type Lane = 'B' | 'L' | 'M' | 'R';

/** One sign box (or one punctuation mark, with lane 'M' and a single S38x symbol). */
export interface Sign {
  lane: Lane;
  /** Bottom-right corner of the sign box (FSW `M518x529` → [518, 529]). */
  max: [number, number];
  symbols: SignSymbol[];
  gloss?: string;
}


export interface ParseResult {
  signs: Sign[];
  diagnostics: Diagnostic[];
}
