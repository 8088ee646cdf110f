/**
 * LaTeX for KaTeX and Beamer: `\frac{\sqrt{3}}{2}`, `a e - b f`, `\cos\theta`,
 * `\cos\left(\frac{\theta}{2}\right)`, `\pi`, `x'`, `q_{1}`; Greek letters (Unicode or spelled out,
 * θ or theta) become commands. Optionally angles in degrees: `\cos\left(22.5^{\circ}\right)`.
 */
import type { Scalar } from '../scalar/types';
import type { PrintOptions, PrintStyle } from './core';
import { isBareSymbol, juxtaposesAfterNumber, makePrinter } from './core';
import { layoutScalar } from '../scalar/layout';
import { isAngleFunction, toDegreesIfNice } from '../scalar/trig';
import { degreesText } from './degrees';

/** The Greek letters written as `\\name` (spelled or typed: θ and theta); the KaTeX trim keeps them. */
export const GREEK_NAMES = [
  'alpha',
  'beta',
  'gamma',
  'delta',
  'epsilon',
  'varepsilon',
  'zeta',
  'eta',
  'theta',
  'vartheta',
  'iota',
  'kappa',
  'lambda',
  'mu',
  'nu',
  'xi',
  'pi',
  'rho',
  'sigma',
  'tau',
  'upsilon',
  'phi',
  'varphi',
  'chi',
  'psi',
  'omega',
  'Gamma',
  'Delta',
  'Theta',
  'Lambda',
  'Xi',
  'Pi',
  'Sigma',
  'Upsilon',
  'Phi',
  'Psi',
  'Omega',
];

const GREEK_LETTERS: Record<string, string> = {
  α: 'alpha',
  β: 'beta',
  γ: 'gamma',
  δ: 'delta',
  ε: 'varepsilon',
  ϵ: 'epsilon',
  ζ: 'zeta',
  η: 'eta',
  θ: 'theta',
  ϑ: 'vartheta',
  ι: 'iota',
  κ: 'kappa',
  λ: 'lambda',
  μ: 'mu',
  ν: 'nu',
  ξ: 'xi',
  π: 'pi',
  ρ: 'rho',
  σ: 'sigma',
  τ: 'tau',
  υ: 'upsilon',
  φ: 'varphi',
  ϕ: 'phi',
  χ: 'chi',
  ψ: 'psi',
  ω: 'omega',
  Γ: 'Gamma',
  Δ: 'Delta',
  Θ: 'Theta',
  Λ: 'Lambda',
  Ξ: 'Xi',
  Π: 'Pi',
  Σ: 'Sigma',
  Υ: 'Upsilon',
  Φ: 'Phi',
  Ψ: 'Psi',
  Ω: 'Omega',
};

/** LaTeX's special characters, written so that they print as themselves in text mode. */
export const TEXT_ESCAPES: Readonly<Record<string, string>> = {
  '\\': '\\textbackslash{}',
  '{': '\\{',
  '}': '\\}',
  '#': '\\#',
  $: '\\$',
  '%': '\\%',
  '&': '\\&',
  _: '\\_',
  '~': '\\textasciitilde{}',
  '^': '\\textasciicircum{}',
};

function latexBase(base: string): string {
  if (GREEK_LETTERS[base] !== undefined) return `\\${GREEK_LETTERS[base]}`;
  if (GREEK_NAMES.includes(base)) return `\\${base}`;
  if (/^[A-Za-z]$/.test(base)) return base;
  if (/^[A-Za-z]+$/.test(base)) return `\\mathrm{${base}}`;
  return `\\text{${[...base].map((c) => TEXT_ESCAPES[c] ?? c).join('')}}`;
}

/**
 * A symbol name as LaTeX: 'θ' → \theta, 'q1' → q_{1}, 'x_12' → x_{12}, "x'" → x', 'vel' → \mathrm{vel}.
 * `simple` is false when the result needs braces before a superscript ({x'}^{2}).
 */
export function latexSymbol(name: string): { tex: string; simple: boolean } {
  let known = LATEX_SYMBOLS.get(name);
  if (known === undefined) {
    // Names come from what the student types: a long session could make many, so the memo is
    // emptied when it is full.
    if (LATEX_SYMBOLS.size >= KEPT_SYMBOLS) LATEX_SYMBOLS.clear();
    known = Object.freeze(symbolLatex(name));
    LATEX_SYMBOLS.set(name, known);
  }
  return known;
}

/** Each name's LaTeX once: a product of five general quaternions prints ~20 000 symbol factors. */
const LATEX_SYMBOLS = new Map<string, { tex: string; simple: boolean }>();
const KEPT_SYMBOLS = 4096;

function symbolLatex(name: string): { tex: string; simple: boolean } {
  const m = /^(.+?)_?(\d*)('*)$/u.exec(name);
  const base = m?.[1] ?? name;
  const digits = m?.[2] ?? '';
  const primes = m?.[3] ?? '';
  const tex = latexBase(base) + (digits ? `_{${digits}}` : '') + primes;
  return { tex, simple: digits === '' && primes === '' };
}

/** a^{e}, braced when the base needs it */
function power(tex: string, simple: boolean, exp: number): string {
  return exp === 1 ? tex : `${simple ? tex : `{${tex}}`}^{${exp}}`;
}

/** A control word like \cos needs a space before a following letter. */
function after(command: string, tex: string): string {
  return /^[A-Za-z0-9]/.test(tex) ? `${command} ${tex}` : `${command}${tex}`;
}

const LATEX_STYLE: PrintStyle = {
  plus: ' + ',
  minus: ' - ',
  unaryMinus: '-',
  number: (n) => n.toString(),
  radical: (r) => `\\sqrt{${r}}`,
  atom(a, exp, printer) {
    switch (a.kind) {
      case 'symbol': {
        const { tex, simple } = latexSymbol(a.name);
        return power(tex, simple, exp);
      }
      case 'pi':
        return power('\\pi', true, exp);
      case 'sqrt':
        return power(`\\sqrt{${printer.polynomial(a.radicand)}}`, false, exp);
      case 'trig': {
        const fn = `\\${a.fn}${exp === 1 ? '' : `^{${exp}}`}`;
        const degrees =
          printer.options.angles === 'degrees' && isAngleFunction(a.fn) ? toDegreesIfNice(a.arg) : null;
        if (degrees !== null) {
          const separator = (printer.options.decimalSeparator ?? '.') === ',' ? '{,}' : '.';
          return `${fn}\\left(${degreesText(degrees, separator, '^{\\circ}')}\\right)`;
        }
        const l = layoutScalar(a.arg);
        return isBareSymbol(l) ? after(fn, printer.layout(l)) : `${fn}\\left(${printer.layout(l)}\\right)`;
      }
    }
  },
  join: (left, right) => (left.kind === 'number' && juxtaposesAfterNumber(right) ? '' : ' '),
  fraction: (num, den) => `\\frac{${num}}{${den}}`,
};

/** @example toLatex(div(sqrtOf(3), int(2))) // '\\frac{\\sqrt{3}}{2}' */
export function toLatex(s: Scalar, options: PrintOptions = {}): string {
  return makePrinter(LATEX_STYLE, options).scalar(s);
}
