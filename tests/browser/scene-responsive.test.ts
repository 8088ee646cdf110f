// The interpolation view playing under software WebGL (SwiftShader): it keeps drawing at a usable
// frame rate and a click on Pause is answered at once. The figures are printed for the report;
// the assertions are conservative floors that a loaded machine still passes (the bench,
// tests/perf/scene-speed.ts, measures the goal: 20 frames/s, clicks under 100 ms).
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

    // Click → painted as the browser's Event Timing reports it (the input event to the paint after
    // its handlers: what a person waits for); a main thread busy with frames would delay it. The
    // frames drawn when the click's handler ran are noted too.
    await page.evaluate(
      ([s]) => {
        const w = window as unknown as { clicks: number[]; framesAtClick: number };
        w.clicks = [];
        new PerformanceObserver((list) => {
          for (const entry of list.getEntries()) if (entry.name === 'click') w.clicks.push(entry.duration);
        }).observe({ type: 'event', durationThreshold: 16 } as PerformanceObserverInit);
        const button = document.querySelector('[data-testid="play"]')!;
        const note = () =>
          (w.framesAtClick = Number(document.querySelector(s!)?.getAttribute('data-frames')));
        button.addEventListener('click', note, { capture: true, once: true });
      },
      [CANVAS],
    );
    const box = await play.boundingBox();
    if (!box) throw new Error('no Play button');
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await expect(play.textContent()).resolves.toBe('Play');
    // Ten browser frames later: the click's entry is reported (none: under the API's 16 ms), and
    // Pause drew nothing more (render on demand only; the paint answering it waits for no scene).
    const { latency, framesAtClick } = await page.evaluate(
      () =>
        new Promise<{ latency: number; framesAtClick: number }>((resolve) => {
          const w = window as unknown as { clicks: number[]; framesAtClick: number };
          let left = 10;
          const next = () =>
            --left === 0
              ? resolve({ latency: Math.max(16, ...w.clicks), framesAtClick: w.framesAtClick })
              : requestAnimationFrame(next);
          requestAnimationFrame(next);
        }),
    );
    console.log(
      `interpolation view, SwiftShader: ${fps.toFixed(1)} frames/s at pixel ratio ${ratio}; ` +
        `click on Pause → painted in ${latency.toFixed(0)} ms (Event Timing)`,
    );
    expect(latency).toBeLessThan(1000);
    expect(fps).toBeGreaterThan(5);
    expect(await framesDrawn(page)).toBe(framesAtClick);
    expect(errors).toEqual([]);
  }, 90_000);
});
