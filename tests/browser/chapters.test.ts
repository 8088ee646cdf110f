// The chapters in real Chromium, in the app (`?view=chapter-N`): each chapter renders in both languages without a console
// error, every worked example shows a live derivation, the paper's wrong claims get their note, the
// links carry the right URLs, the contents work by keyboard (axe checks them in a11y.test.ts).
// Each chapter page is opened once per language and checked for all of these at once.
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

type Lang = 'de' | 'en';
type ChapterNumber = 2 | 3 | 4 | 5;

const fixture = (chapter: ChapterNumber, lang: Lang) => `/?view=chapter-${chapter}&lang=${lang}`;

const titles = {
  2: { de: '2 Mathematische Grundlagen', en: '2 Mathematical foundations' },
  3: { de: '3 Rotation', en: '3 Rotation' },
  4: { de: '4 Gimbal Lock', en: '4 Gimbal lock' },
  5: { de: '5 Vor- und Nachteile', en: '5 Advantages and disadvantages' },
} as const;

/** The sections whose claims the paper gets wrong (paper-errata), by chapter. */
const wrongSections: Record<ChapterNumber, string[]> = { 2: ['2.3'], 3: ['3.1', '3.3', '3.4'], 4: [], 5: [] };
const noteHeading = { de: 'Hinweis zur Ausarbeitung', en: 'Note on the paper' } as const;

async function openChapter(
  chapter: ChapterNumber,
  lang: Lang,
  viewport = { width: 1280, height: 900 },
  hash = '',
) {
  const opened = await openPage(chromium.browser, fixture(chapter, lang) + hash, { viewport });
  await opened.page.locator('[data-testid="chapter"]').waitFor();
  return opened;
}

/** Hrefs of the links matching `selector`, resolved against the page. */
async function hrefs(page: Page, selector: string): Promise<URL[]> {
  const list = await page.$$eval(selector, (links) => links.map((a) => (a as HTMLAnchorElement).href));
  return list.map((href) => new URL(href));
}

async function checkExamples(page: Page, lang: Lang): Promise<void> {
  const examples = page.locator('[data-testid="chapter-example"]');
  const n = await examples.count();
  expect(n).toBeGreaterThan(1);
  for (let i = 0; i < n; i++) {
    const example = examples.nth(i);
    const expr = await example.getAttribute('data-expr');
    expect(await example.locator('[data-testid="result"]').count(), `result of ${expr}`).toBe(1);
    expect(await example.locator('[data-testid="step"]').count(), `steps of ${expr}`).toBeGreaterThan(0);
    expect(await example.locator('[data-testid="error"], [role="alert"]').count(), `error in ${expr}`).toBe(
      0,
    );
    // "Open in the calculator" carries the example's expression and the language.
    const href = await example.locator('a[href*="view=calc"]').getAttribute('href');
    const link = new URL(href ?? '', page.url());
    expect(link.searchParams.get('view')).toBe('calc');
    expect(link.searchParams.get('expr')).toBe(expr);
    expect(link.searchParams.get('lang')).toBe(lang);
  }
}

async function checkPaperNotes(page: Page, chapter: ChapterNumber, lang: Lang): Promise<void> {
  const notes = page.locator('[data-testid="paper-note"]');
  const sections = await notes.evaluateAll((els) => els.map((el) => el.getAttribute('data-section')));
  expect(sections).toEqual(wrongSections[chapter]);
  for (const section of wrongSections[chapter]) {
    const note = page.locator(`[data-testid="paper-note"][data-section="${section}"]`);
    await expect(note.locator('h4').textContent()).resolves.toBe(noteHeading[lang]);
    // Each wrong claim shows what the paper prints, what is right, and the note.
    const claims = note.locator('.paper-note-claim');
    expect(await claims.count()).toBeGreaterThan(0);
    expect(await claims.first().locator('.paper-printed').textContent()).not.toBe('');
    expect(await claims.first().locator('.paper-computed').textContent()).not.toBe('');
    // It sits in the section of the same number.
    const inSection = await note.evaluate((el) => el.closest('section')?.querySelector('h3')?.id);
    expect(inSection).toBe(`section-${section.replace('.', '-')}`);
  }
  if (chapter === 2) {
    // The worked product of 2.3 shows its steps at once; the short examples fold them away.
    await expect(
      page
        .locator('[data-expr="(1 + 0i + j + k)(1 + i + 0j + 0k)"] [data-testid="step"]')
        .first()
        .isVisible(),
    ).resolves.toBe(true);
    await expect(
      page.locator('[data-expr="norm([1, (2, 3, 4)])"] [data-testid="step"]').first().isVisible(),
    ).resolves.toBe(false);
    // 2.3: the paper ends at 1 + i + j; the note gives [1, (1, 2, 0)].
    const note = page.locator('[data-testid="paper-note"][data-section="2.3"]');
    await expect(note.locator('.paper-computed').first().textContent()).resolves.toBe('[1, (1, 2, 0)]');
  }
}

describe('chapters', () => {
  for (const chapter of [2, 3, 4, 5] as const) {
    for (const lang of ['de', 'en'] as const) {
      it(`chapter ${chapter} (${lang}): text, live examples, paper notes, links, no console error`, async () => {
        const { page, errors } = await openChapter(chapter, lang);
        await expect(page.locator('h2').allTextContents()).resolves.toEqual([titles[chapter][lang]]);
        // One h2 for the chapter, then an h3 per section of the paper (the app header has the h1).
        const sections = await page.locator('.chapter-section h3').allTextContents();
        expect(sections.length).toBeGreaterThan(0);
        for (const s of sections) expect(s).toMatch(new RegExp(`^${chapter}(\\.\\d)? `));
        // Every formula rendered (KaTeX HTML + MathML), none fell back to its source.
        expect(await page.locator('.chapter-formula .katex-mathml').count()).toBeGreaterThan(0);
        expect(await page.locator('.qlab-math-error').count()).toBe(0);

        await checkExamples(page, lang);
        await checkPaperNotes(page, chapter, lang);

        // Previous / next chapter.
        const nav = await hrefs(page, '.chapter-nav:first-of-type a');
        const expected = [chapter - 1, chapter + 1]
          .filter((c) => c >= 2 && c <= 5)
          .map((c) => `chapter-${c}`);
        expect(nav.map((u) => u.searchParams.get('view'))).toEqual(expected);
        for (const u of nav) expect(u.searchParams.get('lang')).toBe(lang);
        // Scene links open their view in the same language.
        for (const u of await hrefs(page, '[data-testid="scene-link"]')) {
          expect(['rotation', 'gimbal', 'interpolation', 'hamilton', 's3']).toContain(
            u.searchParams.get('view'),
          );
          expect(u.searchParams.get('lang')).toBe(lang);
        }
        if (chapter === 3) {
          const scenes = await hrefs(page, '[data-testid="scene-link"]');
          const p33 = scenes.find((u) => u.searchParams.get('point') === '0,2,6');
          expect(p33?.search).toBe(`?view=rotation&axis=0,0,-1&angle=60&point=0,2,6&lang=${lang}`);
        }
        if (chapter === 4) {
          const [gimbal] = await hrefs(page, '[data-testid="scene-link"]');
          expect(gimbal?.searchParams.get('view')).toBe('gimbal');
          expect(gimbal?.searchParams.get('beta')).toBe('90');
        }

        await saveScreenshot(page, `chapter-${chapter}-${lang}`);
        if (chapter === 3) {
          await page.locator('[data-testid="paper-note"][data-section="3.3"]').scrollIntoViewIfNeeded();
          await saveScreenshot(page, `chapter-3-paper-note-${lang}`);
        }
        expect(errors).toEqual([]);
      }, 180_000); // a chapter full of KaTeX takes a while on a busy machine (axe: a11y.test.ts)
    }
  }

  it('jumps to a section from the contents by keyboard, keeping the view mounted', async () => {
    const { page, errors } = await openChapter(3, 'de');
    await page.evaluate(() => ((window as unknown as { marker: number }).marker = 42));
    await page.locator('.chapter-toc a', { hasText: '3.3' }).focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => location.hash === '#section-3-3');
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe('section-3-3');
    // Same document, same view: no reload, and the query is kept.
    await expect(page.evaluate(() => (window as unknown as { marker?: number }).marker)).resolves.toBe(42);
    expect(new URL(page.url()).searchParams.get('view')).toBe('chapter-3');
    expect(errors).toEqual([]);
  });

  it('opens at the section named in the URL fragment', async () => {
    const { page } = await openChapter(3, 'en', { width: 1280, height: 900 }, '#section-3-4');
    const top = await page.locator('#section-3-4').evaluate((el) => el.getBoundingClientRect().top);
    expect(Math.abs(top)).toBeLessThan(40);
  });

  it('reads well on a phone: no page-wide horizontal scrolling', async () => {
    const { page, errors } = await openChapter(3, 'de', { width: 390, height: 844 });
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    expect(overflow).toBeLessThanOrEqual(1);
    // Formulas wider than the phone scroll inside their box, and such a box is a tab stop.
    const boxes = await page.$$eval('.chapter-formula', (els) =>
      els.map((el) => ({ wide: el.scrollWidth > el.clientWidth + 1, tab: el.getAttribute('tabindex') })),
    );
    expect(boxes.some((b) => b.wide)).toBe(true);
    for (const box of boxes) expect(box.tab).toBe(box.wide ? '0' : null);
    await saveScreenshot(page, 'chapter-3-de-phone');
    expect(errors).toEqual([]);
  });
});
