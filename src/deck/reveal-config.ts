// The demo deck's reveal.js configuration, on its own so that the build's reveal.js trim
// (vite-reveal-trim.ts, tests/build/reveal-trim.test.ts) can check it asks for nothing trimmed.
import type { RevealConfig } from 'reveal.js';

export const DECK_CONFIG = {
  hash: true,
  slideNumber: 'c/t',
  transition: 'none',
  width: 1280,
  height: 860,
  margin: 0.03,
} as const satisfies RevealConfig;
