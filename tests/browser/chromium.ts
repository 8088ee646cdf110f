// Launching Debian's Chromium through playwright-core. Playwright cannot download its own browser on
// our machines, so the binary comes from the system: CHROMIUM_PATH, or /usr/bin/chromium by default.
import { existsSync } from 'node:fs';
import { chromium, type Browser } from 'playwright-core';

export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export function assertChromiumInstalled(): void {
  if (!existsSync(CHROMIUM_PATH)) {
    throw new Error(
      `Browser tests need Chromium, but there is none at ${CHROMIUM_PATH}.\n` +
        `Install it on Debian/Ubuntu with:  sudo apt-get update && sudo apt-get install -y chromium\n` +
        `or point the tests to another binary:  CHROMIUM_PATH=/path/to/chromium npm test`,
    );
  }
}

export interface LaunchedBrowser {
  browser: Browser;
  close(): Promise<void>;
}

/**
 * Headless Chromium; WebGL runs on SwiftShader. Playwright gives every launch a fresh temporary
 * profile (its own --user-data-dir) and removes it on close.
 */
export async function launchChromium(extraArgs: string[] = []): Promise<LaunchedBrowser> {
  assertChromiumInstalled();
  const browser = await chromium.launch({
    executablePath: CHROMIUM_PATH,
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      '--disable-quic',
      '--enable-unsafe-swiftshader',
      ...extraArgs,
    ],
  });
  return {
    browser,
    close: () => browser.close(),
  };
}
