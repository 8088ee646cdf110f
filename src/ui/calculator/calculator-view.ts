// The calculator: one input, the derivation typeset as the user types, the result, and the reading
// controls, composed of small components over one explicit state. Everything the user sets lives
// in the URL; the last expression also in localStorage (not in an embed).
import './calculator.css';
import { calc } from '../../i18n/calc-strings';
import { ui } from '../../i18n/ui-strings';
import type { MessageApi } from '../../embed/message-api';
import { speed } from '../../i18n/speed-strings';
import type { Calculation } from '../../symbolic';
import { h } from '../dom';
import { cancelIdle, whenIdle } from '../idle';
import { safeStorageGet, safeStorageSet } from '../storage';
import { readEmbedOrigins, readState, stateChanges, type AppState } from '../url-state';
import type { MountView, ViewContext } from '../view-contract';
import { createExpressionInput, type ExpressionInput } from './expression-input';
import { linkToHost } from './host-link';
import { createOutputActions } from './output-actions';
import { createReadingToggles } from './reading-toggles';
import { createAnswerToggle, type AnswerToggle } from './answer-toggle';
import {
  answerHeldBack,
  answerShown,
  embedState,
  shownStep,
  stepAfter,
  type CalculatorState,
} from './calculator-state';
import { createResultPanel, type ResultPanel } from './result-panel';
import { attachStepKeys, type StepMove } from './step-player';
import { createWorking, type WorkingView } from './working';
import { createEngineClient, type EngineAnswer } from './engine/engine-client';
import { layOutAhead } from './layout-ahead';
import { PAGE_RUN, UNBOUNDED } from './engine/thread-cost';
import type { WrittenOutput } from '../engine/written-output';

const EXPR_KEY = 'qlab.expr';
/**
 * The expression whose first calculation on the page's thread has begun and not yet ended: still
 * there on the next visit, that calculation froze or crashed the tab, and the worker takes it.
 */
const PENDING_KEY = 'qlab.expr.pending';
const forgetPending = () => {
  try {
    localStorage.removeItem(PENDING_KEY);
  } catch {
    // Storage blocked (private mode, a sandboxed frame): there was no mark to remove.
  }
};
const DEFAULT_EXPR = '(1 + j + k)(1 + i)';
/** The engine's time for one expression; the student is told to wait only when it takes longer. */
const ENGINE_BUDGET_MS = 3000;
const SHOW_BUSY_AFTER_MS = 150;

interface Parts {
  readonly input: ExpressionInput;
  readonly working: WorkingView;
  readonly result: ResultPanel;
  readonly answer: AnswerToggle;
  /** The working and the result, hidden until something calculated. */
  readonly output: HTMLElement;
  /** "Calculating …" while the engine works, or why it stopped. */
  readonly status: HTMLElement;
}

/** How many steps before the current one stay visible in step mode (undefined: all of them). */
function contextSteps(app: AppState, embedded: boolean): number | undefined {
  // On a projector the previous step stays for context; a slide frame shows the current one alone.
  return app.present ? 1 : embedded ? 0 : undefined;
}

function welcome(context: ViewContext, app: AppState): HTMLElement | string {
  const { lang } = context;
  return context.embedded || app.present
    ? ''
    : h(
        'section',
        { class: 'welcome' },
        h('p', { class: 'tagline' }, ui.tagline[lang]),
        h('p', { class: 'intro' }, ui.intro[lang]),
      );
}

/** The calculator's behaviour over its state and parts: recalculating, redrawing, stepping. */
function createBehaviour(
  state: CalculatorState,
  parts: Parts,
  env: { context: ViewContext; app: AppState; notify(): void },
) {
  const { context, app } = env;
  const { input, working, result, answer, output, status } = parts;
  const render = () => ({ notation: state.notation, numbers: state.numbers, lang: context.lang });

  function redraw(): void {
    output.hidden = state.good === null;
    if (!state.good) return;
    const shown = shownStep(state);
    const reading = { shown, context: shown === undefined ? undefined : contextSteps(app, context.embedded) };
    working.show(state.good.derivation, render(), reading, state.written ?? undefined);
    result.show(state.good, render(), state.written ?? undefined);
    result.setVisible(answerShown(state));
    answer.show(answerHeldBack(state), state.revealed);
    layOutAhead();
  }

  /** Moves the one-step reading; false when there is nothing to move (the key is left alone). */
  function moveStep(move: StepMove): boolean {
    if (!state.good || state.mode !== 'step') return false;
    state.step = stepAfter(move, state.step, state.good.derivation.steps.length);
    context.setParams(stateChanges({ step: state.step }));
    redraw();
    env.notify();
    return true;
  }

  /** Shows `calculation`, with its output as text when the worker wrote it (`written`). */
  function show(calculation: Calculation, written: WrittenOutput | null = null): void {
    state.failed = !calculation.ok;
    if (calculation.ok) {
      state.good = calculation;
      state.written = written;
      input.clearError();
    } else {
      input.showError(calculation, state.good !== null);
    }
    output.classList.toggle('stale', !calculation.ok && state.good !== null);
    redraw();
    env.notify();
  }

  function stopped(): void {
    state.failed = true;
    status.textContent = speed.tooLong[context.lang];
    status.hidden = false;
    output.classList.toggle('stale', state.good !== null);
    redraw();
    env.notify();
  }

  const engine = createEngineClient({ budgetMs: ENGINE_BUDGET_MS, staleAfterMs: 50 });
  let busy = 0;
  /**
   * `first`: the page's first derivation, or a hosting deck's expression, here, answered before
   * returning when it fits `bound` (the page's first: PAGE_RUN, so that it is on screen with the
   * page without a long task; a deck's command: UNBOUNDED, since the deck hears one state per
   * command). A keystroke is answered here too when its expression is of a kind that was cheap
   * (thread-cost.ts): the worker's round trip would cost more than the calculation.
   */
  function update(first = false, bound = PAGE_RUN): void {
    const text = input.textarea.value;
    // An embed is someone else's page: it neither shows nor overwrites what the student typed last
    // (a framing site could otherwise read it through the message API).
    const remember = !context.embedded;
    // Written with the key, not after the frame: a reload right after the key reads the text from
    // the URL.
    const save = () => {
      context.setParams(stateChanges({ expr: text }));
      if (remember) safeStorageSet(EXPR_KEY, text);
    };
    const frozeBefore = remember && safeStorageGet(PENDING_KEY) === text;
    if ((first || engine.cheap(text)) && !frozeBefore) {
      clearTimeout(busy);
      status.hidden = true;
      save();
      if (remember) safeStorageSet(PENDING_KEY, text);
      const here = engine.calculateHere(text, bound);
      if (remember) forgetPending();
      // Beyond the bound (too long to try, or cheap as a kind, not for these values): the worker's.
      if (here) show(here);
      else ask(text);
      return;
    }
    ask(text);
    // After the request, so that the worker (once loaded) calculates while this thread writes.
    save();
  }

  /** Has the worker calculate `text`, with the busy note if it takes a while. */
  function ask(text: string): void {
    clearTimeout(busy);
    busy = window.setTimeout(() => {
      status.textContent = speed.calculating[context.lang];
      status.hidden = false;
    }, SHOW_BUSY_AFTER_MS);
    engine.request(text, render(), (answer: EngineAnswer) => {
      clearTimeout(busy);
      status.hidden = true;
      if (answer.kind === 'done') show(answer.calculation, answer.written);
      else stopped();
    });
  }

  // The worker's script loads once the first derivation is on screen and the page is idle.
  const idle = whenIdle(() => engine.warm(), 2000);
  const dispose = () => {
    cancelIdle(idle);
    clearTimeout(busy);
    engine.dispose();
  };
  return { render, redraw, moveStep, update, dispose };
}

export const mountCalculatorView: MountView = (container, context) => {
  const { lang, embedded } = context;
  const app = readState(context.params);
  // A projector shows one step at a time.
  const mode = app.present ? 'step' : app.mode;
  const state: CalculatorState = {
    notation: app.notation,
    numbers: app.numbers,
    mode,
    step: app.step,
    good: null,
    written: null,
    failed: false,
    revealed: false,
  };
  let messages: MessageApi | null = null;

  const toggles = createReadingToggles(state, lang, (what) => {
    if (what === 'mode') state.step = null;
    const changes = what === 'mode' ? { mode: state.mode, step: null } : { [what]: state[what] };
    context.setParams(stateChanges(changes));
    behaviour.redraw();
  });
  const input = createExpressionInput({
    lang,
    initial: app.expr ?? (embedded ? null : safeStorageGet(EXPR_KEY)) ?? DEFAULT_EXPR,
    hidden: app.show === 'derivation',
    toggles,
    changed: () => {
      state.step = null;
      behaviour.update();
    },
  });
  const working = createWorking(lang, !embedded, (move) => behaviour.moveStep(move));
  const result = createResultPanel(lang, { preview: !embedded && !app.present, linkToScene: !embedded });
  const answer = createAnswerToggle(lang, (revealed) => {
    state.revealed = revealed;
    behaviour.redraw();
  });
  const actions = embedded
    ? ''
    : createOutputActions(lang, app.present, {
        derivation: () => state.good?.derivation ?? null,
        expression: () => input.textarea.value,
        render: () => behaviour.render(),
      });
  const output = h(
    'section',
    { class: 'output', 'aria-label': calc.derivation[lang] },
    h('h2', { class: 'visually-hidden' }, calc.derivation[lang]),
    ...working.elements,
    answer.element,
    ...result.elements,
    actions,
  );
  const status = h('p', { class: 'calc-status', 'data-testid': 'calc-status', role: 'status', hidden: true });
  const behaviour = createBehaviour(
    state,
    { input, working, result, answer, output, status },
    // Tells a hosting slide deck the new step.
    { context, app, notify: () => messages?.notify() },
  );
  container.append(welcome(context, app), input.element, status, output);

  // On the document, not the view: after a click on the math, the focus is on <body>.
  // In a slide, a step key past the first or last step is handed back to the deck, so a presenter
  // who clicked into the frame is not stuck on the slide.
  const detachKeys = attachStepKeys(document, (move) => {
    const before = shownStep(state);
    const moved = behaviour.moveStep(move);
    if (moved && (move === 1 || move === -1) && shownStep(state) === before)
      messages?.passKey(move === 1 ? 'next' : 'prev');
    return moved;
  });
  // Inside a slide's iframe, the hosting page can step the derivation (see src/embed/README.md).
  if (embedded) {
    const calculator = {
      setStep: (step: number) => (state.step = step),
      move: behaviour.moveStep,
      setExpression(expr: string) {
        input.textarea.value = expr;
        state.step = null;
        behaviour.update(true, UNBOUNDED);
      },
      state: () => embedState(state, input.textarea.value),
    };
    messages = linkToHost(calculator, readEmbedOrigins(context.params) ?? ['*']);
  }

  behaviour.update(true);
  return {
    dispose() {
      behaviour.dispose();
      detachKeys();
      messages?.detach();
      result.dispose();
      working.dispose();
    },
  };
};
