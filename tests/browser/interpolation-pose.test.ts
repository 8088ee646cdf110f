// Posing a keyframe by dragging an aeroplane in the interpolation view (mouse and touch): the posed
// keyframe's fields, the text form and the URL's `keys` follow, and the four aeroplanes show exactly
// that keyframe (compared as quaternions, from the scene's `data-orientations`, against the paper's
// qx(γ)·qy(β)·qz(α) multiplied out here). Where to press comes from the canvas' `data-handles`.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openPage, saveScreenshot, useChromium, waitForDrawnCanvas } from './page';

const CANVAS = '[data-testid="scene"] canvas';
const METHODS = ['euler', 'nlerp', 'slerp', 'squad'] as const;

const chromium = useChromium();

const poll = <T>(read: () => T | Promise<T>) => expect.poll(read, { timeout: 15_000, interval: 100 });
const param = (page: Page, name: string) => new URL(page.url()).searchParams.get(name);
const rows = (page: Page) => page.getByTestId('keyframe');
const angles = async (page: Page, row: number) =>
  (
    await Promise.all(
      ['alpha', 'beta', 'gamma'].map((a) => rows(page).nth(row).getByTestId(`keyframe-${a}`).inputValue()),
    )
  ).map(Number) as [number, number, number];

type Q = [number, number, number, number];
const mulQ = ([a, b, c, d]: Q, [e, f, g, h]: Q): Q => [
  a * e - b * f - c * g - d * h,
  a * f + b * e + c * h - d * g,
  a * g - b * h + c * e + d * f,
  a * h + b * g - c * f + d * e,
];
/** qx(γ)·qy(β)·qz(α), the paper's M = Rx(γ)·Ry(β)·Rz(α), angles in degrees. */
function paperQuat([alpha, beta, gamma]: [number, number, number]): Q {
  const half = (deg: number) => (deg * Math.PI) / 360;
  const about = (axis: number, deg: number): Q => {
    const q: Q = [Math.cos(half(deg)), 0, 0, 0];
    q[axis] = Math.sin(half(deg));
    return q;
  };
  return mulQ(about(1, gamma), mulQ(about(2, beta), about(3, alpha)));
}
/** The largest component difference of two quaternions, up to sign (q and −q are one rotation). */
const apart = (p: Q, q: Q) =>
  Math.min(...[1, -1].map((s) => Math.max(...p.map((v, i) => Math.abs(v - s * q[i]!)))));

/** The orientations the four aeroplanes show now. */
const shown = (page: Page) =>
  page.$eval('[data-testid="scene"]', (box) =>
    JSON.parse((box as HTMLElement).dataset.orientations ?? '{}'),
  ) as Promise<Record<string, Q>>;

/** How far the farthest aeroplane's pose is from the keyframe `key`. */
const offPose = async (page: Page, key: [number, number, number]) => {
  const poses = await shown(page);
  return Math.max(...METHODS.map((m) => (poses[m] ? apart(poses[m], paperQuat(key)) : Infinity)));
};

/** The arcball of `lane` in page coordinates, once the scene publishes it (only while posing). */
async function ball(page: Page, lane: (typeof METHODS)[number]) {
  await poll(() =>
    page.$eval(CANVAS, (c, l) => JSON.parse((c as HTMLElement).dataset.handles ?? '{}')[l] ?? null, lane),
  ).not.toBeNull();
  return page.$eval(
    CANVAS,
    (c, l) => {
      const box = c.getBoundingClientRect();
      const b = JSON.parse((c as HTMLElement).dataset.handles!)[l] as { x: number; y: number; r: number };
      return { x: b.x + box.left, y: b.y + box.top, r: b.r };
    },
    lane,
  );
}

async function mouseDrag(page: Page, points: { x: number; y: number }[]) {
  await page.mouse.move(points[0]!.x, points[0]!.y);
  await page.mouse.down();
  for (const p of points.slice(1)) await page.mouse.move(p.x, p.y, { steps: 4 });
  await page.mouse.up();
}

async function openView(query: string, options = {}) {
  const opened = await openPage(chromium.browser, `/?view=interpolation&play=0&${query}`, options);
  await waitForDrawnCanvas(opened.page, CANVAS, { timeout: 30_000 });
  return opened;
}

describe('interpolation view: posing a keyframe by dragging', () => {
  it('a mouse drag turns the posed keyframe: its fields, the text and keys follow; all four show it', async () => {
    const { page, errors } = await openView('lang=en&keys=0,0,0;90,0,0;0,45,0');
    const toggle = rows(page).nth(1).getByTestId('keyframe-pose');
    await toggle.click();
    await poll(() => toggle.getAttribute('aria-pressed')).toBe('true');
    expect(await page.getByTestId('t-number').inputValue()).toBe('0.5');
    expect(await page.getByTestId('pose-hint').textContent()).toContain('Keyframe 2');
    await poll(() => offPose(page, [90, 0, 0])).toBeLessThan(1e-5);

    const b = await ball(page, 'slerp');
    expect(b.r).toBeGreaterThan(30); // a ball big enough to grab
    await mouseDrag(page, [
      { x: b.x - b.r * 0.4, y: b.y + b.r * 0.1 },
      { x: b.x + b.r * 0.4, y: b.y - b.r * 0.2 },
    ]);
    await poll(() => param(page, 'keys')).not.toBe('0,0,0;90,0,0;0,45,0');
    const key = await angles(page, 1);
    expect(key).not.toEqual([90, 0, 0]);
    expect(await angles(page, 0)).toEqual([0, 0, 0]);
    expect(await angles(page, 2)).toEqual([0, 45, 0]);
    const text = `0,0,0;${key.join(',')};0,45,0`;
    expect(await page.getByTestId('keys').inputValue()).toBe(text);
    await poll(() => param(page, 'keys')).toBe(text);
    // what is shown is the keyframe the fields say, in all four aeroplanes
    await poll(() => offPose(page, key)).toBeLessThan(1e-5);
    expect(await page.getByTestId('play').textContent()).toBe('Play');
    await saveScreenshot(page, 'pose-drag-1280-en');

    // the toggle again ends posing: the balls are gone and a drag on an aeroplane orbits the camera
    await toggle.click();
    await poll(() => toggle.getAttribute('aria-pressed')).toBe('false');
    await poll(() => page.$eval(CANVAS, (c) => (c as HTMLElement).dataset.handles)).toBe('{}');
    await mouseDrag(page, [
      { x: b.x - 30, y: b.y },
      { x: b.x + 40, y: b.y - 10 },
    ]);
    await poll(() => param(page, 'cam')).not.toBeNull();
    expect(param(page, 'keys')).toBe(text);
    expect(errors).toEqual([]);
  }, 120_000);

  it('at gimbal lock (β = 90°) a drag there and back gives the typed keyframe back', async () => {
    const { page, errors } = await openView('lang=en&keys=0,0,0;30,90,50;0,45,0');
    await rows(page).nth(1).getByTestId('keyframe-pose').click();
    await poll(() => page.getByTestId('pose-hint').getAttribute('data-locked')).toBe('true');
    expect(await page.getByTestId('pose-hint').textContent()).toContain('gimbal lock');
    const b = await ball(page, 'euler');
    const start = { x: b.x, y: b.y + b.r * 0.2 };
    // one drag: away (the fields follow while the button is still down) and back to the start
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + b.r * 0.3, start.y, { steps: 4 });
    await poll(() => angles(page, 1)).not.toEqual([30, 90, 50]);
    const turned = await angles(page, 1);
    await poll(() => offPose(page, turned)).toBeLessThan(1e-5);
    expect(await page.locator(CANVAS).getAttribute('data-dragging')).toBe('euler');
    // back where it started, the arcball's turn is the identity again; γ is kept at the lock
    await page.mouse.move(start.x, start.y, { steps: 4 });
    await page.mouse.up();
    await poll(() => angles(page, 1)).toEqual([30, 90, 50]);
    await poll(() => param(page, 'keys')).toBe('0,0,0;30,90,50;0,45,0');
    await poll(() => offPose(page, [30, 90, 50])).toBeLessThan(1e-5);
    expect(errors).toEqual([]);
  }, 120_000);

  it('a touch drag on a phone poses the keyframe too; the editor follows a reorder', async () => {
    const { page, errors } = await openView('lang=de', {
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const keys0 = await page.getByTestId('keys').inputValue();
    const toggle = rows(page).nth(2).getByTestId('keyframe-pose');
    await toggle.click();
    await poll(() => toggle.getAttribute('aria-pressed')).toBe('true');
    expect(await page.getByTestId('pose-hint').textContent()).toContain('Schlüsselbild 3');
    await page.locator(CANVAS).scrollIntoViewIfNeeded();
    const b = await ball(page, 'squad');
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) =>
      cdp.send('Input.dispatchTouchEvent', {
        type,
        touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }],
      });
    await touch('touchStart', b.x, b.y - b.r * 0.4);
    for (let i = 1; i <= 6; i++) await touch('touchMove', b.x + i * 2, b.y - b.r * 0.4 + (i * b.r * 0.8) / 6);
    await touch('touchEnd', 0, 0);
    await poll(() => page.getByTestId('keys').inputValue()).not.toBe(keys0);
    const key = await angles(page, 2);
    await poll(() => offPose(page, key)).toBeLessThan(1e-5);
    await poll(() => param(page, 'keys')).toBe(await page.getByTestId('keys').inputValue());

    // moving the posed keyframe up keeps it posed, at its new place (t = 1/2 of three keys)
    await rows(page).nth(2).getByTestId('keyframe-up').click();
    await poll(() => rows(page).nth(1).getByTestId('keyframe-pose').getAttribute('aria-pressed')).toBe(
      'true',
    );
    expect(await page.getByTestId('t-number').inputValue()).toBe('0.5');
    expect(await page.getByTestId('pose-hint').textContent()).toContain('Schlüsselbild 2');
    await poll(() => offPose(page, key)).toBeLessThan(1e-5);
    expect(errors).toEqual([]);
  }, 120_000);

  it('Play ends posing and Esc does too', async () => {
    const { page, errors } = await openView('lang=en');
    const toggle = rows(page).nth(0).getByTestId('keyframe-pose');
    await toggle.click();
    await poll(() => toggle.getAttribute('aria-pressed')).toBe('true');
    await page.getByTestId('play').click();
    await poll(() => rows(page).nth(0).getByTestId('keyframe-pose').getAttribute('aria-pressed')).toBe(
      'false',
    );
    await page.getByTestId('play').click(); // pause
    await rows(page).nth(1).getByTestId('keyframe-pose').click();
    await poll(() => rows(page).nth(1).getByTestId('keyframe-pose').getAttribute('aria-pressed')).toBe(
      'true',
    );
    await page.keyboard.press('Escape');
    await poll(() => rows(page).nth(1).getByTestId('keyframe-pose').getAttribute('aria-pressed')).toBe(
      'false',
    );
    // the keyboard stays on the toggle
    expect(await page.evaluate(() => document.activeElement?.getAttribute('data-testid'))).toBe(
      'keyframe-pose',
    );
    expect(errors).toEqual([]);
  }, 90_000);
});

describe('interpolation view with the editor, posing: screenshots', () => {
  it.each([
    [1280, 800, 'en', 'light'],
    [1280, 800, 'de', 'dark'],
    [390, 844, 'en', 'dark'],
    [390, 844, 'de', 'light'],
  ] as const)('%i×%i %s %s: no sideways scroll', async (width, height, lang, theme) => {
    const { page, errors } = await openView(`lang=${lang}&theme=${theme}`, { viewport: { width, height } });
    await rows(page).nth(1).getByTestId('keyframe-pose').click();
    await poll(() => page.getByTestId('pose-hint').textContent()).toMatch(/2/);
    await page.waitForSelector(`${CANVAS}[data-handles*="slerp"]`);
    await saveScreenshot(page, `pose-${width}-${lang}-${theme}`);
    await rows(page).nth(1).scrollIntoViewIfNeeded();
    await saveScreenshot(page, `pose-${width}-${lang}-${theme}-editor`);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(width);
    expect(errors).toEqual([]);
  });
});
