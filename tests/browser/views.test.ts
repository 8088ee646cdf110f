// The scene views and the Hamilton triangle in real Chromium: each draws, reacts to its controls,
// survives a lost WebGL context, and explains itself without WebGL, with no console error.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { launchChromium } from './chromium';
import {
  canvasPixelHash,
  canvasPixelStats,
  openPage,
  saveScreenshot,
  useChromium,
  waitForUrlParam,
} from './page';

const APP = '/';
const CANVAS = '[data-testid="scene"] canvas';

const chromium = useChromium();

/** Waits (up to 15 s: software WebGL draws slowly) until the canvas no longer shows `before`. */
async function waitForNewPicture(page: Page, before: number, selector = CANVAS): Promise<void> {
  await expect
    .poll(() => canvasPixelHash(page, selector), { timeout: 15_000, interval: 200 })
    .not.toBe(before);
}

async function open(query: string) {
  const opened = await openPage(chromium.browser, `${APP}?${query}`);
  await opened.page.waitForSelector('main .view > *', { state: 'attached' });
  return opened;
}

/** Waits two animation frames, so a requested render has happened. */
async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function expectDrawn(page: Page, selector = CANVAS) {
  await page.locator(selector).first().waitFor();
  await frames(page);
  const stats = await canvasPixelStats(page, selector);
  expect(stats.width).toBeGreaterThan(100);
  expect(stats.opaque).toBeGreaterThan(stats.width * stats.height * 0.01);
  expect(stats.distinctColors).toBeGreaterThan(20);
}

describe('rotation view', () => {
  it("shows the paper's §3.3 example and reacts to its controls", async () => {
    const { page, errors } = await open('view=rotation&lang=en');
    await expectDrawn(page);
    // q = [cos 30°, (0, 0, −sin 30°)], p′ = (√3, 1, 6)
    await expect(page.getByTestId('rotation-q').textContent()).resolves.toBe('q = [0.866; (0; 0; -0.5)]');
    await expect(page.getByTestId('rotation-image').textContent()).resolves.toContain('(1.732; 1; 6)');
    await saveScreenshot(page, 'view-rotation-en');

    const before = await canvasPixelHash(page, CANVAS);
    await page.getByTestId('angle-number').fill('90');
    await frames(page);
    // 90° clockwise about z takes (0, 2, 6) to (2, 0, 6)
    await expect(page.getByTestId('rotation-image').textContent()).resolves.toContain('(2; 0; 6)');
    expect(await canvasPixelHash(page, CANVAS)).not.toBe(before);
    expect(new URL(page.url()).searchParams.get('angle')).toBe('90');

    await page.getByRole('button', { name: 'Rotation axis n +x' }).click();
    // 90° about +x: (0, y, z) ↦ (0, y·cos 90° − z·sin 90°, y·sin 90° + z·cos 90°) = (0, −6, 2)
    await expect(page.getByTestId('rotation-image').textContent()).resolves.toContain('(0; -6; 2)');
    expect(new URL(page.url()).searchParams.get('axis')).toBe('1,0,0');

    // a zero axis is refused with a message, the last valid axis stays
    await page.getByTestId('axis-x').fill('0');
    await expect(page.getByRole('status').first().textContent()).resolves.toContain('zero vector');
    expect(errors).toEqual([]);
  });

  it('plays the turn, orbits with the keyboard and keeps the camera in the URL', async () => {
    const { page, errors } = await open('view=rotation&lang=de&axis=0,0,1&angle=120&point=3,0,1');
    await expectDrawn(page);
    await expect(page.getByTestId('rotation-q').textContent()).resolves.toBe('q = [0,5; (0; 0; 0,866)]');
    const still = await canvasPixelHash(page, CANVAS);
    await page.getByTestId('play').click();
    await waitForNewPicture(page, still);
    await saveScreenshot(page, 'view-rotation-de-playing');
    await page.waitForFunction(
      () => document.querySelector('[data-testid="play"]')?.textContent === 'Abspielen',
      null,
      { timeout: 20_000 },
    );

    await page.locator(CANVAS).focus();
    const beforeOrbit = await canvasPixelHash(page, CANVAS);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await waitForNewPicture(page, beforeOrbit);
    expect(new URL(page.url()).searchParams.get('cam')).toMatch(/^-?[\d.]+,-?[\d.]+,-?[\d.]+$/);
    expect(errors).toEqual([]);
  });

  it('draws again after the WebGL context is lost and restored', async () => {
    const { page, errors } = await open('view=rotation&lang=en');
    await expectDrawn(page);
    await page.evaluate(() => {
      const gl = document.querySelector('[data-testid="scene"] canvas') as HTMLCanvasElement;
      const ctx = gl.getContext('webgl2')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose = ctx.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
    });
    await page.getByText('WebGL context) were lost').waitFor();
    await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
    await page.getByText('WebGL context) were lost').waitFor({ state: 'hidden' });
    await page.getByTestId('angle-number').fill('45');
    await expectDrawn(page);
    expect(errors).toEqual([]);
  });
});

describe('gimbal view', () => {
  it('draws both scenes, and at β = 90° says that α and γ turn about the same axis', async () => {
    const { page, errors } = await open('view=gimbal&lang=en&alpha=30&beta=20&gamma=20');
    await expectDrawn(page, '.gimbal-euler canvas');
    await expectDrawn(page, '.gimbal-quat canvas');
    await expect(page.getByTestId('gimbal-status').getAttribute('data-state')).resolves.toBe('free');
    const before = await canvasPixelHash(page, '.gimbal-euler canvas');
    await page.getByTestId('beta-number').fill('90');
    await frames(page);
    await expect(page.getByTestId('gimbal-status').textContent()).resolves.toContain(
      'α and γ now turn about the same axis',
    );
    await expect(page.getByTestId('gimbal-status').getAttribute('data-state')).resolves.toBe('locked');
    expect(await canvasPixelHash(page, '.gimbal-euler canvas')).not.toBe(before);
    await expect(page.getByTestId('gimbal-q-euler').textContent()).resolves.toContain('in gimbal lock');
    await saveScreenshot(page, 'view-gimbal-locked-en');

    // the quaternion still turns about world z, which no slider reaches now
    const q = await page.getByTestId('gimbal-q').textContent();
    const quatBefore = await canvasPixelHash(page, '.gimbal-quat canvas');
    await page.getByTestId('turn-z+').click();
    await frames(page);
    expect(await page.getByTestId('gimbal-q').textContent()).not.toBe(q);
    expect(await canvasPixelHash(page, '.gimbal-quat canvas')).not.toBe(quatBefore);
    // The view writes its URL at most every 200 ms.
    await waitForUrlParam(page, 'beta', '90');
    expect(errors).toEqual([]);
  });

  it('speaks German', async () => {
    const { page, errors } = await open('view=gimbal&lang=de&beta=-90');
    await expect(page.getByTestId('gimbal-status').textContent()).resolves.toContain(
      'α und γ drehen jetzt um dieselbe Achse',
    );
    await saveScreenshot(page, 'view-gimbal-de');
    expect(errors).toEqual([]);
  });
});

describe('interpolation view', () => {
  it('draws four traced paths and moves with the t slider', async () => {
    const { page, errors } = await open('view=interpolation&lang=en&play=0&t=0.3');
    await expectDrawn(page);
    await saveScreenshot(page, 'view-interpolation-en');
    const before = await canvasPixelHash(page, CANVAS);
    await page.getByTestId('t-number').fill('0.8');
    await waitForNewPicture(page, before);
    const a = await canvasPixelHash(page, CANVAS);
    await page.getByTestId('play').click();
    await waitForNewPicture(page, a);
    // While it animates, software WebGL leaves few idle frames for Playwright's stability check.
    await page.getByTestId('play').dispatchEvent('click');
    await expect(page.getByTestId('play').textContent()).resolves.toBe('Play');
    await waitForUrlParam(page, 'play', '0');
    expect(errors).toEqual([]);
  });
});

describe('Hamilton triangle', () => {
  it('shows i·j = k, j·i = −k and i·i = −1 with the reason', async () => {
    const { page, errors } = await open('view=hamilton&lang=en');
    await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('i · j = k');
    await expect(page.getByTestId('hamilton-explanation').textContent()).resolves.toContain(
      'along the arrow',
    );
    await page.getByTestId('first-j').click();
    await page.getByTestId('second-i').click();
    await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('j · i = −k');
    await expect(page.getByTestId('hamilton-explanation').textContent()).resolves.toContain(
      'against the arrow',
    );
    await expect(page.locator('path.arc.active.against').getAttribute('data-arc')).resolves.toBe('ij');
    await saveScreenshot(page, 'view-hamilton-ji');
    await page.getByTestId('first-i').click();
    await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('i · i = −1');
    await page.getByTestId('first-minus').click();
    await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('−i · i = 1');
    expect(new URL(page.url()).searchParams.get('a')).toBe('-i');
    // keyboard: Tab to a button and press Enter
    await page.getByTestId('second-k').focus();
    await page.keyboard.press('Enter');
    await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('−i · k = j');
    expect(errors).toEqual([]);
  });
});

describe('without WebGL', () => {
  it('every 3D view explains itself, and the Hamilton triangle still works', async () => {
    const noGl = await launchChromium(['--disable-webgl', '--disable-3d-apis']);
    try {
      for (const [view, lang, text] of [
        ['rotation', 'en', 'needs WebGL'],
        ['gimbal', 'de', 'braucht WebGL'],
        ['interpolation', 'en', 'needs WebGL'],
      ] as const) {
        const { page, errors } = await openPage(noGl.browser, `${APP}?view=${view}&lang=${lang}`);
        await page.waitForSelector('main .view > *', { state: 'attached' });
        await expect(page.getByRole('alert').first().textContent()).resolves.toContain(text);
        await expect(page.locator('canvas').count()).resolves.toBe(0);
        expect(errors).toEqual([]);
        if (view === 'gimbal') await saveScreenshot(page, 'view-gimbal-no-webgl');
      }
      const { page, errors } = await openPage(noGl.browser, `${APP}?view=hamilton&lang=en&a=k&b=j`);
      await page.waitForSelector('main .view > *', { state: 'attached' });
      await expect(page.getByTestId('hamilton-product').textContent()).resolves.toBe('k · j = −i');
      expect(errors).toEqual([]);
    } finally {
      await noGl.close();
    }
  });
});
