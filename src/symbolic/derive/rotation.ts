// Rotation of a point (paper §3.2, §3.3): p' = q·p·q* (or q·p·q⁻¹), in two stages, (q·p) and then
// ·q*, each expanded like a product; when q comes from rot(axis, θ) the half angle and
// q = [cos(θ/2), sin(θ/2)·n̂] are shown first (the paper's q = [cos 30°, (0, 0, −1)] lacks the
// factor sin 30° on the axis). Then the three checks of §3.3, computed: the real part is still 0,
// the component along the axis is unchanged (n̂·p = n̂·p'), the length is unchanged
// (|p|² = x² + y² + z² for both: the paper's √(1,73 + 1 + 6) forgets the squares).
import type { Scalar } from '../../algebra';
import {
  ZERO,
  div,
  freeSymbols,
  fromRational,
  int,
  isZero,
  simplifyTrig,
  sub,
  toDegreesIfNice,
  toText,
} from '../../algebra';
import type { CallNode, Expr } from '../parse/ast';
import type { Display } from '../display/display';
import { astToDisplay } from '../display/display-ast';
import {
  callD,
  conjD,
  dotD,
  exact,
  fracD,
  groupD,
  nameD,
  normD,
  powD,
  productD,
  rel,
  vecD,
} from '../display/display-build';
import type { StepRecorder } from './derivation';
import type { DeriveContext } from './context';
import { givenDisplay, isLiteral, operandName, resolve, stripGroups } from './context';
import { expandProduct, quatDisplay } from './multiply';
import { sumOfSquares } from './norm';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import { unitAxis } from '../evaluate/rotation-formulas';
import type { Quat4, Vec3 } from '../evaluate/quaternion-exact';
import {
  qConj,
  qEquals,
  qInverse,
  qIsZero,
  qMap,
  qSub,
  vDot,
  vectorPart,
} from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { fromQuat, requireQuat, requireScalar, requireVector, toQuat } from '../evaluate/value-ops';

export interface RotationPattern {
  /** the whole product */
  readonly node: Expr;
  readonly q: Expr;
  readonly p: Expr;
  readonly closing: Expr;
  /** how the closing factor relates to q */
  readonly closingIs: 'conjugate' | 'inverse';
}

/** q·p·q* or q·p·q⁻¹ (also written out, as the paper's (cos 30° − 0,5k)(2j + 6k)(cos 30° + 0,5k)). */
export function rotationPattern(node: Expr, ctx: DeriveContext): RotationPattern | null {
  const n = stripGroups(node);
  if (n.type !== 'binary' || n.op !== '*') return null;
  const inner = stripGroups(n.left);
  if (inner.type !== 'binary' || inner.op !== '*') return null;
  const qv = toQuat(evaluate(inner.left, ctx.env));
  const pv = evaluate(inner.right, ctx.env);
  const cv = toQuat(evaluate(n.right, ctx.env));
  if (qv === null || cv === null || pv.kind === 'matrix' || pv.kind === 'scalar') return null;
  if (evaluate(inner.left, ctx.env).kind === 'scalar' || qIsZero(qv)) return null;
  if (qEquals(cv, qConj(qv)))
    return { node: n, q: inner.left, p: inner.right, closing: n.right, closingIs: 'conjugate' };
  if (qEquals(cv, qInverse(qv)))
    return { node: n, q: inner.left, p: inner.right, closing: n.right, closingIs: 'inverse' };
  return null;
}

export function angleDisplay(angle: Scalar): Display {
  const degrees = toDegreesIfNice(angle);
  return degrees !== null ? { type: 'degrees', arg: exact(fromRational(degrees)) } : exact(angle);
}

/** A quaternion with free symbols (rot(n, θ)): its products need sin²u + cos²u = 1 to simplify. */
function isSymbolic(q: Quat4): boolean {
  return [q.s, q.x, q.y, q.z].some((c) => freeSymbols(c).size > 0);
}

/** The steps that show where q = rot(axis, θ) comes from: θ/2, n̂, q. Returns n̂. */
export function showRotQuaternion(call: CallNode, qName: Display, ctx: DeriveContext): Vec3 {
  const { rec, env } = ctx;
  const axis = requireVector(evaluate(call.args[0]!, env), call.args[0]!, 'rot');
  const angle = requireScalar(evaluate(call.args[1]!, env), call.args[1]!, 'rot');
  const half = div(angle, int(2));
  const typedAngle = astToDisplay(call.args[1]!, env);
  rec.push('half-angle', rel(fracD(typedAngle, exact(int(2))), '=', angleDisplay(half)), HALF_ANGLE, {
    lhs: fracD(nameD('θ'), exact(int(2))),
  });
  const n = unitAxis(axis, call.args[0]!);
  const axisD = vecD(axis.map(exact));
  rec.push('axis-normalize', rel(fracD(axisD, normD(axisD)), '=', vecD(n.map(exact))), AXIS, {
    lhs: nameD('n̂'),
  });
  const halfD = angleDisplay(half);
  rec.push(
    'substitute',
    {
      type: 'pair',
      scalar: callD('cos', [halfD]),
      vector: productD([callD('sin', [halfD]), vecD(n.map(exact))]),
    },
    ROT_Q,
    { lhs: qName },
  );
  return n;
}

export function deriveRotation(pattern: RotationPattern, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  const { node } = pattern;
  const value = evaluate(node, env);
  const q = requireQuat(evaluate(pattern.q, env), pattern.q, '*');
  const p = requireQuat(evaluate(pattern.p, env), pattern.p, '*');
  const c = pattern.closingIs === 'conjugate' ? qConj(q) : qInverse(q);
  const qName = operandName(pattern.q, env, 'q');
  const pName = operandName(pattern.p, env, 'p');
  const cName = pattern.closingIs === 'conjugate' ? conjD(qName) : powD(qName, -1);
  rec.push('given', givenDisplay(node, ctx), GIVEN);

  const source = resolve(pattern.q, env);
  let axis: Vec3 | null = null;
  if (source.type === 'call' && source.name === 'rot') axis = showRotQuaternion(source, qName, ctx);
  rec.push(
    'substitute',
    productD([quatDisplay(q), quatDisplay(p), quatDisplay(c)]),
    substituteText(pattern, ctx),
    { lhs: productD([qName, pName, cName]) },
  );

  const symbolic = isSymbolic(q);
  const simplify = symbolic ? simplifyTrig : undefined;
  rec.stage({ de: '1. q·p', en: '1. q·p' });
  const qp = expandProduct(q, p, rec, {
    prefix: 'r1-',
    lhs: productD([qName, pName]),
    ...(simplify ? { simplify } : {}),
  });
  rec.stage({ de: `2. (q·p)·${closingText(pattern)}`, en: `2. (q·p)·${closingText(pattern)}` });
  const rotated = expandProduct(qp, c, rec, {
    prefix: 'r2-',
    lhs: productD([groupD(productD([qName, pName])), cName]),
    ...(simplify ? { simplify } : {}),
  });
  const expected = requireQuat(value, node, '*');
  if (!isZeroQuat(qMap(qSub(expected, rotated), simplifyTrig)))
    throw new Error('rotation stages disagree with the evaluated value');

  rec.stage({ de: '3. Proben (§3.3)', en: '3. Checks (§3.3)' });
  rotationChecks(p, rotated, axis ?? axisOf(q), rec);
  rec.push('result', quatDisplay(rotated), RESULT);
  return fromQuat(rotated);
}

function isZeroQuat(q: Quat4): boolean {
  return isZero(q.s) && isZero(q.x) && isZero(q.y) && isZero(q.z);
}

function axisOf(q: Quat4): Vec3 | null {
  const v = vectorPart(q);
  if (isZero(vDot(v, v))) return null;
  return unitAxis(v, { start: 0, end: 0 });
}

function closingText(pattern: RotationPattern): string {
  return pattern.closingIs === 'conjugate' ? 'q*' : 'q⁻¹';
}

function substituteText(pattern: RotationPattern, ctx: DeriveContext): { de: string; en: string } {
  const literal = isLiteral(pattern.q, ctx.env) && isLiteral(pattern.p, ctx.env);
  const closing = pattern.closingIs === 'conjugate' ? 'q* = [s, −v]' : 'q⁻¹ = q*/‖q‖²';
  return literal
    ? { de: `Die drei Faktoren, mit ${closing}`, en: `The three factors, with ${closing}` }
    : { de: `Einsetzen, mit ${closing}`, en: `Substitute, with ${closing}` };
}

function same(a: Scalar, b: Scalar): boolean {
  return isZero(simplifyTrig(sub(a, b)));
}

/** The three checks of §3.3, each computed on the actual p and p'. */
export function rotationChecks(p: Quat4, rotated: Quat4, axis: Vec3 | null, rec: StepRecorder): void {
  const realZero = isZero(simplifyTrig(rotated.s));
  rec.push(
    'rotation-check',
    rel(exact(rotated.s), realZero ? '=' : '≠', exact(ZERO)),
    realZero ? REAL_ZERO : REAL_NOT_ZERO,
  );
  const v = vectorPart(p);
  const w = vectorPart(rotated);
  if (axis !== null) {
    const before = simplifyTrig(vDot(axis, v));
    const after = simplifyTrig(vDot(axis, w));
    const ok = same(before, after);
    const nD = vecD(axis.map(exact));
    rec.push(
      'rotation-check',
      rel(dotD(nD, vecD(v.map(exact))), ok ? '=' : '≠', dotD(nD, vecD(w.map(exact)))),
      {
        de: `Die Komponente längs der Achse bleibt: n̂·p = ${toText(before)}, n̂·p′ = ${toText(after)}`,
        en: `The component along the axis stays: n̂·p = ${toText(before)}, n̂·p′ = ${toText(after)}`,
      },
    );
  }
  const a = sumOfSquares(v);
  const b = sumOfSquares(w);
  const la = simplifyTrig(a.value);
  const lb = simplifyTrig(b.value);
  const ok = same(la, lb);
  rec.push('rotation-check', rel(a.shown, ok ? '=' : '≠', b.shown), {
    de: `Die Länge bleibt: |p|² = x² + y² + z² = ${toText(la)} und |p′|² = ${toText(lb)}${ok ? '' : ' (q ist keine Einheitsquaternion)'}`,
    en: `The length stays: |p|² = x² + y² + z² = ${toText(la)} and |p′|² = ${toText(lb)}${ok ? '' : ' (q is not a unit quaternion)'}`,
  });
}

const HALF_ANGLE = {
  de: 'Halber Winkel: q = rot(n, θ) dreht um θ, enthält aber θ/2, weil p zweimal mit q multipliziert wird (§3.3)',
  en: 'Half angle: q = rot(n, θ) turns by θ but holds θ/2, because p is multiplied by q twice (§3.3)',
};
const AXIS = { de: 'Achse normieren: n̂ = n/|n|', en: 'Normalize the axis: n̂ = n/|n|' };
const ROT_Q = {
  de: 'Einheitsquaternion der Drehung: q = [cos(θ/2), sin(θ/2)·n̂]',
  en: 'The unit quaternion of the rotation: q = [cos(θ/2), sin(θ/2)·n̂]',
};
const REAL_ZERO = {
  de: 'Der Realteil ist wieder 0: das Ergebnis ist wieder ein Punkt',
  en: 'The real part is 0 again: the result is a point again',
};
const REAL_NOT_ZERO = {
  de: 'Der Realteil ist nicht 0: p war kein reiner Vektor',
  en: 'The real part is not 0: p was not a pure vector',
};
