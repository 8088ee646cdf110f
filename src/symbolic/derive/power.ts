// The working of qⁿ for a quaternion q and an integer n (|n| ≥ 2, or n = −1 and below):
// - a negative power is a power of the inverse, q⁻ⁿ = (q⁻¹)ⁿ with q⁻¹ = q*/‖q‖²;
// - where q has a polar form with a known angle, q = r(cos α + n̂ sin α) (rot(n, θ), 1 + i), by de
//   Moivre: qⁿ = rⁿ(cos nα + n̂ sin nα), because n̂² = −1 makes cos α + n̂ sin α multiply like
//   e^(iα): the angles add (rot(n, 20°)³ = rot(n, 60°)); for small n checked by the product;
// - otherwise by repeated products q^(a+b) = q^a·q^b, each by the formula
//   [s s′ − v·v′, v × v′ + s v′ + s′ v] where v × v′ = 0: every power of q is a + b·v, so all the
//   vector parts are parallel. Small n one factor at a time, larger n by squaring.
import type { Scalar } from '../../algebra';
import {
  ONE,
  PI,
  arccos,
  div,
  int,
  isOne,
  isZero,
  mul,
  pow,
  simplifyTrig,
  sin,
  sqrt,
  sub,
  toText,
  cos,
  rational,
  toDegreesIfNice,
  superscript,
} from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Expr, PowerNode } from '../parse/ast';
import type { Display } from '../display/display';
import { dotD, exact, negD, powD, productD, rel, sumD, vecD } from '../display/display-build';
import type { Quat4, Vec3 } from '../evaluate/quaternion-exact';
import {
  fromParts,
  qInverse,
  qMap,
  qMul,
  qNormSq,
  qSub,
  vDot,
  vScale,
  vectorPart,
} from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { exponentOf, fromQuat, requireQuat } from '../evaluate/value-ops';
import { evaluate } from '../evaluate/evaluate';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand } from './context';
import type { StepRecorder } from './derivation';
import { GIVEN, RESULT } from './generic';
import { quatDisplay } from './multiply';
import { polarDisplay } from './exp';
import { angleDisplay } from './rotation';

/** Most factors the de Moivre result is checked against by multiplying out. */
const MAX_CHECKED_FACTORS = 4;
/** Up to this exponent the powers are built one factor at a time, above it by squaring. */
const MAX_STEPWISE = 6;

/** A power of a quaternion (or vector) with an integer exponent that needs working. */
export function powerPattern(node: Expr, ctx: DeriveContext): PowerNode | null {
  if (node.type !== 'power') return null;
  const base = evaluate(node.base, ctx.env);
  if (base.kind !== 'quaternion' && base.kind !== 'vector') return null;
  const n = exponentOf(evaluate(node.exponent, ctx.env), node.exponent);
  return n === 0 || n === 1 ? null : node;
}

const normal = (q: Quat4): Quat4 => qMap(q, simplifyTrig);

interface PolarForm {
  readonly r: Scalar;
  readonly alpha: Scalar;
  readonly axis: Vec3;
}

/** α with cos α = c: x for c = cos x, π − x for c = −cos x, else arccos c when it is exact. */
function angleOfCosine(c: Scalar): Scalar | null {
  const t = c.den.length === 1 && c.num.length === 1 ? c.num[0]! : null;
  const f = t?.factors[0];
  if (
    t &&
    t.radical === 1n &&
    t.factors.length === 1 &&
    f?.exp === 1 &&
    f.atom.kind === 'trig' &&
    f.atom.fn === 'cos'
  ) {
    if (isOne(fromCoef(t.coef))) return f.atom.arg;
    if (isOne(fromCoef({ num: -t.coef.num, den: t.coef.den }))) return sub(PI, f.atom.arg);
  }
  const a = arccos(c);
  return toText(a).includes('arccos') ? null : a;
}

function fromCoef(r: { num: bigint; den: bigint }): Scalar {
  return div(int(r.num), int(r.den));
}

/** q = r(cos α + n̂ sin α) with a known α and a unit n̂, checked; null when there is none. */
export function polarForm(q: Quat4): PolarForm | null {
  const r = sqrt(qNormSq(q));
  if (isZero(r)) return null;
  const alpha = angleOfCosine(simplifyTrig(div(q.s, r)));
  if (alpha === null) return null;
  const sinAlpha = sin(alpha);
  if (isZero(sinAlpha)) return null;
  const axis = vScale(vectorPart(q), div(ONE, mul(r, sinAlpha))).map(simplifyTrig) as unknown as Vec3;
  if (!isZero(simplifyTrig(sub(vDot(axis, axis), ONE)))) return null;
  const back = normal(qSub(fromParts(mul(r, cos(alpha)), vScale(axis, mul(r, sinAlpha))), q));
  return [back.s, back.x, back.y, back.z].every(isZero) ? { r, alpha, axis } : null;
}

export function derivePower(node: PowerNode, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const n = exponentOf(evaluate(node.exponent, env), node.exponent);
  const { name, value } = introduceOperand(node.base, ctx, 'q');
  let base = requireQuat(value, node.base, '^');
  let baseName: Display = name;
  if (n < 0) {
    base = normal(qInverse(base));
    baseName = powD(name, -1);
    rec.push('inverse', quatDisplay(base), INVERSE, { lhs: baseName });
  }
  const m = Math.abs(n);
  const polar = polarForm(base);
  if (polar !== null) deMoivre(rec, base, baseName, m, polar);
  else repeatedProducts(rec, base, baseName, m);
  const result = requireQuat(evaluate(node, env), node, '^');
  rec.push('result', quatDisplay(result), RESULT);
  return fromQuat(result);
}

function deMoivre(rec: StepRecorder, q: Quat4, name: Display, m: number, polar: PolarForm): void {
  const { r, alpha, axis } = polar;
  const lhs = powD(name, m);
  rec.push('polar', polarDisplay(r, angleDisplay(alpha), axis), polarText(r, alpha), { lhs: name });
  const times = productD([exact(int(m)), angleDisplay(alpha)]);
  rec.push('de-moivre', polarDisplay(pow(r, m), times, axis), DE_MOIVRE, { lhs });
  const nAlpha = mul(int(m), alpha);
  rec.pushIfChanged('evaluate', polarDisplay(pow(r, m), angleDisplay(nAlpha), axis), ANGLES_ADD);
  let power = q;
  for (let k = 1; k < m; k++) power = normal(qMul(power, q));
  rec.pushIfChanged('simplify', quatDisplay(power), EXACT_VALUES);
  if (m <= MAX_CHECKED_FACTORS)
    rec.push(
      'check',
      rel(productD(Array.from({ length: m }, () => quatDisplay(q))), '=', quatDisplay(power)),
      CHECK,
    );
}

/** [s s′ − v·v′, s v′ + s′ v] for two powers of one quaternion (v × v′ = 0). */
function productFormula(a: Quat4, b: Quat4): Display {
  const va = vecD(vectorPart(a).map(exact));
  const vb = vecD(vectorPart(b).map(exact));
  return {
    type: 'pair',
    scalar: sumD([productD([exact(a.s), exact(b.s)]), negD(dotD(va, vb))]),
    vector: sumD([productD([exact(a.s), vb]), productD([exact(b.s), va])]),
  };
}

/** The exponents to build, each as the sum of two built before: 2 = 1 + 1, 3 = 2 + 1, … */
function additionChain(m: number): [number, number][] {
  if (m <= MAX_STEPWISE) return Array.from({ length: m - 1 }, (_, k) => [k + 1, 1] as [number, number]);
  const chain: [number, number][] = [];
  let square = 1;
  for (; square * 2 <= m; square *= 2) chain.push([square, square]);
  let built = square;
  for (let bit = square / 2; bit >= 1; bit /= 2)
    if (m & bit) {
      chain.push([built, bit]);
      built += bit;
    }
  return chain;
}

function repeatedProducts(rec: StepRecorder, q: Quat4, name: Display, m: number): void {
  const powers = new Map<number, Quat4>([[1, q]]);
  additionChain(m).forEach(([a, b], index) => {
    const pa = powers.get(a)!;
    const pb = powers.get(b)!;
    const p = normal(qMul(pa, pb));
    powers.set(a + b, p);
    rec.push('power', rel(productFormula(pa, pb), '=', quatDisplay(p)), productText(a, b, index === 0), {
      lhs: powD(name, a + b),
    });
  });
}

const INVERSE: Bilingual = {
  de: 'Negative Potenz: q⁻ⁿ = (q⁻¹)ⁿ mit q⁻¹ = q*/‖q‖²',
  en: 'A negative power: q⁻ⁿ = (q⁻¹)ⁿ with q⁻¹ = q*/‖q‖²',
};
function polarText(r: Scalar, alpha: Scalar): Bilingual {
  const a = angleText(alpha);
  return {
    de: `Polarform q = ‖q‖(cos α + n̂ sin α) mit ‖q‖ = ${toText(r)}, α = ${a} und der Einheitsachse n̂ (§3.1)`,
    en: `Polar form q = ‖q‖(cos α + n̂ sin α) with ‖q‖ = ${toText(r)}, α = ${a} and the unit axis n̂ (§3.1)`,
  };
}
/** 45° for a nice angle, else the angle as text. */
function angleText(alpha: Scalar): string {
  const degrees = toDegreesIfNice(alpha);
  return degrees === null ? toText(alpha) : `${rational.toString(degrees).replace('-', '−')}°`;
}
const DE_MOIVRE: Bilingual = {
  de: 'Satz von de Moivre: (cos α + n̂ sin α)ⁿ = cos nα + n̂ sin nα, denn n̂² = −1 (wie i bei e^(iα)); die Winkel addieren sich',
  en: "De Moivre's formula: (cos α + n̂ sin α)ⁿ = cos nα + n̂ sin nα, because n̂² = −1 (like i in e^(iα)); the angles add",
};
const ANGLES_ADD: Bilingual = { de: 'Den Winkel n·α ausrechnen', en: 'Work out the angle n·α' };
const EXACT_VALUES: Bilingual = {
  de: 'Kosinus und Sinus ausgerechnet (exakt bei Vielfachen von 15°)',
  en: 'Cosine and sine worked out (exact at multiples of 15°)',
};
const CHECK: Bilingual = {
  de: 'Probe: das Produkt der Faktoren ergibt dasselbe',
  en: 'Check: the product of the factors gives the same',
};
const qPow = (k: number): string => (k === 1 ? 'q' : `q${superscript(k)}`);

function productText(a: number, b: number, first: boolean): Bilingual {
  const formula = '[s s′ − v·v′, s v′ + s′ v]';
  const why = first ? ' (v × v′ = 0: jede Potenz von q ist a + b·v, ihre Vektorteile sind parallel)' : '';
  const whyEn = first ? ' (v × v′ = 0: every power of q is a + b·v, so the vector parts are parallel)' : '';
  return {
    de: `${qPow(a + b)} = ${qPow(a)}·${qPow(b)} mit der Produktformel ${formula}${why}`,
    en: `${qPow(a + b)} = ${qPow(a)}·${qPow(b)} by the product formula ${formula}${whyEn}`,
  };
}
