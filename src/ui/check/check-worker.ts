// The check off the page's thread: a task whose derivation is slow (a large power with symbols)
// holds up only this worker, which the page stops and replaces when it runs out of time.
import { createCheckJob, type CheckRequest } from './check-job';

const run = createCheckJob();
self.onmessage = (event: MessageEvent<CheckRequest>) => {
  self.postMessage(run(event.data));
};
// Loaded: from now on a request's time is the check's own (the page's budget starts here).
self.postMessage({ ready: true });
