// The second build pass of `npm run build`: one self-contained dist/quaternion-lab.html that opens
// from a USB stick by double-click (file://, no server, no network). Styles and the KaTeX fonts are
// inlined (vite-plugin-singlefile); the script chunks are inlined as inert text that the page maps
// to blob: URLs (vite-inert-chunks.ts), since a file:// page may not load module scripts from other
// files, and a chunk the first view does not import (three.js, the 3D views) is then never parsed;
// such chunks are stored gzip-packed (the first paint's carry V8's hint to compile them eagerly, off
// the page's thread), the page is written in ASCII (vite-ascii-page.ts), and only the KaTeX faces
// the trimmed KaTeX can typeset are kept (vite-katex-fonts.ts).
import { defineConfig, mergeConfig, type Plugin, type PluginOption } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import base from './vite.config.ts';
import { asciiPage } from './vite-ascii-page.ts';
import { DEFAULT_STATE, VIEWS } from './src/ui/url-state.ts';
import { inertChunks } from './vite-inert-chunks.ts';
import { katexOnlyFaces } from './vite-katex-fonts.ts';
import { KEPT_FONTS } from './vite-katex-trim.ts';

/** Where the single file goes; the offline browser test builds into a temporary folder instead. */
export const OFFLINE_FILE_NAME = 'quaternion-lab.html';

/** The main build's plugins that would make the page fetch files: its modulepreload hints. */
const FETCHING_PLUGINS = ['qlab:boot-preload'];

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

const basePlugins = (base.plugins ?? [])
  .flat(Infinity as 1)
  .filter((plugin: PluginOption) => !(plugin && 'name' in plugin && FETCHING_PLUGINS.includes(plugin.name)));

export default mergeConfig(
  { ...base, plugins: basePlugins },
  defineConfig({
    publicDir: false,
    base: './',
    plugins: [
      katexOnlyFaces(KEPT_FONTS),
      inlineEngineWorker(),
      inertChunks({
        viewRegistry: /\/src\/ui\/shell\/view-registry\.ts$/,
        views: VIEWS,
        defaultView: DEFAULT_STATE.view,
      }),
      // Its recommended config would bundle every chunk into one script: the parts still needed here.
      viteSingleFile({ outputFileName: OFFLINE_FILE_NAME, useRecommendedBuildConfig: false }),
      asciiPage(),
    ],
    build: {
      // The normal build's dist/ is already there: add the one file beside it.
      emptyOutDir: false,
      sourcemap: false,
      // Every asset (the fonts) into the page, every chunk beside it, one style sheet.
      assetsInlineLimit: () => true,
      assetsDir: '',
      cssCodeSplit: false,
      chunkSizeWarningLimit: 100_000_000,
      // A preload hint would fetch the chunk's file; the import map serves them instead.
      modulePreload: false,
      rolldownOptions: { input: 'index.html' },
    },
  }),
);
