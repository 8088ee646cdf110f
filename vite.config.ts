import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { bootPreload } from './vite-boot-preload.ts';
import { deckFontsAsFiles } from './vite-deck-fonts.ts';
import { katexWoff2Only } from './vite-katex-fonts.ts';
import { moduleWorkerWithSharedChunks } from './vite-module-worker.ts';
import { trims } from './vite-trims.ts';

/**
 * The modules of the engine chunk: src/symbolic but its checker, src/algebra, and the LaTeX printer
 * of src/render (not KaTeX's wrapper, the Beamer slides, the JSON and text formats), which every
 * page and worker that loads the engine loads too.
 */
const ENGINE =
  /\/src\/(algebra\/|symbolic\/(?!checker\.ts|check\/(working|slips)\.ts)|render\/(?!katex|beamer|line-break|tex-measure|json|text|index))/;

const page = (path: string) => fileURLToPath(new URL(path, import.meta.url));

// Relative base so that dist/ works from any static host and any sub-path.
// Two pages: the app, and the demo lecture deck (src/deck/) that embeds it.
export default defineConfig({
  base: './',
  // KaTeX's fonts as woff2 only (the single-file build inherits this); the deck's fonts as files;
  // the engine worker sharing the page's chunks; the first paint's downloads started by the HTML.
  plugins: [katexWoff2Only(), deckFontsAsFiles(), moduleWorkerWithSharedChunks(), bootPreload(), trims()],
  // Pre-bundled at start: discovered later (when a 3D view first loads OrbitControls), the dev
  // server would re-optimize and reload the page under a running test.
  optimizeDeps: { include: ['three', 'three/examples/jsm/controls/OrbitControls.js', 'katex'] },
  build: {
    target: 'es2022',
    // The maps are written beside the scripts (tests/perf/chunk-costs.ts reads them) but not named
    // at the end of every script: that comment is bytes every visitor downloads.
    sourcemap: 'hidden',
    rolldownOptions: {
      input: { main: page('./index.html'), deck: page('./src/deck/index.html') },
      // The engine (the language and its exact scalars) as one chunk, which the page's first
      // derivation and the engine worker both load: split by who imports what, it came in three
      // files of which each costs its own request and gzip dictionary. The checker of a student's
      // working stays out (loaded with the first check), and so do the input limits, which the
      // embed protocol (in the deck's page too) reads without the engine.
      output: {
        codeSplitting: {
          groups: [
            { name: 'limits', test: /\/src\/symbolic\/parse\/limits\.ts$/, priority: 2 },
            { name: 'engine', test: ENGINE, priority: 1 },
            // KaTeX as a chunk of its own name, not merged into whichever module shares its loaders.
            { name: 'katex', test: /\/node_modules\/katex\//, priority: 1 },
          ],
        },
      },
    },
  },
});
