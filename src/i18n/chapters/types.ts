// The chapters of the guided path as plain data: a chapter is a list of sections, a
// section a list of blocks. The view (src/ui/chapters/chapter-view.ts) is a function over this data;
// tests check every formula against KaTeX and every example against the engine, so the text can
// never show something the calculator would refuse.
import type { Bilingual } from '../lang';

/** A piece of running text: prose in both languages, or inline math (LaTeX, the same in both). */
export type Inline = { readonly text: Bilingual } | { readonly math: string };

/** The scene views a chapter can open, with their URL parameters (src/ui/url-state.ts). */
export type SceneViewName = 'rotation' | 'gimbal' | 'interpolation' | 'hamilton' | 's3';

export interface ParagraphBlock {
  readonly type: 'paragraph';
  readonly parts: readonly Inline[];
}

export interface ListBlock {
  readonly type: 'list';
  readonly items: readonly (readonly Inline[])[];
}

/** A display formula (LaTeX, rendered with KaTeX in display mode). */
export interface FormulaBlock {
  readonly type: 'formula';
  readonly latex: string;
}

/** A worked example, computed live by the engine and shown as a derivation. */
export interface ExampleBlock {
  readonly type: 'example';
  /** An expression of the calculator's language (src/symbolic/parse/parser.ts). */
  readonly expr: string;
  /** What the example shows, one short sentence. */
  readonly caption: Bilingual;
  readonly notation?: 'sum' | 'bracket';
  /** Show every step at once; otherwise the result is shown and the steps fold out on demand. */
  readonly expanded?: boolean;
}

/** The paper-check notes (src/paper/paper-check.ts) of one section of the paper. */
export interface PaperCheckBlock {
  readonly type: 'paper-check';
  /** The paper's section whose claims are shown, e.g. '2.3'. */
  readonly paperCheck: string;
}

/** A link to (or a small embedded copy of) a scene view, set up for this example. */
export interface SceneBlock {
  readonly type: 'scene';
  readonly view: SceneViewName;
  readonly params: Readonly<Record<string, string>>;
  readonly caption: Bilingual;
}

/**
 * An exercise: the student works it out in "Check my working" (`?view=check&expr=task`), which
 * remembers it as solved; the solution folds out on request. Tests check that the task calculates
 * and that every solution line is right.
 */
export interface ExerciseBlock {
  readonly type: 'exercise';
  /** Stable and unique: the progress key in localStorage and `?exercise=` (e.g. '2-1'). */
  readonly id: string;
  /** 0 easy, 1 medium, 2 hard */
  readonly level: 0 | 1 | 2;
  readonly prompt: readonly Inline[];
  /** An input of the calculator's language (statements allowed: `q = …; q·p·q*`). */
  readonly task: string;
  /** The solution, one line of working per entry; the last is the result. */
  readonly solution: readonly string[];
}

export type Block =
  ParagraphBlock | ListBlock | FormulaBlock | ExampleBlock | PaperCheckBlock | SceneBlock | ExerciseBlock;

export interface Section {
  /** The paper's numbering, e.g. '2.3' (or '4' for a chapter without subsections). */
  readonly number: string;
  readonly title: Bilingual;
  readonly blocks: readonly Block[];
}

export type ChapterNumber = 2 | 3 | 4 | 5;

export interface Chapter {
  readonly number: ChapterNumber;
  readonly title: Bilingual;
  /** One or two sentences: what the chapter is about and what a reader takes away. */
  readonly summary: Bilingual;
  readonly sections: readonly Section[];
}
