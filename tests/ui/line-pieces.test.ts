// Cutting a long line of working into pieces that are each a formula of their own: the pieces say
// what the line says (the same letters and numbers, in order, each piece valid LaTeX for KaTeX with
// the app's settings), and each stays within the bound where the line allows a cut there.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { derivationStepLines } from '../../src/render/latex';
import { katexOptions } from '../../src/render/katex-settings';
import { exceedsTypesetLimit } from '../../src/render/output-limits';
import { calculate } from '../../src/symbolic';
import { piecesOf, PIECE_LATEX, splitLine, WHOLE_LATEX } from '../../src/ui/engine/line-pieces';

/** The identifiers and numbers KaTeX's MathML shows, in order: what a formula says, not how. */
function symbols(latex: string): string[] {
  const mathml = katex.renderToString(`\\displaystyle ${latex}`, {
    ...katexOptions(false),
    output: 'mathml',
  });
  return [...mathml.matchAll(/<m[in](?: [^>]*)?>([^<]*)<\/m[in]>/g)].map((m) => m[1]!);
}

describe('splitLine', () => {
  it('leaves a line within the bound as it is', () => {
    expect(splitLine('a + b', 100)).toEqual(['a + b']);
    const line = `${'x + '.repeat(299)}x`;
    expect(line.length).toBeLessThanOrEqual(PIECE_LATEX);
    expect(splitLine(line)).toEqual([line]);
  });

  it('cuts before a binary operator, the next piece starting with it', () => {
    expect(splitLine('(a + b + c)', 6)).toEqual(['(a + b', '{} + c)']);
    expect(splitLine('a - b - c', 5)).toEqual(['a - b', '{} - c']);
  });

  it('closes and reopens a highlight and \\left … \\right at a cut', () => {
    expect(splitLine('\\htmlClass{m}{a + b + c}', 20)).toEqual([
      '\\htmlClass{m}{a + b}',
      '\\htmlClass{m}{{} + c}',
    ]);
    expect(splitLine('\\left[ a + b \\right]', 12)).toEqual(['\\left[ a\\right.', '\\left.{} + b \\right]']);
  });

  it('never cuts inside a fraction, a script or a matrix with columns', () => {
    expect(splitLine('\\frac{a + b}{c} + d', 5)).toEqual(['\\frac{a + b}{c}', '{} + d']);
    expect(splitLine('x^{a + b} + y', 5)).toEqual(['x^{a + b}', '{} + y']);
    const matrix = '\\begin{pmatrix} a & b \\\\ c & d \\end{pmatrix}';
    expect(splitLine(`${matrix} + e`, 10)).toEqual([matrix, '{} + e']);
  });

  it('writes a long vector as its rows in parentheses, commas between, each row starting a piece', () => {
    expect(splitLine('x = \\begin{pmatrix} a \\\\ c - d \\end{pmatrix}', 20)).toEqual([
      'x = ( a ,',
      ' c - d )',
    ]);
    expect(splitLine('\\begin{pmatrix} a \\\\ b \\end{pmatrix}', 100)).toEqual([
      '\\begin{pmatrix} a \\\\ b \\end{pmatrix}',
    ]);
  });

  it.each([
    ['five general quaternions', '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(p+qi+rj+sk)(t+ui+vj+wk)'],
    ['(a + b + c + d)^6', '(a+b+c+d)^6'],
    ['a rotation about (1, 2, 3)', 'q = rot((1,2,3), 40°); q*(1+2i+3j+4k)*q^-1'],
  ])('cuts every line of %s into valid pieces that say the same', (_name, expr) => {
    const calculation = calculate(expr);
    if (!calculation.ok) throw new Error(`the engine rejected ${expr}`);
    const lines = derivationStepLines(calculation.derivation, {
      notation: 'sum',
      numbers: 'exact',
      marks: 'html',
    });
    let cut = 0;
    for (const line of lines.filter((l) => !exceedsTypesetLimit(l))) {
      const pieces = splitLine(line);
      if (pieces.length > 1) cut++;
      expect(pieces.flatMap(symbols)).toEqual(symbols(line));
      // A reopened highlight adds its class names (about 60 characters) to a piece's length.
      for (const piece of pieces) expect(piece.length).toBeLessThanOrEqual(PIECE_LATEX + 120);
    }
    expect(cut).toBeGreaterThan(0);
  });
});

describe('piecesOf', () => {
  it('keeps a line up to WHOLE_LATEX whole, and cuts a longer one', () => {
    const sum = (terms: number) => Array.from({ length: terms }, (_, i) => `x_{${i}}`).join(' + ');
    const short = sum(200);
    expect(short.length).toBeGreaterThan(PIECE_LATEX);
    expect(short.length).toBeLessThanOrEqual(WHOLE_LATEX);
    expect(piecesOf(short)).toEqual([short]);
    const long = sum(500);
    expect(long.length).toBeGreaterThan(WHOLE_LATEX);
    expect(piecesOf(long).length).toBeGreaterThan(2);
    // Joined, the pieces are the line again, but for the empty groups that keep each + binary.
    expect(piecesOf(long).join('').replaceAll('{}', '')).toBe(long);
  });
});
