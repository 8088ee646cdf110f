// The engine worker as a module worker of the served app: built with the page (vite.config.ts,
// `?module-worker`), it loads the same engine chunk as the page instead of a second copy. The
// single-file build swaps this module for engine-worker-factory.inline.ts (vite.offline.config.ts).
// (A browser without module workers fails to load it: the page's thread then takes over.)
import engineWorkerUrl from './engine-worker?module-worker';

export const createEngineWorker = (): Worker => new Worker(engineWorkerUrl, { type: 'module' });
