// What a lecturer uses: the embed at slide sizes, presentation mode, the share dialog and the
// picture exports, in real Chromium.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage, saveScreenshot } from './page';

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

const PRODUCT = encodeURIComponent('(1 + j + k)(1 + i)');
const ROTATION = encodeURIComponent('q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*');

/** Scrollbars of the page, and math that sticks out of the viewport (cut off). */
async function overflow(page: Page) {
  return page.evaluate(() => {
    const root = document.documentElement;
    const cut = [...document.querySelectorAll('.katex')].filter((el) => {
      const r = el.getBoundingClientRect();
      return r.left < -1 || r.right > innerWidth + 1 || r.top < -1 || r.bottom > innerHeight + 1;
    }).length;
    return {
      horizontal: root.scrollWidth > root.clientWidth,
      vertical: root.scrollHeight > root.clientHeight,
      cut,
    };
  });
}

/** The src of the one <iframe> in an HTML snippet, its entities decoded as a browser would. */
function iframeSrc(html: string): string {
  const match = /<iframe src="([^"]*)"/.exec(html);
  if (!match) throw new Error(`no iframe in ${html}`);
  return match[1]!
    .replace(/&quot;/g, '"')
    .replace(/&lt;/g, '<')
    .replace(/&amp;/g, '&');
}

/** Width and height from a PNG's IHDR chunk. */
function pngSize(bytes: Buffer): { width: number; height: number } {
  expect(bytes.subarray(1, 4).toString('latin1')).toBe('PNG');
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

describe('lecture: embeds and what they keep', () => {
  it.each([
    [320, 240],
    [1920, 1080],
  ])(
    'an embedded step-by-step derivation fits %i×%i without scrollbars or cut-off math',
    async (width, height) => {
      for (const [expr, step] of [
        [PRODUCT, 3],
        [ROTATION, 9],
      ] as const) {
        const { page, errors } = await openPage(
          chromium.browser,
          `/?embed=1&view=calc&show=derivation&mode=step&step=${step}&lang=de&expr=${expr}`,
          { viewport: { width, height } },
        );
        await page.locator('[data-testid="step"].current .katex').waitFor();
        await page.evaluate(() => document.fonts.ready);
        await expect(page.locator('header').count()).resolves.toBe(0);
        await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(1);
        expect(await overflow(page)).toEqual({ horizontal: false, vertical: false, cut: 0 });
        await saveScreenshot(page, `embed-${width}x${height}-step-${step}`);
        expect(errors).toEqual([]);
        await page.context().close();
      }
    },
  );

  it('keeps what the student typed out of embeds (a framing page could read it)', async () => {
    const { page } = await openPage(chromium.browser, '/?lang=en');
    await page.locator('[data-testid="expr-input"]').fill('a + bi');
    await page.waitForFunction(() => localStorage.getItem('qlab.expr') === 'a + bi');
    await page.goto(new URL('/?embed=1&lang=en', page.url()).href);
    await page.locator('[data-testid="result"][data-components]').waitFor();
    await expect(page.locator('[data-testid="expr-input"]').inputValue()).resolves.not.toBe('a + bi');
    await page.goto(new URL('/?embed=1&lang=en&expr=k', page.url()).href);
    await page.locator('[data-testid="result"][data-components]').waitFor();
    await expect(page.evaluate(() => localStorage.getItem('qlab.expr'))).resolves.toBe('a + bi');
  });

  it('never writes the student’s remembered settings from an embed (language, expression, theme)', async () => {
    const { page, errors } = await openPage(chromium.browser, '/?lang=de');
    await page.locator('[data-testid="expr-input"]').fill('a + bi');
    await page.waitForFunction(() => localStorage.getItem('qlab.expr') === 'a + bi');
    const remembered = () => page.evaluate(() => JSON.stringify(Object.entries(localStorage).sort()));
    const before = await remembered();
    expect(JSON.parse(before)).toEqual([
      ['qlab.expr', 'a + bi'],
      ['qlab.lang', 'de'],
    ]);
    for (const [query, ready] of [
      ['embed=1&lang=en&theme=dark&expr=k', '[data-testid="result"][data-components]'],
      ['embed=1&lang=en&mode=step&expr=(1%2Bi)j', '[data-testid="step"].current'],
      ['embed=1&view=hamilton&lang=en&theme=light&a=j', '[data-testid="hamilton-product"]:not(:empty)'],
    ] as const) {
      await page.goto(new URL(`/?${query}`, page.url()).href);
      await page.locator(ready).waitFor({ state: 'attached' });
      // The embed still takes its settings from the URL.
      await expect(page.evaluate(() => document.documentElement.lang)).resolves.toBe('en');
      await page.keyboard.press('PageDown');
      expect(await remembered()).toBe(before);
    }
    // The app on its own page remembers as before.
    await page.goto(new URL('/?lang=en', page.url()).href);
    await page.locator('[data-testid="result"][data-components]').waitFor({ state: 'attached' });
    await expect(page.evaluate(() => localStorage.getItem('qlab.lang'))).resolves.toBe('en');
    expect(errors).toEqual([]);
  });
});

describe('lecture: presenting, sharing, exporting', () => {
  it('presents one step at a time in large type, with the previous step for context', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?present=1&lang=en&step=5&expr=${PRODUCT}`, {
      viewport: { width: 1024, height: 768 },
    });
    await page.locator('[data-testid="step"].current').waitFor();
    await expect(page.locator('[data-testid="step"]').count()).resolves.toBe(2);
    await expect(page.locator('[data-testid="step-count"]').textContent()).resolves.toMatch(
      /^Step 5 of \d+$/,
    );
    const rootFont = await page.evaluate(() =>
      parseFloat(getComputedStyle(document.documentElement).fontSize),
    );
    expect(rootFont).toBeGreaterThanOrEqual(20);
    await page.keyboard.press('PageDown');
    await expect(page.locator('[data-testid="step-count"]').textContent()).resolves.toMatch(/^Step 6 of/);
    // The pointer hides after two idle seconds and comes back when it moves.
    await page.mouse.move(200, 200);
    await page.waitForFunction(() => document.documentElement.classList.contains('cursor-idle'), null, {
      timeout: 5000,
    });
    await page.mouse.move(220, 220);
    await expect(
      page.evaluate(() => document.documentElement.classList.contains('cursor-idle')),
    ).resolves.toBe(false);
    await saveScreenshot(page, 'present-1024x768');
    expect(errors).toEqual([]);
  });

  it('gives the link and an iframe snippet of the current state to share', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?lang=en&mode=step&step=2&expr=${PRODUCT}`);
    await page.locator('[data-testid="share"]').click();
    const dialog = page.locator('[data-testid="share-dialog"]');
    await dialog.waitFor();
    const fields = await dialog
      .locator('.share-field')
      .evaluateAll((els) => els.map((el) => (el as HTMLInputElement).value));
    const [link, embedLink, snippet] = fields as [string, string, string];
    expect(new URL(link).searchParams.get('expr')).toBe('(1 + j + k)(1 + i)');
    expect(new URL(embedLink).searchParams.get('embed')).toBe('1');
    expect(new URL(embedLink).searchParams.get('step')).toBe('2');
    expect(iframeSrc(snippet)).toBe(embedLink);
    await saveScreenshot(page, 'share-dialog-en');
    await page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'detached' });
    expect(errors).toEqual([]);
  });

  it('saves the working as SVG and PNG, and a scene as PNG at 1920×1080', async () => {
    const { page, errors } = await openPage(chromium.browser, `/?lang=en&expr=${PRODUCT}`, {
      acceptDownloads: true,
    });
    await page.locator('[data-testid="result"][data-components]').waitFor();
    const [svgDownload] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'SVG' }).click(),
    ]);
    const svg = readFileSync((await svgDownload.path())!, 'utf8');
    expect(svg.startsWith('<svg')).toBe(true);
    expect(svg).toContain('katex');
    const [pngDownload] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'PNG', exact: true }).first().click(),
    ]);
    const png = readFileSync((await pngDownload.path())!);
    expect(pngSize(png).width).toBeGreaterThan(200);

    const scene = await openPage(chromium.browser, '/?view=rotation&lang=en', { acceptDownloads: true });
    await scene.page.locator('[data-testid="scene"] canvas').waitFor();
    await scene.page.locator('.scene-export summary').click();
    const [sceneDownload] = await Promise.all([
      scene.page.waitForEvent('download'),
      scene.page.locator('.scene-export [data-size="1920x1080"]').click(),
    ]);
    expect(pngSize(readFileSync((await sceneDownload.path())!))).toEqual({ width: 1920, height: 1080 });
    // short names (issue 13): the view and the size, at most 32 safe characters
    expect(sceneDownload.suggestedFilename()).toBe('qlab-rotation-1080p.png');
    expect([...errors, ...scene.errors]).toEqual([]);
  });
});
