// The working of log(q) in the textbook form log q = ln‖q‖ + n̂·arccos(s/‖q‖) (the inverse of exp on
// angles in [0, π]): the norm, the angle θ = arccos(s/‖q‖) (with arccos(cos x) = x where x is known
// to lie in [0, π], so log(exp(2i)) = 2i), the unit axis n̂ = v/|v|, the formula with the values.
import type { Scalar } from '../../algebra';
import { div, ln, sqrt, toText } from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Expr } from '../parse/ast';
import type { Display } from '../display/display';
import {
  callD,
  exact,
  fracD,
  nameD,
  normD,
  productD,
  rel,
  sqrtD,
  sumD,
  vecD,
} from '../display/display-build';
import { quaternionLog } from '../evaluate/exp-log';
import { polarParts } from '../evaluate/rotation-formulas';
import { vDot, vectorPart } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf } from './context';
import { GIVEN, RESULT } from './generic';
import { quatDisplay } from './multiply';
import { sumOfSquares } from './norm';
import { angleDisplay } from './rotation';

export function deriveLog(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const arg = operandOf(node);
  const { name, value } = introduceOperand(arg, ctx, 'q');
  const q = requireQuat(value, arg, 'log');
  const result = quaternionLog(q, arg); // throws for 0 and negative reals, before any step is shown
  const lhs = callD('log', [name]);
  rec.push('formula', FORMULA_SHOWN, FORMULA, { lhs });
  const { norm, angle, axis } = polarParts(q, arg);
  const squares = sumOfSquares(valueComponents(fromQuat(q)));
  rec.push('norm', rel(sqrtD(squares.shown), '=', exact(norm)), NORM, { lhs: normD(name) });
  const cosine = div(q.s, norm);
  const theta = angleDisplay(angle);
  const arccosShown = callD('arccos', [exact(cosine)]);
  const atom = toText(angle).startsWith('arccos');
  rec.push('angle', atom ? arccosShown : rel(arccosShown, '=', theta), angleText(cosine, toText(angle)), {
    lhs: nameD('θ'),
  });
  const v = vectorPart(q);
  if (axis !== null)
    rec.push(
      'axis-normalize',
      rel(fracD(vecD(v.map(exact)), exact(sqrt(vDot(v, v)))), '=', vecD(axis.map(exact))),
      AXIS,
      {
        lhs: nameD('n̂'),
      },
    );
  const shown =
    axis === null ? exact(ln(norm)) : sumD([exact(ln(norm)), productD([theta, vecD(axis.map(exact))])]);
  rec.push('formula', shown, axis === null ? REAL : INSERT, { lhs });
  rec.push('simplify', quatDisplay(result), WORKED_OUT);
  rec.push('result', quatDisplay(result), RESULT);
  return fromQuat(result);
}

const FORMULA_SHOWN: Display = sumD([
  callD('ln', [normD(nameD('q'))]),
  productD([nameD('n̂'), callD('arccos', [fracD(nameD('s'), normD(nameD('q')))])]),
]);
const FORMULA: Bilingual = {
  de: 'log q = ln‖q‖ + n̂·arccos(s/‖q‖): aus q = ‖q‖(cos θ + n̂ sin θ) = ‖q‖·e^(θn̂) mit θ in [0, π]',
  en: 'log q = ln‖q‖ + n̂·arccos(s/‖q‖): from q = ‖q‖(cos θ + n̂ sin θ) = ‖q‖·e^(θn̂) with θ in [0, π]',
};
const NORM: Bilingual = {
  de: 'Betrag ‖q‖ = √(s² + x² + y² + z²)',
  en: 'The norm ‖q‖ = √(s² + x² + y² + z²)',
};
function angleText(cosine: Scalar, angle: string): Bilingual {
  const c = toText(cosine);
  if (/^-?cos/.test(c.replace('−', '-')) && !/arccos/.test(angle))
    return {
      de: `Winkel θ = arccos(s/‖q‖) in [0, π]: arccos(cos x) = x, denn x = ${angle.replace(/^π − /, '')} liegt in [0, π] (arccos(−cos x) = π − x)`,
      en: `The angle θ = arccos(s/‖q‖) in [0, π]: arccos(cos x) = x, because x = ${angle.replace(/^π − /, '')} lies in [0, π] (arccos(−cos x) = π − x)`,
    };
  return {
    de: 'Winkel θ = arccos(s/‖q‖), zwischen 0 und π',
    en: 'The angle θ = arccos(s/‖q‖), between 0 and π',
  };
}
const AXIS: Bilingual = {
  de: 'Achse n̂ = v/|v|, ein Einheitsvektor',
  en: 'The axis n̂ = v/|v|, a unit vector',
};
const INSERT: Bilingual = { de: 'Eingesetzt: log q = ln‖q‖ + θ·n̂', en: 'Inserted: log q = ln‖q‖ + θ·n̂' };
const REAL: Bilingual = {
  de: 'Der Vektorteil ist 0 und q > 0: log q ist der reelle Logarithmus ln q',
  en: 'The vector part is 0 and q > 0: log q is the real logarithm ln q',
};
const WORKED_OUT: Bilingual = { de: 'Ausgerechnet', en: 'Worked out' };
