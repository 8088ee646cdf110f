// valueToJson: the CLI's and the web app's result shape. Expected components are
// written by hand in the algebra's infix syntax; numeric values from Math directly.
import { describe, expect, it } from 'vitest';
import { PI, cos, div, int, ratio, sqrtOf, symbol } from '../../src/algebra';
import { matrixValue, quaternionValue, scalarValue, vectorValue } from '../../src/symbolic/evaluate/value';
import { valueToJson } from '../../src/render/json';
import { katexAccepts } from './katex-check';

describe('valueToJson', () => {
  it('a quaternion with a free symbol has exact components and no numeric values', () => {
    const v = quaternionValue(int(1), div(sqrtOf(3), int(2)), symbol('a'), int(0));
    expect(valueToJson(v)).toEqual({
      kind: 'quaternion',
      text: '1 + (√3/2)·i + aj',
      latex: '1 + \\frac{\\sqrt{3}}{2} i + a j',
      components: ['1', 'sqrt(3)/2', 'a', '0'],
      numeric: null,
    });
  });

  it('the §3.3 image √3 i + j + 6k has numeric values', () => {
    const json = valueToJson(quaternionValue(int(0), sqrtOf(3), int(1), int(6)));
    expect(json.components).toEqual(['0', 'sqrt(3)', '1', '6']);
    expect(json.numeric).toEqual([0, Math.sqrt(3), 1, 6]);
  });

  it('a scalar with a trig atom: exact infix in radians, text in degrees', () => {
    const json = valueToJson(scalarValue(cos(div(PI, int(8)))));
    expect(json.kind).toBe('scalar');
    expect(json.components).toEqual(['cos(pi/8)']);
    expect(json.numeric![0]).toBeCloseTo(Math.cos(Math.PI / 8), 14);
    expect(json.text).toBe('cos(22.5°)');
    expect(valueToJson(scalarValue(cos(div(PI, int(8)))), 'de').text).toBe('cos(22,5°)');
  });

  it('a vector and a matrix (row by row)', () => {
    expect(valueToJson(vectorValue(int(1), ratio(-1, 2), int(0)))).toMatchObject({
      kind: 'vector',
      text: '(1, −1/2, 0)',
      components: ['1', '-1/2', '0'],
      numeric: [1, -0.5, 0],
    });
    const m = valueToJson(
      matrixValue([
        [int(1), int(2)],
        [int(3), symbol('b')],
      ]),
    );
    expect(m.components).toEqual(['1', '2', '3', 'b']);
    expect(m.numeric).toBeNull();
    expect(m.latex).toBe('\\begin{pmatrix} 1 & 2 \\\\ 3 & b \\end{pmatrix}');
  });

  it('LaTeX of every kind renders in KaTeX and the object survives JSON', () => {
    for (const v of [
      quaternionValue(int(1), sqrtOf(2), int(-3), symbol('θ')),
      scalarValue(sqrtOf(40)),
      vectorValue(int(0), int(0), int(-1)),
    ]) {
      const json = valueToJson(v);
      katexAccepts(json.latex);
      expect(JSON.parse(JSON.stringify(json))).toEqual(json);
    }
  });
});
