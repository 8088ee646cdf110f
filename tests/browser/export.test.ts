// The exports in real Chromium: a derivation as a self-contained SVG (parses, holds the math and its
// fonts) and as PNG at a chosen scale (decodes, right size, ink on it, the canvas not tainted), and a
// scene rendered once as PNG at a chosen resolution, with the view on screen put back.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage } from './page';

const FIXTURE = '/tests/browser/fixtures/export.html';
const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';

let chromium: LaunchedBrowser;
let page: Page;
let errors: string[];
beforeAll(async () => {
  chromium = await launchChromium();
  // Warm-up: the dev server may pre-bundle three.js on the first load and reload the page once.
  const warm = await openPage(chromium.browser, FIXTURE);
  await warm.page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 60_000 });
  await warm.page.context().close();
  ({ page, errors } = await openPage(chromium.browser, FIXTURE));
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
});
afterAll(async () => {
  await chromium?.close();
});

function saveArtifact(name: string, data: string | Buffer): void {
  const dir = join(process.cwd(), 'test-artifacts');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, name), data);
}

describe('derivation as SVG', () => {
  it('is one self-contained SVG that parses and holds the math, its CSS and its fonts', async () => {
    const svg = await page.evaluate((expr) => window.qlabExport.svg(expr, 'de'), ROTATION);
    saveArtifact('export-rotation.svg', svg);
    const parsed = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      const root = doc.documentElement;
      return {
        root: root.nodeName,
        errors: doc.getElementsByTagName('parsererror').length,
        width: Number(root.getAttribute('width')),
        height: Number(root.getAttribute('height')),
        foreign: root.getElementsByTagName('foreignObject').length,
        katexHtml: doc.getElementsByClassName('katex-html').length,
        tex: [...doc.getElementsByTagName('annotation')].map((a) => a.textContent ?? ''),
      };
    }, svg);
    expect(parsed.root).toBe('svg');
    expect(parsed.errors).toBe(0);
    expect(parsed.foreign).toBe(1);
    expect(parsed.katexHtml).toBe(1);
    expect(parsed.width).toBeGreaterThan(200);
    expect(parsed.height).toBeGreaterThan(200); // a derivation of many rows
    // The math itself: the TeX source KaTeX keeps in its MathML, with the §3.3 result √3 i + j + 6k.
    expect(parsed.tex).toHaveLength(1);
    expect(parsed.tex[0]).toContain('\\sqrt{3}');
    expect(parsed.tex[0]).toContain('6k');
    // Everything inside: KaTeX's rules and its fonts as data URLs, nothing to load from outside.
    expect(svg).toContain('.katex');
    expect(svg).toMatch(/font-family:\s*KaTeX_Main/);
    expect(svg).toMatch(/font-family:\s*KaTeX_Math/);
    expect(svg).toContain('data:font/woff2;base64,');
    expect(svg).not.toMatch(/url\((?!data:)/);
    expect(svg).not.toMatch(/\.woff\)|\.ttf\)/);
  });
});

describe('derivation as PNG', () => {
  it.each([1, 2])(
    'decodes at scale %i with the SVG’s size times the scale, with ink on it',
    async (scale) => {
      const [svg, png] = await page.evaluate(
        async ([expr, s]) =>
          [await window.qlabExport.svg(expr, 'en'), await window.qlabExport.png(expr, 'en', s)] as const,
        [ROTATION, scale] as const,
      );
      const width = Number(/width="(\d+)"/.exec(svg)![1]);
      const height = Number(/height="(\d+)"/.exec(svg)![1]);
      expect(png.type).toBe('image/png');
      expect([png.width, png.height]).toEqual([width * scale, height * scale]);
      // Not blank: black ink on white, antialiased (many shades), yet mostly background.
      const area = png.width * png.height;
      expect(png.dark).toBeGreaterThan(area * 0.005);
      expect(png.dark).toBeLessThan(area * 0.5);
      expect(png.distinctColors).toBeGreaterThan(10);
      saveArtifact(`export-rotation@${scale}x.png`, Buffer.from(png.base64, 'base64'));
    },
  );
});

describe('scene as PNG', () => {
  it('renders once at the chosen resolution and puts the view back', async () => {
    const result = await page.evaluate(() => window.qlabExport.scene(1600, 900));
    expect(result.png.type).toBe('image/png');
    expect([result.png.width, result.png.height]).toEqual([1600, 900]);
    expect(result.png.distinctColors).toBeGreaterThan(20); // shaded red box and blue ball
    expect(result.after).toEqual(result.before);
    saveArtifact('export-scene-1600x900.png', Buffer.from(result.png.base64, 'base64'));
  });

  it('refuses sizes that are not whole pixels from 1 to 8192', async () => {
    for (const [w, h] of [
      [0, 100],
      [100, 8193],
      [10.5, 10],
      [Number.NaN, 10],
    ]) {
      expect(await page.evaluate(([a, b]) => window.qlabExport.badSize(a!, b!), [w, h])).toBe('RangeError');
    }
  });

  it('left nothing on the console', () => {
    expect(errors).toEqual([]);
  });
});
