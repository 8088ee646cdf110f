// The engine off the page's thread: the calculator posts the expression, this answers with the
// calculation (plain data, copied by structured clone). A slow expression then holds up only this
// worker, which the page stops and replaces when the student types on.
import { calculate } from '../../symbolic';

export interface EngineRequest {
  readonly id: number;
  readonly text: string;
}

self.onmessage = (event: MessageEvent<EngineRequest>) => {
  const { id, text } = event.data;
  self.postMessage({ id, calculation: calculate(text) });
};
