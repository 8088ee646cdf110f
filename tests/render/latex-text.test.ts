import { describe, expect, it } from 'vitest';
import { latexText } from '../../src/render/latex-text';
import { katexAccepts } from './katex-check';

const CASES: readonly (readonly [string, string])[] = [
  ['q·q⁻¹ = 1 für 100%', 'q$\\cdot$q$^{-1}$ = 1 für 100\\%'],
  ['‖q‖ = √3', '$\\Vert$q$\\Vert$ = $\\surd$3'],
  ['Winkel θ/2 = 30°', 'Winkel $\\theta$/2 = 30$^{\\circ}$'],
  ['{x}_# & $ ~ ^ \\', '\\{x\\}\\_\\# \\& \\$ \\textasciitilde{} \\textasciicircum{} \\textbackslash{}'],
  ['x₁₂ → y', 'x$_{12}$ $\\to$ y'],
  ['„Rechte-Hand-Regel“ – ÄÖÜß…', ',,Rechte-Hand-Regel“ – ÄÖÜß…'],
  ['i × j ≠ j × i', 'i $\\times$ j $\\neq$ j $\\times$ i'],
  ['emoji 😀', 'emoji ?'],
  ['Probe (§3.3)', 'Probe (\\textmd{\\S}3.3)'],
  ['Achse n\u0302 = v/|v|, n\u0302·p', 'Achse $\\hat{n}$ = v/|v|, $\\hat{n}\\cdot$p'],
];

describe('latexText', () => {
  it.each(CASES)('%s', (input, expected) => {
    expect(latexText(input)).toBe(expected);
    katexAccepts(`\\text{${expected}}`);
    katexAccepts(`\\text{\\textbf{${expected}}}`);
  });
});
