// The result of a calculation: the value typeset, its components for tests and tools, a link that
// opens a rotation in the 3D view, and (on the student's own page) the value as an orientation.
import { calc } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import { valueToJson } from '../../render/json';
import { displayToLatex } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import type { Calculation } from '../../symbolic';
import { valueToDisplay } from '../../symbolic';
import { h } from '../dom';
import { renderLimitedMath } from './limited-math';
import { createOrientationPreview } from './orientation-preview';
import { rotationViewQuery } from './rotation-link';
import { createResultWarnings } from './result-warnings';

export type Good = Extract<Calculation, { ok: true }>;

export interface ResultPanel {
  /** The heading and the result row. */
  readonly elements: readonly HTMLElement[];
  show(good: Good, render: RenderOptions): void;
  /** Shows or hides the answer (step by step it waits for the last step); it stays up to date either way. */
  setVisible(visible: boolean): void;
  dispose(): void;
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
      for (const element of elements) element.hidden = !visible;
    },
    show(good, render) {
      const { value } = good;
      const json = valueToJson(value);
      result.dataset.components = JSON.stringify(json.components);
      result.dataset.kind = json.kind;
      renderLimitedMath(result, displayToLatex(valueToDisplay(value), { ...render, marks: 'none' }), lang, {
        displayMode: true,
      });
      warnings.show(good.warnings);
      // A rotation q·p·q* previews its q: the result is the turned point, not a rotation.
      preview?.show(value, good.rotation?.q ?? null);
      const rotation = rotationViewQuery(good, lang);
      sceneLink.hidden = rotation === null || !options.linkToScene;
      if (rotation) sceneLink.href = `?${rotation}`;
    },
    dispose() {
      preview?.dispose();
    },
  };
}
