// The public library API: the pure core (no DOM, no three.js). Readers, synthesis and MPEG-4 files.
export * from './notation/index.ts';
export * from './mpeg4/index.ts';
export { SYNTHESIS_DIAGNOSTICS, DICTIONARY_DIAGNOSTICS, type DiagnosticCode, type SynthesisDiagnosticCode, type DictionaryDiagnosticCode } from './diagnostic.ts';
export { synthesize, type SynthesisOptions } from './keyframes/synthesize.ts';
export { skeletonFromProfile, type AvatarProfile } from './avatar/profile.ts';
export type { Skeleton } from './kinematics/skeleton.ts';
export * from './export/index.ts';
