// The LaTeX the app can hand to KaTeX, as a corpus for vite-katex-trim's tests: every formula of
// the chapters, the derivations and results of the chapters' examples and exercises, of the
// calculator's paper examples and of generated expressions (tests/symbolic/arbitraries.ts), in both
// languages, notations, number modes and mark settings the views use, and every character that
// latexText and latexSymbol can put into KaTeX's text mode.
import fc from 'fast-check';
import { latexSymbol } from '../../src/algebra';
import { CHAPTERS, type Block, type Inline } from '../../src/i18n/chapters';
import type { Lang } from '../../src/i18n/lang';
import type { RenderOptions } from '../../src/render/options';
import { derivationStepLines, derivationToLatex, displayToLatex } from '../../src/render/latex';
import { latexText } from '../../src/render/latex-text';
import { calculate, lineToDisplay, valueToDisplay } from '../../src/symbolic';
import { PAPER_EXAMPLES } from '../../src/ui/calculator/examples';
import { expr as generatedExpr } from '../symbolic/arbitraries';

export interface Formula {
  readonly latex: string;
  readonly displayMode: boolean;
}

const LANGS: readonly Lang[] = ['de', 'en'];

const blocks: Block[] = CHAPTERS.flatMap((c) => c.sections.flatMap((s) => s.blocks));

function inlinesOf(block: Block): readonly Inline[] {
  if (block.type === 'paragraph') return block.parts;
  if (block.type === 'list') return block.items.flat();
  if (block.type === 'exercise') return block.prompt;
  return [];
}

/** The chapters' own LaTeX: display formulas and inline `$…$` math. */
function chapterFormulas(): Formula[] {
  return blocks.flatMap((block): Formula[] => [
    ...(block.type === 'formula' ? [{ latex: block.latex, displayMode: true }] : []),
    ...inlinesOf(block).flatMap((part) => ('math' in part ? [{ latex: part.math, displayMode: false }] : [])),
  ]);
}

/** Render option sets of the views: calculator and chapters (sum, bracket; exact, decimal). */
function optionSets(lang: Lang): Partial<RenderOptions>[] {
  return [
    { lang, notation: 'sum', numbers: 'exact', marks: 'html' },
    { lang, notation: 'bracket', numbers: 'exact', marks: 'none', angles: 'radians' },
    { lang, notation: 'sum', numbers: 'decimal', digits: 4, marks: 'html', angles: 'degrees' },
  ];
}

/** What the calculator, the step player, the image export and the check view typeset for `expr`. */
function expressionFormulas(expr: string): Formula[] {
  const calculation = calculate(expr);
  if (!calculation.ok) return [];
  return LANGS.flatMap((lang) =>
    optionSets(lang).flatMap((opts): Formula[] => [
      {
        latex: displayToLatex(valueToDisplay(calculation.value), { ...opts, marks: 'none' }),
        displayMode: true,
      },
      ...derivationStepLines(calculation.derivation, opts).map((line) => ({
        latex: `\\displaystyle ${line}`,
        displayMode: false,
      })),
      { latex: derivationToLatex(calculation.derivation, { ...opts, explain: true }), displayMode: true },
      { latex: derivationToLatex(calculation.derivation, { ...opts, marks: 'none' }), displayMode: true },
    ]),
  );
}

/** A student's line as the check view and an exercise's solution show it. */
function lineFormulas(text: string): Formula[] {
  const display = lineToDisplay(text);
  if (display === null) return [];
  return LANGS.map((lang) => ({
    latex: `${/^\s*=/.test(text) ? '=' : ''}${displayToLatex(display, { lang })}`,
    displayMode: false,
  }));
}

/** Every character latexText lets through or spells, and every symbol name the lexer can read. */
function characterFormulas(): Formula[] {
  const plain = Array.from({ length: 0x5f }, (_, i) => String.fromCharCode(0x20 + i)).join('');
  const latin1 = Array.from({ length: 0x40 }, (_, i) => String.fromCharCode(0xc0 + i)).join('');
  const mathChars = '·⋅×÷‖−±≠≈≤≥√→←⇒↦∈∞∗° ′⊥∘∑∏⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺ⁿ₀₁₂₃₄₅₆₇₈₉§„‚«»“”‘’–—…n̂';
  // The lexer's letters (src/symbolic/parse/lexer.ts): ASCII and lowercase Greek with variants; it
  // reads ο as the name 'omicron' and ς as σ.
  const greek = Array.from({ length: 0x3c9 - 0x3b1 + 1 }, (_, i) => String.fromCharCode(0x3b1 + i)).join('');
  const letters = [...greek].filter((c) => c !== 'ο' && c !== 'ς');
  const names = [...letters, 'ϑ', 'ϕ', 'ϵ', 'omicron', 'theta', 'Omega', 'vel', "x''", 'q_12', 'alpha1'];
  return [
    ...[plain, latin1, mathChars, greek, 'ΓΔΘΛΞΠΣΥΦΨΩ'].map((text) => ({
      latex: `\\text{${latexText(text)}} \\text{\\textbf{${latexText(text)}}}`,
      displayMode: false,
    })),
    { latex: names.map((name) => latexSymbol(name).tex).join(' + '), displayMode: false },
  ];
}

/** Expressions from the generator of tests/symbolic/arbitraries.ts, reproducibly. */
export function generatedExpressions(count: number): string[] {
  return fc.sample(generatedExpr, { seed: 20261222, numRuns: count });
}

/** Every expression the course gives: the chapters' examples and exercises, the paper's examples. */
export function courseExpressions(): string[] {
  return [
    ...blocks.flatMap((b) => (b.type === 'example' ? [b.expr] : b.type === 'exercise' ? [b.task] : [])),
    ...PAPER_EXAMPLES.map((example) => example.expr),
  ];
}

/** The corpus, each formula once (`generated`: how many generated expressions). */
export function katexCorpus(generated = 60): Formula[] {
  const exprs = [...courseExpressions(), ...generatedExpressions(generated)];
  const solutions = blocks.flatMap((b) => (b.type === 'exercise' ? b.solution : []));
  const all = [
    ...chapterFormulas(),
    ...characterFormulas(),
    ...solutions.flatMap(lineFormulas),
    ...exprs.flatMap(expressionFormulas),
  ];
  const unique = new Map(all.map((f) => [`${f.displayMode} ${f.latex}`, f]));
  return [...unique.values()];
}
