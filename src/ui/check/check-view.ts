// "Check my working" (`?view=check&expr=task&work=line%0Aline`): the student's own working, line by
// line, each typeset as it is typed and checked against the task (right, wrong with the slip and
// the difference, or an error with its place), and on request the calculator's next step. The
// task and the lines live in the URL; the check runs in a worker, a short pause after typing.
import './check.css';
import { findExercise } from '../../i18n/chapters';
import { check, firstWrongLine } from '../../i18n/check-strings';
import type { Lang } from '../../i18n/lang';
import { speed } from '../../i18n/speed-strings';
import { displayToLatex } from '../../render';
import { lineToDisplay, MAX_INPUT_LENGTH } from '../../symbolic';
import { renderLimitedMath } from '../calculator/limited-math';
import { h } from '../dom';
import { createCheckJob, type CheckReport } from '../engine/check-job';
import type { EngineJob } from '../engine/engine-worker';
import { createEngineWorker } from '../engine/engine-worker-factory';
import { createLatestWinsClient, type LatestWinsAnswer } from '../engine/latest-wins-worker';
import { isExerciseSolved, markExerciseSolved } from '../exercise-progress';
import { calculatorQuery, readCheckParams, readState, stateChanges, workChange } from '../url-state';
import type { MountView } from '../view-contract';
import { createLineList } from './line-list';

/** A pause in typing this long starts a check: each key does not start one. */
const DEBOUNCE_MS = 200;
/** A check (with the task's derivation) taking longer is stopped. */
const CHECK_BUDGET_MS = 4000;
const DEFAULT_TASK = '(1 + j + k)(1 + i)';

type CheckJob = Extract<EngineJob, { kind: 'check' }>;
type CheckAnswer = LatestWinsAnswer<CheckReport>;

function createTaskInput(initial: string, lang: Lang) {
  const input = h('input', {
    type: 'text',
    id: 'check-task',
    class: 'check-input check-task-input',
    'data-testid': 'check-task',
    spellcheck: 'false',
    autocomplete: 'off',
    autocapitalize: 'off',
    maxlength: String(MAX_INPUT_LENGTH),
  });
  input.value = initial;
  const math = h('div', { class: 'check-task-math', 'aria-hidden': 'true' });
  const error = h('p', { class: 'check-task-error', 'data-testid': 'check-task-error', hidden: true });
  const element = h(
    'div',
    { class: 'check-task' },
    h('label', { for: 'check-task', class: 'check-task-label' }, `${check.task[lang]} (1)`),
    input,
    math,
    error,
  );
  return {
    element,
    input,
    typeset() {
      const display = lineToDisplay(input.value);
      if (display === null) math.replaceChildren();
      else renderLimitedMath(math, displayToLatex(display, { lang }), lang, { displayMode: true });
    },
    showError(report: CheckReport | null) {
      const e = report?.taskError ?? null;
      error.hidden = e === null;
      error.textContent = e === null ? '' : `${e.message[lang]} (${check.atPosition[lang]} ${e.start + 1})`;
    },
  };
}

function renderHint(panel: HTMLElement, answer: CheckAnswer, afterLine: number, lang: Lang): void {
  panel.hidden = false;
  // (a slide's frame scrolls the view, not the page: the hint may be below its edge)
  requestAnimationFrame(() => panel.scrollIntoView({ block: 'nearest' }));
  if (answer.kind === 'too-long') {
    panel.replaceChildren(h('p', {}, check.hintTooLong[lang]));
    return;
  }
  const { hint } = answer.result;
  if (hint.kind !== 'step') {
    panel.replaceChildren(
      h('p', {}, hint.kind === 'done' ? check.hintDone[lang] : check.hintTaskError[lang]),
    );
    return;
  }
  const math = h('div', { class: 'check-hint-math' });
  renderLimitedMath(math, hint.latex, lang, { displayMode: true });
  panel.replaceChildren(
    h('p', { class: 'check-hint-title' }, `${check.hintTitle[lang]} (${check.line[lang]} ${afterLine + 1})`),
    math,
    h('p', { class: 'check-hint-explanation' }, hint.explanation[lang]),
  );
}

/** The line under the working: the first wrong line, or how far the working is. */
function summaryText(answer: CheckAnswer, lines: readonly string[], lang: Lang): string {
  if (answer.kind === 'too-long') return speed.tooLong[lang];
  const { result: report } = answer;
  if (report.taskError !== null || lines.every((l) => l.trim() === '')) return '';
  if (report.firstWrong !== null) return firstWrongLine(report.firstWrong)[lang];
  if (report.finished) return check.solved[lang];
  return lines.some((l) => l.trim() === '') ? check.allRight[lang] : check.notFinished[lang];
}

/** Above the task: the way back to the exercise's chapter, and whether it was solved before. */
function exerciseHeader(
  found: ReturnType<typeof findExercise>,
  solved: boolean,
  embedded: boolean,
  lang: Lang,
) {
  if (!found) return [];
  const back = embedded
    ? ''
    : h(
        'a',
        { class: 'check-back', href: `?view=chapter-${found.chapter.number}&lang=${lang}` },
        check.backToChapter[lang],
      );
  const badge = solved ? h('p', { class: 'check-solved-before' }, `✓ ${check.exerciseSolved[lang]}`) : '';
  return [back, badge];
}

/** Add a line, show the next step, and (outside an embed) the task in the calculator. */
function createActions(lang: Lang, embedded: boolean) {
  const add = h(
    'button',
    { type: 'button', class: 'check-btn', 'data-testid': 'check-add' },
    `+ ${check.addLine[lang]}`,
  );
  const hint = h(
    'button',
    { type: 'button', class: 'check-btn', 'data-testid': 'check-hint' },
    check.nextStep[lang],
  );
  const calculator = embedded
    ? null
    : h('a', { class: 'check-calc-link', 'data-testid': 'check-open-calc' }, check.openCalculator[lang]);
  return {
    element: h('div', { class: 'check-actions' }, add, hint, calculator),
    add,
    hint,
    setTask(task: string) {
      calculator?.setAttribute('href', `?${calculatorQuery(task, lang)}`);
    },
  };
}

/** The check runs in the engine worker, the newest working winning (latest-wins-worker.ts). */
function createCheckClient() {
  const checkHere = createCheckJob();
  return createLatestWinsClient<CheckJob, CheckReport>({
    startWorker: createEngineWorker,
    runOnThread: (job) => checkHere(job.check),
    budgetMs: CHECK_BUDGET_MS,
  });
}

export const mountCheckView: MountView = (container, context) => {
  const { lang, embedded } = context;
  const app = readState(context.params);
  const settings = readCheckParams(context.params);
  const found = findExercise(settings.exercise);
  const task = createTaskInput(app.expr ?? found?.exercise.task ?? DEFAULT_TASK, lang);
  const summary = h('p', { class: 'check-summary', role: 'status', 'data-testid': 'check-summary' });
  const hintPanel = h('div', {
    class: 'check-hint',
    'data-testid': 'check-hint-step',
    'aria-live': 'polite',
    hidden: true,
  });
  const actions = createActions(lang, embedded);
  const list = createLineList(settings.lines, lang, () => changed());
  const { rows } = list;
  const client = createCheckClient();
  let version = 0;
  let latest: CheckAnswer | null = null;
  let hintWanted = false;
  let timer = 0;

  const exercise = () => (found && task.input.value === found.exercise.task ? found.exercise : undefined);
  const lines = () => list.lines();
  const lastRightLine = (answer: CheckAnswer): number => {
    if (answer.kind !== 'done') return 1;
    const right = answer.result.lines.map((l, n) => (l.verdict === 'right' ? n + 2 : 1));
    return Math.max(1, ...right);
  };

  function showAnswer(answer: CheckAnswer): void {
    latest = answer;
    const report = answer.kind === 'done' ? answer.result : null;
    rows.forEach((row, n) => {
      row.showReport(report?.lines[n] ?? null);
      row.setPending(false);
    });
    task.showError(report);
    const ex = exercise();
    if (report?.finished && ex) markExerciseSolved(ex.id);
    summary.textContent = summaryText(answer, lines(), lang);
    summary.dataset.finished = String(report?.finished ?? false);
    if (hintWanted) {
      hintWanted = false;
      renderHint(hintPanel, answer, lastRightLine(answer), lang);
    }
  }

  function runCheck(): void {
    clearTimeout(timer);
    const mine = version;
    const ex = exercise();
    const working = { task: task.input.value, lines: lines(), lang, finalLine: ex?.solution.at(-1) ?? null };
    client.request({ kind: 'check', check: working }, (answer) => {
      // an answer for what the student has since changed would overwrite newer typing: dropped
      if (mine === version) showAnswer(answer);
    });
  }

  /** Something was typed: the URL follows at once, the check after a pause. */
  function changed(): void {
    version++;
    latest = null;
    context.setParams({ ...stateChanges({ expr: task.input.value }), ...workChange(lines()) });
    for (const row of rows) row.setPending(true);
    clearTimeout(timer);
    timer = window.setTimeout(runCheck, DEBOUNCE_MS);
  }

  task.input.addEventListener('input', () => {
    task.typeset();
    actions.setTask(task.input.value);
    changed();
  });
  actions.add.addEventListener('click', () => list.append());
  actions.hint.addEventListener('click', () => {
    if (latest && !hintWanted) renderHint(hintPanel, latest, lastRightLine(latest), lang);
    else {
      hintWanted = true;
      hintPanel.hidden = false;
      hintPanel.replaceChildren(h('p', {}, check.checking[lang]));
      runCheck();
    }
  });

  const ex = exercise();
  container.replaceChildren(
    h(
      'section',
      { class: 'check-view', 'data-testid': 'check-view', 'aria-labelledby': 'check-title' },
      h(
        'h2',
        { id: 'check-title', class: embedded ? 'check-visually-hidden' : 'check-title' },
        check.title[lang],
      ),
      embedded ? '' : h('p', { class: 'check-intro' }, check.intro[lang]),
      ...exerciseHeader(found, ex !== undefined && isExerciseSolved(ex.id), embedded, lang),
      task.element,
      h('h3', { class: 'check-working-title' }, check.working[lang]),
      embedded ? '' : h('p', { class: 'check-keys', id: 'check-keys' }, check.keys[lang]),
      list.element,
      actions.element,
      summary,
      hintPanel,
    ),
  );
  task.typeset();
  runCheck();
  actions.setTask(task.input.value);
  return {
    dispose() {
      clearTimeout(timer);
      client.dispose();
    },
  };
};
