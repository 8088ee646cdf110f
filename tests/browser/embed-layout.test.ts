// Every embedded view at slide sizes from 320×240 to 1920×1080, in a host page on another origin
// (localhost) than the app (127.0.0.1), as on a lecturer's deck: the frame's page never scrolls,
// nothing sticks out of the frame, no formula is wider than its box, the current step is inside the
// frame, the math is readable (≥ 11 px; ≥ 28 px presenting at 1920×1080), and the 3D canvases take at
// least a third of the frame. One page for the whole file: each view is loaded once, then its frame
// is resized, which is what a slide tool does too.
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { calculate } from '../../src/symbolic';
import { launchChromium, type LaunchedBrowser } from './chromium';

const SIZES = [
  [320, 240],
  [600, 400],
  [960, 540],
  [1280, 720],
  [1920, 1080],
] as const;

const PRODUCT = '(1 + j + k)(1 + i)';
const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';

let chromium: LaunchedBrowser;
let page: Page;
let appOrigin: string;
const errors: string[] = [];

beforeAll(async () => {
  chromium = await launchChromium();
  const app = new URL(inject('baseUrl'));
  appOrigin = app.origin;
  const hostOrigin = `${app.protocol}//localhost:${app.port}`;
  expect(hostOrigin).not.toBe(appOrigin);
  const context = await chromium.browser.newContext({ viewport: { width: 1920, height: 1080 } });
  page = await context.newPage();
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(`${hostOrigin}/tests/browser/fixtures/embed-host.html`);
}, 60_000);
afterAll(async () => {
  await chromium?.close();
});

function stepsOf(expr: string): number {
  const c = calculate(expr);
  if (!c.ok) throw new Error(`the engine rejected ${expr}`);
  return c.derivation.steps.length;
}

async function embedFrame(): Promise<Frame> {
  const frame = await (await page.$('#embed'))?.contentFrame();
  if (!frame) throw new Error('no embed frame');
  return frame;
}

/** What the host page (fixtures/embed-host.html) offers the test. */
interface HostPage {
  frameTo(src: string | null, width: number, height: number): void;
}

/** Loads `query` into the frame (or only resizes it) and waits for the layout after two frames. */
async function showIn(query: string | null, width: number, height: number, ready: string): Promise<Frame> {
  const src = query === null ? null : `${appOrigin}/index.html?${query}`;
  await page.evaluate(([s, w, h]) => (window as unknown as HostPage).frameTo(s, w, h), [
    src,
    width,
    height,
  ] as const);
  const frame = await embedFrame();
  await frame.waitForFunction(([w, h]) => innerWidth === w && innerHeight === h, [width, height], {
    timeout: 60_000,
  });
  await frame.waitForSelector(ready, { state: 'attached', timeout: 60_000 });
  await frame.evaluate(() => document.fonts.ready);
  await settled(frame);
  return frame;
}

/** Two animation frames: the fitting (one frame after a change) has run and been laid out. */
function settled(frame: Frame): Promise<void> {
  return frame.evaluate(
    () => new Promise<void>((done) => requestAnimationFrame(() => requestAnimationFrame(() => done()))),
  );
}

interface Layout {
  scrolls: { x: boolean; y: boolean };
  /** Visible elements outside the frame that no scroll box of their own can bring into it. */
  cut: string[];
  /** Formula boxes whose content is wider than the box. */
  wide: number;
  /** The current step's rectangle is inside the frame and inside its list's visible box. */
  currentInside: boolean | null;
  mathPx: number | null;
  canvasFraction: number;
}

function measure(frame: Frame): Promise<Layout> {
  return frame.evaluate(() => {
    const root = document.documentElement;
    const inFrame = (r: DOMRect) =>
      r.left >= -1 && r.top >= -1 && r.right <= innerWidth + 1 && r.bottom <= innerHeight + 1;
    const scrollBox = (el: Element) => {
      for (let p = el.parentElement; p && p !== document.body && p !== root; p = p.parentElement) {
        const { overflowX, overflowY } = getComputedStyle(p);
        if ([overflowX, overflowY].some((o) => o === 'auto' || o === 'scroll' || o === 'hidden')) return p;
      }
      return null;
    };
    const cut: string[] = [];
    for (const el of document.querySelectorAll('main *')) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.height === 0 || inFrame(r) || scrollBox(el)) continue;
      cut.push(`${el.tagName.toLowerCase()}.${el.className}`);
    }
    const wide = [...document.querySelectorAll<HTMLElement>('.step-math, .result')].filter(
      (box) => box.getClientRects().length > 0 && box.scrollWidth > box.clientWidth + 1,
    ).length;
    const current = document.querySelector('.step.current');
    let currentInside: boolean | null = null;
    if (current) {
      const r = current.getBoundingClientRect();
      const list = current.closest('.steps')!.getBoundingClientRect();
      currentInside = inFrame(r) && r.top >= list.top - 1 && r.bottom <= list.bottom + 1;
    }
    const math = document.querySelector('.step.current .katex') ?? document.querySelector('.step .katex');
    const canvases = [...document.querySelectorAll('canvas, [data-testid="hamilton-diagram"] svg')];
    const area = canvases.reduce((sum, c) => {
      const r = c.getBoundingClientRect();
      const w = Math.max(0, Math.min(r.right, innerWidth) - Math.max(r.left, 0));
      const h = Math.max(0, Math.min(r.bottom, innerHeight) - Math.max(r.top, 0));
      return sum + w * h;
    }, 0);
    return {
      scrolls: {
        x: root.scrollWidth > root.clientWidth || document.body.scrollWidth > document.body.clientWidth,
        y: root.scrollHeight > root.clientHeight || document.body.scrollHeight > document.body.clientHeight,
      },
      cut,
      wide,
      currentInside,
      mathPx: math ? Number.parseFloat(getComputedStyle(math).fontSize) : null,
      canvasFraction: area / (innerWidth * innerHeight),
    };
  });
}

async function shoot(name: string): Promise<void> {
  const { mkdirSync } = await import('node:fs');
  mkdirSync('test-artifacts', { recursive: true });
  await (await page.$('#embed'))!.screenshot({ path: `test-artifacts/${name}.png` });
}

/** Steps the embed to `step` through the message API, as a deck would, and waits for it. */
async function gotoStep(frame: Frame, step: number, total: number): Promise<void> {
  await page.evaluate(
    (n) =>
      (document.getElementById('embed') as HTMLIFrameElement).contentWindow!.postMessage(
        { type: 'qlab:goto', step: n },
        '*',
      ),
    step,
  );
  await frame.waitForFunction(
    (text) => document.querySelector('[data-testid="step-count"]')?.textContent === text,
    `Schritt ${step} von ${total}`,
  );
  await settled(frame);
}

const figures: string[] = [];
afterAll(() => console.log(`embed layout figures:\n${figures.join('\n')}`));

function expectFits(layout: Layout, label: string): void {
  expect(layout.scrolls, label).toEqual({ x: false, y: false });
  expect(layout.cut, label).toEqual([]);
  expect(layout.wide, label).toBe(0);
}

describe('embedded calculator at slide sizes', () => {
  it.each([
    ['step by step, compact input', PRODUCT, 'mode=step&input=compact', false],
    ['derivation only', ROTATION, 'mode=step&show=derivation', false],
    ['presenting', PRODUCT, 'present=1&show=derivation', true],
  ] as const)(
    '%s: fits, current step inside, readable',
    async (name, expr, extra, presenting) => {
      const total = stepsOf(expr);
      const query = `embed=1&view=calc&lang=de&${extra}&expr=${encodeURIComponent(expr)}`;
      let first = true;
      for (const [width, height] of SIZES) {
        const frame = await showIn(
          first ? query : null,
          width,
          height,
          '[data-testid="step"].current .katex',
        );
        first = false;
        for (const step of [1, Math.ceil(total / 2), total]) {
          await gotoStep(frame, step, total);
          const layout = await measure(frame);
          const label = `${name} ${width}×${height} step ${step}/${total}`;
          expectFits(layout, label);
          expect(layout.currentInside, label).toBe(true);
          expect(layout.mathPx, label).toBeGreaterThanOrEqual(presenting && width >= 1920 ? 28 : 11);
          figures.push(`${label}: math ${layout.mathPx?.toFixed(1)} px`);
          if (step === Math.ceil(total / 2) || step === total)
            await shoot(`embed-calc-${name.split(/[ ,]+/)[0]}-${width}x${height}-step-${step}`);
        }
      }
      expect(errors).toEqual([]);
    },
    240_000,
  );

  it('all steps at once: the list scrolls inside the frame, the page does not', async () => {
    const query = `embed=1&view=calc&lang=en&mode=all&expr=${encodeURIComponent(PRODUCT)}`;
    let first = true;
    for (const [width, height] of SIZES) {
      const frame = await showIn(first ? query : null, width, height, '[data-testid="result"] .katex');
      first = false;
      const layout = await measure(frame);
      expectFits(layout, `all steps ${width}×${height}`);
      expect(layout.mathPx).toBeGreaterThanOrEqual(11);
      figures.push(`all steps ${width}×${height}: math ${layout.mathPx?.toFixed(1)} px`);
    }
    await shoot('embed-calc-all-1920x1080');
    expect(errors).toEqual([]);
  }, 240_000);
});

describe('embedded views at slide sizes', () => {
  it.each([
    ['rotation', 'view=rotation', 'canvas'],
    ['gimbal', 'view=gimbal', 'canvas'],
    ['interpolation', 'view=interpolation&play=0', 'canvas'],
    ['hamilton', 'view=hamilton&a=i&b=j', '[data-testid="hamilton-product"]:not(:empty)'],
    ['s3', 'view=s3', 'canvas'],
  ] as const)(
    '%s: the picture first, the controls in reach',
    async (name, query, ready) => {
      let first = true;
      for (const [width, height] of SIZES) {
        const frame = await showIn(first ? `embed=1&lang=de&${query}` : null, width, height, ready);
        first = false;
        const layout = await measure(frame);
        const label = `${name} ${width}×${height}`;
        expectFits(layout, label);
        expect(layout.canvasFraction, label).toBeGreaterThanOrEqual(1 / 3);
        figures.push(`${label}: picture ${(layout.canvasFraction * 100).toFixed(0)}% of the frame`);
        await shoot(`embed-${name}-${width}x${height}`);
        // In small frames the controls fold behind a toggle; open, they are inside the frame too.
        const toggle = frame.locator('[data-testid="panel-toggle"]');
        if (await toggle.isVisible()) {
          await toggle.click();
          await settled(frame);
          const open = await measure(frame);
          expectFits(open, `${label} with the controls open`);
          await expect(frame.locator('.panel').isVisible()).resolves.toBe(true);
          await shoot(`embed-${name}-${width}x${height}-controls`);
          await toggle.click();
        }
      }
      expect(errors).toEqual([]);
    },
    240_000,
  );
});
