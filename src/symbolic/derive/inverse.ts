// The inverse (paper §2.6): q⁻¹ = q*/‖q‖² (for a unit quaternion q⁻¹ = q*), with the check
// q·q⁻¹ = 1 computed.
import { equals, isOne, simplifyTrig } from '../../algebra';
import type { Expr } from '../parse/ast';
import { conjD, exact, fracD, normD, powD, productD, rel } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf } from './context';
import { PYTHAGOREAN, sumOfSquares } from './norm';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import { qConj, qMap, qMul } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';

export function deriveInverse(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  const value = evaluate(node, ctx.env); // reports inverse-of-zero at the node
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const { name, value: operand } = introduceOperand(operandOf(node), ctx, 'q');
  const q = requireQuat(operand, operandOf(node), 'inv');
  const conj = fromQuat(qConj(q));
  rec.push('conjugate', valueToDisplay(conj), CONJ, { lhs: conjD(name) });
  const { shown, expanded, value: squares } = sumOfSquares(valueComponents(fromQuat(q)));
  rec.push('norm', rel(shown, '=', exact(expanded)), NORM_SQ, { lhs: powD(normD(name), 2) });
  if (!equals(expanded, squares))
    rec.push('simplify', rel(exact(expanded), '=', exact(squares)), PYTHAGOREAN, {
      lhs: powD(normD(name), 2),
    });
  const inverseName = powD(name, -1);
  rec.push('inverse', fracD(valueToDisplay(conj), exact(squares)), isOne(squares) ? UNIT : INVERSE, {
    lhs: inverseName,
  });
  const inv = requireQuat(value, node, 'inv');
  rec.pushIfChanged('simplify', valueToDisplay(fromQuat(inv)), DIVIDE);
  const check = qMap(qMul(q, inv), simplifyTrig);
  rec.push(
    'check',
    rel(
      productD([valueToDisplay(fromQuat(q)), valueToDisplay(fromQuat(inv))]),
      '=',
      valueToDisplay(fromQuat(check)),
    ),
    CHECK,
    {
      lhs: productD([name, inverseName]),
    },
  );
  rec.push('result', valueToDisplay(fromQuat(inv)), RESULT);
  return fromQuat(inv);
}

const CONJ = { de: 'Konjugiertes q* = [s, −v]', en: 'The conjugate q* = [s, −v]' };
const NORM_SQ = {
  de: 'Quadrat des Betrags: ‖q‖² = s² + x² + y² + z²',
  en: 'The squared norm: ‖q‖² = s² + x² + y² + z²',
};
const INVERSE = { de: 'Inverse: q⁻¹ = q*/‖q‖² (§2.6)', en: 'Inverse: q⁻¹ = q*/‖q‖² (§2.6)' };
const UNIT = {
  de: 'Inverse: q⁻¹ = q*/‖q‖²; hier ist ‖q‖ = 1, also q⁻¹ = q* (§2.6)',
  en: 'Inverse: q⁻¹ = q*/‖q‖²; here ‖q‖ = 1, so q⁻¹ = q* (§2.6)',
};
const DIVIDE = { de: 'Durch ‖q‖² teilen', en: 'Divide by ‖q‖²' };
const CHECK = { de: 'Probe: q·q⁻¹ = 1, ausgerechnet', en: 'Check: q·q⁻¹ = 1, computed' };
