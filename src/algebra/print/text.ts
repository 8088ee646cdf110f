/**
 * Readable Unicode: `√3/2`, `a·e − b·f`, `cos θ`, `cos²(θ/2)`, `π/6`, `2√(a² + b²)`; symbol names
 * as they are (x'). Optionally angles in degrees: `cos(22.5°)`.
 */
import type { Scalar } from '../scalar/types';
import type { PrintOptions, PrintStyle } from './core';
import { isBareSymbol, juxtaposesAfterNumber, makePrinter } from './core';
import { layoutPolynomial, layoutScalar } from '../scalar/layout';
import { isAngleFunction, toDegreesIfNice } from '../scalar/trig';
import { degreesText } from './degrees';

const SUPERSCRIPT: Record<string, string> = {
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
  '-': '⁻',
};

export function superscript(n: number): string {
  return [...String(n)].map((c) => SUPERSCRIPT[c] ?? c).join('');
}

const group = (s: string, yes: boolean): string => (yes ? `(${s})` : s);

const TEXT_STYLE: PrintStyle = {
  plus: ' + ',
  minus: ' − ',
  unaryMinus: '−',
  number: (n) => n.toString(),
  radical: (r) => `√${r}`,
  atom(a, exp, printer) {
    const power = exp === 1 ? '' : superscript(exp);
    switch (a.kind) {
      case 'symbol':
        return a.name + power;
      case 'pi':
        return `π${power}`;
      case 'sqrt': {
        const l = layoutPolynomial(a.radicand);
        return `√${group(printer.layout(l), !isBareSymbol(l))}${power}`;
      }
      case 'trig': {
        const degrees =
          printer.options.angles === 'degrees' && isAngleFunction(a.fn) ? toDegreesIfNice(a.arg) : null;
        if (degrees !== null)
          return `${a.fn}${power}(${degreesText(degrees, printer.options.decimalSeparator ?? '.', '°')})`;
        const l = layoutScalar(a.arg);
        // cos θ, cos²θ, cos(θ/2)
        if (isBareSymbol(l)) return `${a.fn}${power}${power === '' ? ' ' : ''}${printer.layout(l)}`;
        return `${a.fn}${power}(${printer.layout(l)})`;
      }
    }
  },
  join: (left, right) => (left.kind === 'number' && juxtaposesAfterNumber(right) ? '' : '·'),
  fraction: (num, den, numIsSum, denIsCompound) => `${group(num, numIsSum)}/${group(den, denIsCompound)}`,
};

/** @example toText(cos(symbol('θ'))) // 'cos θ' */
export function toText(s: Scalar, options: PrintOptions = {}): string {
  return makePrinter(TEXT_STYLE, options).scalar(s);
}
