/**
 * Display trees and derivations as LaTeX, for KaTeX in the browser and for a lecturer's Beamer
 * slides: `\frac{\sqrt{3}}{2} i`, `q^{*}`, `\lVert q \rVert`, `\cos(30^{\circ})`,
 * `\left[ s, \begin{pmatrix} x \\ y \\ z \end{pmatrix} \right]` (the paper's typesetting, §2.1).
 * Marks become `\htmlClass{qlab-mark qlab-mark-<id>}{…}` with `marks: 'html'`; export uses 'none'.
 */
import type { Scalar } from '../algebra';
import { latexSymbol, toLatex } from '../algebra';
import type { Display, Unit } from '../symbolic';
import type { Derivation, Step } from '../symbolic';
import type { RenderOptions, ResolvedOptions } from './options';
import { resolveOptions } from './options';
import type { Piece } from './piece';
import { Prec, piece } from './piece';
import type { Style } from './display-printer';
import { DisplayPrinter, fullText } from './display-printer';
import type { ExactShape } from './exact-shape';
import { latexText } from './latex-text';
import { derivationLayout } from './derivation-layout';
import { PrintedScalars } from './printed-scalars';

/** Functions LaTeX has an operator for (upright, with the right spacing). */
const LATEX_OPERATORS = new Set(['cos', 'sin', 'tan', 'exp', 'log', 'ln', 'det']);

/** Content that is taller than a line gets growing delimiters. */
function isTall(tex: string): boolean {
  return /\\frac|\\begin|\\left|\\sqrt/.test(tex);
}

function functionName(name: string): string {
  if (LATEX_OPERATORS.has(name)) return `\\${name}`;
  const sub = /^([A-Za-z])_([A-Za-z0-9]+)$/.exec(name);
  if (sub) return `${sub[1]}_{${sub[2]}}`;
  if (/^[A-Za-z]$/.test(name)) return name;
  if (/^[A-Za-z]+$/.test(name)) return `\\operatorname{${name}}`;
  return latexSymbol(name).tex;
}

/** A class name from a mark id: letters, digits, '-' and '_' only (it goes into an HTML attribute). */
function classSafe(id: string): string {
  return id.replace(/[^A-Za-z0-9_-]/g, '_');
}

const paren = (t: string): string => (isTall(t) ? `\\left(${t}\\right)` : `(${t})`);

const pmatrix = (rows: readonly (readonly string[])[]): string =>
  `\\begin{pmatrix} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;

const SHAPE_PREC: Readonly<Record<ExactShape, Prec>> = {
  integer: Prec.atom,
  symbol: Prec.atom,
  scripted: Prec.scripted,
  radical: Prec.closed,
  function: Prec.product,
  juxtaposed: Prec.product,
  over: Prec.closed,
  sum: Prec.sum,
};

/** Exact values as LaTeX, each printed once per value and option set (printed-scalars.ts: why). */
const printedLatex = new PrintedScalars();

function exactLatex(value: Scalar, o: ResolvedOptions): string {
  return printedLatex.print(value, `${o.angles} ${o.decimalSeparator}`, () =>
    toLatex(value, { angles: o.angles, decimalSeparator: o.decimalSeparator }),
  );
}

export const LATEX_STYLE: Style = {
  unaryMinus: '-',
  plus: ' + ',
  minus: ' - ',
  dot: ' \\cdot ',
  cross: ' \\times ',
  conjugate: '^{*}',
  degree: '^{\\circ}',
  relation: { '=': '=', '≠': '\\neq', '≈': '\\approx' },
  pi: '\\pi',
  shapePrec: (shape) => SHAPE_PREC[shape],
  exact: exactLatex,
  // a comma in math mode is punctuation with a space after it; {,} is the decimal comma
  decimal: (text) => text.replace(',', '{,}'),
  name(name) {
    const { tex, simple } = latexSymbol(name);
    return piece(tex, Prec.atom, simple ? {} : { braceBeforeScript: true });
  },
  unit: (u: Unit) => u,
  paren,
  juxtapose(left: Piece, right: Piece) {
    // 2 · 3 and 2 · \frac{1}{2} (not the mixed number 2½) need the dot
    if (/^[0-9]/.test(right.body) || right.body.startsWith('\\frac')) return ' \\cdot ';
    if (/^[0-9]+$/.test(left.body) && /^[A-Za-z\\(]/.test(right.body)) return '';
    if (left.body.endsWith(')') && /^(\(|\\left\()/.test(right.body)) return '';
    return ' ';
  },
  fraction(num, den) {
    const lift = num.sign && num.prec >= Prec.product;
    const top = lift ? num.body : fullText(num, LATEX_STYLE);
    return { body: `\\frac{${top}}{${fullText(den, LATEX_STYLE)}}`, sign: lift, prec: Prec.closed };
  },
  power: (base, _exponent, e) => `${base}^{${fullText(e, LATEX_STYLE)}}`,
  trigPower: (fn, n, args) => `\\${fn}^{${n}}${args}`,
  norm: (t) => (isTall(t) ? `\\left\\lVert ${t} \\right\\rVert` : `\\lVert ${t} \\rVert`),
  sqrt: (arg) => piece(`\\sqrt{${fullText(arg, LATEX_STYLE)}}`, Prec.closed),
  call: (name, args) => functionName(name) + paren(args.join(', ')),
  args: (items) => paren(items.join(', ')),
  bracket: (s, v) => `\\left[ ${s}, ${v} \\right]`,
  vector: (items) => pmatrix(items.map((x) => [x])),
  matrix: (rows) => pmatrix(rows),
  mark(body, id, o) {
    if (o.marks !== 'html') return body;
    const highlight = o.highlight.has(id) ? ' qlab-highlight' : '';
    return `\\htmlClass{qlab-mark qlab-mark-${classSafe(id)}${highlight}}{${body}}`;
  },
  scriptBase: (p) => (p.braceBeforeScript ? `{${p.body}}` : p.body),
};

/**
 * @example displayToLatex({ type: 'conjugate', arg: { type: 'name', name: 'q' } }) // 'q^{*}'
 */
export function displayToLatex(d: Display, opts: Partial<RenderOptions> = {}): string {
  return new DisplayPrinter(LATEX_STYLE, resolveOptions(opts)).text(d);
}

export interface DerivationLatexOptions extends RenderOptions {
  /** add each step's explanation in a column on the right (`&& \text{…}`) */
  readonly explain?: boolean;
}

/** The options for one step: the 'write-as-sum' step shows zero components (1 + 0i + j + k). */
function stepOptions(st: Step, opts: Partial<DerivationLatexOptions>): Partial<RenderOptions> {
  return {
    ...opts,
    showZeros: opts.showZeros === true || st.rule === 'write-as-sum',
    highlight: opts.highlight ?? (opts.marks === 'html' ? st.touched : []),
  };
}

/** One row of the aligned block in parts, for renderers that lay the rows out themselves. */
export type DerivationCells =
  | { readonly kind: 'stage'; readonly heading: string }
  | {
      readonly kind: 'line';
      /** `left op right`; left null: a continuation `op right`; op null: `right` alone */
      readonly left: string | null;
      readonly op: string | null;
      readonly right: string;
      /** the explanation of the row's last step, as plain text in the chosen language */
      readonly explanation: string;
    };

/** The rows as cells (see derivation-layout.ts for how steps become rows). */
export function derivationCells(der: Derivation, opts: Partial<RenderOptions> = {}): DerivationCells[] {
  const lang = opts.lang ?? 'en';
  const show = (d: Display, st: Step): string => displayToLatex(d, stepOptions(st, opts));
  return derivationLayout(der).map((row): DerivationCells => {
    if (row.kind === 'stage') return { kind: 'stage', heading: latexText(row.step.stage?.[lang] ?? '') };
    const last = row.steps[row.steps.length - 1]!;
    return {
      kind: 'line',
      left: row.left === null || row.op === null ? null : show(row.left.display, row.left.step),
      op: row.op === null ? null : LATEX_STYLE.relation[row.op],
      right: show(row.right.display, row.right.step),
      explanation: last.explanation[lang],
    };
  });
}

/** The rows of the aligned block: `left &op right`, with `&& \text{explanation}` if asked for. */
export function derivationRows(der: Derivation, opts: Partial<DerivationLatexOptions> = {}): string[] {
  return derivationCells(der, opts).map((row) => {
    if (row.kind === 'stage') return `& \\text{\\textbf{${row.heading}}}`;
    const note = opts.explain ? ` && \\text{${latexText(row.explanation)}}` : '';
    if (row.op === null) return `${row.right}${note}`;
    const left = row.left === null ? '' : `${row.left} `;
    return `${left}&${row.op} ${row.right}${note}`;
  });
}

/**
 * One line of LaTeX per step, for views that show steps one at a time (the step player). The lines
 * follow the same layout as the aligned block: a step that the block writes as `= …` is `= …` here,
 * and a given expression that the block puts on the left of the next row is a line of its own.
 */
export function derivationStepLines(der: Derivation, opts: Partial<RenderOptions> = {}): string[] {
  const lines = new Map<Step, string>();
  const show = (d: Display, st: Step): string => displayToLatex(d, stepOptions(st, opts));
  for (const row of derivationLayout(der)) {
    if (row.kind === 'stage') continue;
    const right = show(row.right.display, row.right.step);
    const op = row.op === null ? '' : `${LATEX_STYLE.relation[row.op]} `;
    if (row.left !== null && row.left.step !== row.right.step && row.steps.includes(row.left.step)) {
      // A pending given and the step that continues it: the given stands on its own line above.
      lines.set(row.left.step, show(row.left.display, row.left.step));
      lines.set(row.right.step, `${op}${right}`);
    } else {
      const left = row.left === null ? '' : `${show(row.left.display, row.left.step)} `;
      lines.set(row.right.step, `${left}${op}${right}`);
    }
  }
  return der.steps.map((st) => lines.get(st) ?? show(st.expr, st));
}

/**
 * The derivation as a lecturer typesets it: one `\begin{aligned} … \end{aligned}` block (put it in
 * display math; KaTeX renders it as it is).
 */
export function derivationToLatex(der: Derivation, opts: Partial<DerivationLatexOptions> = {}): string {
  return `\\begin{aligned}\n${derivationRows(der, opts).join(' \\\\\n')}\n\\end{aligned}`;
}
