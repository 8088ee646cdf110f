// The opening the keystroke diagnostics share (profile-keystroke.ts, trace-keystroke.ts): their
// arguments `[dist-dir] [rotation|product]`, the build served by vite preview, and a page with the
// expression's first value derived and settled, ready for the keys of keystroke-script.ts.
import type { BrowserContextOptions, Page } from 'playwright-core';
import { preview } from 'vite';
import { launchChromium } from '../browser/chromium';

export interface KeystrokePage {
  readonly page: Page;
  /** The expression with coefficient k: §3.3's rotation or the product (the bench's two). */
  readonly expr: (k: number) => string;
  close(): Promise<void>;
}

/**
 * Opens `?view=calc` on `args[0]` (default: the bench's build) with `args[1]`'s expression at k = 6
 * and waits until its result is shown and the page has settled. STILL=1: reduced motion (no
 * animated preview).
 */
export async function openKeystrokePage(
  args: readonly string[],
  options: BrowserContextOptions = {},
): Promise<KeystrokePage> {
  const dir = args[0] ?? 'node_modules/.cache/qlab-bench-dist';
  const kind = args[1] ?? 'rotation';
  const expr = (k: number) =>
    kind === 'rotation' ? `q = cos(30°) - 0,5k; p = 2j + ${k}k; q · p · q*` : `(1 + j + ${k}k)(1 + i)`;
  const server = await preview({
    logLevel: 'error',
    build: { outDir: dir },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const chromium = await launchChromium();
  const page = await (await chromium.browser.newContext(options)).newPage();
  if (process.env.STILL) await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto(`${server.resolvedUrls!.local[0]!}?view=calc&lang=de&expr=${encodeURIComponent(expr(6))}`);
  await page.waitForSelector('[data-testid="result"][data-components]');
  // every line typeset and every step refilled (none left aria-busy)
  await page.waitForFunction(() => !document.querySelector('.output [aria-busy]'), null, { timeout: 30_000 });
  return {
    page,
    expr,
    close: async () => {
      await chromium.close();
      server.httpServer.close();
    },
  };
}
