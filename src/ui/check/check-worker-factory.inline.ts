// The check worker inlined into the page (the single-file build opened from file://, where a page
// may not load a worker script from another file): vite starts it from a blob URL.
import CheckWorker from './check-worker?worker&inline';

export const createCheckWorker = (): Worker => new CheckWorker();
