// vite-katex-metrics.ts on the installed KaTeX: the packed table decodes to exactly the original
// numbers, and the packed module lays out formulas in every font exactly as the original does.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { packKatexMetrics } from '../../vite-katex-metrics';
import { importFile, importTransformed, type TransformedModule } from './transformed-module';

const katexPath = join(createRequire(import.meta.url).resolve('katex'), '../katex.mjs');
const original = readFileSync(katexPath, 'utf8');

type Katex = typeof import('katex');

/** One formula per KaTeX font: main (regular, bold, italic), math, AMS, script, big delimiters … */
const CORPUS = [
  String.raw`q = \cos\tfrac{\theta}{2} + \sin\tfrac{\theta}{2}\,(x\mathbf i + y\mathbf j + z\mathbf k)`,
  String.raw`\mathbb{R}^3 \subsetneq \mathbb{H},\ \mathcal{Q},\ \mathfrak{so}(3),\ \mathscr{L},\ \mathsf{SU}(2),\ \mathtt{slerp}`,
  String.raw`\boldsymbol{\omega} \times \mathbf v,\ \left(\sum_{n=0}^{\infty} \frac{\mathbf q^n}{n!}\right) \Bigg\rangle \lVert q \rVert`,
  String.raw`\begin{pmatrix} 1 - 2(y^2+z^2) & 2(xy - wz) \\ 2(xy + wz) & \int_0^1 \sqrt[3]{t}\,dt \end{pmatrix} \lesssim \circledast \nleqq`,
];

describe('vite-katex-metrics on the installed KaTeX', () => {
  let transformed: TransformedModule<{ default: Katex }>;
  let packed: Katex;
  let before: Katex;

  beforeAll(async () => {
    transformed = await importTransformed<{ default: Katex }>(
      'katex-metrics',
      { 'katex.mjs': packKatexMetrics(original) },
      'katex.mjs',
    );
    packed = transformed.module.default;
    before = (await importFile<{ default: Katex }>(katexPath)).default;
  });
  afterAll(() => transformed.remove());

  it('decodes to exactly the numbers of KaTeX’s own table', () => {
    const start = original.indexOf('var fontMetricsData = {') + 'var fontMetricsData = '.length;
    const table: unknown = JSON.parse(original.slice(start, original.indexOf('\n};\n', start) + 2));
    const code = packKatexMetrics(original);
    const line = code.slice(
      code.indexOf('function unpackFontMetrics'),
      code.indexOf('\n', code.indexOf('var fontMetricsData')),
    );
    const decoded: unknown = new Function(`${line}; return fontMetricsData;`)();
    expect(decoded).toEqual(table);
    expect(Object.keys(decoded as object)).toContain('Size4-Regular');
    // Smaller, and line for line: KaTeX's source map still fits.
    expect(code.length).toBeLessThan(original.length - 10_000);
    expect(code.split('\n').length).toBe(original.split('\n').length);
  });

  it('renders every font as before', () => {
    for (const tex of CORPUS) {
      const html = packed.renderToString(tex, { displayMode: true, output: 'htmlAndMathml' });
      expect(html).toBe(before.renderToString(tex, { displayMode: true, output: 'htmlAndMathml' }));
      expect(html).toMatch(/style="height:\d/); // laid out with metrics, not an error box
    }
  });

  it('fails loudly when the table is gone', () => {
    const renamed = original.replace('var fontMetricsData = {', 'var metrics = {');
    expect(() => packKatexMetrics(renamed)).toThrow(/expected one `var fontMetricsData = \{`.*KaTeX changed/);
  });
});
