// The operations the engine offers, as plain functions over plain data. The Worker runs them off the
// main thread; the client runs the same functions in-thread when no Worker can start.
import { parseNotation } from '../notation/index.ts';
import { synthesize, type SynthesisOptions } from '../keyframes/synthesize.ts';
import type { Sign } from '../notation/types.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { AvatarData } from '../export/avatar-data.ts';
import { exportFile, type FileFormatName } from '../export/formats.ts';
import type { OnProgress } from '../export/pose.ts';
import type { Skeleton } from '../kinematics/skeleton.ts';
import { DEFAULT_SKELETON } from '../kinematics/default-skeleton.ts';

/** Avatars' skeletons seen, by their content (JSON, ~18 kB for ada; 0.2 ms to write). A Worker gets
 * a fresh copy of the skeleton with every request (structured clone), while synthesize keeps its rig
 * (arm chains, landmarks; ~90 ms to make) per skeleton object: handing it the first copy again keeps
 * that rig warm between requests. A page shows a few avatars: the oldest beyond this count goes. */
const WARM_SKELETONS = 4;
const skeletons = new Map<string, Skeleton>();
function warm(skeleton: Skeleton | undefined): Skeleton | undefined {
  if (!skeleton) return undefined;
  const key = JSON.stringify(skeleton);
  const known = skeletons.get(key);
  if (known) return known;
  skeletons.set(key, skeleton);
  if (skeletons.size > WARM_SKELETONS) skeletons.delete(skeletons.keys().next().value!);
  return skeleton;
}
/** The skeleton object the latest synthesis ran on (see warm(); the default skeleton when the
 * request named none): the Worker fits hand shapes on it in its idle time (warm-up.ts). */
let synthesizedOn: Skeleton | undefined;
const warmOptions = (options: SynthesisOptions | undefined) => {
  const skeleton = warm(options?.skeleton);
  synthesizedOn = skeleton ?? DEFAULT_SKELETON;
  return skeleton ? { ...options, skeleton } : options;
};
/** That skeleton; undefined before any synthesis. */
export const latestSkeleton = (): Skeleton | undefined => synthesizedOn;

export const handlers = {
  parse: (text: string) => parseNotation(text),
  synthesize: ({ signs, options }: { signs: Sign[]; options?: SynthesisOptions }) => synthesize(signs, warmOptions(options)),
  /** Notation text straight to its signs and their clip: one round trip for a new text (the
   * element's attributes, the app's notation box and links). `glosses` (the words' choices, FSW has
   * none) go to the signs in order when there is one per sign read; a gloss the notation carries wins. */
  animate: ({ text, glosses, options }: { text: string; glosses?: readonly (string | undefined)[]; options?: SynthesisOptions }) => {
    const parsed = parseNotation(text);
    if (glosses && glosses.length === parsed.signs.length) parsed.signs.forEach((s, i) => (s.gloss ??= glosses[i]));
    return { ...parsed, clip: synthesize(parsed.signs, warmOptions(options)) };
  },
  /** A download of the clip on the avatar (VRML, X3D, BAP, FAP, glTF, BVH): text or bytes; its
   * progress (0–1) goes to the request's progress messages. */
  export: ({ format, clip, avatar, name }: { format: FileFormatName; clip: FbaClip; avatar: AvatarData; name: string }, onProgress?: OnProgress) => exportFile(format, clip, avatar, name, onProgress),
} as const;

export type Op = keyof typeof handlers;
export type OpInput<K extends Op> = Parameters<(typeof handlers)[K]>[0];
export type OpOutput<K extends Op> = ReturnType<(typeof handlers)[K]>;

export interface Request {
  id: number;
  op: Op;
  input: unknown;
}

/** `ms`: how long the handler ran in the Worker (performance.now() ms), for the page's measures. */
export type Response = ({ id: number; ok: true; output: unknown } | { id: number; ok: false; error: string }) & { ms?: number };

/** Sent while a request runs (exports): the fraction of it done, 0–1; its Response follows. */
export interface ProgressMessage {
  id: number;
  progress: number;
}


/** Runs one request; an exception becomes an error response, never a dead worker. Handlers that
 * report progress (exports) tell `onProgress`. */
export function handle(request: Request, onProgress?: OnProgress): Response {
  try {
    const run = handlers[request.op] as (input: unknown, onProgress?: OnProgress) => unknown;
    return { id: request.id, ok: true, output: run(request.input, onProgress) };
  } catch (error) {
    return { id: request.id, ok: false, error: error instanceof Error ? error.message : String(error) };
  }
}

/** The ArrayBuffers inside a result (typed arrays up to two levels deep), so postMessage moves them
 * instead of copying. Example: transferables({ bap: new Int32Array(4) }) → [ArrayBuffer(16)] */
export function transferables(value: unknown, depth = 0): ArrayBuffer[] {
  if (ArrayBuffer.isView(value)) return value.buffer instanceof ArrayBuffer ? [value.buffer] : [];
  if (depth > 1 || value === null || typeof value !== 'object') return [];
  const found = new Set<ArrayBuffer>();
  for (const child of Object.values(value)) for (const b of transferables(child, depth + 1)) found.add(b);
  return [...found];
}
