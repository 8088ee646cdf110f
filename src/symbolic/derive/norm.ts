// The norm (paper §2.5): ‖q‖ = √(s² + x² + y² + z²), and the unit check ‖q‖ = 1.
import type { Scalar } from '../../algebra';
import {
  ONE,
  equals,
  freeSymbols,
  isNegativeLeading,
  isOne,
  isSum,
  mul,
  simplifyTrig,
  sqrt,
  sum,
  toText,
} from '../../algebra';
import type { Expr } from '../parse/ast';
import type { Display } from '../display/display';
import { exact, groupD, normD, powD, rel, sqrtD, sumD } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf } from './context';
import { GIVEN, RESULT } from './generic';
import type { Value } from '../evaluate/value';
import { scalarValue, valueComponents } from '../evaluate/value';

/** c² with parentheses around a negative or compound c: (−2)², (a + b)². */
export function squareD(c: Scalar): Display {
  return powD(isNegativeLeading(c) || isSum(c) ? groupD(exact(c)) : exact(c), 2);
}

/**
 * s² + x² + y² + z² as shown, its value as added up (`expanded`), and the value with
 * sin²u + cos²u = 1 applied where that shortens it (`value`).
 */
export function sumOfSquares(components: readonly Scalar[]): {
  shown: Display;
  expanded: Scalar;
  value: Scalar;
} {
  const expanded = sum(components.map((c) => mul(c, c)));
  return { shown: sumD(components.map(squareD)), expanded, value: simplifyTrig(expanded) };
}

export function deriveNorm(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const { name, value: operand } = introduceOperand(operandOf(node), ctx, 'q');
  const { shown, expanded, value: squares } = sumOfSquares(valueComponents(operand));
  const lhs = normD(name);
  rec.push('norm', sqrtD(shown), NORM, { lhs });
  const norm = sqrt(squares);
  rec.push('simplify', sqrtD(exact(expanded)), SQUARES);
  if (!equals(expanded, squares)) rec.push('simplify', sqrtD(exact(squares)), PYTHAGOREAN);
  const squaresText = toText(squares);
  const rootText = toText(norm);
  if (rootText !== `√${squaresText}` && rootText !== `√(${squaresText})`)
    rec.push('simplify', exact(norm), ROOT);
  const [check, why] = unitCheck(lhs, squares);
  rec.push('unit-check', check, why, freeSymbols(squares).size > 0 ? { lhs: powD(lhs, 2) } : {});
  rec.push('result', exact(norm), RESULT);
  return scalarValue(norm);
}

/** ‖q‖ = 1 exactly when ‖q‖² = 1: decided for numbers, stated as a condition for symbols. */
export function unitCheck(
  lhs: Display,
  squares: Scalar,
): [rule: Display, explanation: { de: string; en: string }] {
  if (isOne(squares)) return [rel(lhs, '=', exact(ONE)), IS_UNIT];
  // with free symbols the check is a condition: show ‖q‖² and say when it is 1
  if (freeSymbols(squares).size > 0) return [exact(squares), CONDITION];
  return [rel(lhs, '≠', exact(ONE)), NOT_UNIT];
}

const NORM = {
  de: 'Betrag: ‖q‖ = √(s² + x² + y² + z²) (§2.5)',
  en: 'Norm: ‖q‖ = √(s² + x² + y² + z²) (§2.5)',
};
const SQUARES = { de: 'Quadrate addieren', en: 'Add the squares' };
export const PYTHAGOREAN = { de: 'sin²u + cos²u = 1', en: 'sin²u + cos²u = 1' };
const ROOT = { de: 'Wurzel vereinfachen', en: 'Simplify the root' };
const IS_UNIT = { de: 'Einheitsquaternion: ‖q‖ = 1', en: 'A unit quaternion: ‖q‖ = 1' };
const NOT_UNIT = { de: 'Keine Einheitsquaternion: ‖q‖ ≠ 1', en: 'Not a unit quaternion: ‖q‖ ≠ 1' };
const CONDITION = {
  de: 'Einheitsquaternion genau dann, wenn ‖q‖² = 1 ist',
  en: 'A unit quaternion exactly when ‖q‖² = 1',
};
