// What the worker writes of a calculation for the page (src/ui/engine/written-output.ts): the
// page may use it only for the reading options it was written for.
import { describe, expect, it } from 'vitest';
import { derivationStepLines } from '../../src/render/latex';
import { calculate } from '../../src/symbolic';
import { latexFor, workOut, type LatexOptions } from '../../src/ui/engine/written-output';

const GERMAN_DECIMAL: LatexOptions = { notation: 'sum', numbers: 'decimal', lang: 'de' };
const ENGLISH_EXACT: LatexOptions = { notation: 'sum', numbers: 'exact', lang: 'en' };

describe('the output the worker writes', () => {
  const text = '(1 + i)(1 + j) / 3';
  const { calculation, written } = workOut(text, GERMAN_DECIMAL);

  it('is the page’s own LaTeX for the options asked for, and only for those', () => {
    const good = calculate(text);
    if (!good.ok || !written) throw new Error('the example calculates');
    expect(calculation).toEqual(good);
    expect(written.lines).toEqual(derivationStepLines(good.derivation, { ...GERMAN_DECIMAL, marks: 'html' }));
    expect(written.lines.at(-1)).toContain('{,}'); // the German decimal comma
    expect(latexFor(written, { ...GERMAN_DECIMAL })).toBe(written);
    expect(latexFor(written, ENGLISH_EXACT)).toBeUndefined();
    expect(latexFor(written, { ...GERMAN_DECIMAL, notation: 'bracket' })).toBeUndefined();
  });

  it('cuts a long line into formulas and writes nothing for an expression that fails', () => {
    const five = workOut('(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)', ENGLISH_EXACT);
    const cut = five.written?.formulas.filter((f) => Array.isArray(f) && f.length > 1) ?? [];
    expect(cut.length).toBeGreaterThan(5);
    expect(five.written?.components).toHaveLength(4);
    expect(workOut('(1 + i', ENGLISH_EXACT).written).toBeNull();
  });
});
