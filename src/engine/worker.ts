/// <reference lib="webworker" />
// Module Web Worker entry: parse, synthesize and export off the main thread; results are
// transferred. A long export posts progress messages before its answer.
import { handle, transferables, type ProgressMessage, type Request } from './handlers.ts';

const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<Request>) => {
  const { id } = event.data;
  // Exporters already throttle to 1 % steps: every report is worth a message.
  const started = performance.now();
  const response = handle(event.data, (progress) => scope.postMessage({ id, progress } satisfies ProgressMessage));
  response.ms = performance.now() - started;
  scope.postMessage(response, response.ok ? transferables(response.output) : []);
};
