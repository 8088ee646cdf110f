// A chapter's exercise: the prompt, its level, whether the student has solved it (remembered in
// localStorage), the link that opens "Check my working" on its task, and the solution folded away
// until asked for (a <details> disclosure: keyboard and screen readers handle it natively).
import { check } from '../../i18n/check-strings';
import type { ExerciseBlock, Inline } from '../../i18n/chapters';
import type { Lang } from '../../i18n/lang';
import { displayToLatex } from '../../render';
import { renderMath } from '../../render/katex';
import { lineToDisplay } from '../../symbolic';
import './exercise.css';
import { h } from '../dom';
import { isExerciseSolved } from '../exercise-progress';
import { checkQuery } from '../url-state';

function solutionLine(text: string, lang: Lang): HTMLElement {
  const item = h('li', { class: 'exercise-solution-line' });
  const display = lineToDisplay(text);
  if (display === null) item.textContent = text;
  else renderMath(item, `${/^\s*=/.test(text) ? '=' : ''}${displayToLatex(display, { lang })}`);
  return item;
}

export function renderExercise(
  block: ExerciseBlock,
  lang: Lang,
  number: string,
  renderInline: (parts: readonly Inline[], lang: Lang) => Node[],
): HTMLElement {
  const solved = isExerciseSolved(block.id);
  const titleId = `exercise-${block.id}`;
  return h(
    'section',
    {
      class: 'chapter-exercise',
      'data-testid': 'exercise',
      'data-exercise': block.id,
      'data-solved': String(solved),
      'aria-labelledby': titleId,
    },
    h(
      'h4',
      { id: titleId, class: 'exercise-title' },
      `${check.exercise[lang]} ${number}`,
      h('span', { class: 'exercise-level' }, ` (${check.levels[lang][block.level]})`),
    ),
    h(
      'p',
      { class: `exercise-status${solved ? ' solved' : ''}`, 'data-testid': 'exercise-status' },
      solved ? `✓ ${check.exerciseSolved[lang]}` : `○ ${check.exerciseOpenStatus[lang]}`,
    ),
    h('p', { class: 'exercise-prompt' }, ...renderInline(block.prompt, lang)),
    h(
      'p',
      {},
      h(
        'a',
        {
          class: 'exercise-open',
          href: `?${checkQuery(block.task, lang, block.id)}`,
          'data-testid': 'exercise-open',
        },
        check.exerciseOpen[lang],
      ),
    ),
    h(
      'details',
      { class: 'exercise-solution' },
      h('summary', {}, check.showSolution[lang]),
      h(
        'ol',
        { class: 'exercise-solution-lines' },
        ...block.solution.map((line) => solutionLine(line, lang)),
      ),
    ),
  );
}
