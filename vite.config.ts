import { defineConfig } from 'vite';

// Relative base so that dist/ works from any static host and any sub-path.
export default defineConfig({
  base: './',
  build: { target: 'es2022', sourcemap: true },
});
