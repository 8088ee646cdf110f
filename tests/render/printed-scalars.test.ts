// The kept texts of exact values (printed-scalars.ts) must never change what a line says: every
// step of generated and of large derivations, in every option set the views use and in an order
// that mixes the sets, is the text of a printer that asks the algebra each time.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Scalar } from '../../src/algebra';
import { add, int, symbol, toLatex } from '../../src/algebra';
import { DisplayPrinter } from '../../src/render/display-printer';
import { derivationStepLines, displayToLatex, LATEX_STYLE } from '../../src/render/latex';
import type { RenderOptions } from '../../src/render/options';
import { resolveOptions } from '../../src/render/options';
import { PrintedScalars } from '../../src/render/printed-scalars';
import type { Display } from '../../src/symbolic';
import { calculate } from '../../src/symbolic';
import { expr as generatedExpr } from '../symbolic/arbitraries';

/** LATEX_STYLE without kept texts: the algebra prints every exact value anew. */
const PLAIN_STYLE = {
  ...LATEX_STYLE,
  exact: (value: Scalar, o: ReturnType<typeof resolveOptions>) =>
    toLatex(value, { angles: o.angles, decimalSeparator: o.decimalSeparator }),
};

const plainLatex = (d: Display, opts: Partial<RenderOptions>): string =>
  new DisplayPrinter(PLAIN_STYLE, resolveOptions(opts)).text(d);

const OPTION_SETS: Partial<RenderOptions>[] = (['de', 'en'] as const).flatMap((lang) =>
  (['degrees', 'radians'] as const).flatMap((angles) => [
    { lang, angles, notation: 'sum', numbers: 'exact', marks: 'html' },
    { lang, angles, notation: 'bracket', numbers: 'exact', marks: 'none' },
  ]),
);

const LARGE = [
  '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)',
  'q = rot((1,2,3), 40°); q*(1+2i+3j+4k)*q^-1',
  'q = cos(22,5°) + sin(22,5°)i; q*(x i + y j + z k)*q*',
];

function derivationOf(expr: string) {
  const calculation = calculate(expr);
  return calculation.ok ? calculation.derivation : null;
}

describe('kept texts of exact values', () => {
  it('give every step the text the algebra prints, whichever option set came before', () => {
    const exprs = [...LARGE, ...fc.sample(generatedExpr, { seed: 20261222, numRuns: 150 })];
    const derivations = exprs.flatMap((e) => derivationOf(e) ?? []);
    expect(derivations.length).toBeGreaterThan(40);
    for (const der of derivations) {
      // twice round the sets: the second round reads what the first kept
      for (const opts of [...OPTION_SETS, ...OPTION_SETS.slice().reverse()]) {
        for (const step of der.steps)
          expect(displayToLatex(step.expr, opts)).toBe(plainLatex(step.expr, opts));
      }
    }
  });

  it('give the same lines to an equal derivation calculated again', () => {
    for (const expr of LARGE) {
      const opts: Partial<RenderOptions> = { lang: 'de', marks: 'html' };
      const first = derivationStepLines(derivationOf(expr)!, opts);
      expect(derivationStepLines(derivationOf(expr)!, opts)).toEqual(first);
      expect(first.join('')).toContain('\\htmlClass{qlab-mark');
    }
  });
});

describe('PrintedScalars', () => {
  const a = symbol('a');
  const b = symbol('b');

  it('prints equal values once per options key, and different values apart', () => {
    const kept = new PrintedScalars();
    const printed: string[] = [];
    const print = (value: Scalar, options: string, text: string): string =>
      kept.print(value, options, () => {
        printed.push(text);
        return text;
      });
    expect(print(add(a, int(1)), 'x', 'a + 1')).toBe('a + 1');
    // an equal value built anew, and the same options: the kept text
    expect(print(add(int(1), a), 'x', 'other')).toBe('a + 1');
    expect(print(add(a, int(1)), 'y', 'a + 1 (y)')).toBe('a + 1 (y)');
    expect(print(add(b, int(1)), 'x', 'b + 1')).toBe('b + 1');
    expect(printed).toEqual(['a + 1', 'a + 1 (y)', 'b + 1']);
  });

  it('lets go of the least recently used texts beyond its limit, never of the newest', () => {
    const kept = new PrintedScalars(2500);
    let prints = 0;
    const print = (value: Scalar, text: string): string =>
      kept.print(value, 'x', () => {
        prints++;
        return text;
      });
    // texts of 1000 characters against keys of a few dozen: two fit in the limit, three do not
    const long = 'x'.repeat(1000);
    print(a, long);
    print(b, long);
    print(a, long); // a is now the more recently used
    expect(prints).toBe(2);
    print(int(7), long); // over the limit: b goes first
    print(a, long);
    expect(prints).toBe(3);
    print(b, long);
    expect(prints).toBe(4);
    print(int(8), 'y'.repeat(5000)); // alone over the limit, and still kept
    print(int(8), 'other');
    expect(prints).toBe(5);
  });
});
