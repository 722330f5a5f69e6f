export { BAP_COUNT, BAP_EXTENSION_COUNT, FAP_COUNT } from './clip.ts';
export type { ExpressionTrack, FbaClip, VisemeTrack } from './clip.ts';
export { createClip } from './create-clip.ts';
export { BAP_VERSION, decodeBap, encodeBap } from './bap-file.ts';
export { FAP_VERSION, decodeFap, encodeFap } from './fap-file.ts';
export type { Decoded, FbaFile } from './fba-file.ts';
export { FBA_DIAGNOSTICS, type FbaDiagnosticCode } from '../diagnostic.ts';
