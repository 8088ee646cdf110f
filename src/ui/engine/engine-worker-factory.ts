// The engine worker as its own script (the served app). The single-file build swaps this module
// for engine-worker-factory.inline.ts (see vite.offline.config.ts).
import EngineWorker from './engine-worker?worker';

export const createEngineWorker = (): Worker => new EngineWorker();
