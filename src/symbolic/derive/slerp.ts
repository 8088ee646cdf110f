// The working of slerp (Shoemake 1985): the unit quaternions â and b̂, their dot product, the sign
// flip onto the shorter arc (q and −q are one rotation), Ω = arccos(â·b̂), the weights
// sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω, and the weighted sum.
import type { Scalar } from '../../algebra';
import { ONE, div, isOne, mul, simplifyTrig, sin, sub, toText } from '../../algebra';
import type { CallNode } from '../parse/ast';
import type { Display } from '../display/display';
import {
  callD,
  dotD,
  exact,
  fracD,
  groupD,
  nameD,
  negD,
  normD,
  productD,
  rel,
  sumD,
} from '../display/display-build';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { qNormSq } from '../evaluate/quaternion-exact';
import { slerpParts, type SlerpArc, type SlerpParts } from '../evaluate/slerp-formula';
import type { Value } from '../evaluate/value';
import { fromQuat, requireQuat, requireScalar } from '../evaluate/value-ops';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, valueOf } from './context';
import type { StepRecorder } from './derivation';
import { GIVEN, RESULT } from './generic';
import { quatDisplay } from './multiply';
import { angleDisplay } from './rotation';

const HAT_A = nameD('â');
const HAT_B = nameD('b̂');
const TARGET = nameD("b̂'");

export function deriveSlerp(call: CallNode, ctx: DeriveContext, arc: SlerpArc): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(call, ctx), GIVEN);
  const [aNode, bNode, tNode] = call.args as [CallNode['args'][0], CallNode['args'][0], CallNode['args'][0]];
  const a = introduceOperand(aNode, ctx, 'a');
  const b = introduceOperand(bNode, ctx, 'b');
  const t = requireScalar(valueOf(tNode, ctx), tNode, call.name);
  const parts = slerpParts(
    requireQuat(a.value, aNode, call.name),
    requireQuat(b.value, bNode, call.name),
    t,
    call,
    arc,
  );
  showUnit(rec, a.name, HAT_A, requireQuat(a.value, aNode, call.name), parts.an);
  showUnit(rec, b.name, HAT_B, requireQuat(b.value, bNode, call.name), parts.bn);
  rec.push('dot-product', rel(dotSum(parts.an, parts.bn), '=', exact(parts.dot)), DOT, {
    lhs: dotD(HAT_A, HAT_B),
  });
  showArc(rec, parts, arc);
  const lhs = callD(call.name, [a.name, b.name, exact(t)]);
  const omega = angleDisplay(parts.omega);
  rec.push('angle', rel(callD('arccos', [exact(parts.cosOmega)]), '=', omega), ANGLE, { lhs: nameD('Ω') });
  if (isOne(parts.cosOmega)) {
    rec.push('result', quatDisplay(parts.result), SAME_ROTATION);
    return fromQuat(parts.result);
  }
  const weights = showWeights(rec, t, parts.omega, omega);
  const target = parts.flipped ? TARGET : HAT_B;
  rec.push(
    'formula',
    sumD([
      productD([exact(weights[0]), quatDisplay(parts.an)]),
      productD([exact(weights[1]), quatDisplay(parts.target)]),
    ]),
    formulaText(target),
    { lhs },
  );
  rec.push('simplify', quatDisplay(parts.result), EQUAL_FORM, { lhs });
  rec.push('result', quatDisplay(parts.result), RESULT);
  return fromQuat(parts.result);
}

/** â = a/‖a‖, shown when a is not already a unit quaternion. */
function showUnit(rec: StepRecorder, name: Display, hat: Display, q: Quat4, unit: Quat4): void {
  if (isOne(simplifyTrig(qNormSq(q)))) return;
  rec.push('normalize', rel(fracD(name, normD(name)), '=', quatDisplay(unit)), NORMALIZE, { lhs: hat });
}

/** s s' + x x' + y y' + z z' with the components filled in. */
function dotSum(a: Quat4, b: Quat4): Display {
  const pairs: [Scalar, Scalar][] = [
    [a.s, b.s],
    [a.x, b.x],
    [a.y, b.y],
    [a.z, b.z],
  ];
  return sumD(pairs.map(([x, y]) => productD([groupD(exact(x)), groupD(exact(y))])));
}

/** The sign of â·b̂ decides the arc. */
function showArc(rec: StepRecorder, parts: SlerpParts, arc: SlerpArc): void {
  if (parts.flipped) {
    rec.push(
      'sign-flip',
      rel(negD(quatDisplay(parts.bn)), '=', quatDisplay(parts.target)),
      FLIP(toText(parts.cosOmega)),
      {
        lhs: TARGET,
      },
    );
  } else if (parts.negative === true && arc === 'long') {
    rec.push('sign-flip', rel(dotD(HAT_A, HAT_B), '=', exact(parts.dot)), LONG_ARC);
  } else if (parts.negative === null) {
    rec.push('sign-flip', rel(dotD(HAT_A, HAT_B), '=', exact(parts.dot)), SIGN_OPEN);
  }
}

/** w₁ = sin((1 − t)Ω)/sin Ω and w₂ = sin(tΩ)/sin Ω, as shown and as values. */
function showWeights(rec: StepRecorder, t: Scalar, omega: Scalar, omegaShown: Display): [Scalar, Scalar] {
  const sinOmega = sin(omega);
  const oneMinusT = sub(ONE, t);
  const w1 = simplifyTrig(div(sin(mul(oneMinusT, omega)), sinOmega));
  const w2 = simplifyTrig(div(sin(mul(t, omega)), sinOmega));
  const sinOf = (factor: Display): Display => callD('sin', [productD([factor, omegaShown])]);
  const denominator = callD('sin', [omegaShown]);
  rec.push('weights', rel(fracD(sinOf(groupD(exact(oneMinusT))), denominator), '=', exact(w1)), WEIGHT_A, {
    lhs: nameD('w_1'),
  });
  rec.push('weights', rel(fracD(sinOf(exact(t)), denominator), '=', exact(w2)), WEIGHT_B, {
    lhs: nameD('w_2'),
  });
  return [w1, w2];
}

const DOT = {
  de: 'Skalarprodukt der Einheitsquaternionen: â·b̂ = s s′ + x x′ + y y′ + z z′ = cos Ω',
  en: 'Dot product of the unit quaternions: â·b̂ = s s′ + x x′ + y y′ + z z′ = cos Ω',
};
const NORMALIZE = {
  de: 'Slerp rechnet mit Einheitsquaternionen: durch den Betrag teilen',
  en: 'Slerp works on unit quaternions: divide by the norm',
};
const FLIP = (cos: string) => ({
  de: `â·b̂ < 0: −b̂ ist dieselbe Drehung wie b̂ (q und −q drehen jeden Punkt gleich) und liegt näher an â; slerp nimmt den kürzeren Bogen zu b̂′ = −b̂, mit â·b̂′ = ${cos}`,
  en: `â·b̂ < 0: −b̂ is the same rotation as b̂ (q and −q turn every point alike) and lies nearer to â; slerp takes the shorter arc to b̂′ = −b̂, with â·b̂′ = ${cos}`,
});
const LONG_ARC = {
  de: 'â·b̂ < 0: slerplong bleibt auf dem langen Bogen zu b̂ (slerp nähme −b̂, dieselbe Drehung auf dem kürzeren Bogen)',
  en: 'â·b̂ < 0: slerplong stays on the long arc to b̂ (slerp would take −b̂, the same rotation on the shorter arc)',
};
const SIGN_OPEN = {
  de: 'Das Vorzeichen von â·b̂ hängt von den Variablen ab: der Bogen wird wie gegeben genommen (für â·b̂ < 0 wäre −b̂ der kürzere Weg)',
  en: 'The sign of â·b̂ depends on the variables: the arc is taken as given (for â·b̂ < 0, −b̂ would be the shorter way)',
};
const ANGLE = {
  de: 'Der Winkel Ω zwischen â und b̂ auf der Einheitssphäre',
  en: 'The angle Ω between â and b̂ on the unit sphere',
};
const SAME_ROTATION = {
  de: 'Ω = 0: beide sind dieselbe Drehung, slerp ist für jedes t die Quaternion â',
  en: 'Ω = 0: both are the same rotation; slerp is the quaternion â for every t',
};
const WEIGHT_A = { de: 'Gewicht von â: sin((1 − t)Ω)/sin Ω', en: 'Weight of â: sin((1 − t)Ω)/sin Ω' };
const WEIGHT_B = { de: 'Gewicht des Ziels: sin(tΩ)/sin Ω', en: 'Weight of the target: sin(tΩ)/sin Ω' };
const formulaText = (target: Display) => {
  const name = target === TARGET ? 'b̂′' : 'b̂';
  return {
    de: `slerp = w₁·â + w₂·${name} (Shoemake 1985)`,
    en: `slerp = w₁·â + w₂·${name} (Shoemake 1985)`,
  };
};
const EQUAL_FORM = {
  de: 'Ausmultipliziert, in der gleichen Form â·(cos tΩ + n̂ sin tΩ), die die halben Winkel exakt lässt',
  en: 'Multiplied out, in the equal form â·(cos tΩ + n̂ sin tΩ), which keeps the half angles exact',
};
