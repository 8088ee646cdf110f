/** Degree values for printing angles: 30, 22.5 (or 22,5), else a fraction 180/7. */
import type { Rational } from '../number/rational';
import * as Q from '../number/rational';

/** `unit` is appended: '22.5°'; a non-terminating value is grouped: '(180/7)°'. */
export function degreesText(degrees: Rational, separator: string, unit: string): string {
  const decimal = Q.toTerminatingDecimal(degrees, 6, separator);
  return decimal !== null ? `${decimal}${unit}` : `(${Q.toString(degrees)})${unit}`;
}
