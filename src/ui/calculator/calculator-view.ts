// The calculator: one input, the derivation typeset as the user types, the result, and the reading
// controls. Everything the user sets lives in the URL; the last expression also in localStorage.
import './calculator.css';
import { calc } from '../../i18n/calc-strings';
import { formatError } from '../../i18n/errors';
import { derivationToBeamer } from '../../render/beamer';
import { displayToLatex } from '../../render/latex';
import { valueToJson } from '../../render/json';
import { renderMath } from '../../render/katex';
import { calculate, type Calculation } from '../../symbolic/engine';
import { valueToDisplay } from '../../symbolic/display/display-value';
import { share } from '../../i18n/share-strings';
import { ui } from '../../i18n/ui-strings';
import { currentUrl, openShareDialog } from '../share-dialog';
import { safeStorageGet, safeStorageSet } from '../storage';
import { segmented } from '../controls';
import { h } from '../dom';
import { watchOverflow } from '../overflow';
import { readState, type Notation, type NumberMode, type ReadingMode } from '../url-state';
import type { MountView } from '../view-contract';
import { renderDerivationList } from './derivation-list';
import { PAPER_EXAMPLES } from './examples';
import { renderKeypad } from './keypad';
import { attachMessageApi } from '../../embed/message-api';
import { derivationToPng, derivationToSvg, downloadBlob, fileNameFor } from '../../export';
import { createOrientationPreview } from './orientation-preview';
import { rotationViewQuery } from './rotation-link';
import { attachStepKeys, createStepPlayer, type StepMove } from './step-player';

const EXPR_KEY = 'qlab.expr';
const DEFAULT_EXPR = '(1 + j + k)(1 + i)';

type Good = Extract<Calculation, { ok: true }>;

export const mountCalculatorView: MountView = (container, context) => {
  const { lang } = context;
  const state = readState(context.params);
  let notation: Notation = state.notation;
  let numbers: NumberMode = state.numbers;
  // A projector shows one step at a time.
  let mode: ReadingMode = state.present ? 'step' : state.mode;
  let step: number | null = state.step;
  let good: Good | null = null;
  /** Tells a hosting slide deck the new step (set once the message API is attached). */
  let notify = () => {};

  const input = h('textarea', {
    id: 'expr',
    class: 'expr-input',
    rows: '2',
    spellcheck: 'false',
    autocapitalize: 'off',
    autocomplete: 'off',
    'data-testid': 'expr-input',
    'aria-describedby': 'expr-hint expr-error',
  });
  // An embed is someone else's page: it neither shows nor overwrites what the student typed last
  // (a framing site could otherwise read it through the message API).
  const remember = !context.embedded;
  input.value = state.expr ?? (remember ? safeStorageGet(EXPR_KEY) : null) ?? DEFAULT_EXPR;

  const examples = h(
    'select',
    { class: 'examples', 'aria-label': calc.examples[lang] },
    h('option', { value: '' }, calc.examplesPick[lang]),
    ...PAPER_EXAMPLES.map((example) => h('option', { value: example.expr }, example.label[lang])),
  );
  examples.addEventListener('change', () => {
    if (!examples.value) return;
    input.value = examples.value;
    examples.value = '';
    step = null;
    update();
  });

  const error = h('div', {
    id: 'expr-error',
    class: 'error',
    'data-testid': 'error',
    role: 'alert',
    hidden: true,
  });
  const result = h('div', { class: 'result', 'data-testid': 'result', 'aria-live': 'polite' });
  const steps = h('ol', { class: 'steps', 'aria-label': calc.derivation[lang] });
  const overflow = watchOverflow(steps, '.step-math', calc.wideLine[lang]);
  const player = createStepPlayer(lang, (move) => moveStep(move));
  const copyStatus = h('span', { class: 'copy-status', role: 'status' });
  const sceneLink = h(
    'a',
    { class: 'scene-link', 'data-testid': 'scene-link', hidden: true },
    calc.showInScene[lang],
  );
  // Slides and projectors show the working; the 3D preview is for the student's own page.
  const preview = context.embedded || state.present ? null : createOrientationPreview(lang);
  const copyButton = h('button', { type: 'button', class: 'copy' }, calc.copyLatex[lang]);
  // The derivation as a picture for slides (PowerPoint, Keynote): SVG scales, PNG at 2× for projectors.
  const exportImage = (kind: 'svg' | 'png') => {
    if (!good) return;
    const render = { notation, numbers, lang };
    const image =
      kind === 'svg' ? derivationToSvg(good.derivation, render) : derivationToPng(good.derivation, render);
    image.then(
      (blob) => downloadBlob(blob, fileNameFor(input.value, kind)),
      () => (copyStatus.textContent = calc.exportFailed[lang]),
    );
  };
  const svgButton = h('button', { type: 'button', class: 'copy', title: calc.exportSvg[lang] }, 'SVG');
  svgButton.addEventListener('click', () => exportImage('svg'));
  const pngButton = h('button', { type: 'button', class: 'copy', title: calc.exportPng[lang] }, 'PNG');
  pngButton.addEventListener('click', () => exportImage('png'));
  const shareButton = h(
    'button',
    { type: 'button', class: 'copy', 'data-testid': 'share' },
    share.button[lang],
  );
  shareButton.addEventListener('click', () => openShareDialog(lang, `Quaternion Lab: ${input.value}`));
  const presentLink = h(
    'a',
    {
      class: 'copy present-link',
      href: state.present ? currentUrl({ present: null }) : currentUrl({ present: '1', mode: 'step' }),
    },
    state.present ? share.endPresent[lang] : share.present[lang],
  );
  const output = h(
    'section',
    { class: 'output', 'aria-label': calc.derivation[lang] },
    h('h2', { class: 'visually-hidden' }, calc.derivation[lang]),
    player.element,
    steps,
    h('h3', { class: 'result-heading' }, calc.result[lang]),
    h('div', { class: 'result-row' }, h('div', { class: 'result-col' }, result, sceneLink), preview?.element),
    context.embedded
      ? ''
      : h(
          'div',
          { class: 'output-actions' },
          copyButton,
          svgButton,
          pngButton,
          shareButton,
          presentLink,
          copyStatus,
        ),
  );

  const toggles = h(
    'div',
    { class: 'toggles' },
    segmented<Notation>(
      calc.notation[lang],
      [
        { value: 'sum', label: calc.notationSum[lang] },
        { value: 'bracket', label: calc.notationBracket[lang] },
      ],
      notation,
      (value) => {
        notation = value;
        context.setParams({ notation: value === 'sum' ? null : value });
        redraw();
      },
    ).element,
    segmented<NumberMode>(
      calc.numbers[lang],
      [
        { value: 'exact', label: calc.exact[lang] },
        { value: 'decimal', label: calc.decimal[lang] },
      ],
      numbers,
      (value) => {
        numbers = value;
        context.setParams({ numbers: value === 'exact' ? null : value });
        redraw();
      },
    ).element,
    segmented<ReadingMode>(
      calc.reading[lang],
      [
        { value: 'all', label: calc.allSteps[lang] },
        { value: 'step', label: calc.oneStep[lang] },
      ],
      mode,
      (value) => {
        mode = value;
        context.setParams({ mode: value === 'all' ? null : value, step: null });
        step = null;
        redraw();
      },
    ).element,
  );

  container.append(
    context.embedded || state.present
      ? ''
      : h(
          'section',
          { class: 'welcome' },
          h('p', { class: 'tagline' }, ui.tagline[lang]),
          h('p', { class: 'intro' }, ui.intro[lang]),
        ),
    h(
      'section',
      // A slide may show the derivation alone (?show=derivation); the input then stays out of sight.
      { class: 'calc-input', hidden: state.show === 'derivation' },
      h('label', { for: 'expr', class: 'input-label' }, calc.inputLabel[lang]),
      input,
      h('p', { id: 'expr-hint', class: 'hint' }, calc.inputHint[lang]),
      h('div', { class: 'input-tools' }, renderKeypad(input, lang), examples),
      error,
      toggles,
    ),
    output,
  );

  /** Shows the message and marks the offending characters; the last good derivation stays, dimmed. */
  function showError(calculation: Extract<Calculation, { ok: false }>): void {
    const { start, end } = calculation.error;
    const text = calculation.input;
    const from = Math.max(0, Math.min(start, text.length));
    const to = Math.max(from, Math.min(end, text.length));
    const marked = h('mark', {}, text.slice(from, to) || ' ');
    error.replaceChildren(
      h('p', { class: 'error-message' }, formatError(calculation.error, lang)),
      h('p', { class: 'error-source' }, h('code', {}, text.slice(0, from), marked, text.slice(to))),
      good ? h('p', { class: 'error-stale' }, calc.staleNote[lang]) : '',
    );
    error.hidden = false;
    input.setAttribute('aria-invalid', 'true');
    output.classList.toggle('stale', good !== null);
  }

  function clearError(): void {
    error.hidden = true;
    error.replaceChildren();
    input.removeAttribute('aria-invalid');
    output.classList.remove('stale');
  }

  function redraw(): void {
    if (!good) {
      output.hidden = true;
      return;
    }
    output.hidden = false;
    const { derivation, value } = good;
    const total = derivation.steps.length;
    const shown = mode === 'step' ? Math.min(step ?? 1, total) : undefined;
    // On a projector the previous step stays for context; a slide frame shows the current one alone.
    const before = mode !== 'step' ? undefined : state.present ? 1 : context.embedded ? 0 : undefined;
    renderDerivationList(steps, derivation, { notation, numbers, lang, shown, context: before });
    overflow.update();
    if (!context.embedded) steps.querySelector('.current')?.scrollIntoView({ block: 'nearest' });
    player.element.hidden = mode !== 'step';
    if (shown !== undefined) player.show(shown, total);
    const json = valueToJson(value);
    result.dataset.components = JSON.stringify(json.components);
    result.dataset.kind = json.kind;
    renderMath(result, displayToLatex(valueToDisplay(value), { notation, numbers, lang, marks: 'none' }), {
      displayMode: true,
    });
    preview?.show(value);
    const rotation = rotationViewQuery(good, lang);
    // Inside a slide's frame a link would navigate the frame itself, away from the working.
    sceneLink.hidden = rotation === null || context.embedded;
    if (rotation) sceneLink.href = `?${rotation}`;
  }

  /** Moves the one-step reading; false when there is nothing to move (the key is left alone). */
  function moveStep(move: StepMove): boolean {
    if (!good || mode !== 'step') return false;
    const total = good.derivation.steps.length;
    const current = Math.min(step ?? 1, total);
    const target = move === 'first' ? 1 : move === 'last' ? total : current + move;
    step = Math.max(1, Math.min(target, total));
    context.setParams({ step: String(step) });
    redraw();
    notify();
    return true;
  }

  function update(): void {
    const text = input.value;
    context.setParams({ expr: text });
    if (remember) safeStorageSet(EXPR_KEY, text);
    const calculation = calculate(text);
    if (calculation.ok) {
      good = calculation;
      clearError();
    } else {
      showError(calculation);
    }
    redraw();
    notify();
  }

  // Re-typeset at most once per frame while the user types.
  let pending = 0;
  input.addEventListener('input', () => {
    step = null;
    if (!pending) {
      pending = requestAnimationFrame(() => {
        pending = 0;
        update();
      });
    }
  });

  copyButton.addEventListener('click', () => {
    if (!good) return;
    // An align* block: pastes into a Beamer frame (or any LaTeX document) as it is.
    const latex = derivationToBeamer(good.derivation, { notation, numbers, lang, layout: 'align' });
    navigator.clipboard.writeText(latex).then(
      () => (copyStatus.textContent = calc.copied[lang]),
      () => (copyStatus.textContent = calc.copyFailed[lang]),
    );
  });

  // On the document, not the view: after a click on the math, the focus is on <body>.
  const detachKeys = attachStepKeys(document, moveStep);

  // Inside a slide's iframe, the hosting page can step the derivation (see src/embed/README.md).
  const messages =
    context.embedded && window.parent !== window
      ? attachMessageApi({
          next: () => moveStep(1),
          prev: () => moveStep(-1),
          goto: (n) => {
            step = n;
            moveStep(0);
          },
          reset: () => moveStep('first'),
          setExpression(expr) {
            input.value = expr;
            step = null;
            update();
          },
          state: () => ({
            step: mode === 'step' ? Math.min(step ?? 1, good?.derivation.steps.length ?? 0) : 0,
            total: good?.derivation.steps.length ?? 0,
            expr: input.value,
          }),
        })
      : null;
  notify = () => messages?.notify();

  update();
  return {
    dispose() {
      cancelAnimationFrame(pending);
      detachKeys();
      messages?.detach();
      preview?.dispose();
      overflow.dispose();
    },
  };
};
