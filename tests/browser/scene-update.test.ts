// The 3D views move their scene parts in place when a field changes (src/scene: tubes get new
// geometry, labels repaint, arrows turn) instead of building the scene again. That must not show:
// a view changed from state A to state B by its fields draws exactly the picture of the same view
// opened at B, pixel for pixel (same build, same size, same software rasterizer).
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, waitForDrawnCanvas } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});
afterEach(async () => {
  await Promise.all(chromium.browser.contexts().map((c) => c.close()));
});

/** A fingerprint of every pixel of the canvas (copied through a 2D canvas). */
async function pixelHash(page: Page, selector: string): Promise<number> {
  return page.$eval(selector, (source) => {
    const canvas = source as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const ctx = copy.getContext('2d')!;
    ctx.drawImage(canvas, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    let hash = 0;
    for (let i = 0; i < data.length; i += 4)
      hash = (hash * 31 + data[i]! + 7 * data[i + 1]! + 13 * data[i + 2]! + 17 * data[i + 3]!) | 0;
    return hash;
  });
}

async function opened(query: string, canvas: string): Promise<{ page: Page; errors: string[] }> {
  const { page, errors } = await openPage(chromium.browser, `/?${query}&lang=en`);
  await page.waitForSelector(canvas, { timeout: 30_000 });
  await waitForDrawnCanvas(page, canvas, { minColors: 20, timeout: 30_000 });
  expect(errors).toEqual([]);
  return { page, errors };
}

/** Types `value` over the number field `testId` (its text selected first, as a person would). */
async function typeInto(page: Page, testId: string, value: string): Promise<void> {
  await page.getByTestId(testId).selectText();
  await page.keyboard.type(value);
}

const CASES = [
  {
    name: 'rotation: the angle, then the axis',
    view: 'view=rotation',
    canvas: '.rotation-scene canvas',
    edits: [
      ['angle-number', '135'],
      ['axis-x', '1'],
    ],
    after: 'view=rotation&angle=135&axis=1,0,-1',
  },
  {
    // a small turn: −q lies beyond the drawn region, its marker turns into a wire ball, "−q ⋯"
    name: 'S³: q from 120° to 20°',
    view: 'view=s3',
    canvas: '.s3-scene canvas',
    edits: [['angle-number', '20']],
    after: 'view=s3&angle=20',
  },
  {
    // β = 90°: the lock, where two axes coincide and are drawn thick
    name: 'gimbal: β into the lock',
    view: 'view=gimbal&alpha=30&beta=20&gamma=20',
    canvas: '.gimbal-euler canvas',
    edits: [['beta-number', '90']],
    after: 'view=gimbal&alpha=30&beta=90&gamma=20',
  },
] as const;

describe('a scene changed by its fields', () => {
  for (const c of CASES)
    it(`draws what the view opened at the new state draws (${c.name})`, async () => {
      const fresh = await pixelHash((await opened(c.after, c.canvas)).page, c.canvas);
      const { page, errors } = await opened(c.view, c.canvas);
      const before = await pixelHash(page, c.canvas);
      expect(before).not.toBe(fresh); // the change is one the picture shows
      for (const [testId, value] of c.edits) await typeInto(page, testId, value);
      await expect.poll(() => pixelHash(page, c.canvas), { timeout: 30_000, interval: 200 }).toBe(fresh);
      expect(errors).toEqual([]); // the updates in place threw nothing
    });
});
