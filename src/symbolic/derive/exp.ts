// The working of exp(q) for q = s + v: the formula e^q = eˢ(cos|v| + n̂ sin|v|) with n̂ = v/|v|, the
// length |v| = √(v·v), where v·v = L² the step to L (cos is even and so is sin(x)/x, so the sign of
// L does not matter: exp(a·i) = cos a + i sin a), the formula with the values, the result.
import type { Scalar } from '../../algebra';
import { ONE, div, equals, exp as expOf, isOne, isSum, isZero, sqrt, toText } from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Expr } from '../parse/ast';
import type { Display } from '../display/display';
import {
  callD,
  exact,
  fracD,
  groupD,
  nameD,
  normD,
  productD,
  rel,
  sqrtD,
  sumD,
  vecD,
} from '../display/display-build';
import { vDot, vScale, vectorPart } from '../evaluate/quaternion-exact';
import type { Vec3 } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { expAngle, quaternionExp } from '../evaluate/exp-log';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf, valueOf } from './context';
import { GIVEN, RESULT } from './generic';
import { quatDisplay } from './multiply';
import { sumOfSquares } from './norm';

/** The call when its argument is a quaternion or a vector (e^x of a scalar is evaluated as it is). */
export function quaternionArgument(name: string): (node: Expr, ctx: DeriveContext) => Expr | null {
  return (node, ctx) =>
    node.type === 'call' && node.name === name && valueOf(operandOf(node), ctx).kind !== 'scalar'
      ? node
      : null;
}

/** eˢ·(cos L + sin L·n̂), with the factor eˢ left out when s = 0. */
export function polarDisplay(factor: Scalar, angle: Display, axis: Vec3): Display {
  const inner = sumD([callD('cos', [angle]), productD([callD('sin', [angle]), vecD(axis.map(exact))])]);
  return isOne(factor) ? inner : productD([exact(factor), groupD(inner)]);
}

export function deriveExp(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const arg = operandOf(node);
  const { name, value } = introduceOperand(arg, ctx, 'q');
  const q = requireQuat(value, arg, 'exp');
  const result = quaternionExp(q);
  const v = vectorPart(q);
  const lhs = callD('exp', [name]);
  rec.push('formula', FORMULA_SHOWN, FORMULA, { lhs });
  const es = expOf(q.s);
  if (isZero(vDot(v, v))) {
    rec.push('formula', exact(es), REAL, { lhs });
    rec.push('result', quatDisplay(result), RESULT);
    return fromQuat(result);
  }
  const length = sqrt(vDot(v, v));
  const squares = sumOfSquares(v);
  rec.push('norm', rel(sqrtD(squares.shown), '=', exact(length)), LENGTH, { lhs: normD(vecD(v.map(exact))) });
  const angle = expAngle(q);
  if (!equals(angle, length))
    rec.push(
      'parity',
      rel(callD('cos', [exact(length)]), '=', callD('cos', [exact(angle)])),
      parityText(angle, length),
    );
  const axis = vScale(v, div(ONE, angle));
  const axisText = equals(angle, length) ? AXIS : AXIS_BY_ANGLE;
  rec.push(
    'axis-normalize',
    rel(fracD(vecD(v.map(exact)), exact(angle)), '=', vecD(axis.map(exact))),
    axisText,
    {
      lhs: nameD('n̂'),
    },
  );
  rec.push('formula', polarDisplay(es, exact(angle), axis), INSERT, { lhs });
  rec.push('simplify', quatDisplay(result), WORKED_OUT);
  rec.push('result', quatDisplay(result), RESULT);
  return fromQuat(result);
}

const FORMULA_SHOWN: Display = productD([
  callD('exp', [nameD('s')]),
  groupD(
    sumD([
      callD('cos', [normD(nameD('v'))]),
      productD([callD('sin', [normD(nameD('v'))]), fracD(nameD('v'), normD(nameD('v')))]),
    ]),
  ),
]);
const FORMULA: Bilingual = {
  de: 'Für q = s + v gilt e^q = eˢ(cos|v| + n̂ sin|v|) mit n̂ = v/|v|, denn v² = −|v|² (die Reihe von e^q wie die von e^(iθ))',
  en: 'For q = s + v, e^q = eˢ(cos|v| + n̂ sin|v|) with n̂ = v/|v|, because v² = −|v|² (the series of e^q, like that of e^(iθ))',
};
const REAL: Bilingual = {
  de: 'Der Vektorteil ist 0: e^q ist die reelle Zahl eˢ',
  en: 'The vector part is 0: e^q is the real number eˢ',
};
const LENGTH: Bilingual = { de: 'Die Länge |v| = √(x² + y² + z²)', en: 'The length |v| = √(x² + y² + z²)' };
function parityText(angle: Scalar, length: Scalar): Bilingual {
  const l = isSum(angle) ? `(${toText(angle)})` : toText(angle);
  const root = toText(length);
  return {
    de: `${root} = ±${l}: cos ist gerade und sin(x)/x auch, also cos|v| = cos(${l}) und sin|v|/|v| = sin(${l})/${l}, welches Vorzeichen ${l} auch hat`,
    en: `${root} = ±${l}: cos is even and so is sin(x)/x, hence cos|v| = cos(${l}) and sin|v|/|v| = sin(${l})/${l}, whatever the sign of ${l}`,
  };
}
const AXIS: Bilingual = {
  de: 'Die Achse n̂ = v/|v|, ein Einheitsvektor',
  en: 'The axis n̂ = v/|v|, a unit vector',
};
const AXIS_BY_ANGLE: Bilingual = {
  de: 'Die Achse n̂ = v/|v|, hier v durch denselben Winkel geteilt wie im Sinus (sin(x)/x ist gerade)',
  en: 'The axis n̂ = v/|v|, here v divided by the same angle as in the sine (sin(x)/x is even)',
};
const INSERT: Bilingual = {
  de: 'Eingesetzt: e^q = eˢ(cos θ + n̂ sin θ), eine Einheitsquaternion mal eˢ',
  en: 'Inserted: e^q = eˢ(cos θ + n̂ sin θ), a unit quaternion times eˢ',
};
const WORKED_OUT: Bilingual = { de: 'Ausgerechnet', en: 'Worked out' };
