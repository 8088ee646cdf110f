// Small constructors that keep the chapter files readable. Prose is written as one German and one
// English string with inline math between dollar signs; both languages must carry the same formulas
// in the same order (checked here, when the chapter module loads, and so by every test that loads it).
import type { Bilingual } from '../lang';
import type {
  ExampleBlock,
  ExerciseBlock,
  FormulaBlock,
  Inline,
  ListBlock,
  PaperCheckBlock,
  ParagraphBlock,
  SceneBlock,
  SceneViewName,
} from './types';

/** Splits `text $math$ text` into parts; odd pieces are math. */
function pieces(source: string): string[] {
  const split = source.split('$');
  if (split.length % 2 === 0) throw new Error(`unbalanced $ in chapter text: ${source}`);
  return split;
}

/**
 * Inline parts from a German and an English string with `$…$` math.
 * @example inline('Für $q \\ne 0$ gilt', 'For $q \\ne 0$ we have')
 */
export function inline(de: string, en: string): Inline[] {
  const a = pieces(de);
  const b = pieces(en);
  const mathA = a.filter((_, i) => i % 2 === 1);
  const mathB = b.filter((_, i) => i % 2 === 1);
  if (mathA.length !== mathB.length || mathA.some((m, i) => m !== mathB[i])) {
    throw new Error(`German and English text carry different formulas:\n${de}\n${en}`);
  }
  const parts: Inline[] = [];
  for (let i = 0; i < a.length; i++) {
    if (i % 2 === 1) {
      parts.push({ math: a[i] ?? '' });
    } else {
      const text = { de: a[i] ?? '', en: b[i] ?? '' };
      if (text.de !== '' || text.en !== '') parts.push({ text });
    }
  }
  return parts;
}

export function paragraph(de: string, en: string): ParagraphBlock {
  return { type: 'paragraph', parts: inline(de, en) };
}

/** A bulleted list; each item is a [German, English] pair. */
export function list(...items: readonly (readonly [string, string])[]): ListBlock {
  return { type: 'list', items: items.map(([de, en]) => inline(de, en)) };
}

export function formula(latex: string): FormulaBlock {
  return { type: 'formula', latex };
}

export function example(
  expr: string,
  caption: Bilingual,
  options: { readonly notation?: 'sum' | 'bracket'; readonly expanded?: boolean } = {},
): ExampleBlock {
  return { type: 'example', expr, caption, ...options };
}

export function paperCheck(section: string): PaperCheckBlock {
  return { type: 'paper-check', paperCheck: section };
}

export function scene(
  view: SceneViewName,
  params: Readonly<Record<string, string>>,
  caption: Bilingual,
): SceneBlock {
  return { type: 'scene', view, params, caption };
}

/** An exercise; the prompt is a [German, English] pair with `$…$` math, like a paragraph. */
export function exercise(
  id: string,
  level: ExerciseBlock['level'],
  prompt: readonly [string, string],
  task: string,
  solution: readonly string[],
): ExerciseBlock {
  return { type: 'exercise', id, level, prompt: inline(prompt[0], prompt[1]), task, solution };
}
