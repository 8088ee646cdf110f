// Where a working stands in the calculator's derivation ("Show the next step") and when it is
// finished; and the check job's reports (empty lines, a task error, a wrong line's difference).
import { describe, expect, it } from 'vitest';
import { displayToText } from '../../src/render';
import { calculate } from '../../src/symbolic';
import { createCheckJob } from '../../src/ui/engine/check-job';
import { isFinished, nextStepIndex, printedLine } from '../../src/ui/engine/next-step';

const TASK = '(1 + 2i)(3 - j)';
const derivation = (() => {
  const c = calculate(TASK);
  if (!c.ok) throw new Error('task must calculate');
  return c.derivation;
})();
const printed = (index: number) => displayToText(derivation.steps[index]!.expr).replace(/[\s·*]/g, '');

describe('nextStepIndex', () => {
  it('starts after the given steps when nothing is written', () => {
    const index = nextStepIndex(derivation, [])!;
    expect(derivation.steps[index - 1]?.rule).toBe('given');
    expect(derivation.steps[index]?.rule).not.toBe('given');
  });

  it("continues after the calculator's own step the last right line matches", () => {
    // each of the calculator's steps, typed as the student would, leads to the step after it
    let placed = 0;
    for (let n = 1; n < derivation.steps.length - 1; n++) {
      const typed = displayToText(derivation.steps[n]!.expr);
      // (a step printed in a form the language does not read back cannot be typed)
      if (printedLine(typed) !== printed(n)) continue;
      const next = nextStepIndex(derivation, [typed]);
      if (next !== null) {
        expect(next).toBeGreaterThan(n);
        expect(printed(next)).not.toBe(printed(n));
      }
      placed++;
    }
    expect(placed).toBeGreaterThan(0);
  });

  it('has nothing left after the result', () => {
    expect(nextStepIndex(derivation, ['= 3 + 6i - j - 2k'])).toBeNull();
  });

  it('counts right lines it cannot place as steps taken', () => {
    const start = nextStepIndex(derivation, [])!;
    // a right line in the student's own order, which the calculator never prints
    expect(nextStepIndex(derivation, ['= -2k - j + 6i + 3'])).toBe(
      Math.min(start + 1, derivation.steps.length - 1),
    );
  });
});

describe('isFinished and printedLine', () => {
  it('reads lines as the calculator prints them, spacing and dots aside', () => {
    expect(printedLine('= 3 + 6i - j - 2k')).toBe(printedLine('3+6i-j-2k'));
    expect(printedLine('= 1/4 - 1/4 i')).toBe(printedLine('1/4 - 1/4·i'));
    expect(printedLine('= (1 +')).toBeNull();
  });
  it('finishes only at the result in the normal form, with every line right', () => {
    expect(isFinished(['= 3 + 6i - j - 2k'], true, '3 + 6i − j − 2k', null)).toBe(true);
    expect(isFinished(['= -2k - j + 6i + 3'], true, '3 + 6i − j − 2k', null)).toBe(false);
    expect(isFinished(['= 3 + 6i - j - 2k'], false, '3 + 6i − j − 2k', null)).toBe(false);
    expect(isFinished([], true, '3', null)).toBe(false);
    expect(isFinished(['= euler(0°, 90°, 45°)'], true, '((0, 0, 1), …)', 'euler(0°, 90°, 45°)')).toBe(true);
  });
});

describe('the check job', () => {
  const run = createCheckJob();
  it('leaves empty lines without a verdict and numbers lines as the CLI does', () => {
    // (1 + 2i)(3 − j) = 3 + 6i − j − 2k (i·j = k); the paper-style slip writes +2k (j·i order)
    const report = run({
      task: TASK,
      lines: ['= 3 - j + 6i - 2ij', '', '= 3 + 6i - j + 2k'],
      lang: 'en',
      finalLine: null,
    });
    expect(report.lines.map((l) => l.verdict)).toEqual(['right', 'empty', 'wrong']);
    expect(report.firstWrong).toBe(4);
    expect(report.lines[2]!.differenceLatex).toBe('-4k');
    expect(report.finished).toBe(false);
  });
  it('gives an error its range in the line, and a task error no verdicts', () => {
    const report = run({ task: TASK, lines: ['= 3 + * j'], lang: 'de', finalLine: null });
    expect(report.lines[0]!.verdict).toBe('error');
    expect(report.lines[0]!.error!.start).toBeGreaterThan(0);
    const bad = run({ task: '(1 + ', lines: ['= 1'], lang: 'en', finalLine: null });
    expect(bad.taskError).not.toBeNull();
    expect(bad.hint.kind).toBe('task-error');
    expect(bad.lines[0]!.verdict).toBe('empty');
  });
  it('hints the step after the last right line and none after the result', () => {
    const start = run({ task: TASK, lines: [''], lang: 'en', finalLine: null });
    expect(start.hint.kind).toBe('step');
    const done = run({ task: TASK, lines: ['= 3 + 6i - j - 2k'], lang: 'en', finalLine: null });
    expect(done.finished).toBe(true);
    expect(done.hint.kind).toBe('done');
  });
});
