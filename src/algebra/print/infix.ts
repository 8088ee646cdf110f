/**
 * Plain ASCII infix for machines and JSON, re-parseable by an ordinary infix parser:
 * `sqrt(3)/2`, `a*e - b*f`, `(sqrt(6) + sqrt(2))/4`, `cos(θ/2)^2`, `pi/6`. Symbol names are kept
 * as they are (θ, x'). Angles are always in radians.
 */
import type { Scalar } from '../scalar/types';
import type { PrintStyle } from './core';
import { makePrinter } from './core';

const group = (s: string, yes: boolean): string => (yes ? `(${s})` : s);

const INFIX: PrintStyle = {
  plus: ' + ',
  minus: ' - ',
  unaryMinus: '-',
  number: (n) => n.toString(),
  radical: (r) => `sqrt(${r})`,
  atom(a, exp, printer) {
    let base: string;
    switch (a.kind) {
      case 'symbol':
        base = a.name;
        break;
      case 'pi':
        base = 'pi';
        break;
      case 'sqrt':
        base = `sqrt(${printer.polynomial(a.radicand)})`;
        break;
      case 'trig':
        // the language spells the natural logarithm log
        base = `${a.fn === 'ln' ? 'log' : a.fn}(${printer.scalar(a.arg)})`;
        break;
    }
    return exp === 1 ? base : `${base}^${exp}`;
  },
  join: () => '*',
  fraction: (num, den, numIsSum, denIsCompound) => `${group(num, numIsSum)}/${group(den, denIsCompound)}`,
};

const printer = makePrinter(INFIX, {});

/** @example toInfix(div(sqrtOf(3), int(2))) // 'sqrt(3)/2' */
export function toInfix(s: Scalar): string {
  return printer.scalar(s);
}
