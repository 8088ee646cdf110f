// The chapters' exercises against the engine: every task calculates, every solution line is
// checked right by checkWorking, the solution's last line finishes the working (what marks the
// exercise solved), the prompts typeset, and each chapter has at least three, from easy to hard.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { allExercises, CHAPTERS } from '../../src/i18n/chapters';
import { katexOptions } from '../../src/render/katex-settings';
import { calculate } from '../../src/symbolic';
import { checkWorking } from '../../src/symbolic/checker';
import { createCheckJob } from '../../src/ui/engine/check-job';

const exercises = allExercises();

describe('chapter exercises', () => {
  it('has at least three per chapter, from easy to hard, with unique ids', () => {
    for (const chapter of CHAPTERS) {
      const mine = exercises.filter((e) => e.chapter === chapter).map((e) => e.exercise);
      expect(mine.length).toBeGreaterThanOrEqual(3);
      const levels = mine.map((e) => e.level);
      expect(levels).toEqual([...levels].sort());
      expect(levels[0]).toBe(0);
      expect(levels.at(-1)).toBe(2);
    }
    const ids = exercises.map((e) => e.exercise.id);
    expect(new Set(ids).size).toBe(ids.length);
  });

  it.each(exercises.map((e) => [e.exercise.id, e.exercise]))('%s: the task calculates', (_, exercise) => {
    const result = calculate(exercise.task);
    expect(result.ok ? 'ok' : JSON.stringify(result.error)).toBe('ok');
  });

  it.each(exercises.map((e) => [e.exercise.id, e.exercise]))(
    '%s: every solution line is right',
    (_, exercise) => {
      const checked = checkWorking(exercise.task, exercise.solution);
      expect(checked.lines.map((l) => `${l.text}: ${l.verdict}`)).toEqual(
        exercise.solution.map((text) => `${text}: right`),
      );
      expect(checked.firstWrong).toBeNull();
    },
  );

  it.each(exercises.map((e) => [e.exercise.id, e.exercise]))(
    '%s: the solution finishes the working, and stopping one line short does not',
    (_, exercise) => {
      const run = createCheckJob();
      const finalLine = exercise.solution.at(-1)!;
      const whole = run({ task: exercise.task, lines: exercise.solution, lang: 'en', finalLine });
      expect(whole.finished).toBe(true);
      const short = exercise.solution.slice(0, -1);
      const part = run({ task: exercise.task, lines: short, lang: 'en', finalLine });
      expect(part.finished).toBe(false);
    },
  );

  it('typesets every prompt formula and has both languages', () => {
    for (const { exercise } of exercises) {
      for (const part of exercise.prompt) {
        if ('math' in part) expect(() => katex.renderToString(part.math, katexOptions(false))).not.toThrow();
        else expect(part.text.de.trim() === '').toBe(part.text.en.trim() === '');
      }
    }
  });
});
