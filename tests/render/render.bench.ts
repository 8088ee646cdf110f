// Every paper example from parse to LaTeX (calculate = parse + evaluate + derive, then
// derivationToLatex as the browser renders it), and the renderer alone on the largest derivation.
import { bench, describe } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { PAPER_EXAMPLES } from '../../src/ui/calculator/examples';
import { derivationToLatex } from '../../src/render/latex';
import { derivationToText } from '../../src/render/text';

describe('paper examples: parse + derive + derivationToLatex', () => {
  for (const example of PAPER_EXAMPLES) {
    bench(`${example.section} ${example.expr}`, () => {
      const c = calculate(example.expr);
      if (!c.ok) throw new Error(`${example.expr}: ${c.error.code}`);
      derivationToLatex(c.derivation, { marks: 'html' });
    });
  }
});

describe('renderers alone: §3.3 rotation', () => {
  const c = calculate('q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*');
  if (!c.ok) throw new Error('§3.3 example does not calculate');
  bench('derivationToLatex', () => {
    derivationToLatex(c.derivation, { marks: 'html' });
  });
  bench('derivationToText', () => {
    derivationToText(c.derivation, { lang: 'de' });
  });
});
