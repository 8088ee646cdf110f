// The checker of a student's working: the paper's own wrong derivations as workings (the first wrong
// line found, the difference right), right workings with letters, slips of each kind named, errors
// with their position in the line, bindings from the task. Differences are worked out by hand.
import { describe, expect, it } from 'vitest';
import { toText } from '../../../src/algebra';
import { valueComponents } from '../../../src/symbolic';
import { checkWorking } from '../../../src/symbolic/checker';

const verdicts = (task: string, lines: string[]) => checkWorking(task, lines).lines.map((l) => l.verdict);
const difference = (task: string, line: string) => {
  const d = checkWorking(task, [line]).lines[0]!.difference;
  return d === null ? null : valueComponents(d).map((x) => toText(x));
};
const message = (task: string, line: string) => checkWorking(task, [line]).lines[0]!.message;

describe('the paper’s wrong derivations, as a student would hand them in', () => {
  it('§2.3: 1 + i + j·i + k·i drops j·1 and k·1 (first wrong line 2); 1 + i + 2j is right', () => {
    const task = '[1, (0, 1, 1)] · [1, (1, 0, 0)]';
    const checked = checkWorking(task, ['= 1 + i + j·i + k·i', '= 1 + i + j', '= 1 + i + 2j']);
    expect(checked.lines.map((l) => l.verdict)).toEqual(['wrong', 'wrong', 'right']);
    expect(checked.firstWrong).toBe(2);
    // task 1 + i + 2j; the line is 1 + i − k + j; their difference is j + k = j·1 + k·1
    expect(difference(task, '1 + i + j·i + k·i')).toEqual(['0', '0', '1', '1']);
    expect(checked.lines[0]!.message.en).toContain('j·1, k·1');
    expect(checked.lines[0]!.message.de).toContain('j·1, k·1');
  });

  it('§3.3: the rounded result (1.73, 1, 6) is wrong by √3 − 1.73 in x; √3 i + j + 6k is right', () => {
    const task = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*';
    const checked = checkWorking(task, [
      '= (2j · cos(30°) + 6k · cos(30°) + i + 3) · (cos(30°) + 0.5k)',
      '= (1.73, 1, 6)',
      '= √3 i + j + 6k',
    ]);
    expect(checked.lines.map((l) => l.verdict)).toEqual(['right', 'wrong', 'right']);
    expect(checked.firstWrong).toBe(3);
    expect(difference(task, '(1.73, 1, 6)')).toEqual(['0', '−173/100 + √3', '0', '0']);
  });

  it('§3.3: the second line of the paper’s working (cos 30° instead of 2j·cos 30°) is wrong', () => {
    const task = 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p';
    expect(
      verdicts(task, ['cos(30°) + 6k·cos(30°) - 0.5k·2j - 0.5k·6k', '2j·cos(30°) + 6k·cos(30°) + i + 3']),
    ).toEqual(['wrong', 'right']);
  });
});

describe('slips are named', () => {
  it('a product in the other order', () => {
    expect(message('(1 + i)(1 + j)', '(1 + j)(1 + i)').en).toContain('(1 + j) · (1 + i)');
    expect(message('(1 + i)(1 + j)', '1 + i + j - k').de).toContain('nicht kommutativ');
  });

  it('a Hamilton rule with the wrong sign', () => {
    expect(message('(a + bi)(c + di)', 'ac + bd + (ad + bc)i').en).toContain('i² = −1');
    // i·j = k taken as −k: (1 + i)(1 + j) = 1 + i + j + k, with the slip 1 + i + j − k is the other
    // order too, so use a product whose reversal differs: (i)(j + k) = k − j; with i·j = −k: −k − j
    expect(message('i·(j + k)', '-k - j').en).toContain('i·j = k');
  });

  it('a term with the wrong sign, and a missing factor 2', () => {
    expect(message('(1 + i)(1 + j)', '1 - i + j + k').en).toContain('the i part is 1');
    expect(message('(1 + i)(1 + i)', 'i').en).toContain('1·i is missing'); // 2i − i is the dropped product
    expect(message('2(1 + i)', '1 + i').en).toContain('factor 2');
  });

  it('otherwise only that it differs: the difference is the line’s difference, not repeated in the words', () => {
    // (1 + i)(1 + j) = 1 + i + j + k; minus 2 + 2i: −1 − i + j + k
    expect(difference('(1 + i)(1 + j)', '2 + 2i')).toEqual(['−1', '−1', '1', '1']);
    const words = message('(1 + i)(1 + j)', '2 + 2i');
    expect(words.en).toContain('Differs from the task');
    expect(words.de).toContain('Weicht von der Aufgabe ab');
    for (const text of [words.de, words.en]) expect(text).not.toMatch(/[−-]1|task − line|Aufgabe − Zeile/);
  });

  it('a wrong matrix has its difference as a matrix of the same shape', () => {
    // Rz(90°) = ((0, −1, 0), (1, 0, 0), (0, 0, 1)), Rz(−90°) = ((0, 1, 0), (−1, 0, 0), (0, 0, 1))
    const line = checkWorking('matrix(rot((0,0,1), 90°))', ['matrix(rot((0,0,1), -90°))']).lines[0]!;
    expect(line.verdict).toBe('wrong');
    expect(line.difference?.kind).toBe('matrix');
    expect(valueComponents(line.difference!).map((x) => toText(x))).toEqual([
      '0',
      '−2',
      '0',
      '2',
      '0',
      '0',
      '0',
      '0',
      '0',
    ]);
  });

  it('a line of another shape says so, and has no difference', () => {
    const line = checkWorking('(1 + i)(1 + j)', ['matrix(i)']).lines[0]!;
    expect(line.message.en).toBe("That is a matrix, but the task's value is a quaternion.");
    expect(line.difference).toBeNull();
  });
});

describe('working with letters, bindings and errors', () => {
  it('right workings with letters, exact and at random values when the quotient does not cancel', () => {
    expect(verdicts('(a + bi)(c + di)', ['ac + adi + bci + bd i·i', 'ac - bd + (ad + bc)i'])).toEqual([
      'right',
      'right',
    ]);
    const inverse = checkWorking('inv(a + bi + cj)', ['(a - bi - cj)/(a^2 + b^2 + c^2)']).lines[0]!;
    expect(inverse.verdict).toBe('right');
  });

  it('binds q and p from the task for the lines', () => {
    expect(verdicts('q = 1 + i; p = 2j; q·p', ['q·p', '= 2j + 2k', 'p·q'])).toEqual([
      'right',
      'right',
      'wrong',
    ]);
  });

  it('a line that does not parse is an error with its position in the line; later lines are still checked', () => {
    const checked = checkWorking('(1 + i)(1 + j)', ['= 1 + i +* j', '= 1 + i + j + k']);
    expect(checked.lines.map((l) => l.verdict)).toEqual(['error', 'right']);
    expect(checked.lines[0]!.error).toMatchObject({ start: 8, end: 9 });
    expect(checked.lines[0]!.message.en).toContain("'+'");
    expect(checked.firstWrong).toBe(2);
  });

  it('a task with an error is line 1', () => {
    const checked = checkWorking('(1 + i', ['1']);
    expect(checked.firstWrong).toBe(1);
    expect(checked.lines[0]).toMatchObject({ line: 1, verdict: 'error' });
  });
});
