import type { Diagnostic } from '../diagnostic.ts';

/** Number of normative MPEG-4 Body Animation Parameters (ids 1–186). */
export const BAP_COUNT = 186;
/** Number of optional extension BAPs (ids 187–296) a file may carry. */
export const BAP_EXTENSION_COUNT = 110;
/** Number of MPEG-4 Face Animation Parameters (ids 1–68). */
export const FAP_COUNT = 68;

/** FAP 1 per frame: two visemes and their blend (MPEG-4 viseme_select1, viseme_select2,
 * viseme_blend, viseme_def), -1 in viseme_select1 where a frame sends none. Stride 4. */
export type VisemeTrack = Int32Array;
/** FAP 2 per frame: expression_select1, expression_intensity1, expression_select2,
 * expression_intensity2, init_face, expression_def; -1 in expression_select1 where a frame
 * sends none. Stride 6. */
export type ExpressionTrack = Int32Array;

/**
 * An MPEG-4 Face and Body Animation clip: the canonical output of synthesis.
 * Flat typed arrays, row per frame, so the buffers transfer between Worker and page without copying.
 */
export interface FbaClip {
  /** Frames per second. */
  frameRate: number;
  frameCount: number;
  /** frameCount × 186; BAP id i at column i−1; MPEG-4 units (1e-5 rad; 181–183 in mm). */
  bap: Int32Array;
  /** 186 entries: 1 where the clip drives that BAP. */
  bapMask: Uint8Array;
  /** frameCount × 110: extension BAPs 187–296 (id i at column i−187), when a file carried them.
   * They have no normative meaning; kept so a read file writes back unchanged. */
  bapExt?: Int32Array;
  /** 110 entries: 1 where the clip drives that extension BAP. */
  bapExtMask?: Uint8Array;
  /** frameCount × 68; FAP id i at column i−1 in FAPU; columns 0–1 unused (see visemes/expressions). */
  fap: Int32Array;
  /** 68 entries: 1 where the clip drives that FAP (entries 0–1: FAP 1 and 2 are used). */
  fapMask: Uint8Array;
  visemes?: VisemeTrack;
  expressions?: ExpressionTrack;
  /** Frames [start, end) of each sign (index into the input signs), transitions excluded. */
  spans: { sign: number; start: number; end: number }[];
  diagnostics: Diagnostic[];
}
