/**
 * Display trees and derivations as plain Unicode text for a terminal or a screen reader:
 * `√3/2 + i − k`, `[1, (1, 2, 0)]`, `q*`, `‖q‖`, `cos²(30°)`.
 */
import type { Scalar } from '../algebra';
import { asRational, superscript, toText } from '../algebra';
import type { Display, Unit } from '../symbolic';
import type { Derivation, Step } from '../symbolic';
import type { RenderOptions, ResolvedOptions } from './options';
import { resolveOptions } from './options';
import type { Piece } from './piece';
import { Prec, piece } from './piece';
import type { Style } from './display-printer';
import { DisplayPrinter, fullText } from './display-printer';
import type { ExactShape } from './exact-shape';
import { derivationLayout } from './derivation-layout';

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
    // (2/5)·i: a parenthesized fraction keeps its dot, so it reads as the coefficient it is
    if (left.slashed === true) return '·';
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
    return { body: `${top.body}/${bottom}`, sign: top.sign, prec: Prec.product, slashed: true };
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
 * Readable lines: the title, each stage heading after a blank line, each row of working (`= …`
 * under the '=' of its line; see derivation-layout.ts) and below it the explanations of its steps
 * in the chosen language.
 */
export function derivationToText(der: Derivation, opts: Partial<RenderOptions> = {}): string {
  const lang = opts.lang ?? 'en';
  const lines: string[] = [der.title[lang]];
  const show = (d: Display, st: Step): string =>
    displayToText(d, { ...opts, showZeros: opts.showZeros === true || st.rule === 'write-as-sum' });
  let anchor = 0;
  for (const row of derivationLayout(der)) {
    if (row.kind === 'stage') {
      lines.push('', row.step.stage?.[lang] ?? '');
      continue;
    }
    const right = show(row.right.display, row.right.step);
    if (row.op === null) {
      anchor = 0;
      lines.push(right);
    } else if (row.left === null) {
      lines.push(`${' '.repeat(anchor)}${row.op} ${right}`);
    } else {
      const left = show(row.left.display, row.left.step);
      const long = width(left) > MAX_ANCHOR;
      anchor = long ? 2 : width(left) + 1;
      lines.push(long ? `${left}\n${' '.repeat(anchor)}${row.op} ${right}` : `${left} ${row.op} ${right}`);
    }
    for (const st of row.steps) lines.push(`${' '.repeat(anchor + 2)}${st.explanation[lang]}`);
  }
  return lines.join('\n');
}
