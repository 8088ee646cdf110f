// The 3D views move their scene parts in place when a field changes (src/scene: tubes get new
// geometry, labels repaint, arrows turn) instead of building the scene again. That must not show:
// a view changed from state A to state B by its fields draws exactly the picture of the same view
// opened at B, pixel for pixel (same build, same size, same software rasterizer).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { canvasPixelHash, openPage, useChromium, waitForDrawnCanvas } from './page';

const chromium = useChromium();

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
      const fresh = await canvasPixelHash((await opened(c.after, c.canvas)).page, c.canvas);
      const { page, errors } = await opened(c.view, c.canvas);
      const before = await canvasPixelHash(page, c.canvas);
      expect(before).not.toBe(fresh); // the change is one the picture shows
      for (const [testId, value] of c.edits) await typeInto(page, testId, value);
      await expect
        .poll(() => canvasPixelHash(page, c.canvas), { timeout: 30_000, interval: 200 })
        .toBe(fresh);
      expect(errors).toEqual([]); // the updates in place threw nothing
    });
});
