/// <reference lib="webworker" />
// Module Web Worker entry: parse, synthesize and export off the main thread; results are
// transferred. A long export posts progress messages before its answer. Between requests the
// Worker fits hand shapes on the latest avatar (warm-up.ts), in slices posted as background tasks:
// a request's message is served before the next slice.
import { handle, latestSkeleton, transferables, type ProgressMessage, type Request } from './handlers.ts';
import { idleFitting } from './warm-up.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope & { scheduler?: { postTask(task: () => void, options: { priority: 'background' }): Promise<unknown> } };
/** A background task: after every message waiting (the Prioritized Task Scheduling API where the
 * browser has it, else a timer). */
const background = (task: () => void) => (scope.scheduler ? void scope.scheduler.postTask(task, { priority: 'background' }) : void setTimeout(task, 0));
const idle = idleFitting(background);

scope.onmessage = (event: MessageEvent<Request>) => {
  const { id } = event.data;
  // Exporters already throttle to 1 % steps: every report is worth a message.
  const started = performance.now();
  const response = handle(event.data, (progress) => scope.postMessage({ id, progress } satisfies ProgressMessage));
  response.ms = performance.now() - started;
  scope.postMessage(response, response.ok ? transferables(response.output) : []);
  const skeleton = latestSkeleton();
  if (skeleton) idle.after(skeleton);
};
