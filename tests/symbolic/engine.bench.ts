// Speed of the engine from text to derivation: every paper example (parse, evaluate, derive), and
// the stress case of four fully symbolic quaternions multiplied out. (The renderers' share, to
// LaTeX, is benchmarked by the renderer's own bench.) A keystroke must be answered well within one
// frame (16 ms) for the paper's examples.
import { bench, describe } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { computePaperCheck } from '../../src/paper/paper-check';
import { PAPER_EXAMPLES } from './examples';

describe('paper examples, parse to derivation', () => {
  for (const [name, input] of Object.entries(PAPER_EXAMPLES)) {
    bench(name, () => {
      calculate(input);
    });
  }
});

describe('stress', () => {
  bench('four fully symbolic quaternions', () => {
    calculate('(a + bi + cj + dk)(e + fi + gj + hk)(l + mi + nj + ok)(p + qi + rj + sk)');
  });
  bench('paper check (all claims, computed afresh)', () => {
    computePaperCheck();
  });
});
