// The polar form (paper §3.1): q = ‖q‖·[cos θ, n̂ sin θ] = ‖q‖(cos θ + n̂ sin θ) with
// θ = arccos(s/‖q‖) ∈ [0, π] and the unit axis n̂ = v/|v|. The paper's printed forms are judged in
// src/paper (claims 'polar-form', 'unit-form'); this layer may not import it, so the text names them.
import { ONE, ZERO, cos, sin, sqrt } from '../../algebra';
import type { Expr } from '../parse/ast';
import { callD, exact, fracD, nameD, normD, productD, rel, sqrtD, vecD } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf } from './context';
import { angleDisplay } from './rotation';
import { sumOfSquares } from './norm';
import { GIVEN, RESULT } from './generic';
import { polarParts } from '../evaluate/rotation-formulas';
import { fromParts, qEquals, qScale, vDot, vScale, vectorPart } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { quatDisplay } from './multiply';

export function derivePolar(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const arg = operandOf(node);
  const { name, value } = introduceOperand(arg, ctx, 'q');
  const q = requireQuat(value, arg, 'polar');
  const { norm, angle, axis } = polarParts(q, arg);
  const squares = sumOfSquares(valueComponents(fromQuat(q)));
  rec.push('norm', rel(sqrtD(squares.shown), '=', exact(norm)), NORM, { lhs: normD(name) });
  const theta = angleDisplay(angle);
  rec.push('polar', rel(callD('arccos', [fracD(exact(q.s), exact(norm))]), '=', theta), ANGLE, {
    lhs: nameD('θ'),
  });
  const v = vectorPart(q);
  if (axis !== null) {
    rec.push(
      'axis-normalize',
      rel(fracD(vecD(v.map(exact)), exact(sqrt(vDot(v, v)))), '=', vecD(axis.map(exact))),
      AXIS,
      {
        lhs: nameD('n̂'),
      },
    );
  } else {
    // a real q: sin θ = 0, so every unit vector gives q; one is chosen and said to be a choice
    rec.push('axis-normalize', vecD(REAL_AXIS.map(exact)), NO_AXIS, { lhs: nameD('n̂') });
  }
  const n = axis ?? REAL_AXIS;
  const form = productD([
    exact(norm),
    {
      type: 'pair',
      scalar: callD('cos', [theta]),
      vector: productD([callD('sin', [theta]), vecD(n.map(exact))]),
    },
  ]);
  rec.push('polar', form, POLAR, { lhs: name });
  // the polar form evaluated back must give q
  const back = qScale(fromParts(cos(angle), vScale(n, sin(angle))), norm);
  if (!qEquals(back, q)) throw new Error('polar form does not give q back');
  rec.push('check', rel(form, '=', quatDisplay(q)), CHECK);
  rec.push('result', quatDisplay(q), RESULT);
  return fromQuat(q);
}

const NORM = { de: 'Betrag ‖q‖ = √(s² + x² + y² + z²)', en: 'The norm ‖q‖ = √(s² + x² + y² + z²)' };
const ANGLE = {
  de: 'Winkel θ = arccos(s/‖q‖), zwischen 0° und 180°',
  en: 'The angle θ = arccos(s/‖q‖), between 0° and 180°',
};
const AXIS = { de: 'Achse n̂ = v/|v|, ein Einheitsvektor', en: 'The axis n̂ = v/|v|, a unit vector' };
/** The axis written for a real quaternion, where any unit vector would do. */
const REAL_AXIS = [ZERO, ZERO, ONE] as const;
const NO_AXIS = {
  de: 'Der Vektorteil ist 0, q ist reell: sin θ = 0 (θ = 0° oder 180°), also ist die Achse beliebig; jeder Einheitsvektor n̂ gibt q. Gewählt wird n̂ = (0, 0, 1)',
  en: 'The vector part is 0, q is real: sin θ = 0 (θ = 0° or 180°), so the axis is arbitrary; every unit vector n̂ gives q. Chosen here: n̂ = (0, 0, 1)',
};
const POLAR = {
  de: 'Polarform q = ‖q‖·[cos θ, n̂ sin θ] = ‖q‖(cos θ + n̂ sin θ). Die beiden Formen des Papiers (§3.1) beurteilt die Papierprüfung: Aussagen „polar-form“ und „unit-form“',
  en: "Polar form q = ‖q‖·[cos θ, n̂ sin θ] = ‖q‖(cos θ + n̂ sin θ). The paper's two forms (§3.1) are judged by the paper check: claims “polar-form” and “unit-form”",
};
const CHECK = { de: 'Probe: die Polarform ergibt wieder q', en: 'Check: the polar form gives q back' };
