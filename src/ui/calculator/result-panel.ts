// The result of a calculation: the value typeset, its components for tests and tools, a link that
// opens a rotation in the 3D view, and (on the student's own page) the value as an orientation.
import { calc } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import { componentTexts } from '../../render/components';
import { displayToLatex } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import type { Calculation } from '../../symbolic';
import { valueToDisplay } from '../../symbolic';
import { h } from '../dom';
import { resultFormulas } from '../engine/line-pieces';
import { latexFor, type WrittenOutput } from '../engine/written-output';
import { cancelIdle, whenIdle } from '../idle';
import { renderLimitedMathInSlices, type SlicedMath } from './limited-math';
import { createOrientationPreview } from './orientation-preview';
import { rotationViewQuery } from './rotation-link';
import { createResultWarnings } from './result-warnings';

export type Good = Extract<Calculation, { ok: true }>;

export interface ResultPanel {
  /** The heading and the result row. */
  readonly elements: readonly HTMLElement[];
  /**
   * `written`: what the worker wrote of `good`: its components, and its formulas (used when
   * written for `render`, else written here).
   */
  show(good: Good, render: RenderOptions, written?: WrittenOutput): void;
  /** Shows or hides the answer (step by step it waits for the last step); it stays up to date either way. */
  setVisible(visible: boolean): void;
  dispose(): void;
}

const same = (a: readonly string[], b: readonly string[] | null) =>
  a.length === b?.length && a.every((formula, at) => formula === b[at]);

/**
 * The result's formula. In sight (as of the last frame, from an IntersectionObserver: measuring it
 * now would lay the changed page out) it is typeset at once; below a long working it waits, like
 * the lines out of sight, until it scrolls into sight, is shown, or the page is idle (and is then
 * `aria-busy`). Unchanged LaTeX is not typeset again.
 */
function createResultFormula(result: HTMLElement, lang: Lang) {
  let inSight = true; // until the observer has seen it: the first result is typeset at once
  /** The formulas (a formula's pieces, see `resultFormulas`) typeset, and those waiting. */
  let shown: readonly string[] | null = null;
  let pending: readonly string[] | null = null;
  let idle = 0;
  /** A long formula goes in as pieces, a slice at a time (`aria-busy` until all are in). */
  let slices: SlicedMath | null = null;
  const typeset = () => {
    cancelIdle(idle);
    idle = 0;
    if (pending === null) return;
    if (!same(pending, shown)) {
      slices?.cancel();
      slices = renderLimitedMathInSlices(result, pending, lang, { displayMode: true }, () => {
        slices = null;
        // A newer result may be waiting (shown while this one was going in, out of sight).
        if (pending === null) result.removeAttribute('aria-busy');
      });
    }
    if (slices) result.setAttribute('aria-busy', 'true');
    else result.removeAttribute('aria-busy');
    shown = pending;
    pending = null;
  };
  const print = () => {
    typeset();
    slices?.finish();
  };
  const observer =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver((entries) => {
          // Oldest first: the last entry is where the result is now.
          inSight = entries.at(-1)?.isIntersecting ?? true;
          if (inSight) typeset();
        });
  observer?.observe(result);
  addEventListener('beforeprint', print);
  return {
    show(formulas: readonly string[]) {
      pending = formulas;
      if (inSight || same(formulas, shown)) return typeset();
      result.setAttribute('aria-busy', 'true');
      idle ||= whenIdle(typeset, 1000);
    },
    /** Typesets a waiting formula now (it is about to be shown). */
    flush: typeset,
    dispose() {
      cancelIdle(idle);
      observer?.disconnect();
      removeEventListener('beforeprint', print);
      slices?.cancel();
    },
  };
}

/**
 * `preview`: the 3D orientation beside the result (slides and projectors show the working alone);
 * `linkToScene`: a link into the rotation view (inside a slide's frame it would navigate the frame
 * itself, away from the working).
 */
export function createResultPanel(
  lang: Lang,
  options: { preview: boolean; linkToScene: boolean },
): ResultPanel {
  const result = h('div', { class: 'result', 'data-testid': 'result', 'aria-live': 'polite' });
  const sceneLink = h(
    'a',
    { class: 'scene-link', 'data-testid': 'scene-link', hidden: true },
    calc.showInScene[lang],
  );
  const formula = createResultFormula(result, lang);
  const preview = options.preview ? createOrientationPreview(lang) : null;
  const warnings = createResultWarnings(lang);
  const elements = [
    h('h3', { class: 'result-heading' }, calc.result[lang]),
    h(
      'div',
      { class: 'result-row' },
      h('div', { class: 'result-col' }, result, warnings.element, sceneLink),
      preview?.element,
    ),
  ];
  return {
    elements,
    setVisible(visible) {
      if (visible && elements[0]!.hidden) formula.flush();
      for (const element of elements) element.hidden = !visible;
    },
    show(good, render, written) {
      const { value } = good;
      result.dataset.components = JSON.stringify(written?.components ?? componentTexts(value));
      result.dataset.kind = value.kind;
      const latex = () => displayToLatex(valueToDisplay(value), { ...render, marks: 'none' });
      formula.show(latexFor(written, render)?.result ?? resultFormulas(latex()));
      warnings.show(good.warnings);
      // A rotation q·p·q* previews its q: the result is the turned point, not a rotation.
      preview?.show(value, good.rotation?.q ?? null);
      const rotation = rotationViewQuery(good, lang);
      sceneLink.hidden = rotation === null || !options.linkToScene;
      if (rotation) sceneLink.href = `?${rotation}`;
    },
    dispose() {
      formula.dispose();
      preview?.dispose();
    },
  };
}
