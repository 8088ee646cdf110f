// The interpolation view playing under software WebGL (SwiftShader): it keeps drawing at a usable
// frame rate and a click on Pause is answered at once. The figures are printed for the report;
// the assertions are conservative floors that a loaded machine still passes.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot } from './page';

const CANVAS = '[data-testid="scene"] canvas';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

/** Frames the host has drawn so far (it counts them in `data-frames`). */
async function framesDrawn(page: Page): Promise<number> {
  return Number(await page.locator(CANVAS).getAttribute('data-frames'));
}

describe('interpolation view under software WebGL', () => {
  it('plays at a usable frame rate and answers a click on Pause within a second', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=interpolation&lang=en');
    await page.locator(CANVAS).waitFor();
    const play = page.getByTestId('play');
    await expect(play.textContent()).resolves.toBe('Pause'); // it plays when opened
    // let the resolution settle (the host lowers it when frames are slow), then count frames
    await page.waitForFunction(
      (s) => Number(document.querySelector(s)?.getAttribute('data-frames')) > 30,
      CANVAS,
      {
        timeout: 30_000,
      },
    );
    const start = await framesDrawn(page);
    const started = Date.now();
    await page.waitForFunction(
      ([s, n]) => Number(document.querySelector(s as string)?.getAttribute('data-frames')) >= (n as number),
      [CANVAS, start + 60] as const,
      { timeout: 30_000 },
    );
    const fps = ((await framesDrawn(page)) - start) / ((Date.now() - started) / 1000);
    const ratio = await page.locator(CANVAS).getAttribute('data-pixel-ratio');
    await saveScreenshot(page, 'scene-responsive-interpolation-playing');

    // Time from the browser's click event (its timestamp is when the input arrived) to the
    // button's new text, measured in the page: a main thread busy with frames would delay it.
    await page.evaluate(() => {
      const button = document.querySelector('[data-testid="play"]')!;
      const w = window as unknown as { clickLatency?: Promise<number> };
      w.clickLatency = new Promise((resolve) => {
        button.addEventListener(
          'click',
          (event) => {
            const observer = new MutationObserver(() => {
              observer.disconnect();
              resolve(performance.now() - event.timeStamp);
            });
            observer.observe(button, { childList: true, characterData: true, subtree: true });
          },
          { capture: true, once: true },
        );
      });
    });
    const clicked = Date.now();
    await play.click();
    await expect(play.textContent()).resolves.toBe('Play');
    const roundTrip = Date.now() - clicked;
    const latency = await page.evaluate(
      () => (window as unknown as { clickLatency: Promise<number> }).clickLatency,
    );
    console.log(
      `interpolation view, SwiftShader: ${fps.toFixed(1)} frames/s at pixel ratio ${ratio}; ` +
        `click → Pause answered in ${latency.toFixed(0)} ms in the page, ${roundTrip} ms from the test`,
    );
    expect(latency).toBeLessThan(1000);
    expect(fps).toBeGreaterThan(5);

    // paused: the next ten browser frames draw nothing (render on demand only)
    const after = await framesDrawn(page);
    await page.evaluate(
      () =>
        new Promise<void>((resolve) => {
          let left = 10;
          const next = () => (--left === 0 ? resolve() : requestAnimationFrame(next));
          requestAnimationFrame(next);
        }),
    );
    expect(await framesDrawn(page)).toBe(after);
    expect(errors).toEqual([]);
  }, 90_000);
});
