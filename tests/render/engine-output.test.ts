// Everything the renderers make of the engine's real derivations (the paper's examples and more)
// must typeset in KaTeX with the app's strict settings, in every option combination the app and
// the exports use.
import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { PAPER_EXAMPLES } from '../../src/ui/calculator/examples';
import type { RenderOptions } from '../../src/render/options';
import { derivationToLatex, displayToLatex } from '../../src/render/latex';
import { derivationToBeamer } from '../../src/render/beamer';
import { derivationToText } from '../../src/render/text';
import { derivationToJson, valueToJson } from '../../src/render/json';
import { katexAccepts } from './katex-check';
import { alignBlocks } from './beamer-check';

const MORE = [
  '(1 + j + k)(1 + i)',
  '(a + bi + cj + dk)(e + fi + gj + hk)',
  'rot((1, 1, 0), 90°)',
  'matrix(s + xi + yj + zk)',
  'slerp(1, rot((0, 0, 1), 90°), 1/2)',
  'q = 1 + 2i; q^-1',
  '-(1 + i) - (-j)',
  'cos(22.5°) + sin(pi/8)k',
  'q1 = rot((1, 0, 0), 90°); q2 = rot((0, 1, 0), 90°); q2*q1',
  'quat(((1, 0, 0), (0, 0, -1), (0, 1, 0)))',
  'quat(matrix(rot((1, 0, 0), 210°)))',
  'angles(rot((0, 1, 0), 60°)·rot((0, 0, 1), 30°))',
  'angles(quat(euler(30°, -90°, 15°)))',
];

const OPTION_SETS: readonly Partial<RenderOptions>[] = [
  { marks: 'html', lang: 'en' },
  { marks: 'none', notation: 'bracket', lang: 'de' },
  { marks: 'html', numbers: 'decimal', lang: 'de' },
];

const INPUTS = [...PAPER_EXAMPLES.map((e) => e.expr), ...MORE];

describe('renderers on the engine’s derivations', () => {
  it.each(INPUTS)('%s', (input) => {
    const c = calculate(input);
    expect(c.ok, JSON.stringify(c.ok ? null : c.error)).toBe(true);
    if (!c.ok) return;
    for (const opts of OPTION_SETS) {
      katexAccepts(derivationToLatex(c.derivation, { ...opts, explain: true }));
      for (const st of c.derivation.steps)
        katexAccepts(displayToLatex(st.expr, { ...opts, highlight: st.touched }));
      const text = derivationToText(c.derivation, opts);
      expect(text).not.toMatch(/undefined|NaN|\[object/);
    }
    const frames = derivationToBeamer(c.derivation, { lang: 'de', layout: 'frames' });
    expect(frames).not.toContain('htmlClass');
    for (const block of alignBlocks(frames)) katexAccepts(block);
    katexAccepts(derivationToBeamer(c.derivation, { lang: 'en', layout: 'align' }));
    for (const title of frames.match(/^\\begin\{frame\}\{(.*)\}$/gm) ?? [])
      katexAccepts(`\\text{${title.slice('\\begin{frame}{'.length, -1)}}`);
    const json = valueToJson(c.value);
    katexAccepts(json.latex);
    const steps = derivationToJson(c.derivation, 'de');
    expect(JSON.parse(JSON.stringify(steps))).toEqual(steps);
  });
});
