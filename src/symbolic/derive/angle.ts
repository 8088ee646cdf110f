// The working of angle(q): θ = arccos(s/‖q‖) from the polar form, the rotation angle 2θ ∈ [0°, 360°]
// of p ↦ q·p·q⁻¹. An angle above 180° is said to be the same rotation as 360° − 2θ the other way
// round (−q); for a negative real q (−1) it is 360°, the identity rotation.
import { PI, int, isZero, mul, sub, toNumber } from '../../algebra';
import type { CallNode } from '../parse/ast';
import { callD, exact, fracD, nameD, productD, rel } from '../display/display-build';
import { polarParts } from '../evaluate/rotation-formulas';
import { vDot, vectorPart } from '../evaluate/quaternion-exact';
import { scalarValue, type Value } from '../evaluate/value';
import { requireQuat } from '../evaluate/value-ops';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand } from './context';
import { GIVEN, RESULT } from './generic';
import { angleDisplay } from './rotation';

export function deriveAngle(call: CallNode, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(call, ctx), GIVEN);
  const arg = call.args[0]!;
  const { value } = introduceOperand(arg, ctx, 'q');
  const q = requireQuat(value, arg, 'angle');
  const { norm, angle: theta } = polarParts(q, arg);
  rec.push('polar', rel(callD('arccos', [fracD(exact(q.s), exact(norm))]), '=', angleDisplay(theta)), HALF, {
    lhs: nameD('θ'),
  });
  const angle = mul(int(2), theta);
  const real = isZero(vDot(vectorPart(q), vectorPart(q)));
  const reflex = (toNumber(angle) ?? 0) > Math.PI + 1e-12;
  const explanation = real && reflex ? IDENTITY : reflex ? OTHER_WAY : TWICE;
  rec.push('angle', angleDisplay(angle), explanation, { lhs: productD([exact(int(2)), nameD('θ')]) });
  if (reflex && !real)
    rec.push('angle', angleDisplay(sub(mul(int(2), PI), angle)), SAME_AS, {
      lhs: callD('angle', [nameD('−q')]),
    });
  rec.push('result', angleDisplay(angle), RESULT);
  return scalarValue(angle);
}

const HALF = {
  de: 'Der halbe Winkel θ = arccos(s/‖q‖) der Polarform q = ‖q‖(cos θ + n̂ sin θ), zwischen 0° und 180°',
  en: 'The half angle θ = arccos(s/‖q‖) of the polar form q = ‖q‖(cos θ + n̂ sin θ), between 0° and 180°',
};
const TWICE = {
  de: 'q·p·q⁻¹ dreht um den doppelten Winkel 2θ',
  en: 'q·p·q⁻¹ turns by twice the angle, 2θ',
};
const IDENTITY = {
  de: '2θ = 360°: q ist eine negative reelle Zahl wie −1, und q·p·q⁻¹ = p; eine Drehung um 360° ist die identische Drehung. q und −q sind dieselbe Drehung: −1 dreht wie 1 (Winkel 0°)',
  en: '2θ = 360°: q is a negative real number such as −1, and q·p·q⁻¹ = p; a turn by 360° is the identity rotation. q and −q are one rotation: −1 turns like 1 (angle 0°)',
};
const OTHER_WAY = {
  de: '2θ > 180°, weil s < 0: q und −q sind dieselbe Drehung, und −q dreht um 360° − 2θ um die Gegenachse',
  en: '2θ > 180° because s < 0: q and −q are one rotation, and −q turns by 360° − 2θ about the opposite axis',
};
const SAME_AS = {
  de: 'Dieselbe Drehung, von −q aus gelesen: 360° − 2θ',
  en: 'The same rotation read from −q: 360° − 2θ',
};
