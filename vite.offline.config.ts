// The second build pass of `npm run build`: one self-contained dist/quaternion-lab.html that opens
// from a USB stick by double-click (file://, no server, no network). Scripts, styles and the KaTeX
// fonts are inlined (vite-plugin-singlefile), lazy chunks (three.js views) are bundled into the one
// script, since a file:// page may not load module scripts from other files.
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import base from './vite.config.ts';

/** Where the single file goes; the offline browser test builds into a temporary folder instead. */
export const OFFLINE_FILE_NAME = 'quaternion-lab.html';

/**
 * A page opened from file:// may not start a worker from another file: the engine worker (the
 * calculator's and the check view's, src/ui/engine) is inlined, started from a blob URL, in the
 * single file only.
 */
export function inlineEngineWorker(): Plugin {
  return {
    name: 'qlab:inline-engine-worker',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      if (!/\/engine-worker-factory$/.test(source) || !importer) return null;
      return this.resolve(`${source}.inline`, importer, { ...options, skipSelf: true });
    },
  };
}

export default mergeConfig(
  base,
  defineConfig({
    publicDir: false,
    plugins: [inlineEngineWorker(), viteSingleFile({ outputFileName: OFFLINE_FILE_NAME })],
    build: {
      // The normal build's dist/ is already there: add the one file beside it.
      emptyOutDir: false,
      sourcemap: false,
      rolldownOptions: { input: 'index.html' },
    },
  }),
);
