// The line breaker for slides: it breaks only before an operator of the outermost sum (or, failing
// that, product), never inside braces (\frac, \sqrt, scripts), parentheses, \left … \right or an
// environment, and the pieces joined with a space are the line again.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { breakLine, breakPoints } from '../../src/render/line-break';
import { texWidth } from '../../src/render/tex-measure';
import { derivationCells } from '../../src/render/latex';
import { calculate } from '../../src/symbolic/engine';
import { PAPER_EXAMPLES } from '../../src/ui/calculator/examples';

/** Every kind of bracket closes in the piece where it opened. */
function balanced(piece: string): boolean {
  const opens = (piece.match(/\{|\(|\[|\\left(?![A-Za-z])|\\begin(?![A-Za-z])/g) ?? []).length;
  const closes = (piece.match(/\}|\)|\]|\\right(?![A-Za-z])|\\end(?![A-Za-z])/g) ?? []).length;
  // \left( and \right) count twice (the command and its delimiter), on both sides alike
  return opens === closes && !/\\(left|right)\s*$/.test(piece);
}

/** Depth never goes below zero and ends at zero, counting only braces. */
function bracesBalanced(piece: string): boolean {
  let depth = 0;
  for (const c of piece.replace(/\\[{}]/g, '')) {
    if (c === '{') depth++;
    if (c === '}' && --depth < 0) return false;
  }
  return depth === 0;
}

describe('breakPoints', () => {
  it('finds the outermost + and − and products, nothing inside brackets of any kind', () => {
    const tex =
      '\\frac{a + b}{2} - \\left( c + d \\right) + (e - f) \\cdot g^{h + i} + \\begin{pmatrix} x + y \\end{pmatrix}';
    const { sums, products } = breakPoints(tex);
    expect(sums.map((i) => tex.slice(i, i + 3))).toEqual([' - ', ' + ', ' + ']);
    expect(sums.map((i) => tex.slice(i + 3, i + 8))).toEqual(['\\left', '(e - ', '\\begi']);
    expect(products.map((i) => tex.slice(i, i + 7))).toEqual([' \\cdot ']);
  });

  it('does not take a sign for an operator', () => {
    expect(breakPoints('-a - b').sums).toEqual([2]);
    expect(breakPoints('a = -b').sums).toEqual([]);
    expect(breakPoints('\\left[ 1 - 0, v + w \\right]').sums).toEqual([]);
    expect(breakPoints('\\lVert q + p \\rVert + a').sums).toEqual([19]);
  });
});

describe('breakLine', () => {
  it('keeps a line that fits', () => {
    expect(breakLine('a + b', 10, 10)).toEqual(['a + b']);
  });

  it('breaks a long sum before its operators, each piece as full as the width allows', () => {
    // a, b, c are about 0.5 em, each " + x" about 1.7 em
    expect(breakLine('a + b - c + d', 3.5, 3.5)).toEqual(['a + b', '- c + d']);
    expect(breakLine('a + b - c + d', 2, 4)).toEqual(['a', '+ b - c', '+ d']);
  });

  it('breaks a product only when a term of the sum is still too wide', () => {
    const tex = 'a \\cdot b \\cdot c \\cdot d \\cdot e + f';
    expect(breakLine(tex, 4, 4)).toEqual(['a \\cdot b \\cdot c', '\\cdot d \\cdot e', '+ f']);
  });

  it('leaves an unbreakable piece whole (the caller sets it smaller)', () => {
    const tex = '\\begin{pmatrix} a + b + c + d + e + f \\end{pmatrix}';
    expect(breakLine(tex, 3, 3)).toEqual([tex]);
  });

  const lines = [...PAPER_EXAMPLES.map((e) => e.expr), '(a + bi + cj + dk)(e + fi + gj + hk)'].flatMap(
    (input) => {
      const c = calculate(input);
      if (!c.ok) return [];
      return derivationCells(c.derivation).flatMap((r) => (r.kind === 'line' ? [r.right, r.left ?? ''] : []));
    },
  );

  it.each([6, 12, 20, 30])(
    'every line of the paper’s examples at %d em: re-joined, balanced, fitting',
    (width) => {
      expect(lines.length).toBeGreaterThan(50);
      for (const line of lines) {
        const pieces = breakLine(line, width, width);
        expect(pieces.join(' ')).toBe(line);
        for (const [k, p] of pieces.entries()) {
          expect(balanced(p) && bracesBalanced(p), p).toBe(true);
          if (k > 0) expect(p).toMatch(/^(\+|-|\\cdot|\\times) /);
          // a piece wider than the width is one that has no outer operator left to break at
          if (texWidth(p) > width) {
            const rest = k > 0 ? p.replace(/^\S+ /, '') : p;
            const points = breakPoints(rest);
            expect(points.sums.length + points.products.length, p).toBe(0);
          }
        }
      }
    },
  );

  // terms that must never be cut, joined by outer operators
  const term = fc.constantFrom(
    'a',
    '2j',
    '\\frac{\\sqrt{3}}{2} k',
    '\\frac{a + b}{c - d}',
    '\\left(x + y\\right)',
    '(s^{2} + x^{2} - y^{2})',
    '\\begin{pmatrix} a + b \\\\ c - d \\end{pmatrix}',
    'x^{2 + y}',
    '\\lVert q + p \\rVert',
    '-b',
  );
  const op = fc.constantFrom(' + ', ' - ', ' \\cdot ');

  it('cuts only between whole terms, and the pieces re-join to the line', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(op, term), { minLength: 1, maxLength: 25 }),
        term,
        fc.double({ min: 1, max: 30, noNaN: true }),
        (rest, first, width) => {
          const line = first + rest.map(([o, t]) => o + t).join('');
          const pieces = breakLine(line, width, width);
          expect(pieces.join(' ')).toBe(line);
          // every cut is at one of the joins: the boundaries of the pieces are term boundaries
          const joins = new Set<number>();
          let at = first.length;
          for (const [o, t] of rest) {
            joins.add(at);
            at += o.length + t.length;
          }
          let cut = 0;
          for (const p of pieces.slice(0, -1)) {
            cut += p.length;
            expect(joins.has(cut), `${line} cut at ${cut}`).toBe(true);
            cut += 1;
          }
        },
      ),
    );
  });
});
