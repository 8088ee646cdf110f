// Derivation renderers on a hand-made derivation of the paper's §2.3 example, worked by hand:
// (1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + j − k + k + j = 1 + i + 2j (the paper
// prints 1 + i + j, having dropped the products j·1 and k·1), and ‖q‖ = √(1 + 0 + 1 + 1) = √3.
import { describe, expect, it } from 'vitest';
import { sqrtOf } from '../../src/algebra';
import type { Derivation, Step } from '../../src/symbolic/derive/derivation';
import { derivationToLatex } from '../../src/render/latex';
import { derivationToText } from '../../src/render/text';
import { derivationToBeamer } from '../../src/render/beamer';
import { derivationToJson } from '../../src/render/json';
import { katexAccepts } from './katex-check';
import { alignBlocks } from './beamer-check';
import { conj, dotProd, e, mark, n, norm, prod, quat, rel, sqrt, sum } from './fixtures';

const bi = (en: string, de: string) => ({ en, de });
const st = (s: Partial<Step> & Pick<Step, 'rule' | 'expr'>): Step => ({
  touched: [],
  explanation: bi(`${s.rule}.`, `${s.rule} (de).`),
  ...s,
});

const q = quat(e(1), e(0), e(1), e(1));
const p = quat(e(1), e(1), e(0), e(0));

const DER: Derivation = {
  title: bi('Product q·p', 'Produkt q·p'),
  steps: [
    st({ rule: 'given', expr: dotProd(n('q'), n('p')) }),
    st({
      rule: 'write-as-sum',
      expr: prod(q, p),
      explanation: bi('Write both factors as sums.', 'Beide Faktoren als Summen schreiben.'),
    }),
    st({ rule: 'result', expr: quat(e(1), mark('x', e(1)), e(2), e(0)), touched: ['x'] }),
    st({ rule: 'check', expr: rel(norm(n('q')), '=', sqrt(e(3))), stage: bi('Check', 'Probe') }),
    st({ rule: 'norm', lhs: norm(n('p')), expr: sqrt(sum(e(1), e(1))) }),
    st({ rule: 'simplify', expr: e(sqrtOf(2)) }),
  ],
};

const ROWS = [
  'q \\cdot p &= (1 + 0i + j + k)(1 + i + 0j + 0k)',
  '&= 1 + i + 2j',
  '& \\text{\\textbf{Check}}',
  '\\lVert q \\rVert &= \\sqrt{3}',
  '\\lVert p \\rVert &= \\sqrt{1 + 1}',
  '&= \\sqrt{2}',
];

describe('derivationToLatex', () => {
  it('typesets an aligned block: first expression as left side, new lhs, relations, stages', () => {
    const latex = derivationToLatex(DER, { lang: 'en' });
    expect(latex).toBe(`\\begin{aligned}\n${ROWS.join(' \\\\\n')}\n\\end{aligned}`);
    katexAccepts(latex);
  });

  it('highlights the marks each step touched with marks: html', () => {
    const latex = derivationToLatex(DER, { marks: 'html' });
    expect(latex).toContain('&= 1 + \\htmlClass{qlab-mark qlab-mark-x qlab-highlight}{i} + 2j');
    katexAccepts(latex);
  });

  it('adds explanations in a column on request, in the chosen language', () => {
    const latex = derivationToLatex(DER, { lang: 'de', explain: true });
    expect(latex).toContain(
      '(1 + 0i + j + k)(1 + i + 0j + 0k) && \\text{Beide Faktoren als Summen schreiben.}',
    );
    expect(latex).toContain('& \\text{\\textbf{Probe}}');
    katexAccepts(latex);
  });
});

describe('lines of working', () => {
  // after assignments, the expression of the last statement starts a new line; the result after a
  // check is written as "given = result", not as a continuation of the check
  const der: Derivation = {
    title: bi('Rotation', 'Drehung'),
    steps: [
      st({ rule: 'given', lhs: n('p'), expr: quat(e(0), e(0), e(2), e(6)) }),
      st({ rule: 'given', expr: dotProd(n('q'), n('p'), conj(n('q'))) }),
      st({ rule: 'substitute', expr: quat(e(0), sqrt(e(3)), e(1), e(6)) }),
      st({ rule: 'rotation-check', expr: rel(e(0), '=', e(0)), stage: bi('Checks', 'Proben') }),
      st({ rule: 'result', expr: quat(e(0), sqrt(e(3)), e(1), e(6)) }),
    ],
  };

  it('LaTeX', () => {
    const latex = derivationToLatex(der);
    expect(latex).toBe(
      [
        '\\begin{aligned}',
        'p &= 2j + 6k \\\\',
        'q \\cdot p \\cdot q^{*} &= \\sqrt{3} i + j + 6k \\\\',
        '& \\text{\\textbf{Checks}} \\\\',
        '0 &= 0 \\\\',
        'q \\cdot p \\cdot q^{*} &= \\sqrt{3} i + j + 6k',
        '\\end{aligned}',
      ].join('\n'),
    );
    katexAccepts(latex);
  });

  it('text', () => {
    expect(
      derivationToText(der)
        .split('\n')
        .filter((l) => !l.startsWith('  ')),
    ).toEqual([
      'Rotation',
      'p = 2j + 6k',
      'q·p·q* = √3·i + j + 6k',
      '',
      'Checks',
      '0 = 0',
      'q·p·q* = √3·i + j + 6k',
    ]);
  });
});

describe('derivationToText', () => {
  it('prints readable lines with explanations under each expression', () => {
    expect(derivationToText(DER, { lang: 'en' })).toBe(
      [
        'Product q·p',
        'q·p = (1 + 0i + j + k)(1 + i + 0j + 0k)',
        '      given.',
        '      Write both factors as sums.',
        '    = 1 + i + 2j',
        '      result.',
        '',
        'Check',
        '‖q‖ = √3',
        '      check.',
        '‖p‖ = √(1 + 1)',
        '      norm.',
        '    = √2',
        '      simplify.',
      ].join('\n'),
    );
  });

  it('uses the chosen language', () => {
    const text = derivationToText(DER, { lang: 'de' });
    expect(text.split('\n')[0]).toBe('Produkt q·p');
    expect(text).toContain('      Beide Faktoren als Summen schreiben.');
    expect(text).toContain('\nProbe\n');
  });
});

describe('derivationToBeamer', () => {
  const aligned = ROWS.map((r) => r.replace('&= ', '&{}= '));

  it('gives an align* block', () => {
    const tex = derivationToBeamer(DER, { lang: 'en' });
    expect(tex).toBe(`\\begin{align*}\n${aligned.join(' \\\\\n')}\n\\end{align*}`);
    katexAccepts(tex);
  });

  it('gives one frame per stage, row n on overlay n with its explanation under it, never \\htmlClass', () => {
    const raw = derivationToBeamer(DER, { lang: 'de', layout: 'frames', marks: 'html' });
    // explanations start where the centred math does: an indent from the estimated widths
    const indents = raw.match(/\\intertext\{\\small\\color\{black!70\}\\leftskip=\d+\.\dpt\\onslide/g);
    expect(indents).toHaveLength(5);
    const tex = raw.replace(/\\leftskip=\d+\.\dpt/g, '');
    const explain = (n: number, text: string) =>
      `\\intertext{\\small\\color{black!70}\\onslide<${n}->{${text}}}`;
    const skips = '\\setlength{\\abovedisplayskip}{4pt}\\setlength{\\belowdisplayskip}{4pt}';
    expect(tex).toBe(
      [
        '\\begin{frame}{Produkt q$\\cdot$p}',
        skips,
        '\\begin{align*}',
        '\\onslide<1->{q \\cdot p} &\\onslide<1->{{}= (1 + 0i + j + k)(1 + i + 0j + 0k)} \\\\',
        explain(1, 'Beide Faktoren als Summen schreiben.'),
        ' &\\onslide<2->{{}= 1 + i + 2j} \\\\',
        explain(2, 'result (de).'),
        '\\end{align*}',
        '\\end{frame}',
        '',
        '\\begin{frame}{Produkt q$\\cdot$p: Probe}',
        skips,
        '\\begin{align*}',
        '\\onslide<1->{\\lVert q \\rVert} &\\onslide<1->{{}= \\sqrt{3}} \\\\',
        explain(1, 'check (de).'),
        '\\onslide<2->{\\lVert p \\rVert} &\\onslide<2->{{}= \\sqrt{1 + 1}} \\\\',
        explain(2, 'norm (de).'),
        ' &\\onslide<3->{{}= \\sqrt{2}} \\\\',
        explain(3, 'simplify (de).'),
        '\\end{align*}',
        '\\end{frame}',
      ].join('\n'),
    );
    expect(tex).not.toContain('\\pause');
    const blocks = alignBlocks(tex);
    expect(blocks).toHaveLength(2);
    for (const block of blocks) katexAccepts(block);
    katexAccepts('\\text{Produkt q$\\cdot$p: Probe}');
  });
});

describe('derivationToJson', () => {
  it('gives the steps as data with LaTeX and text of each expression', () => {
    const json = derivationToJson(DER, 'en');
    expect(json.title).toEqual(DER.title);
    expect(json.steps.map((s) => s.rule)).toEqual([
      'given',
      'write-as-sum',
      'result',
      'check',
      'norm',
      'simplify',
    ]);
    expect(json.steps[1]).toEqual({
      rule: 'write-as-sum',
      latex: '(1 + 0i + j + k)(1 + i + 0j + 0k)',
      text: '(1 + 0i + j + k)(1 + i + 0j + 0k)',
      explanation: DER.steps[1]!.explanation,
      touched: [],
    });
    expect(json.steps[2]).toMatchObject({ latex: '1 + i + 2j', touched: ['x'] });
    expect(json.steps[3]!.stage).toEqual({ en: 'Check', de: 'Probe' });
    expect(json.steps[4]!.lhs).toEqual({ latex: '\\lVert p \\rVert', text: '‖p‖' });
    // plain data: survives a JSON round trip unchanged
    expect(JSON.parse(JSON.stringify(json))).toEqual(json);
  });
});
