// Accessibility of every view, checked by axe-core in Chromium: no serious or critical violations
// (labels, contrast, roles, keyboard names), and the math carries MathML for screen readers.
import { createRequire } from 'node:module';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { openPage } from './page';

const axePath = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

let chromium: LaunchedBrowser;
beforeAll(async () => {
  chromium = await launchChromium();
});
afterAll(async () => {
  await chromium?.close();
});

interface AxeViolation {
  id: string;
  impact: string | null;
  help: string;
  nodes: { target: string[] }[];
}

const VIEWS = [
  ['calc', 'expr=(1%2Bj%2Bk)(1%2Bi)'],
  ['calc', 'expr=(1%2Bj%2Bk)(1%2Bi)&mode=step&step=3'],
  ['calc', 'expr=(1%2B'],
  ['rotation', ''],
  ['gimbal', 'beta=90'],
  ['interpolation', ''],
  ['hamilton', ''],
  ['s3', ''],
  ['chapter-2', ''],
  ['chapter-3', ''],
  ['chapter-4', ''],
  ['chapter-5', ''],
  ['check', 'expr=(1%2B2i)(3-j)&work=%3D3-j%2B6i-2ij%0A%3D3%2B6i-j%2B2k%0A%3D3%2B*'],
] as const;

describe('accessibility (axe-core)', () => {
  it.each(VIEWS)('%s %s has no serious or critical violations', async (view, extra) => {
    for (const lang of ['de', 'en'] as const) {
      const { page } = await openPage(chromium.browser, `/?view=${view}&lang=${lang}&${extra}`);
      await page.locator('main .view > *').first().waitFor();
      await page.waitForLoadState('networkidle');
      await page.addScriptTag({ path: axePath });
      const violations = await page.evaluate(async () => {
        const axe = (
          window as unknown as { axe: { run(ctx: Document): Promise<{ violations: AxeViolation[] }> } }
        ).axe;
        return (await axe.run(document)).violations;
      });
      const serious = violations
        .filter((v) => v.impact === 'serious' || v.impact === 'critical')
        .map((v) => `${v.id}: ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
      expect(serious, `${view} (${lang})`).toEqual([]);
      await page.context().close();
    }
  });

  it('gives screen readers the math as MathML', async () => {
    const { page } = await openPage(chromium.browser, '/?view=calc&lang=en&expr=(1%2Bj%2Bk)(1%2Bi)');
    await page.locator('[data-testid="result"] math').waitFor({ state: 'attached' });
    const mathml = await page.locator('[data-testid="result"] .katex-mathml math').textContent();
    expect(mathml?.replace(/\s+/g, '')).toContain('1+i+2j');
  });
});
