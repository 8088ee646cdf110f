// The third build pass of `npm run build`: the reveal.js plugin as one self-contained ES module,
// dist/quaternion-lab-reveal.js, with no imports of other chunks, so a lecturer can copy it next to
// a deck (README "In the lecture").
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

export const REVEAL_PLUGIN_FILE = 'quaternion-lab-reveal.js';

export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    emptyOutDir: false,
    sourcemap: false,
    lib: {
      entry: fileURLToPath(new URL('./src/embed/reveal-plugin.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => REVEAL_PLUGIN_FILE,
    },
  },
});
