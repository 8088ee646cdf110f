// Browser benchmark (part of `npm run bench`): builds the app, serves dist/ with vite preview, and
// measures in Chromium what a student feels: time from navigation to the rendered derivation of the
// paper's §3.3 example, time per keystroke to re-render it, and the JavaScript bytes (gzip) loaded
// before that first derivation and in total. Prints a table; asserts nothing (speed is reported,
// not unit-tested).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build, preview } from 'vite';
import { launchChromium } from '../browser/chromium';

const EXAMPLE = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';
const RUNS = 5;
const OUT_DIR = 'node_modules/.cache/qlab-bench-dist';

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)]!;

function gzipSize(file: string): number {
  return gzipSync(readFileSync(file), { level: 9 }).length;
}

function allJs(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return allJs(path);
    return name.endsWith('.js') ? [path] : [];
  });
}

async function main(): Promise<void> {
  await build({ logLevel: 'error', build: { outDir: OUT_DIR, emptyOutDir: true } });
  const server = await preview({
    logLevel: 'error',
    build: { outDir: OUT_DIR },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const base = server.resolvedUrls?.local[0];
  if (!base) throw new Error('vite preview did not report an address');
  const chromium = await launchChromium();
  try {
    const firstDerivation: number[] = [];
    const keystroke: number[] = [];
    let bytesBeforeDerivation = 0;
    for (let run = 0; run < RUNS; run++) {
      const context = await chromium.browser.newContext();
      const page = await context.newPage();
      const loaded: string[] = [];
      let derived = false;
      page.on('response', (response) => {
        const url = new URL(response.url());
        if (url.pathname.endsWith('.js') && !derived) loaded.push(url.pathname);
      });
      const url = `${base}?view=calc&lang=de&expr=${encodeURIComponent(EXAMPLE)}`;
      const start = Date.now();
      await page.goto(url);
      await page.locator('[data-testid="result"][data-components]').waitFor();
      firstDerivation.push(Date.now() - start);
      derived = true;
      if (run === 0) {
        bytesBeforeDerivation = [...new Set(loaded)].reduce(
          (sum, path) => sum + gzipSize(join(OUT_DIR, path.replace(/^\//, ''))),
          0,
        );
      }
      // Keystrokes that change the value: the point's k coefficient typed as 6 → 7 → 8 …, so every
      // key re-parses, re-derives and re-typesets the lines that changed.
      const perKey = await page.evaluate(async () => {
        const input = document.querySelector('[data-testid="expr-input"]') as HTMLTextAreaElement;
        const times: number[] = [];
        for (let i = 0; i < 20; i++) {
          input.value = `q = cos(30°) - 0,5k; p = 2j + ${7 + i}k; q · p · q*`;
          input.dispatchEvent(new Event('input', { bubbles: true }));
          // The view re-derives and re-typesets in the next animation frame, in a callback queued
          // before ours: the time from that frame's start to our callback is the view's work.
          const work = await new Promise<number>((resolve) =>
            requestAnimationFrame((frameStart) => resolve(performance.now() - frameStart)),
          );
          times.push(work);
        }
        return times;
      });
      keystroke.push(median(perKey));
      await context.close();
    }
    const totalJs = allJs(OUT_DIR).reduce((sum, file) => sum + gzipSize(file), 0);
    const kb = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;
    console.log('\nQuaternion Lab in Chromium (production build, median of %d runs)', RUNS);
    console.table({
      'navigation → §3.3 derivation rendered': `${median(firstDerivation)} ms`,
      'keystroke → derivation re-derived and re-typeset': `${median(keystroke).toFixed(1)} ms`,
      'JS (gzip) before the first derivation': kb(bytesBeforeDerivation),
      'JS (gzip) in total, all views': kb(totalJs),
    });
  } finally {
    await chromium.close();
    server.httpServer.close();
  }
}

await main();
