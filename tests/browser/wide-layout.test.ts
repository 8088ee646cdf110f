// The scene views on a wide screen (a 1920 × 1080 projector): the picture takes most of the width
// and fits under the header with the controls beside it, the text keeps a readable measure, the
// renderer's drawing buffer follows the larger canvas; on a laptop (1280 × 800), with ?present=1 and
// in an embed the layout is the one it always was (views.css, "Wide screens").
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { RESOLUTION_STEPS, bufferRatio } from '../../src/scene/frame-budget';
import { openPage, saveScreenshot, useChromium } from './page';

const chromium = useChromium();

const VIEWS = ['rotation', 'gimbal', 'interpolation', 'hamilton', 's3'] as const;
type View = (typeof VIEWS)[number];

/** What a view draws in: its canvases, or the Hamilton triangle's drawing. */
const PICTURE = '.scene-view canvas, [data-testid="hamilton-diagram"] svg';

async function open(view: View, query: string, viewport: { width: number; height: number }) {
  // play=0: the interpolation view would otherwise play when opened; its size is what is measured
  const opened = await openPage(chromium.browser, `/?view=${view}&play=0&${query}`, { viewport });
  await opened.page.locator(PICTURE).first().waitFor();
  // a canvas' size is set by the host's ResizeObserver: wait until every one has drawn at its size
  await opened.page.waitForFunction(
    () =>
      [...document.querySelectorAll<HTMLCanvasElement>('.scene-view canvas')].every(
        (c) => c.dataset.settled === 'true' && Number(c.dataset.frames) > 0,
      ),
    null,
    { timeout: 30_000 },
  );
  return opened;
}

interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** CSS boxes of the view's pictures, each canvas with its drawing buffer and pixel ratio. */
function pictures(page: Page) {
  return page.$$eval(PICTURE, (elements) =>
    elements.map((e) => {
      const { x, y, width, height } = e.getBoundingClientRect();
      const canvas = e instanceof HTMLCanvasElement ? e : null;
      return {
        x,
        y,
        width,
        height,
        buffer: canvas && {
          width: canvas.width,
          height: canvas.height,
          ratio: Number(canvas.dataset.pixelRatio),
          // the whole CSS pixels the host sizes the buffer from, and the device's ratio
          cssWidth: canvas.clientWidth,
          cssHeight: canvas.clientHeight,
          deviceRatio: window.devicePixelRatio,
        },
      };
    }),
  );
}

/** The box around all of `boxes`. */
function union(boxes: readonly Box[]): Box {
  const left = Math.min(...boxes.map((b) => b.x));
  const top = Math.min(...boxes.map((b) => b.y));
  const right = Math.max(...boxes.map((b) => b.x + b.width));
  const bottom = Math.max(...boxes.map((b) => b.y + b.height));
  return { x: left, y: top, width: right - left, height: bottom - top };
}

/**
 * The most characters on one rendered line of each element at `selector` (its text's characters
 * grouped by the top of their boxes), so that a measure can be checked however the text wraps.
 */
function longestLines(page: Page, selector: string) {
  return page.$$eval(selector, (elements) =>
    elements.map((element) => {
      const perLine = new Map<number, number>();
      const walker = document.createTreeWalker(element, NodeFilter.SHOW_TEXT);
      const range = document.createRange();
      for (let node = walker.nextNode(); node; node = walker.nextNode()) {
        const text = node.textContent ?? '';
        for (let i = 0; i < text.length; i++) {
          range.setStart(node, i);
          range.setEnd(node, i + 1);
          const rect = range.getClientRects()[0];
          if (!rect) continue; // a collapsed space at a line's end
          const line = Math.round(rect.top + rect.height / 2);
          perLine.set(line, (perLine.get(line) ?? 0) + 1);
        }
      }
      return Math.max(0, ...perLine.values());
    }),
  );
}

/**
 * The renderer follows its canvas: the drawing buffer is the CSS size times the pixel ratio the host
 * reports, to the pixel (the host sizes it from the container's whole pixels, CSS may lay out
 * fractions of one), and that ratio is one the resolution policy gives a canvas of this size (the
 * device's times a step's scale, or less to keep to the step's pixel budget: frame-budget.ts).
 */
function expectBufferFollows({ width, height, buffer }: Awaited<ReturnType<typeof pictures>>[number]) {
  if (!buffer) return; // the Hamilton triangle is an SVG
  expect(Math.abs(buffer.width - width * buffer.ratio)).toBeLessThan(1);
  expect(Math.abs(buffer.height - height * buffer.ratio)).toBeLessThan(1);
  const allowed = RESOLUTION_STEPS.map((step) =>
    bufferRatio(buffer.deviceRatio, buffer.cssWidth, buffer.cssHeight, step),
  );
  expect(allowed.some((ratio) => Math.abs(ratio - buffer.ratio) < 1e-9)).toBe(true);
}

const horizontalOverflow = (page: Page) =>
  page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);

describe('the scene views at 1920 × 1080', () => {
  const viewport = { width: 1920, height: 1080 };

  for (const view of VIEWS)
    it(`${view}: the picture uses the width, fits under the header beside its controls`, async () => {
      const { page, errors } = await open(view, 'lang=de', viewport);
      const shown = await pictures(page);
      const picture = union(shown);
      expect(picture.width).toBeGreaterThanOrEqual(0.55 * viewport.width);
      // the main picture (the first) is taller than the 30rem it had at most before
      expect(shown[0]!.height).toBeGreaterThan(30 * 16);
      // the whole picture is in sight when the page opens, and so is the top of the panel beside it
      expect(picture.y + picture.height).toBeLessThanOrEqual(viewport.height);
      const panel = await page.locator('.scene-view .panel').boundingBox();
      expect(panel!.x).toBeGreaterThanOrEqual(picture.x + picture.width);
      expect(panel!.x + panel!.width).toBeLessThanOrEqual(viewport.width);
      expect(panel!.y).toBeLessThan(viewport.height / 2);
      expect(await horizontalOverflow(page)).toBe(0);
      for (const p of shown) expectBufferFollows(p);
      // the text keeps a readable measure (at most ~75 characters a line)
      const text = '.view-intro, .scene-caption, .legend, .s3-guide p, .panel .hint';
      for (const longest of await longestLines(page, text)) expect(longest).toBeLessThanOrEqual(75);
      await saveScreenshot(page, `wide-${view}-de`);
      expect(errors).toEqual([]);
    });

  it('keeps the same layout in English and in the dark theme', async () => {
    const { page, errors } = await open('s3', 'lang=en&theme=dark', viewport);
    const picture = union(await pictures(page));
    expect(picture.width).toBeGreaterThanOrEqual(0.55 * viewport.width);
    expect(picture.y + picture.height).toBeLessThanOrEqual(viewport.height);
    expect(await horizontalOverflow(page)).toBe(0);
    for (const longest of await longestLines(page, '.view-intro, .scene-caption, .legend, .s3-guide p'))
      expect(longest).toBeLessThanOrEqual(75);
    await saveScreenshot(page, 'wide-s3-en-dark');
    expect(errors).toEqual([]);
  });

  it('follows the window: a narrower one shrinks the canvas and its buffer', async () => {
    const { page } = await open('rotation', 'lang=en', viewport);
    const wide = (await pictures(page))[0]!;
    await page.setViewportSize({ width: 1500, height: 900 });
    // The CSS box shrinks at once, the buffer when the host's ResizeObserver has run and drawn:
    // wait until it has caught up (a canvas still `settled` from before may not have yet).
    await page.waitForFunction(
      (before) => {
        const canvas = document.querySelector<HTMLCanvasElement>('.scene-view canvas')!;
        const box = canvas.getBoundingClientRect();
        const ratio = Number(canvas.dataset.pixelRatio);
        const follows =
          Math.abs(canvas.width - box.width * ratio) < 1 && Math.abs(canvas.height - box.height * ratio) < 1;
        return box.width < before && follows && canvas.dataset.settled === 'true';
      },
      wide.width,
      { timeout: 15_000 },
    );
    const narrow = (await pictures(page))[0]!;
    expect(narrow.width).toBeGreaterThanOrEqual(0.55 * 1500);
    expect(narrow.y + narrow.height).toBeLessThanOrEqual(900);
    expectBufferFollows(narrow);
  });

  it('while the interpolation view plays, the buffer follows the pixel ratio its frame times give', async () => {
    // Under SwiftShader (as here) its frames are slow at 1920 × 1080 and the governor lowers the
    // ratio, down to the pixel budgets; on faster graphics it may stay at full resolution. Either
    // way the buffer is the canvas' size times the ratio the host reports, which the policy allows.
    const { page, errors } = await openPage(chromium.browser, '/?view=interpolation&lang=en', { viewport });
    await page.waitForFunction(
      () => Number(document.querySelector<HTMLCanvasElement>('.scene-view canvas')?.dataset.frames) >= 40,
      null,
      { timeout: 45_000 },
    );
    expectBufferFollows((await pictures(page))[0]!);
    expect(errors).toEqual([]);
  });

  it('leaves ?present=1 and the embeds as they were', async () => {
    for (const query of ['lang=de&present=1', 'lang=de&embed=1']) {
      const { page, errors } = await open('rotation', query, viewport);
      // the wide layout makes the section a grid with the intro beside the picture; these do not
      await expect(page.$eval('.scene-view', (e) => getComputedStyle(e).display)).resolves.toBe(
        query.includes('embed') ? 'flex' : 'block',
      );
      for (const picture of await pictures(page)) expectBufferFollows(picture);
      expect(errors).toEqual([]);
      await page.context().close();
    }
    // two pages, each with WebGL under SwiftShader: near a minute on a busy machine
  }, 120_000);
});

describe('the scene views at 1280 × 800', () => {
  // The layout below the breakpoint, worked out from the style sheets: main is 64rem (1024 px) less
  // 2 × 3rem padding = 928 px; the picture's column is that less the 1rem gap and the 20rem panel
  // (16rem..22rem and 22rem for the Hamilton triangle); a canvas is its box less the 1 px border.
  //   rotation, interpolation: 592 − 2 wide, min(62vh, 30rem) − 2 = 478 high
  //   gimbal: (592 − 0.75rem) split 3 : 2 = 348 and 232, less 2; min(52vh, 26rem) − 2 = 414 high
  //   S³: 590 × (min(58vh, 30rem) − 2 = 462), the aeroplanes 590 × (clamp(8rem, 24vh, 12rem) − 2)
  //   Hamilton: 928 − 16 − 352 = 560 wide, at most 28rem = 448 high
  const expected: Record<View, [number, number][]> = {
    rotation: [[590, 478]],
    interpolation: [[590, 478]],
    gimbal: [
      [346, 414],
      [230, 414],
    ],
    s3: [
      [590, 462],
      [590, 190],
    ],
    hamilton: [[560, 448]],
  };
  const viewport = { width: 1280, height: 800 };

  for (const view of VIEWS)
    it(`${view}: the canvases have the sizes they had`, async () => {
      const { page, errors } = await open(view, 'lang=en', viewport);
      const sizes = (await pictures(page)).map(({ width, height }) => [
        Math.round(width),
        Math.round(height),
      ]);
      expect(sizes).toEqual(expected[view]);
      expect(await horizontalOverflow(page)).toBe(0);
      expect(errors).toEqual([]);
    });
});
