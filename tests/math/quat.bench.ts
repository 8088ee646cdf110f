/**
 * `npm run bench`: the hot operations of src/math against three.js and gl-matrix (the cases of
 * `quat-ratios.ts`). vitest prints its per-`describe` summaries; before them this file prints the
 * ratio table src/math ÷ three.js and ÷ gl-matrix measured in shuffled interleaved rounds over
 * several fresh compilations of each loop, three runs with their range and the copy ÷ original
 * noise floor, which is the figure to report (tinybench runs one bench after the other, each on
 * a single compilation, so a machine whose load changes, or one lucky or unlucky compilation,
 * skews its ratios). `-t none` prints the table alone (no bench matches).
 */
import { bench, describe } from 'vitest';
import { CASES, formatRatios, measureRatios } from './quat-ratios';

console.log(formatRatios(measureRatios()));

const ops = [...new Set(CASES.map((c) => c.op))];
for (const op of ops) {
  describe(op, () => {
    for (const c of CASES.filter((k) => k.op === op)) bench(c.name, c.run);
  });
}
