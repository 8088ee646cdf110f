// Direct manipulation in Chromium: dragging the rotation view's arcball, p and the axis tip (mouse
// and touch), a gimbal ring, and the interpolation view's keyframe editor. Where to press comes
// from the scene itself (the canvas' `data-handles`), never from fixed coordinates.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openPage, saveScreenshot, useChromium, waitForDrawnCanvas } from './page';

const CANVAS = '[data-testid="scene"] canvas';

const chromium = useChromium();

interface Handle {
  /** Page coordinates (CSS pixels) of the handle's anchor. */
  x: number;
  y: number;
  /** The arcball's radius on screen. */
  r?: number;
  /** A ring's: the gimbal's centre on screen (page coordinates). */
  cx?: number;
  cy?: number;
}

/** The handles' positions in page coordinates, once the scene has published them. */
async function handles(page: Page, canvas = CANVAS): Promise<Record<string, Handle>> {
  const handle = await page.waitForSelector(`${canvas}[data-handles]`, { timeout: 20_000 });
  return handle.evaluate((el) => {
    const box = el.getBoundingClientRect();
    const raw = JSON.parse((el as HTMLElement).dataset.handles!) as Record<string, Handle>;
    return Object.fromEntries(
      Object.entries(raw).map(([k, v]) => [
        k,
        {
          ...v,
          x: v.x + box.left,
          y: v.y + box.top,
          ...(v.cx === undefined ? {} : { cx: v.cx + box.left, cy: v.cy! + box.top }),
        },
      ]),
    );
  });
}

async function openView(query: string, options = {}) {
  const opened = await openPage(chromium.browser, `/?${query}`, options);
  await waitForDrawnCanvas(opened.page, CANVAS, { timeout: 30_000 });
  return opened;
}

/** A mouse drag from one page point to another in a few steps. */
async function mouseDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / 6, from.y + ((to.y - from.y) * i) / 6);
  }
  await page.mouse.up();
}

/** A one-finger drag through the DevTools protocol (Chromium turns it into touch pointer events). */
async function touchDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }) {
  const cdp = await page.context().newCDPSession(page);
  const at = (x: number, y: number) => [{ x, y, id: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(from.x, from.y) });
  for (let i = 1; i <= 6; i++) {
    const x = from.x + ((to.x - from.x) * i) / 6;
    const y = from.y + ((to.y - from.y) * i) / 6;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(x, y) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** Polls a condition for up to 15 s (software WebGL and batched URL writes are slow here). */
const poll = <T>(read: () => T | Promise<T>) => expect.poll(read, { timeout: 15_000, interval: 100 });
const param = (page: Page, name: string) => new URL(page.url()).searchParams.get(name);
const text = (page: Page, testId: string) => page.getByTestId(testId).textContent();

describe('rotation view: dragging', () => {
  it('a mouse drag on the ball turns q; the fields, the URL and the calculator link follow', async () => {
    const { page, errors } = await openView('view=rotation&lang=en');
    const q0 = await text(page, 'rotation-q');
    const link0 = await page.getByTestId('rotation-calc-link').getAttribute('href');
    const { ball } = await handles(page);
    expect(ball!.r).toBeGreaterThan(40); // big enough to hit
    // a horizontal drag through the ball's centre turns about the view's vertical axis
    await mouseDrag(
      page,
      { x: ball!.x - ball!.r! * 0.3, y: ball!.y },
      { x: ball!.x + ball!.r! * 0.3, y: ball!.y },
    );
    await poll(() => text(page, 'rotation-q')).not.toBe(q0);
    await poll(() => param(page, 'angle')).not.toBe('60');
    expect(param(page, 'axis')).not.toBe('0,0,-1');
    expect(await page.getByTestId('angle-number').inputValue()).toBe(String(Number(param(page, 'angle'))));
    const axis = param(page, 'axis')!.split(',').map(Number);
    const fields = await Promise.all(['x', 'y', 'z'].map((c) => page.getByTestId(`axis-${c}`).inputValue()));
    expect(fields.map(Number)).toEqual(axis);
    expect(await page.getByTestId('rotation-calc-link').getAttribute('href')).not.toBe(link0);
    // the image of p follows q: p′ = q·p·q* with the new numbers
    await saveScreenshot(page, 'drag-rotation-ball-1280');
    expect(await page.locator(CANVAS).getAttribute('data-dragging')).toBeNull();
    expect(errors).toEqual([]);
  });

  it('a drag on the background orbits the camera and leaves q alone', async () => {
    const { page, errors } = await openView('view=rotation&lang=en');
    const q0 = await text(page, 'rotation-q');
    const box = (await page.locator(CANVAS).boundingBox())!;
    const from = { x: box.x + box.width * 0.06, y: box.y + box.height * 0.94 };
    await mouseDrag(page, from, { x: from.x + 80, y: from.y - 30 });
    await poll(() => param(page, 'cam')).not.toBeNull();
    expect(await text(page, 'rotation-q')).toBe(q0);
    expect(param(page, 'angle')).toBeNull();
    expect(errors).toEqual([]);
  });

  it('a touch drag on the ball turns q too', async () => {
    const { page, errors } = await openView('view=rotation&lang=de', {
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const q0 = await text(page, 'rotation-q');
    const { ball } = await handles(page);
    await page.locator(CANVAS).scrollIntoViewIfNeeded();
    const { ball: seen } = await handles(page);
    expect(seen!.r).toBeGreaterThan(25);
    await touchDrag(
      page,
      { x: seen!.x, y: seen!.y - seen!.r! * 0.3 },
      { x: seen!.x, y: seen!.y + seen!.r! * 0.3 },
    );
    await poll(() => text(page, 'rotation-q')).not.toBe(q0);
    await poll(() => param(page, 'axis')).not.toBeNull();
    expect(ball).toBeDefined();
    await saveScreenshot(page, 'drag-rotation-touch-390');
    expect(errors).toEqual([]);
  });

  it('dragging p moves p and its image p′; q stays', async () => {
    const { page, errors } = await openView('view=rotation&lang=en');
    const q0 = await text(page, 'rotation-q');
    const image0 = await text(page, 'rotation-image');
    const { p } = await handles(page);
    await mouseDrag(page, p!, { x: p!.x + 60, y: p!.y + 40 });
    await poll(() => text(page, 'rotation-image')).not.toBe(image0);
    await poll(() => param(page, 'point')).not.toBeNull();
    expect(param(page, 'point')).not.toBe('0,2,6');
    expect(await text(page, 'rotation-q')).toBe(q0);
    expect(await page.getByTestId('point-x').inputValue()).toBe(param(page, 'point')!.split(',')[0]);
    expect(errors).toEqual([]);
  });

  it('dragging the knob on the axis turns the axis; the angle stays', async () => {
    const { page, errors } = await openView('view=rotation&lang=en');
    const { axis } = await handles(page);
    await mouseDrag(page, axis!, { x: axis!.x + 70, y: axis!.y });
    await poll(() => param(page, 'axis')).not.toBeNull();
    expect(param(page, 'axis')).not.toBe('0,0,-1');
    expect(param(page, 'angle')).toBe('60');
    expect(errors).toEqual([]);
  });
});

describe('gimbal view: dragging a ring', () => {
  it('turns that ring’s own angle; its slider and the URL follow, the others stay', async () => {
    const euler = '.gimbal-euler canvas';
    const { page, errors } = await openPage(
      chromium.browser,
      '/?view=gimbal&lang=en&alpha=30&beta=20&gamma=20',
    );
    await waitForDrawnCanvas(page, euler, { timeout: 30_000 });
    const { gamma } = await handles(page, euler);
    expect(gamma).toBeDefined();
    // across the line from the centre to the press: the way round the ring
    const dx = gamma!.x - gamma!.cx!;
    const dy = gamma!.y - gamma!.cy!;
    const len = Math.hypot(dx, dy);
    await mouseDrag(page, gamma!, { x: gamma!.x - (dy / len) * 50, y: gamma!.y + (dx / len) * 50 });
    // The URL is written in batches and Playwright hears of each write a little later: wait until
    // it has caught up with the field, which follows the ring at once.
    const field = () => page.getByTestId('gamma-number').inputValue();
    await poll(async () => Math.abs(Number(await field()) - Number(param(page, 'gamma') ?? NaN)) < 5e-4).toBe(
      true,
    );
    expect(param(page, 'gamma')).not.toBe('20');
    expect(param(page, 'alpha')).toBe('30');
    expect(param(page, 'beta')).toBe('20');
    await saveScreenshot(page, 'drag-gimbal-ring-1280');
    expect(errors).toEqual([]);
  });
});

describe('interpolation view: the keyframe editor', () => {
  const keysParam = (page: Page) => param(page, 'keys');
  const rows = (page: Page) => page.getByTestId('keyframe');
  const angles = (page: Page, row: number) =>
    Promise.all(
      ['alpha', 'beta', 'gamma'].map((a) => rows(page).nth(row).getByTestId(`keyframe-${a}`).inputValue()),
    );

  it('add, edit, reorder and remove round-trip through the URL and the text field; a reload restores them', async () => {
    const { page, errors } = await openPage(
      chromium.browser,
      '/?view=interpolation&lang=en&play=0&keys=0,0,0;90,0,0;0,45,0',
    );
    await rows(page).first().waitFor({ timeout: 30_000 });
    await poll(() => rows(page).count()).toBe(3);
    expect(await angles(page, 1)).toEqual(['90', '0', '0']);

    // add after the first: halfway to the second
    await rows(page).nth(0).getByRole('button', { name: 'Keyframe 1: Add after' }).click();
    await poll(() => keysParam(page)).toBe('0,0,0;45,0,0;90,0,0;0,45,0');
    expect(await page.getByTestId('keys').inputValue()).toBe('0,0,0;45,0,0;90,0,0;0,45,0');

    // edit an angle
    await rows(page).nth(1).getByTestId('keyframe-gamma').fill('12.5');
    await poll(() => keysParam(page)).toBe('0,0,0;45,0,12.5;90,0,0;0,45,0');
    expect(await page.getByTestId('keys').inputValue()).toBe('0,0,0;45,0,12.5;90,0,0;0,45,0');
    // a bad angle is refused with a message; what was typed stays
    await rows(page).nth(1).getByTestId('keyframe-beta').fill('9999');
    await expect
      .poll(() => page.locator('.keyframe-editor .field-error').first().textContent())
      .toContain('β');
    expect(await rows(page).nth(1).getByTestId('keyframe-beta').inputValue()).toBe('9999');
    expect(keysParam(page)).toBe('0,0,0;45,0,12.5;90,0,0;0,45,0');

    // move the last one up, then the first one down
    await rows(page).nth(3).getByTestId('keyframe-up').click();
    await poll(() => keysParam(page)).toBe('0,0,0;45,0,12.5;0,45,0;90,0,0');
    // the keyboard stays on the moved keyframe's button
    expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe(
      'Keyframe 3: Move up',
    );
    await rows(page).nth(0).getByTestId('keyframe-down').click();
    await poll(() => keysParam(page)).toBe('45,0,12.5;0,0,0;0,45,0;90,0,0');

    // remove down to two; the last remove is refused with a message
    await rows(page).nth(0).getByTestId('keyframe-remove').click();
    await rows(page).nth(0).getByTestId('keyframe-remove').click();
    await poll(() => keysParam(page)).toBe('0,45,0;90,0,0');
    // aria-disabled: still focusable and pressable (Playwright counts it as disabled, hence force)
    await rows(page).nth(0).getByTestId('keyframe-remove').click({ force: true });
    await poll(() => rows(page).count()).toBe(2);
    await expect
      .poll(() => page.locator('.keyframe-editor .field-error').first().textContent())
      .toBe('At least two keyframes remain.');

    // the text field imports: the list follows
    await page.getByTestId('keys').fill('10,20,30;40,50,60;70,80,90');
    await page.getByTestId('keys').press('Enter');
    await poll(() => rows(page).count()).toBe(3);
    expect(await angles(page, 2)).toEqual(['70', '80', '90']);
    await poll(() => keysParam(page)).toBe('10,20,30;40,50,60;70,80,90');
    await saveScreenshot(page, 'drag-keyframes-1280');

    await page.reload();
    await poll(() => rows(page).count()).toBe(3);
    expect(await angles(page, 1)).toEqual(['40', '50', '60']);
    expect(await page.getByTestId('keys').inputValue()).toBe('10,20,30;40,50,60;70,80,90');
    expect(errors).toEqual([]);
  }, 150_000);

  it('is labelled in German', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=interpolation&lang=de&play=0', {
      viewport: { width: 390, height: 844 },
    });
    await poll(() => rows(page).count()).toBe(3);
    await expect(page.getByRole('button', { name: 'Schlüsselbild 2: Nach oben' }).count()).resolves.toBe(1);
    await rows(page).nth(2).scrollIntoViewIfNeeded();
    await saveScreenshot(page, 'drag-keyframes-de-390');
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    expect(errors).toEqual([]);
  });
});
