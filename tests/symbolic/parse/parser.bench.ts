// How long parsing takes for the paper's examples (a keystroke re-parses the whole input, so this
// must stay far below a frame), and for the largest input the limits allow.
import { bench, describe } from 'vitest';
import { parse } from '../../../src/symbolic';
import { MAX_INPUT_LENGTH } from '../../../src/symbolic/parse/limits';

const PAPER_EXAMPLES = [
  's + ix + jy + kz',
  '[s, (x, y, z)]',
  '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
  "(s + ix + jy + kz) · (s' + ix' + jy' + kz')",
  '[1, (0, 1, 1)] · [1, (1, 0, 0)]',
  '(1 + 0i + j + k) · (1 + i + 0j + 0k)',
  '[1, (2, 3, 4)]^*',
  'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*',
  '(cos(30°) - 0,5k) · (2j + 6k) · (cos(30°) + 0,5k)',
  'q_2 · (q_1 · p · q_1^*) · q_2^*',
  'matrix([s, (x, y, z)])',
  'euler(α, β, γ)',
];

const joined = PAPER_EXAMPLES.join('\n');
const stress = '(a + bi + cj + dk)(e + fi + gj + hk)'.repeat(40).slice(0, MAX_INPUT_LENGTH);

describe('parse', () => {
  bench('every paper example, one at a time', () => {
    for (const example of PAPER_EXAMPLES) parse(example);
  });
  bench('all paper examples as one program', () => {
    parse(joined);
  });
  bench(`a ${MAX_INPUT_LENGTH}-character symbolic product`, () => {
    parse(stress);
  });
});
