// The labels in every 3D view follow a theme change live, without a reload: the system's colour
// scheme (emulated here) and the root's `data-theme` (what `?theme=` sets). Each scene box notes the
// ink its labels were last drawn in (`data-label-ink`); the rotation view's pixels show it too.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { contrastRatio, luminance } from './contrast';
import { contrastingGreyPixels, openPage, saveScreenshot, useChromium, waitForDrawnCanvas } from './page';

const chromium = useChromium();

const BOXES = '[data-testid="scene"]';

/** Each scene box's label ink and background as the page computes them now. */
const inks = (page: Page) =>
  page.$$eval(BOXES, (all) =>
    all.map((box) => ({ ink: box.dataset.labelInk ?? '', back: getComputedStyle(box).backgroundColor })),
  );

/** True when every box has an ink readable on its background and the background is `theme`-coloured. */
async function readable(page: Page, theme: 'light' | 'dark'): Promise<boolean> {
  const boxes = await inks(page);
  return (
    boxes.length > 0 &&
    boxes.every(
      ({ ink, back }) =>
        /^rgb/.test(ink) &&
        (theme === 'dark' ? luminance(back) < 0.1 : luminance(back) > 0.5) &&
        contrastRatio(ink, back) >= 4.5,
    )
  );
}

const poll = (read: () => Promise<boolean>) => expect.poll(read, { timeout: 20_000, interval: 150 });

describe('scene labels recolour when the theme changes', () => {
  it.each(['rotation', 'gimbal', 'interpolation', 's3'])(
    '%s: system light → dark → light, and data-theme',
    async (view) => {
      const { page, errors } = await openPage(chromium.browser, `/?view=${view}&lang=en&play=0`, {
        colorScheme: 'light',
      });
      await waitForDrawnCanvas(page, `${BOXES} canvas`, { timeout: 30_000 });
      await poll(() => readable(page, 'light')).toBe(true);
      const light = (await inks(page)).map((b) => b.ink);

      await page.emulateMedia({ colorScheme: 'dark' });
      await poll(() => readable(page, 'dark')).toBe(true);
      expect((await inks(page)).map((b) => b.ink)).not.toEqual(light);
      await saveScreenshot(page, `label-theme-${view}-dark`);

      await page.emulateMedia({ colorScheme: 'light' });
      await poll(() => readable(page, 'light')).toBe(true);
      // the app's own theme (?theme=dark sets data-theme on the root) wins over the system's
      await page.evaluate(() => (document.documentElement.dataset.theme = 'dark'));
      await poll(() => readable(page, 'dark')).toBe(true);
      expect(errors).toEqual([]);
    },
    90_000,
  );

  it('repaints the rotation view’s label pixels light after the switch to dark', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=rotation&lang=en', {
      colorScheme: 'light',
    });
    const canvas = `${BOXES} canvas`;
    await waitForDrawnCanvas(page, canvas, { timeout: 30_000 });
    // Grey pixels (no hue: not an arrow, the axis or the arc) at 4.5 : 1 or more against the scene's
    // background can only be the labels x, y, z, n, p, p′ and 60° (dark ones on the light scene, light
    // ones on the dark; dark labels left on the dark scene would give next to none).
    const labelPixels = () => contrastingGreyPixels(page, canvas);
    await expect.poll(labelPixels, { timeout: 20_000 }).toBeGreaterThan(100);
    await page.emulateMedia({ colorScheme: 'dark' });
    await poll(() => readable(page, 'dark')).toBe(true);
    await expect.poll(labelPixels, { timeout: 20_000 }).toBeGreaterThan(100);
    await saveScreenshot(page, 'label-theme-rotation-pixels-dark');
    expect(errors).toEqual([]);
  });
});
