// The engine worker inlined into the page (the single-file build opened from file://, where a page
// may not load a worker script from another file): vite starts it from a blob URL.
import EngineWorker from './engine-worker?worker&inline';

export const createEngineWorker = (): Worker => new EngineWorker();
