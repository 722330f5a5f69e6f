import type { Diagnostic } from '../diagnostic.ts';
import type { FbaClip } from './clip.ts';

/** A decoded .bap or .fap file: its header fields and the clip it holds. */
export interface FbaFile {
  /** Version as written, e.g. '3.1' or '2.1'. For BAP 3.2 the values are kept in the file's unit. */
  version: string;
  /** Name from the header (may be empty). */
  name: string;
  /** The frames; `clip.diagnostics` is the same array as the decode's diagnostics. */
  clip: FbaClip;
}

/** What readers of user text return: a value, always, and located diagnostics. */
export interface Decoded<T> {
  value: T;
  diagnostics: Diagnostic[];
}
