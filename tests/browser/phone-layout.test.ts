// Every view on a phone (390×844): no sideways page scroll, a compact header whose menu works by
// click, tap and keyboard, touch-sized controls; scene labels readable in the dark theme; the
// calculator's 3D preview; the loading notes; short export file names.
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { contrastRatio } from './contrast';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot, waitForDrawnCanvas } from './page';

const axePath = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

const PHONE = { viewport: { width: 390, height: 844 } };
const VIEWS = [
  'calc',
  'rotation',
  'gimbal',
  'interpolation',
  'hamilton',
  'chapter-2',
  'chapter-3',
  'chapter-4',
  'chapter-5',
] as const;
/** The paper's rotation (§3.3 with the axis +z): q = cos 30° + sin 30° k turns p = 2j + 6k. */
const ROTATION_EXPR = encodeURIComponent('q = cos(30°) + sin(30°)k; p = 2j + 6k; q*p*conj(q)');

/** Waits until the view has mounted, its fonts are in and two frames are painted. */
async function settled(page: Page): Promise<void> {
  await page.waitForSelector('main .view > *', { state: 'attached', timeout: 30_000 });
  await page.evaluate(async () => {
    await document.fonts.ready;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
}

describe('phone layout (390×844)', () => {
  it.each(
    VIEWS.flatMap((view) => [[view, 'lang=en&theme=light'] as const, [view, 'lang=de&theme=dark'] as const]),
  )('%s (%s): no sideways scroll, header at most 120 px', async (view, extra) => {
    const { page, errors } = await openPage(chromium.browser, `/?view=${view}&${extra}`, PHONE);
    await settled(page);
    if (view === 'calc') await page.locator('[data-testid="result"][data-components]').waitFor();
    const size = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      inner: innerWidth,
      header: document.querySelector('header.top')!.getBoundingClientRect().height,
    }));
    expect(size.scroll).toBeLessThanOrEqual(size.inner);
    expect(size.header).toBeLessThanOrEqual(120);
    await saveScreenshot(page, `phone-${view}-${extra.replace(/\W+/g, '-')}`);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the calculator with a rotation and its action buttons stays within 390 px', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?lang=de&expr=${ROTATION_EXPR}`, PHONE);
    await page.locator('[data-testid="result"][data-components]').waitFor();
    await settled(page);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    // "Teilen / einbetten" on one line: a button no taller than one line of its text and padding.
    const share = await page.getByTestId('share').boundingBox();
    expect(share!.height).toBeLessThan(48);
    expect(share!.x + share!.width).toBeLessThanOrEqual(390);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('the header menu', () => {
  it('opens and closes by click, and by keyboard with Escape giving the focus back', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=rotation&lang=en', PHONE);
    await settled(page);
    const button = page.getByTestId('menu-button');
    const nav = page.locator('#site-nav');
    await expect(nav.isVisible()).resolves.toBe(false);
    await expect(button.getAttribute('aria-controls')).resolves.toBe('site-nav');

    await button.click();
    await expect(button.getAttribute('aria-expanded')).resolves.toBe('true');
    await expect(nav.isVisible()).resolves.toBe(true);
    await saveScreenshot(page, 'phone-menu-open');
    await button.click();
    await expect(button.getAttribute('aria-expanded')).resolves.toBe('false');
    await expect(nav.isVisible()).resolves.toBe(false);

    // Keyboard: Enter opens and moves to the first link, Escape closes and returns to the button.
    await button.focus();
    await page.keyboard.press('Enter');
    await expect(button.getAttribute('aria-expanded')).resolves.toBe('true');
    await expect(page.evaluate(() => document.activeElement?.textContent)).resolves.toBe('Calculator');
    await page.keyboard.press('Escape');
    await expect(button.getAttribute('aria-expanded')).resolves.toBe('false');
    await expect(page.evaluate(() => document.activeElement?.getAttribute('data-testid'))).resolves.toBe(
      'menu-button',
    );

    // A tap outside closes it; a link in it navigates (and the new page's menu is closed).
    await button.click();
    await page.mouse.click(200, 600);
    await expect(button.getAttribute('aria-expanded')).resolves.toBe('false');
    await button.click();
    await nav.getByText('Gimbal lock').click();
    await page.waitForSelector('.view-gimbal > *');
    await expect(page.getByTestId('menu-button').getAttribute('aria-expanded')).resolves.toBe('false');
    expect(new URL(page.url()).searchParams.get('view')).toBe('gimbal');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('open on a phone, in German and dark, has no serious axe violation', async () => {
    const { page } = await openPage(chromium.browser, '/?view=calc&lang=de&theme=dark', PHONE);
    await settled(page);
    await page.getByTestId('menu-button').click();
    await page.locator('#site-nav').waitFor({ state: 'visible' });
    await page.addScriptTag({ path: axePath });
    const serious = await page.evaluate(async () => {
      type Result = { violations: { id: string; impact: string | null }[] };
      const axe = (window as unknown as { axe: { run(ctx: Document): Promise<Result> } }).axe;
      return (await axe.run(document)).violations
        .filter((v) => v.impact === 'serious' || v.impact === 'critical')
        .map((v) => v.id);
    });
    expect(serious).toEqual([]);
    await page.context().close();
  });

  it('is not there on a laptop, where the links fit in one row', async () => {
    const { page } = await openPage(chromium.browser, '/?view=calc&lang=de');
    await settled(page);
    await expect(page.getByTestId('menu-button').isVisible()).resolves.toBe(false);
    await expect(page.locator('#site-nav').isVisible()).resolves.toBe(true);
    const header = await page.locator('header.top').boundingBox();
    expect(header!.height).toBeLessThan(80);
    await page.context().close();
  });
});

describe('touch', () => {
  it('gives every control a target of at least 44 × 44 px on a coarse pointer', async () => {
    for (const view of ['rotation', 'calc', 'gimbal'] as const) {
      const { page } = await openPage(chromium.browser, `/?view=${view}&lang=de`, {
        ...PHONE,
        isMobile: true,
        hasTouch: true,
      });
      await settled(page);
      expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
      expect(await page.evaluate(() => innerWidth)).toBe(390);
      const small = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('button, .btn, select, input[type="number"], summary')]
          .filter((el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden')
          .map((el) => ({ el, box: el.getBoundingClientRect() }))
          .filter(({ el, box }) => box.height < 44 || (el.matches('button') && box.width < 44))
          .map(({ el, box }) => `${el.tagName} "${el.textContent}" ${box.width}×${box.height}`),
      );
      expect(small, view).toEqual([]);
      await page.context().close();
    }
  });
});

describe('scene labels follow the theme', () => {
  it.each([
    ['rotation', 'dark'],
    ['gimbal', 'dark'],
    ['interpolation', 'dark'],
    ['rotation', 'light'],
  ] as const)('%s, %s theme: label ink against the scene at least 4.5 : 1', async (view, theme) => {
    const { page } = await openPage(chromium.browser, `/?view=${view}&theme=${theme}&lang=de`);
    await settled(page);
    const boxes = await page.$$eval('[data-testid="scene"]', (all) =>
      all.map((box) => ({ ink: box.dataset.labelInk ?? '', back: getComputedStyle(box).backgroundColor })),
    );
    expect(boxes.length).toBeGreaterThan(0);
    for (const { ink, back } of boxes) {
      expect(ink).toMatch(/^rgb/);
      expect(contrastRatio(ink, back)).toBeGreaterThanOrEqual(4.5);
    }
    await page.context().close();
  });

  it('draws light label pixels on the dark rotation scene', async () => {
    const { page } = await openPage(chromium.browser, '/?view=rotation&theme=dark&lang=en');
    await settled(page);
    const canvas = '[data-testid="scene"] canvas';
    await waitForDrawnCanvas(page, canvas);
    // Grey pixels (no hue: not an arrow, the axis or the arc) at 4.5 : 1 or more against the scene's
    // background can only be the labels x, y, z, n, p, p′ and 60°; dark ink would give none.
    const bright = await page.$eval(canvas, (source) => {
      const c = source as HTMLCanvasElement;
      const copy = document.createElement('canvas');
      [copy.width, copy.height] = [c.width, c.height];
      const ctx = copy.getContext('2d')!;
      ctx.drawImage(c, 0, 0);
      const { data } = ctx.getImageData(0, 0, c.width, c.height);
      const lin = (v: number) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4);
      const back = getComputedStyle(c.parentElement!).backgroundColor.match(/\d+/g)!.map(Number);
      const lb = 0.2126 * lin(back[0]!) + 0.7152 * lin(back[1]!) + 0.0722 * lin(back[2]!);
      let count = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b] = [data[i]!, data[i + 1]!, data[i + 2]!];
        if (Math.max(r, g, b) - Math.min(r, g, b) > 24) continue;
        const l = 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
        if ((l + 0.05) / (lb + 0.05) >= 4.5) count++;
      }
      return count;
    });
    expect(bright).toBeGreaterThan(200);
    await page.context().close();
  });
});

describe('the calculator preview', () => {
  it('previews q of q·p·q* with steady numbers, its PNG menu clear of the caption', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?lang=en&expr=${ROTATION_EXPR}`);
    await page.locator('.preview [data-testid="scene"] canvas').waitFor({ timeout: 30_000 });
    const figure = page.locator('.preview');
    await expect(figure.getAttribute('data-reads')).resolves.toBe('rotation');
    // q = cos 30° + sin 30° k, a unit quaternion: its own numbers, not those of the point −√3i + j + 6k.
    const expected = `[${Math.cos(Math.PI / 6).toFixed(3)}, (0.000, 0.000, ${Math.sin(Math.PI / 6).toFixed(3)})]`;
    const readout = () => page.getByTestId('orientation').textContent();
    await expect.poll(readout).toBe(expected);
    await expect(figure.locator('figcaption').textContent()).resolves.toContain('The rotation q');
    const canvas = '.preview canvas';
    await waitForDrawnCanvas(page, canvas);
    const picture = () => page.$eval(canvas, (c) => (c as HTMLCanvasElement).toDataURL());
    const before = await picture();
    await expect.poll(picture, { timeout: 10_000 }).not.toBe(before); // the aeroplane turns
    expect(await readout()).toBe(expected); // its numbers do not

    await figure.scrollIntoViewIfNeeded();
    await figure.locator('.scene-export summary').click();
    const menu = (await figure.locator('.scene-export-menu').boundingBox())!;
    const caption = (await figure.locator('figcaption').boundingBox())!;
    const scene = (await figure.locator('.preview-scene').boundingBox())!;
    expect(menu.y + menu.height).toBeLessThanOrEqual(caption.y);
    expect(menu.y).toBeGreaterThanOrEqual(scene.y);
    await saveScreenshot(page, 'calc-preview-menu-open');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('still reads a plain quaternion result as a rotation', async () => {
    const { page } = await openPage(chromium.browser, '/?lang=en&expr=2k');
    const figure = page.locator('.preview');
    await page.getByTestId('orientation').waitFor({ state: 'attached' });
    await expect
      .poll(() => page.getByTestId('orientation').textContent())
      .toBe('[0.000, (0.000, 0.000, 1.000)]');
    await expect(figure.getAttribute('data-reads')).resolves.toBe('result');
    await page.context().close();
  });
});

describe('loading', () => {
  it('shows a note in the served HTML, before any script, that the app replaces', async () => {
    const html = await (await fetch(inject('baseUrl'))).text();
    expect(html).toMatch(/<div class="boot" role="status" data-testid="boot">/);
    expect(html).toMatch(/wird geladen/);
    const { page } = await openPage(chromium.browser, '/?lang=en');
    await settled(page);
    await expect(page.getByTestId('boot').count()).resolves.toBe(0);
    await page.context().close();
  });

  it('shows a note while a view’s code loads, gone once it has mounted', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=calc&lang=de');
    await settled(page);
    let release = () => {};
    const held = new Promise<void>((resolve) => (release = resolve));
    await page.route('**/src/ui/views/hamilton-view.ts*', async (route) => {
      await held;
      await route.continue();
    });
    await page.locator('nav a', { hasText: 'Hamilton' }).click();
    const note = page.getByTestId('view-loading');
    await note.waitFor({ state: 'visible' });
    await expect(note.getAttribute('role')).resolves.toBe('status');
    await expect(note.textContent()).resolves.toContain('geladen');
    release();
    await page.waitForSelector('.view-hamilton > *');
    await expect(note.count()).resolves.toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('export file names', () => {
  it('saves a scene as qlab-rotation-720p.png', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?view=rotation&lang=de', {
      acceptDownloads: true,
    });
    await waitForDrawnCanvas(page, '[data-testid="scene"] canvas');
    await page.locator('.scene-export summary').click();
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.locator('.scene-export-menu [data-size="1280x720"]').click(),
    ]);
    expect(download.suggestedFilename()).toBe('qlab-rotation-720p.png');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
