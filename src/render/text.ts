/**
 * Display trees and derivations as plain Unicode text for a terminal or a screen reader:
 * `√3/2 + i − k`, `[1, (1, 2, 0)]`, `q*`, `‖q‖`, `cos²(30°)`.
 */
import type { Scalar } from '../algebra';
import { asRational, toText } from '../algebra';
import { superscript } from '../algebra/print-text';
import type { Display, Unit } from '../symbolic/display';
import type { Derivation, Step } from '../symbolic/derivation';
import type { RenderOptions, ResolvedOptions } from './options';
import { resolveOptions } from './options';
import type { Piece } from './piece';
import { Prec, piece } from './piece';
import type { Style } from './display-printer';
import { DisplayPrinter, fullText } from './display-printer';
import type { ExactShape } from './exact-shape';

const SHAPE_PREC: Readonly<Record<ExactShape, Prec>> = {
  integer: Prec.atom,
  symbol: Prec.atom,
  scripted: Prec.scripted,
  radical: Prec.closed,
  function: Prec.product,
  juxtaposed: Prec.product,
  // √3/2 is a division in text, not a closed fraction
  over: Prec.product,
  sum: Prec.sum,
};

/** German decimals use the comma, so lists of them are separated by semicolons: (1,73; 1; 6). */
function separator(o: ResolvedOptions): string {
  return o.numbers === 'decimal' && o.decimalSeparator === ',' ? '; ' : ', ';
}

const paren = (t: string): string => `(${t})`;

function integerExponent(d: Display): number | null {
  if (d.type !== 'exact') return null;
  const r = asRational(d.value);
  return r !== null && r.den === 1n && r.num >= -1000n && r.num <= 1000n ? Number(r.num) : null;
}

export const TEXT_STYLE: Style = {
  unaryMinus: '−',
  plus: ' + ',
  minus: ' − ',
  dot: '·',
  cross: ' × ',
  conjugate: '*',
  degree: '°',
  relation: { '=': '=', '≠': '≠', '≈': '≈' },
  pi: 'π',
  shapePrec: (shape) => SHAPE_PREC[shape],
  exact: (value: Scalar, o: ResolvedOptions) =>
    toText(value, { angles: o.angles, decimalSeparator: o.decimalSeparator }),
  decimal: (text) => text,
  name: (name) => piece(name, Prec.atom),
  unit: (u: Unit) => u,
  paren,
  juxtapose(left: Piece, right: Piece) {
    if (/^[0-9]/.test(right.body)) return '·';
    if (/^[0-9]+$/.test(left.body) && /^[\p{L}√(π]/u.test(right.body)) return '';
    if (left.body.endsWith(')') && right.body.startsWith('(')) return '';
    // the paper's xi, yj, zk and (a + b)i: a unit directly after a letter or a bracket
    if (/^[ijk]$/.test(right.body) && (/^\p{L}['′]*$/u.test(left.body) || left.body.endsWith(')'))) return '';
    return '·';
  },
  fraction(num, den) {
    const top = num.prec < Prec.product ? piece(paren(fullText(num, TEXT_STYLE)), Prec.atom) : num;
    const bottom = den.sign || den.prec <= Prec.product ? paren(fullText(den, TEXT_STYLE)) : den.body;
    return { body: `${top.body}/${bottom}`, sign: top.sign, prec: Prec.product };
  },
  power(base, exponent, e) {
    const n = integerExponent(exponent);
    if (n !== null) return base + superscript(n);
    return e.prec === Prec.atom && !e.sign ? `${base}^${e.body}` : `${base}^(${fullText(e, TEXT_STYLE)})`;
  },
  trigPower: (fn, n, args) => `${fn}${superscript(n)}${args}`,
  norm: (t) => `‖${t}‖`,
  sqrt: (arg) =>
    piece(
      arg.prec === Prec.atom && !arg.sign ? `√${arg.body}` : `√(${fullText(arg, TEXT_STYLE)})`,
      Prec.closed,
    ),
  call: (name, args) => `${name}(${args.join(', ')})`,
  args: (items, o) => paren(items.join(separator(o))),
  bracket: (s, v, o) => `[${s}${separator(o)}${v}]`,
  vector: (items, o) => paren(items.join(separator(o))),
  matrix: (rows, o) => paren(rows.map((r) => paren(r.join(separator(o)))).join(separator(o))),
  mark: (body) => body,
  scriptBase: (p) => p.body,
};

/** @example displayToText({ type: 'norm', arg: { type: 'name', name: 'q' } }) // '‖q‖' */
export function displayToText(d: Display, opts: Partial<RenderOptions> = {}): string {
  return new DisplayPrinter(TEXT_STYLE, resolveOptions(opts)).text(d);
}

/** Width on a terminal, counting code points (our symbols are all one column wide). */
function width(s: string): number {
  return [...s].length;
}

/** Left sides longer than this do not push the '=' of the following lines to the right. */
const MAX_ANCHOR = 30;

/**
 * Readable lines: the title, each stage heading after a blank line, each step's expression (`= …`
 * under the '=' of its line of working) and below it the explanation in the chosen language.
 */
export function derivationToText(der: Derivation, opts: Partial<RenderOptions> = {}): string {
  const lang = opts.lang ?? 'en';
  const lines: string[] = [der.title[lang]];
  let anchor = 0;
  let lineOpen = false;
  let pending: { text: string; step: Step } | null = null;
  const show = (st: Step, d: Display): string =>
    displayToText(d, { ...opts, showZeros: opts.showZeros === true || st.rule === 'write-as-sum' });
  const explain = (steps: readonly Step[]): void => {
    for (const st of steps) lines.push(`${' '.repeat(anchor + 2)}${st.explanation[lang]}`);
  };
  const startLine = (left: string, rest: string, steps: readonly Step[]): void => {
    anchor = width(left) > MAX_ANCHOR ? 2 : width(left) + 1;
    lines.push(width(left) > MAX_ANCHOR ? `${left}\n${' '.repeat(anchor)}${rest}` : `${left} ${rest}`);
    explain(steps);
    lineOpen = true;
  };
  const flush = (): void => {
    if (pending === null) return;
    anchor = 0;
    lines.push(pending.text);
    explain([pending.step]);
    pending = null;
  };
  for (const st of der.steps) {
    if (st.stage !== undefined) {
      flush();
      lines.push('', st.stage[lang]);
      lineOpen = false;
    }
    const expr = show(st, st.expr);
    if (st.lhs !== undefined) {
      flush();
      startLine(show(st, st.lhs), `= ${expr}`, [st]);
    } else if (st.expr.type === 'relation') {
      flush();
      const { left, op, right } = st.expr;
      startLine(show(st, left), `${op} ${show(st, right)}`, [st]);
      // a = b = c continues a working; a ≠ b = c would say something else
      lineOpen = op !== '≠';
    } else if (pending !== null) {
      const first: { text: string; step: Step } = pending;
      pending = null;
      startLine(first.text, `= ${expr}`, [first.step, st]);
    } else if (!lineOpen) {
      pending = { text: expr, step: st };
    } else {
      lines.push(`${' '.repeat(anchor)}= ${expr}`);
      explain([st]);
    }
  }
  flush();
  return lines.join('\n');
}
