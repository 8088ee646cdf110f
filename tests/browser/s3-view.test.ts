// The S³ view in real Chromium: it draws, follows q (field → URL → picture → readouts), its links
// carry q and the path, bad URL values give the notice instead of a crash; and every view's
// container names its view in `data-view`.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { launchChromium } from './chromium';
import { VIEWS } from '../../src/ui/url-state';
import {
  canvasPixelHash,
  canvasPixelStats,
  openPage,
  saveScreenshot,
  useChromium,
  waitForDrawnCanvas,
  waitForUrlParam,
} from './page';

const S3_CANVAS = '.s3-scene canvas';
const PLANES_CANVAS = '.s3-planes canvas';

const chromium = useChromium();

async function open(query: string, options: Parameters<typeof openPage>[2] = {}) {
  const opened = await openPage(chromium.browser, `/?${query}`, options);
  // generous: seven of us share two cores, and the view's chunk loads three.js first
  await opened.page.waitForSelector('main .view > *', { state: 'attached', timeout: 30_000 });
  if (query.includes('view=s3')) await opened.page.waitForSelector(S3_CANVAS, { timeout: 30_000 });
  return opened;
}

const text = (page: Page, testId: string) => page.getByTestId(testId).textContent();
const href = async (page: Page, testId: string) =>
  new URL((await page.getByTestId(testId).getAttribute('href'))!, page.url());

describe('S³ view', () => {
  it('draws q, −q and the aeroplanes, and follows q from the angle field to URL, picture and links', async () => {
    const { page, errors } = await open('view=s3&lang=en');
    await expect(page.locator('main [data-view="s3"]').count()).resolves.toBe(1);
    await waitForDrawnCanvas(page, S3_CANVAS, { minColors: 20 });
    await waitForDrawnCanvas(page, PLANES_CANVAS, { minColors: 20 });
    const stats = await canvasPixelStats(page, S3_CANVAS);
    expect(stats.opaque).toBeGreaterThan(stats.width * stats.height * 0.02);

    // default q = 120° about (1, 1, 1) = ½(1 + i + j + k); by hand: P(q) = (½, ½, ½)/(3/2) = (⅓, ⅓, ⅓)
    // and P(−q) = (−½, −½, −½)/(1 − ½) = (−1, −1, −1), the inversion −p/|p|² of (⅓, ⅓, ⅓)
    await expect(text(page, 's3-q')).resolves.toBe('q = [0.5; (0.5; 0.5; 0.5)]');
    await expect(text(page, 's3-minus-q')).resolves.toBe('−q = [-0.5; (-0.5; -0.5; -0.5)]');
    await expect(text(page, 's3-point-q')).resolves.toBe('P(q) = (0.333; 0.333; 0.333)');
    await expect(text(page, 's3-point-minus-q')).resolves.toBe('P(−q) = (-1; -1; -1)');
    await saveScreenshot(page, 's3-en-1280');

    const before = await canvasPixelHash(page, S3_CANVAS);
    const planesBefore = await canvasPixelHash(page, PLANES_CANVAS);
    await page.getByTestId('angle-number').fill('180');
    // a half turn is a pure unit quaternion: P(q) = (1, 1, 1)/√3 on the unit sphere, and so is P(−q)
    await expect(text(page, 's3-point-q')).resolves.toBe('P(q) = (0.577; 0.577; 0.577)');
    await expect(text(page, 's3-point-minus-q')).resolves.toBe('P(−q) = (-0.577; -0.577; -0.577)');
    await waitForUrlParam(page, 'angle', '180', 30_000);
    await expect.poll(() => canvasPixelHash(page, S3_CANVAS), { timeout: 30_000 }).not.toBe(before);
    await expect.poll(() => canvasPixelHash(page, PLANES_CANVAS), { timeout: 30_000 }).not.toBe(planesBefore);

    const rotation = await href(page, 's3-link-rotation');
    expect(rotation.searchParams.get('view')).toBe('rotation');
    expect(rotation.searchParams.get('axis')).toBe('1,1,1');
    expect(rotation.searchParams.get('angle')).toBe('180');
    const calc = await href(page, 's3-link-calc');
    expect(calc.searchParams.get('view')).toBe('calc');
    expect(calc.searchParams.get('expr')).toBe('rot((1, 1, 1), 180°)');
    const interpolation = await href(page, 's3-link-interpolation');
    expect(interpolation.searchParams.get('view')).toBe('interpolation');
    // a = 170° about x, b = 170° about z: the paper's Euler angles (α about z, γ about x)
    expect(interpolation.searchParams.get('keys')).toBe('0,0,170;170,0,0');

    // the rotation view opened by the link shows the same q
    await page.goto(rotation.href);
    await expect
      .poll(() => text(page, 'rotation-q'), { timeout: 30_000 })
      .toBe('q = [0; (0.577; 0.577; 0.577)]');
    expect(errors).toEqual([]);
  });

  it('tells where −q is drawn when it lies far out, and where the path flips to −b', async () => {
    // q = 30° about z: P(−q) = −cot(7.5°)·ẑ, about 7.6 from the origin
    const { page, errors } = await open('view=s3&lang=de&axis=0,0,1&angle=30&a=1,0,0,0&b=-0.5,0.5,0.5,0.5');
    await waitForDrawnCanvas(page, S3_CANVAS, { minColors: 20 });
    const far = page.getByTestId('s3-far-note');
    await expect(far.count()).resolves.toBe(1);
    await expect(far.textContent()).resolves.toContain('−q liegt weit draußen (Abstand 7,6 vom Ursprung)');
    // a·b = −0.5 < 0: both methods run to −b
    await expect(page.getByTestId('s3-flipped').count()).resolves.toBe(1);
    // at a full turn q = −1: at infinity, said so
    await page.getByTestId('angle-number').fill('360');
    await expect(far.textContent()).resolves.toContain('q = −1 liegt im Unendlichen');
    expect(errors).toEqual([]);
  });

  it('a path typed into a and b reaches the URL normalised; a zero b is refused with a message', async () => {
    const { page, errors } = await open('view=s3&lang=en');
    await page.getByTestId('b-y').fill('2');
    for (const c of ['w', 'x', 'z']) await page.getByTestId(`b-${c}`).fill('0');
    await waitForUrlParam(page, 'b', '0,0,1,0', 30_000);
    await page.getByTestId('b-y').fill('0');
    await expect(page.locator('.panel .field-error', { hasText: 'zero quaternion' }).count()).resolves.toBe(
      1,
    );
    // the last valid b stays (URL unchanged) and the play button still runs the path
    expect(new URL(page.url()).searchParams.get('b')).toBe('0,0,1,0');
    const frames = async () => Number(await page.locator(S3_CANVAS).getAttribute('data-frames'));
    const settled = () => page.locator(S3_CANVAS).getAttribute('data-settled');
    const framesBefore = await frames();
    await page.getByTestId('play').click();
    // while it plays (3 s) the frame loop is busy; once the path is run, it is idle and draws no more
    await expect.poll(settled, { timeout: 15_000, interval: 50 }).toBe('false');
    await expect.poll(frames, { timeout: 15_000 }).toBeGreaterThan(framesBefore + 3);
    await expect.poll(settled, { timeout: 15_000 }).toBe('true');
    const framesSettled = await frames();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(await frames()).toBe(framesSettled);
    expect(errors).toEqual([]);
  });

  it('bad URL values give the notice, not a crash', async () => {
    const { page, errors } = await open(
      'view=s3&lang=de&axis=0,0,0&angle=1e999&a=0,0,0,0&b=1,2,x,4&cam=0,0,0',
    );
    await waitForDrawnCanvas(page, S3_CANVAS, { minColors: 20 });
    const notice = page.getByTestId('param-notice');
    await expect(notice.textContent()).resolves.toContain('(axis, angle, a, b, cam)');
    // the defaults are shown instead
    await expect(text(page, 's3-q')).resolves.toBe('q = [0,5; (0,5; 0,5; 0,5)]');
    expect(errors).toEqual([]);
  });

  it('without WebGL says so once, leaves the aeroplanes out and still computes q', async () => {
    const noGl = await launchChromium(['--disable-webgl', '--disable-3d-apis']);
    try {
      const { page, errors } = await openPage(noGl.browser, '/?view=s3&lang=en&angle=90');
      await page.waitForSelector('main .view > *', { state: 'attached', timeout: 30_000 });
      await expect(page.getByTestId('no-webgl').textContent()).resolves.toContain('needs WebGL');
      // one message: the second picture is left out, not given a second "needs WebGL"
      await expect(page.getByTestId('no-webgl').count()).resolves.toBe(1);
      await expect(page.locator('.s3-planes').count()).resolves.toBe(0);
      // 90° about (1, 1, 1): [cos 45°; sin 45°/√3·(1, 1, 1)]
      await expect(text(page, 's3-q')).resolves.toBe('q = [0.707; (0.408; 0.408; 0.408)]');
      expect(errors).toEqual([]);
    } finally {
      await noGl.close();
    }
  });
});

// Looked at by us (test-artifacts/): a laptop, a phone, a 320×240 embed, light and dark, de and en.
const SHOTS: [string, string, { width: number; height: number }][] = [
  ['s3-de-dark-1280', 'view=s3&lang=de&theme=dark', { width: 1280, height: 800 }],
  ['s3-en-phone', 'view=s3&lang=en', { width: 390, height: 844 }],
  ['s3-de-dark-phone', 'view=s3&lang=de&theme=dark&angle=40', { width: 390, height: 844 }],
  ['s3-embed-320-en', 'view=s3&lang=en&embed=1', { width: 320, height: 240 }],
  ['s3-embed-320-de-dark', 'view=s3&lang=de&embed=1&theme=dark', { width: 320, height: 240 }],
];

describe('S³ view on other screens', () => {
  it.each(SHOTS)(
    '%s: drawn, no sideways scroll (an embed: no scroll at all)',
    async (name, query, viewport) => {
      const { page, errors } = await open(query, { viewport });
      await waitForDrawnCanvas(page, S3_CANVAS, { minColors: 20 });
      const overflow = await page.evaluate(() => ({
        x: document.documentElement.scrollWidth - document.documentElement.clientWidth,
        y: document.documentElement.scrollHeight - document.documentElement.clientHeight,
      }));
      expect(overflow.x).toBeLessThanOrEqual(0);
      if (query.includes('embed=1')) expect(overflow.y).toBeLessThanOrEqual(0);
      await saveScreenshot(page, name);
      // the whole page too, to see the panel and the guide under the picture
      if (!query.includes('embed=1'))
        await page.screenshot({
          path: join(process.cwd(), 'test-artifacts', `${name}-full.png`),
          fullPage: true,
        });
      expect(errors).toEqual([]);
    },
  );
});

describe('every view', () => {
  it.each(VIEWS.map((v) => [v]))('%s has its name in data-view on its container', async (view) => {
    const { page, errors } = await open(`view=${view}&lang=en`);
    await expect(page.locator(`main > .view[data-view="${view}"]`).count()).resolves.toBe(1);
    await expect(page.locator('[data-view]').count()).resolves.toBe(1);
    expect(errors).toEqual([]);
  });
});
