// The demo lecture deck (src/deck/) in real Chromium: reveal.js opens, the embedded calculator shows
// the derivation, the deck's fragments and keys step it through the message API, the API answers
// get-state and set-expression with a qlab:state, ignores what it does not know, and nothing reaches
// the console.
import type { Frame, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { canvasPixelStats, openPage, saveScreenshot, waitForDrawnCanvas } from './page';

const DECK = '/src/deck/index.html';
const PRODUCT = '(1 + 0i + j + k) · (1 + i + 0j + 0k)';
const CANVAS = '[data-testid="scene"] canvas';
const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';

/** Step count of the engine's derivation: what the embed must offer, one fragment per step after the first. */
function stepsOf(expr: string): number {
  const c = calculate(expr);
  if (!c.ok) throw new Error(`engine rejected ${expr}`);
  return c.derivation.steps.length;
}

let chromium: LaunchedBrowser;
/** One deck for all tests, as a lecture goes: each test goes on from where the last one left it. */
let page: Page;
let errors: string[];
beforeAll(async () => {
  chromium = await launchChromium();
  // Warm-up: on a fresh checkout the dev server pre-bundles reveal.js, KaTeX and three.js on first
  // use and may reload the page once; do that here so the tests' page stays put.
  const warm = await openPage(chromium.browser, `${DECK}#/1`);
  await warm.page.waitForSelector('[data-testid="deck-step"]:not(:empty)', {
    state: 'attached',
    timeout: 90_000,
  });
  await warm.page.waitForSelector('.reveal.ready', { state: 'attached', timeout: 60_000 });
  await warm.page.context().close();
  ({ page, errors } = await openPage(chromium.browser, `${DECK}#/1`, {
    viewport: { width: 1280, height: 860 },
  }));
  await page.waitForSelector('.reveal.ready', { state: 'attached', timeout: 60_000 });
}, 150_000);
afterAll(async () => {
  await chromium?.close();
});

/** The embed's frame on the deck slide with this expression. */
async function embedFrame(page: Page, expr: string): Promise<Frame> {
  const handle = await page.waitForSelector(`section[data-qlab-expr="${expr}"] iframe`, {
    state: 'attached',
  });
  const frame = await handle.contentFrame();
  if (!frame) throw new Error('the slide has no embed frame');
  return frame;
}

/** Waits until the embed's step counter (and the deck's copy of it) say "Schritt n von total". */
async function expectStep(page: Page, frame: Frame, expr: string, n: number, total: number): Promise<void> {
  const want = `Schritt ${n} von ${total}`;
  await frame.waitForFunction(
    (text) => document.querySelector('[data-testid="step-count"]')?.textContent === text,
    want,
    { timeout: 30_000 },
  );
  await page.waitForFunction(
    ([selector, text]) => document.querySelector(selector!)?.textContent === text,
    [`section[data-qlab-expr="${expr}"] [data-testid="deck-step"]`, want],
    { timeout: 30_000 },
  );
}

/** Keys go to the deck, not into a frame. */
async function focusDeck(page: Page): Promise<void> {
  await page.locator('section.present h2').click();
}

// Several live embeds on software WebGL: give each test more than the project's 60 s.
interface StateAnswer {
  readonly type: 'qlab:state';
  readonly step: number;
  readonly total: number;
  readonly expr: string;
}

/**
 * Posts `commands` to the embed of the slide showing `expr`, from the deck page, and gives every
 * message the embed sent back until a state matching `until` came (the deck's own connection hears
 * them too). The embed answers in order, so whatever came before that state was sent before it.
 */
function exchange(
  page: Page,
  expr: string,
  commands: readonly unknown[],
  until: Partial<StateAnswer>,
): Promise<unknown[]> {
  return page.evaluate(
    ([slideExpr, messages, match]) =>
      new Promise<unknown[]>((resolve) => {
        const frameEl = document.querySelector<HTMLIFrameElement>(
          `section[data-qlab-expr="${slideExpr}"] iframe`,
        )!;
        const heard: unknown[] = [];
        const matches = (data: Record<string, unknown>) =>
          data.type === 'qlab:state' && Object.entries(match).every(([key, value]) => data[key] === value);
        const onMessage = (event: MessageEvent) => {
          if (event.source !== frameEl.contentWindow) return;
          heard.push(event.data);
          if (
            typeof event.data === 'object' &&
            event.data !== null &&
            matches(event.data as Record<string, unknown>)
          ) {
            window.removeEventListener('message', onMessage);
            resolve(heard);
          }
        };
        window.addEventListener('message', onMessage);
        for (const message of messages) frameEl.contentWindow!.postMessage(message, location.origin);
      }),
    [expr, commands, until] as const,
  );
}

const DECK_TEST_TIMEOUT = 480_000;
const SCENE_TIMEOUT = 180_000;

describe('demo deck: stepping', () => {
  it(
    'steps the embedded derivation with the deck’s fragments and keys',
    async () => {
      const total = stepsOf(PRODUCT);
      expect(total).toBeGreaterThan(2);
      const frame = await embedFrame(page, PRODUCT);
      // The embed shows the derivation; its result (§2.3 corrected: 1 + i + 2j) is computed but held
      // back until the last step.
      await frame.waitForSelector('[data-testid="step"] .katex', { timeout: 60_000 });
      expect(
        JSON.parse((await frame.locator('[data-testid="result"]').getAttribute('data-components')) ?? ''),
      ).toEqual(['1', '1', '2', '0']);
      await expectStep(page, frame, PRODUCT, 1, total);
      // One fragment per step after the first.
      expect(await page.locator(`section[data-qlab-expr="${PRODUCT}"] .fragment.qlab-step`).count()).toBe(
        total - 1,
      );
      await saveScreenshot(page, 'deck-product-step-1');

      await focusDeck(page);
      await page.keyboard.press('ArrowRight');
      await expectStep(page, frame, PRODUCT, 2, total);
      await page.keyboard.press('ArrowLeft');
      await expectStep(page, frame, PRODUCT, 1, total);
      // What presenter remotes send.
      await page.keyboard.press('PageDown');
      await expectStep(page, frame, PRODUCT, 2, total);
      await page.keyboard.press('Space');
      await expectStep(page, frame, PRODUCT, 3, total);
      await page.keyboard.press('PageUp');
      await expectStep(page, frame, PRODUCT, 2, total);
      for (let n = 3; n <= total; n++) {
        await page.keyboard.press('ArrowRight');
        await expectStep(page, frame, PRODUCT, n, total);
      }
      await saveScreenshot(page, 'deck-product-last-step');

      // Past the last step the deck goes on to the §3.3 slide, whose embed starts at step 1 ...
      await page.keyboard.press('ArrowRight');
      const rotationTotal = stepsOf(ROTATION);
      const rotationFrame = await embedFrame(page, ROTATION);
      await expectStep(page, rotationFrame, ROTATION, 1, rotationTotal);
      await page.keyboard.press('ArrowRight');
      await expectStep(page, rotationFrame, ROTATION, 2, rotationTotal);
      await saveScreenshot(page, 'deck-rotation-step-2');
      // ... and back on the product slide, where reveal shows all its fragments, the last step again.
      await page.keyboard.press('ArrowLeft');
      await expectStep(page, rotationFrame, ROTATION, 1, rotationTotal);
      await page.keyboard.press('ArrowLeft');
      await expectStep(page, frame, PRODUCT, total, total);
      await page.keyboard.press('ArrowLeft');
      await expectStep(page, frame, PRODUCT, total - 1, total);
      expect(errors).toEqual([]);
    },
    DECK_TEST_TIMEOUT,
  );
});

describe('demo deck: message API', () => {
  it(
    'the message API round-trips: get-state and set-expression answer with qlab:state',
    async () => {
      // The first test left the deck on the product slide, one fragment before its last step.
      const total = stepsOf(PRODUCT);
      const frame = await embedFrame(page, PRODUCT);
      await expectStep(page, frame, PRODUCT, total - 1, total);

      const answer = async (command: unknown, until: Partial<StateAnswer>) =>
        (await exchange(page, PRODUCT, [command], until)).at(-1);

      expect(await answer({ type: 'qlab:get-state' }, {})).toEqual({
        type: 'qlab:state',
        step: total - 1,
        total,
        expr: PRODUCT,
      });
      expect(await answer({ type: 'qlab:goto', step: 3 }, { step: 3 })).toEqual({
        type: 'qlab:state',
        step: 3,
        total,
        expr: PRODUCT,
      });
      // Exactly one answer per command: three gotos, three states (the last one ends the wait).
      expect(total).toBeGreaterThanOrEqual(4);
      const gotos = [2, 3, 4].map((step) => ({ type: 'qlab:goto', step }));
      expect(await exchange(page, PRODUCT, gotos, { step: 4 })).toEqual(
        [2, 3, 4].map((step) => ({ type: 'qlab:state', step, total, expr: PRODUCT })),
      );
      // Not commands: no answer, nothing changes. The goto after them is the fence: an answer to
      // any of them would have come before its answer.
      const notCommands = [
        { type: 'qlab:goto', step: '1' },
        'slide:start',
        { type: 'qlab:eval', expr: 'alert(1)' },
      ];
      expect(
        await exchange(page, PRODUCT, [...notCommands, { type: 'qlab:goto', step: 2 }], { step: 2 }),
      ).toEqual([{ type: 'qlab:state', step: 2, total, expr: PRODUCT }]);
      await answer({ type: 'qlab:goto', step: 3 }, { step: 3 });
      await expectStep(page, frame, PRODUCT, 3, total);

      // A new expression: the embed answers with its derivation, the deck makes its fragments anew.
      const next = '(1 + j + k)(1 + i)';
      const nextTotal = stepsOf(next);
      expect(await answer({ type: 'qlab:set-expression', expr: next }, { expr: next })).toEqual({
        type: 'qlab:state',
        step: 1,
        total: nextTotal,
        expr: next,
      });
      // (1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + j − k + k + j = 1 + i + 2j
      expect(
        JSON.parse((await frame.locator('[data-testid="result"]').getAttribute('data-components')) ?? ''),
      ).toEqual(['1', '1', '2', '0']);
      await page.waitForFunction(
        ([expr, n]) =>
          document.querySelectorAll(`section[data-qlab-expr="${expr}"] .fragment.qlab-step`).length === n,
        [PRODUCT, nextTotal - 1] as const,
      );
      // An expression beyond the page thread's work bound (the worker's, at a keystroke): still
      // one answer, with its own derivation's total.
      const heavy = '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)';
      expect(
        await exchange(page, PRODUCT, [{ type: 'qlab:set-expression', expr: heavy }], { expr: heavy }),
      ).toEqual([{ type: 'qlab:state', step: 1, total: stepsOf(heavy), expr: heavy }]);
      // An expression with an error: 0 of 0 steps while it has one, as documented (the last good
      // working stays on screen, dimmed, but there is nothing to step).
      const broken = '(1 + i';
      expect(await answer({ type: 'qlab:set-expression', expr: broken }, { expr: broken })).toEqual({
        type: 'qlab:state',
        step: 0,
        total: 0,
        expr: broken,
      });
      expect(await answer({ type: 'qlab:get-state' }, {})).toMatchObject({ step: 0, total: 0 });
      await frame.locator('[data-testid="error"]:not([hidden])').waitFor({ state: 'attached' });
      expect(errors).toEqual([]);
    },
    DECK_TEST_TIMEOUT,
  );
});

/**
 * Moves the deck to slide `index` by its URL hash and waits until the slide with `view` is the
 * present one. CI once saw the hash change go unanswered while the scenes of the slides nearby
 * started (their iframes load ahead), so an unanswered change is announced again.
 */
async function goToSlide(page: Page, index: number, view: string): Promise<void> {
  await expect
    .poll(
      async () => {
        await page.evaluate((i) => {
          if (location.hash === `#/${i}`) window.dispatchEvent(new HashChangeEvent('hashchange'));
          else location.hash = `#/${i}`;
        }, index);
        return page.locator(`section[data-qlab-view="${view}"].present`).isVisible();
      },
      { timeout: SCENE_TIMEOUT, interval: 1000 },
    )
    .toBe(true);
}

describe('demo deck: scene slides', () => {
  it(
    'shows the scene slides: rotation and gimbal lock draw, the Hamilton triangle is there',
    async () => {
      for (const [index, view] of [
        [3, 'rotation'],
        [4, 'gimbal'],
      ] as const) {
        await goToSlide(page, index, view);
        // Software WebGL: starting a scene beside others can hold the page's thread for half a minute.
        const handle = await page.waitForSelector(`section[data-qlab-view="${view}"] iframe`, {
          state: 'attached',
          timeout: SCENE_TIMEOUT,
        });
        const frame = (await handle.contentFrame())!;
        await frame.waitForSelector(CANVAS, { timeout: SCENE_TIMEOUT });
        // canvasPixelStats only calls $eval, which a Frame has just like a Page.
        const inFrame = frame as unknown as Page;
        await waitForDrawnCanvas(inFrame, CANVAS, { timeout: 15_000 });
        // the share of drawn pixels, not their number: on slow software WebGL the renderer lowers
        // its pixel ratio, and the canvas holds a quarter of the pixels at 0.5
        await expect
          .poll(
            async () => {
              const stats = await canvasPixelStats(inFrame, CANVAS);
              return stats.opaque / Math.max(1, stats.width * stats.height);
            },
            { timeout: 15_000, interval: 200 },
          )
          .toBeGreaterThan(0.005);
        await saveScreenshot(page, `deck-${view}`);
      }
      await page.evaluate(() => (location.hash = '#/5'));

      const hamilton = (await (
        await page.waitForSelector('section[data-qlab-view="hamilton"] iframe', { timeout: SCENE_TIMEOUT })
      ).contentFrame())!;
      await hamilton.waitForSelector('svg', { timeout: SCENE_TIMEOUT });
      await hamilton.waitForSelector('[data-testid="hamilton-product"]:not(:empty)');
      await page.waitForSelector('section[data-qlab-view="hamilton"].present', { state: 'visible' });
      await saveScreenshot(page, 'deck-hamilton');
      expect(errors).toEqual([]);
    },
    DECK_TEST_TIMEOUT,
  );
});
