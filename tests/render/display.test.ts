// Display trees to LaTeX and text: exact output strings, written by hand from the paper's
// typesetting (§2.1–§3.4) and the usual precedence rules; every LaTeX string must render in KaTeX.
import { describe, expect, it } from 'vitest';
import { add, cos, div, int, neg as negS, ratio, sqrtOf, sub, symbol } from '../../src/algebra';
import type { Display } from '../../src/symbolic/display/display';
import type { RenderOptions } from '../../src/render/options';
import { displayToLatex } from '../../src/render/latex';
import { displayToText } from '../../src/render/text';
import { katexAccepts } from './katex-check';
import {
  call,
  conj,
  cross,
  deg,
  dot,
  dotProd,
  e,
  frac,
  group,
  half,
  mark,
  mat,
  n,
  neg,
  norm,
  pair,
  pow,
  prod,
  quat,
  rel,
  sqrt,
  sum,
  u,
  vec,
} from './fixtures';

const [a, b, c, d] = ['a', 'b', 'c', 'd'].map(n) as [Display, Display, Display, Display];
const sqrt3 = e(sqrtOf(3));
const sqrt3over2 = e(div(sqrtOf(3), int(2)));

type Case = readonly [
  name: string,
  display: Display,
  latex: string,
  text: string,
  opts?: Partial<RenderOptions>,
];

const CASES: readonly Case[] = [
  // precedence and signs
  ['−(a + b)', neg(sum(a, b)), '-(a + b)', '−(a + b)'],
  ['a − (−b)', sum(a, neg(neg(b))), 'a - (-b)', 'a − (−b)'],
  ['a + (−b) prints as a − b', sum(a, neg(b)), 'a - b', 'a − b'],
  ['(a + b)(c + d)', prod(sum(a, b), sum(c, d)), '(a + b)(c + d)', '(a + b)(c + d)'],
  ['2·(−i) explicit', dotProd(e(2), neg(u('i'))), '2 \\cdot (-i)', '2·(−i)'],
  ['2(−i) implicit', prod(e(2), neg(u('i'))), '2(-i)', '2(−i)'],
  ['−(2i) lifts the sign', neg(prod(e(2), u('i'))), '-2i', '−2i'],
  ['−(−2)', neg(e(-2)), '-(-2)', '−(−2)'],
  ['q·(−2)', prod(n('q'), e(-2)), 'q (-2)', 'q·(−2)'],
  [
    'x + (−a + b) is x − a + b',
    sum(n('x'), e(add(negS(symbol('a')), symbol('b')))),
    'x - a + b',
    'x − a + b',
  ],
  ['2·3 needs a dot', prod(e(2), e(3)), '2 \\cdot 3', '2·3'],
  ['2·½ is not a mixed number', prod(e(2), half(1)), '2 \\cdot \\frac{1}{2}', '2·1/2'],
  ['q·p·q* as in the paper', dotProd(n('q'), n('p'), conj(n('q'))), 'q \\cdot p \\cdot q^{*}', 'q·p·q*'],
  ['k · i', dotProd(u('k'), u('i')), 'k \\cdot i', 'k·i'],
  // fractions
  ['fraction of sums', frac(sum(a, b), sum(c, neg(d))), '\\frac{a + b}{c - d}', '(a + b)/(c − d)'],
  ['−a over 2 lifts the sign', frac(neg(a), e(2)), '-\\frac{a}{2}', '−a/2'],
  ['1 over 2q', frac(e(1), prod(e(2), n('q'))), '\\frac{1}{2q}', '1/(2q)'],
  [
    'q* over ‖q‖²',
    frac(conj(n('q')), pow(norm(n('q')), 2)),
    '\\frac{q^{*}}{\\lVert q \\rVert^{2}}',
    'q*/‖q‖²',
  ],
  // powers and postfix
  ['(a + b)²', pow(sum(a, b), 2), '(a + b)^{2}', '(a + b)²'],
  ['q⁻¹', pow(n('q'), -1), 'q^{-1}', 'q⁻¹'],
  ['q^t', pow(n('q'), n('t')), 'q^{t}', 'q^t'],
  ['q^(1/2)', pow(n('q'), frac(e(1), e(2))), 'q^{\\frac{1}{2}}', 'q^(1/2)'],
  ['(√3)²', pow(sqrt3, 2), '\\left(\\sqrt{3}\\right)^{2}', '(√3)²'],
  ['(1/2)²', pow(half(1), 2), '\\left(\\frac{1}{2}\\right)^{2}', '(1/2)²'],
  ['(−q)²', pow(neg(n('q')), 2), '(-q)^{2}', '(−q)²'],
  ['(q + p)*', conj(sum(n('q'), n('p'))), '(q + p)^{*}', '(q + p)*'],
  ['(q*)*: no double superscript', conj(conj(n('q'))), '(q^{*})^{*}', '(q*)*'],
  ["x'* braced", conj(n("x'")), "{x'}^{*}", "x'*"],
  ['q_1*', conj(n('q_1')), '{q_{1}}^{*}', 'q_1*'],
  ['‖q‖', norm(n('q')), '\\lVert q \\rVert', '‖q‖'],
  ['‖q‖²', pow(norm(n('q')), 2), '\\lVert q \\rVert^{2}', '‖q‖²'],
  ['‖q/2‖ grows', norm(frac(n('q'), e(2))), '\\left\\lVert \\frac{q}{2} \\right\\rVert', '‖q/2‖'],
  ['√40', sqrt(e(40)), '\\sqrt{40}', '√40'],
  ['√(0 + 4 + 36)', sqrt(sum(e(0), e(4), e(36))), '\\sqrt{0 + 4 + 36}', '√(0 + 4 + 36)'],
  ['√q', sqrt(n('q')), '\\sqrt{q}', '√q'],
  // functions and angles
  ['cos(30°)', call('cos', deg(30)), '\\cos(30^{\\circ})', 'cos(30°)'],
  ['cos²(30°)', pow(call('cos', deg(30)), 2), '\\cos^{2}(30^{\\circ})', 'cos²(30°)'],
  ['cos(θ/2)', call('cos', frac(n('θ'), e(2))), '\\cos\\left(\\frac{\\theta}{2}\\right)', 'cos(θ/2)'],
  ['(45/2)°', deg(e(ratio(45, 2))), '\\left(\\frac{45}{2}\\right)^{\\circ}', '(45/2)°'],
  ['cos θ before a unit gets parentheses', prod(e(cos(symbol('θ'))), u('i')), '(\\cos\\theta) i', '(cos θ)i'],
  [
    'rot(axis, angle)',
    call('rot', vec(e(0), e(0), e(1)), deg(60)),
    '\\operatorname{rot}\\left(\\begin{pmatrix} 0 \\\\ 0 \\\\ 1 \\end{pmatrix}, 60^{\\circ}\\right)',
    'rot((0, 0, 1), 60°)',
  ],
  ['R_x(γ)', call('R_x', n('γ')), 'R_{x}(\\gamma)', 'R_x(γ)'],
  // quaternions, sum notation
  ['√3/2 + i − k', quat(sqrt3over2, e(1), e(0), e(-1)), '\\frac{\\sqrt{3}}{2} + i - k', '√3/2 + i − k'],
  ['coefficient before unit', quat(e(0), sqrt3over2, e(0), e(0)), '\\frac{\\sqrt{3}}{2} i', '(√3/2)·i'],
  ['zeros left out', quat(e(1), e(0), e(1), e(1)), '1 + j + k', '1 + j + k'],
  [
    'zeros shown (write-as-sum)',
    quat(e(1), e(0), e(1), e(1)),
    '1 + 0i + j + k',
    '1 + 0i + j + k',
    { showZeros: true },
  ],
  ['all zero', quat(e(0), e(0), e(0), e(0)), '0', '0'],
  ['§3.3 result √3 i + j + 6k', quat(e(0), sqrt3, e(1), e(6)), '\\sqrt{3} i + j + 6k', '√3·i + j + 6k'],
  [
    'symbolic s + xi + yj + zk',
    quat(n('s'), n('x'), n('y'), n('z')),
    's + x i + y j + z k',
    's + xi + yj + zk',
  ],
  ['sum coefficient', quat(e(0), e(sub(symbol('a'), symbol('b'))), e(0), e(0)), '(a - b) i', '(a − b)i'],
  ['negative fraction coefficient', quat(e(1), half(-1), e(0), e(0)), '1 - \\frac{1}{2} i', '1 − (1/2)·i'],
  ['−2k', quat(e(0), e(0), e(0), e(-2)), '-2k', '−2k'],
  ['quaternion as a factor', prod(quat(e(1), e(1), e(0), e(0)), u('j')), '(1 + i) j', '(1 + i)j'],
  // quaternions, bracket notation; vectors and matrices
  [
    '[1, (1, 2, 0)]',
    quat(e(1), e(1), e(2), e(0)),
    '\\left[ 1, \\begin{pmatrix} 1 \\\\ 2 \\\\ 0 \\end{pmatrix} \\right]',
    '[1, (1, 2, 0)]',
    { notation: 'bracket' },
  ],
  [
    'bracket with negative entries',
    quat(e(1), e(-2), e(-3), e(-4)),
    '\\left[ 1, \\begin{pmatrix} -2 \\\\ -3 \\\\ -4 \\end{pmatrix} \\right]',
    '[1, (−2, −3, −4)]',
    { notation: 'bracket' },
  ],
  ['vector', vec(e(1), e(2), e(3)), '\\begin{pmatrix} 1 \\\\ 2 \\\\ 3 \\end{pmatrix}', '(1, 2, 3)'],
  [
    'matrix',
    mat([e(1), e(0)], [e(0), sum(e(1), neg(prod(e(2), pow(n('y'), 2))))]),
    '\\begin{pmatrix} 1 & 0 \\\\ 0 & 1 - 2y^{2} \\end{pmatrix}',
    '((1, 0), (0, 1 − 2y²))',
  ],
  [
    '[s, v × v′ + s v′]',
    pair(n('s'), sum(cross(n('v'), n("v'")), prod(n('s'), n("v'")))),
    "\\left[ s, v \\times v' + s v' \\right]",
    "[s, v × v' + s·v']",
  ],
  ['s s′ − v·v′', sum(prod(n('s'), n("s'")), neg(dot(n('v'), n("v'")))), "s s' - v \\cdot v'", "s·s' − v·v'"],
  ['(a + b) × c', cross(sum(a, b), c), '(a + b) \\times c', '(a + b) × c'],
  ['2(v·w)', prod(e(2), dot(n('v'), n('w'))), '2(v \\cdot w)', '2(v·w)'],
  ['(q)', group(n('q')), '(q)', '(q)'],
  // relations
  ['i·j = k', rel(dotProd(u('i'), u('j')), '=', u('k')), 'i \\cdot j = k', 'i·j = k'],
  ['‖q‖ ≠ 1', rel(norm(n('q')), '≠', e(1)), '\\lVert q \\rVert \\neq 1', '‖q‖ ≠ 1'],
  [
    '√40 ≈ …',
    rel(sqrt(e(40)), '≈', e(ratio(632, 100))),
    '\\sqrt{40} \\approx \\frac{158}{25}',
    '√40 ≈ 158/25',
  ],
  // decimals
  [
    'decimal en',
    quat(e(0), sqrt3, e(1), e(6)),
    '1.7321 i + j + 6k',
    '1.7321·i + j + 6k',
    { numbers: 'decimal' },
  ],
  [
    'decimal de',
    quat(e(0), sqrt3, e(1), e(6)),
    '1{,}7321 i + j + 6k',
    '1,7321·i + j + 6k',
    { numbers: 'decimal', lang: 'de' },
  ],
  [
    'German decimals in a vector use semicolons in text',
    vec(sqrt3, e(1), e(6)),
    '\\begin{pmatrix} 1{,}73 \\\\ 1 \\\\ 6 \\end{pmatrix}',
    '(1,73; 1; 6)',
    { numbers: 'decimal', lang: 'de', digits: 2 },
  ],
  ['negative decimal', sum(a, half(-1)), 'a - 0.5', 'a − 0.5', { numbers: 'decimal' }],
  [
    'decimal degrees de',
    deg(e(ratio(45, 2))),
    '22{,}5^{\\circ}',
    '22,5°',
    { numbers: 'decimal', lang: 'de' },
  ],
  ['decimal keeps symbols exact', sum(a, sqrt3), 'a + 1.7321', 'a + 1.7321', { numbers: 'decimal' }],
  // marks
  [
    'mark, html',
    sum(e(1), mark('t1', u('i'))),
    '1 + \\htmlClass{qlab-mark qlab-mark-t1}{i}',
    '1 + i',
    { marks: 'html' },
  ],
  [
    'mark, highlighted',
    sum(e(1), mark('t1', u('i'))),
    '1 + \\htmlClass{qlab-mark qlab-mark-t1 qlab-highlight}{i}',
    '1 + i',
    { marks: 'html', highlight: ['t1'] },
  ],
  ['mark, export', sum(e(1), mark('t1', u('i'))), '1 + i', '1 + i', { marks: 'none' }],
  [
    'the sign of a marked term stays outside',
    sum(a, mark('m', neg(b))),
    'a - \\htmlClass{qlab-mark qlab-mark-m}{b}',
    'a − b',
    { marks: 'html' },
  ],
  [
    'a marked component marks its whole term',
    quat(e(1), mark('x', e(2)), e(0), e(0)),
    '1 + \\htmlClass{qlab-mark qlab-mark-x}{2i}',
    '1 + 2i',
    { marks: 'html' },
  ],
  [
    'mark ids are made class-safe',
    mark('a b"<', n('q')),
    '\\htmlClass{qlab-mark qlab-mark-a_b__}{q}',
    'q',
    { marks: 'html' },
  ],
];

describe('displayToLatex and displayToText', () => {
  it.each(CASES.map((c) => ({ name: c[0], display: c[1], latex: c[2], text: c[3], opts: c[4] })))(
    '$name',
    ({ display, latex, text, opts }) => {
      expect(displayToLatex(display, opts)).toBe(latex);
      expect(displayToText(display, opts)).toBe(text);
      expect(() => katexAccepts(latex)).not.toThrow();
    },
  );
});
