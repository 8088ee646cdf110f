// The reveal.js plugin as a lecturer gets it: dist/quaternion-lab-reveal.js is one ES module with no
// imports (so it can be copied next to a deck) whose default export is a reveal.js plugin object;
// and which keys it takes from reveal (the rest stays reveal's).
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'vite';
import { describe, expect, it } from 'vitest';
import { keyDirection } from '../../src/embed/reveal-plugin';
import { REVEAL_PLUGIN_FILE } from '../../vite.reveal.config';

const key = (key: string, modifiers: Partial<KeyboardEvent> = {}): KeyboardEvent =>
  ({ key, shiftKey: false, altKey: false, ctrlKey: false, metaKey: false, ...modifiers }) as KeyboardEvent;

describe('the reveal.js plugin', () => {
  it('builds as one self-contained ES module whose default export is a plugin object', async () => {
    const outDir = mkdtempSync(join(tmpdir(), 'qlab-reveal-'));
    try {
      await build({ configFile: 'vite.reveal.config.ts', logLevel: 'silent', build: { outDir } });
      const file = join(outDir, REVEAL_PLUGIN_FILE);
      const code = readFileSync(file, 'utf8');
      expect(code).not.toMatch(/^\s*import[\s{*'"]/m);
      expect(code).not.toMatch(/\bimport\s*\(/);
      const plugin = ((await import(pathToFileURL(file).href)) as { default: { id: string; init: unknown } })
        .default;
      expect(plugin.id).toBe('quaternion-lab');
      expect(typeof plugin.init).toBe('function');
    } finally {
      rmSync(outDir, { recursive: true, force: true });
    }
  }, 60_000);

  it.each([
    ['ArrowRight', {}, 'next'],
    ['PageDown', {}, 'next'],
    [' ', {}, 'next'],
    ['n', {}, 'next'],
    ['ArrowLeft', {}, 'prev'],
    ['PageUp', {}, 'prev'],
    [' ', { shiftKey: true }, 'prev'],
    ['p', {}, 'prev'],
    ['ArrowRight', { altKey: true }, null], // reveal: skip fragments
    ['ArrowRight', { shiftKey: true }, null], // reveal: last slide
    ['ArrowDown', {}, null],
    ['f', {}, null],
  ] as const)('takes %j %j as %s', (name, modifiers, expected) => {
    expect(keyDirection(key(name, modifiers))).toBe(expected);
  });
});
