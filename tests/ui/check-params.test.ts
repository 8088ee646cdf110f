// The check view's URL parameters (work, exercise) and the exercise progress, which survives a
// storage that throws (here: no localStorage at all, as in a sandboxed frame).
import { describe, expect, it } from 'vitest';
import { isExerciseSolved, markExerciseSolved } from '../../src/ui/exercise-progress';
import { applyChanges, checkQuery, readCheckParams, readState, workChange } from '../../src/ui/url-state';

describe('check view parameters', () => {
  it('round-trips the lines, empty ones and all, through the URL', () => {
    const lines = ['= 3 - j + 6i - 2ij', '', '= 3 + 6i - j - 2k'];
    const params = applyChanges(new URLSearchParams('view=check'), workChange(lines));
    const reread = readCheckParams(new URLSearchParams(params.toString()));
    expect(reread.lines).toEqual(lines);
    expect(applyChanges(params, workChange([''])).has('work')).toBe(false);
  });

  it('reads \\r\\n line ends, no work as no lines, and only plain exercise ids', () => {
    expect(readCheckParams(new URLSearchParams({ work: 'a\r\nb' })).lines).toEqual(['a', 'b']);
    expect(readCheckParams(new URLSearchParams()).lines).toEqual([]);
    expect(readCheckParams(new URLSearchParams({ exercise: '2-1' })).exercise).toBe('2-1');
    for (const bad of ['', '<b>', 'a'.repeat(41), '2 1']) {
      expect(readCheckParams(new URLSearchParams({ exercise: bad })).exercise).toBeNull();
    }
  });

  it('opens the check view on a task, with the exercise when given', () => {
    const state = readState(checkQuery('(1 + 2i)(3 - j)', 'de', '2-1'));
    expect(state.view).toBe('check');
    expect(state.expr).toBe('(1 + 2i)(3 - j)');
    expect(state.lang).toBe('de');
    expect(new URLSearchParams(checkQuery('i', 'en')).has('exercise')).toBe(false);
  });
});

describe('exercise progress', () => {
  it('is remembered for the session even where storage throws', () => {
    expect(typeof localStorage).toBe('undefined');
    expect(isExerciseSolved('test-1')).toBe(false);
    expect(() => markExerciseSolved('test-1')).not.toThrow();
    expect(isExerciseSolved('test-1')).toBe(true);
    expect(isExerciseSolved('test-2')).toBe(false);
  });
});
