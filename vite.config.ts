import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { bootPreload } from './vite-boot-preload.ts';
import { deckFontsAsFiles } from './vite-deck-fonts.ts';
import { katexWoff2Only } from './vite-katex-fonts.ts';
import { moduleWorkerWithSharedChunks } from './vite-module-worker.ts';
import { trims } from './vite-trims.ts';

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
    sourcemap: true,
    rolldownOptions: {
      input: { main: page('./index.html'), deck: page('./src/deck/index.html') },
    },
  },
});
