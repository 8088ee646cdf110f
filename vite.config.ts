import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const page = (path: string) => fileURLToPath(new URL(path, import.meta.url));

// Relative base so that dist/ works from any static host and any sub-path.
// Two pages: the app, and the demo lecture deck (src/deck/) that embeds it.
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    sourcemap: true,
    rolldownOptions: {
      input: { main: page('./index.html'), deck: page('./src/deck/index.html') },
    },
  },
});
