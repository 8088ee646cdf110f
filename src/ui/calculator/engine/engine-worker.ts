// The engine off the page's thread: the calculator posts the expression, this answers with the
// calculation (plain data, copied by structured clone). A slow expression then holds up only this
// worker, which the page stops and replaces when the student types on.
import { calculate } from '../../../symbolic';

export interface EngineRequest {
  readonly id: number;
  readonly text: string;
}

self.onmessage = (event: MessageEvent<EngineRequest>) => {
  const { id, text } = event.data;
  self.postMessage({ id, calculation: calculate(text) });
};
// Loaded: from now on the time a request takes is the engine's (the page's budget starts here).
self.postMessage({ ready: true });
