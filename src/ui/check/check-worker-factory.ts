// The check worker as its own script (the served app). The single-file build swaps this module for
// check-worker-factory.inline.ts (see vite.offline.config.ts).
import CheckWorker from './check-worker?worker';

export const createCheckWorker = (): Worker => new CheckWorker();
