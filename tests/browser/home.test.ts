import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { canvasPixelStats, openPage, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

describe('first page', () => {
  it('loads with no console error and draws a live, non-blank scene', async () => {
    // The first page is the calculator; the default product's result turns an aeroplane in 3D.
    const { page, errors } = await openPage(chromium.browser, '/?lang=en');
    await expect(page.locator('h1').textContent()).resolves.toBe('Quaternion Lab');
    await expect(page.locator('.intro').textContent()).resolves.toContain('course paper');
    await page.locator('[data-testid="scene"] canvas').waitFor();
    await page.waitForFunction(() => document.querySelector('[data-testid="orientation"]')?.textContent);

    const stats = await canvasPixelStats(page, '[data-testid="scene"] canvas');
    expect(stats.width).toBeGreaterThan(100);
    // A blank canvas has one colour; the lit box, arrows and grid give many.
    expect(stats.opaque).toBeGreaterThan(stats.width * stats.height * 0.01);
    expect(stats.distinctColors).toBeGreaterThan(20);

    // The readout shows the target, the result (1 + j + k)(1 + i) = 1 + i + 2j over its norm √6,
    // and stays put while the aeroplane turns (numbers from mid-turn are no answer).
    const r = 1 / Math.sqrt(6);
    const expected = `[${r.toFixed(3)}, (${r.toFixed(3)}, ${(2 * r).toFixed(3)}, 0.000)]`;
    const readout = () => page.locator('[data-testid="orientation"]').textContent();
    await expect.poll(readout).toBe(expected);
    const picture = () =>
      page.$eval('[data-testid="scene"] canvas', (c) => (c as HTMLCanvasElement).toDataURL());
    const before = await picture();
    await expect.poll(picture, { timeout: 10_000 }).not.toBe(before);
    expect(await readout()).toBe(expected);
    await saveScreenshot(page, 'home-en');
    expect(errors).toEqual([]);
  });

  it('shows German text with ?lang=de and switches language on click', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?lang=de');
    await expect(page.locator('.tagline').textContent()).resolves.toContain('Schritt für Schritt');
    await expect(page.locator('html').getAttribute('lang')).resolves.toBe('de');
    await page.getByRole('button', { name: 'EN', exact: true }).click();
    await expect(page.locator('.tagline').textContent()).resolves.toContain('step by step');
    await saveScreenshot(page, 'home-de-switched');
    expect(errors).toEqual([]);
  });

  it('explains itself when WebGL is unavailable', async () => {
    const noGl = await launchChromium(['--disable-webgl', '--disable-3d-apis']);
    try {
      const { page, errors } = await openPage(noGl.browser, '/?lang=en');
      await expect(page.locator('[data-testid="scene"] [role="alert"]').textContent()).resolves.toMatch(
        /WebGL/,
      );
      // The calculator still works.
      await page.locator('[data-testid="result"][data-components]').waitFor();
      expect(errors).toEqual([]);
    } finally {
      await noGl.close();
    }
  });
});
