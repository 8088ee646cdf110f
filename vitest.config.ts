import { defineConfig } from 'vitest/config';

// Two projects: fast unit/property tests in Node, and browser tests that drive real Chromium
// (playwright-core) against a vite server started by the browser project's global setup.
export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/browser/**'],
          environment: 'node',
          setupFiles: ['tests/setup/fast-check.ts'],
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          globalSetup: ['tests/browser/global-setup.ts'],
          testTimeout: 60_000,
          hookTimeout: 60_000,
          fileParallelism: false,
        },
      },
    ],
    benchmark: { include: ['tests/**/*.bench.ts'] },
  },
});
