// The functions of the language (ast.ts FUNCTION_ARITY), on evaluated arguments. Each formula cites
// where it comes from; every type rule that fails is an EvalFailure at the argument's span.
import type { Scalar } from '../../algebra';
import {
  ONE,
  ZERO,
  arccos,
  cos,
  div,
  exp,
  int,
  isZero,
  ln,
  mul,
  simplifyTrig,
  sin,
  sqrt,
  sum,
  tan,
} from '../../algebra';
import type { CallNode, Span } from '../parse/ast';
import { evalFail } from './eval-error';
import { eulerMatrix } from './euler-matrix';
import type { Quat4, Vec3 } from './quaternion-exact';
import {
  fromParts,
  qConj,
  qIsZero,
  qMap,
  qMul,
  qNormSq,
  qScale,
  quat4,
  vDot,
  vScale,
  vCross,
  vectorPart,
} from './quaternion-exact';
import { rotationMatrix } from './rotation-matrix';
import type { Value } from './value';
import { matrixValue, scalarValue, vectorValue } from './value';
import {
  conjValue,
  fromQuat,
  invValue,
  normValue,
  normalizeValue,
  requireQuat,
  requireScalar,
  requireVector,
} from './value-ops';

/** n̂ = a/|a| for a nonzero axis a. */
export function unitAxis(axis: Vec3, span: Span): Vec3 {
  const lengthSq = vDot(axis, axis);
  if (isZero(lengthSq)) throw evalFail('zero-axis', span);
  const length = sqrt(lengthSq);
  return [div(axis[0], length), div(axis[1], length), div(axis[2], length)];
}

/** rot(axis, θ) = [cos(θ/2), sin(θ/2)·n̂] (paper §3.3: the angle is halved). */
export function rotationQuaternion(axis: Vec3, angle: Scalar, span: Span): Quat4 {
  const n = unitAxis(axis, span);
  const half = div(angle, int(2));
  return fromParts(cos(half), vScale(n, sin(half)));
}

/** Polar form q = ‖q‖(cos θ + n̂ sin θ) (§3.1, corrected): θ = arccos(s/‖q‖) ∈ [0, π], n̂ = v/|v|. */
export interface PolarParts {
  readonly norm: Scalar;
  readonly angle: Scalar;
  /** null when v = 0 (any axis will do) */
  readonly axis: Vec3 | null;
}

export function polarParts(q: Quat4, span: Span): PolarParts {
  if (qIsZero(q)) throw evalFail('zero-quaternion', span, { op: 'polar' });
  const norm = sqrt(qNormSq(q));
  const angle = arccos(div(q.s, norm));
  const v = vectorPart(q);
  const vSq = vDot(v, v);
  if (isZero(vSq)) return { norm, angle, axis: null };
  const length = sqrt(vSq);
  return { norm, angle, axis: [div(v[0], length), div(v[1], length), div(v[2], length)] };
}

/** exp q = eˢ·[cos|v|, sin|v|·v/|v|] (the series of e^q, with v² = −|v|²). */
export function quaternionExp(q: Quat4): Quat4 {
  const es = exp(q.s);
  const v = vectorPart(q);
  const vSq = vDot(v, v);
  if (isZero(vSq)) return quat4(es, ZERO, ZERO, ZERO);
  const length = sqrt(vSq);
  return qScale(fromParts(cos(length), vScale(v, div(sin(length), length))), es);
}

/** log q = [ln‖q‖, arccos(s/‖q‖)·v/|v|], the inverse of exp on angles in [0, π]. */
export function quaternionLog(q: Quat4, span: Span): Quat4 {
  if (qIsZero(q)) throw evalFail('log-undefined', span);
  const { norm, angle, axis } = polarParts(q, span);
  if (axis === null) {
    if (!isZero(angle)) throw evalFail('log-undefined', span); // a negative real: the axis is not determined
    return quat4(ln(norm), ZERO, ZERO, ZERO);
  }
  return fromParts(ln(norm), vScale(axis, angle));
}

/**
 * slerp(a, b, t) = sin((1 − t)Ω)/sin Ω · â + sin(tΩ)/sin Ω · b̂ with cos Ω = â·b̂ (Shoemake 1985),
 * on the normalized inputs, along the great arc between them as given (no sign flip). Computed in
 * the equal form â·(â*·b̂)^t = â·(cos tΩ + n̂ sin tΩ), where â*·b̂ = cos Ω + n̂ sin Ω (its real part is
 * â·b̂): the weights sin((1 − t)Ω)/sin Ω are then never formed, so slerp(1, rot(k, 90°), 1/2) comes
 * out as cos 22.5° + sin 22.5°·k rather than (1 + √2)·sin 22.5° + sin 22.5°·k.
 */
export function quaternionSlerp(a: Quat4, b: Quat4, t: Scalar, span: Span): Quat4 {
  if (qIsZero(a) || qIsZero(b)) throw evalFail('zero-quaternion', span, { op: 'slerp' });
  const an = qScale(a, div(ONE, sqrt(qNormSq(a))));
  const bn = qScale(b, div(ONE, sqrt(qNormSq(b))));
  const cosOmega = dot4(an, bn);
  const omega = arccos(cosOmega);
  const sinOmega = sin(omega);
  if (isZero(sinOmega)) {
    if (isZero(omega)) return an;
    throw evalFail('slerp-opposite', span);
  }
  const axis = vScale(vectorPart(qMul(qConj(an), bn)), div(ONE, sinOmega));
  const tOmega = mul(t, omega);
  return qMap(qMul(an, fromParts(cos(tOmega), vScale(axis, sin(tOmega)))), simplifyTrig);
}

/** The 4D dot product a·b = s s' + x x' + y y' + z z'. */
export function dot4(a: Quat4, b: Quat4): Scalar {
  return sum([mul(a.s, b.s), mul(a.x, b.x), mul(a.y, b.y), mul(a.z, b.z)]);
}

/** Applies a function of the language to its evaluated arguments. */
export function applyFunction(node: CallNode, args: readonly Value[]): Value {
  const arg = (n: number): Value => args[n]!;
  const span = (n: number): Span => node.args[n] ?? node;
  const scalarArg = (n: number): Scalar => requireScalar(arg(n), span(n), node.name);
  switch (node.name) {
    case 'conj':
      return conjValue(arg(0), span(0));
    case 'inv':
      return invValue(arg(0), node);
    case 'norm':
      return scalarValue(normValue(arg(0), span(0)));
    case 'normalize':
      return normalizeValue(arg(0), node);
    case 'sqrt':
      return scalarValue(sqrt(scalarArg(0)));
    case 'cos':
      return scalarValue(cos(scalarArg(0)));
    case 'sin':
      return scalarValue(sin(scalarArg(0)));
    case 'tan':
      return scalarValue(tan(scalarArg(0)));
    case 'arccos':
      return scalarValue(arccos(scalarArg(0)));
    case 'rot':
      return fromQuat(rotationQuaternion(requireVector(arg(0), span(0), 'rot'), scalarArg(1), span(0)));
    case 'slerp':
      return fromQuat(
        quaternionSlerp(
          requireQuat(arg(0), span(0), 'slerp'),
          requireQuat(arg(1), span(1), 'slerp'),
          scalarArg(2),
          node,
        ),
      );
    case 'exp': {
      const v = arg(0);
      if (v.kind === 'scalar') return scalarValue(exp(v.value));
      return fromQuat(quaternionExp(requireQuat(v, span(0), 'exp')));
    }
    case 'log': {
      const v = arg(0);
      if (v.kind === 'scalar') return scalarValue(ln(v.value));
      return fromQuat(quaternionLog(requireQuat(v, span(0), 'log'), node));
    }
    case 'matrix': {
      const q = requireQuat(arg(0), span(0), 'matrix');
      if (qIsZero(q)) throw evalFail('inverse-of-zero', node);
      return matrixValue(rotationMatrix(q));
    }
    case 'polar':
      return fromQuat(requireQuat(arg(0), span(0), 'polar'));
    case 'euler':
      return matrixValue(eulerMatrix(scalarArg(0), scalarArg(1), scalarArg(2)));
    case 'dot': {
      const a = arg(0);
      const b = arg(1);
      if (a.kind === 'quaternion' || b.kind === 'quaternion')
        return scalarValue(dot4(requireQuat(a, span(0), 'dot'), requireQuat(b, span(1), 'dot')));
      return scalarValue(vDot(requireVector(a, span(0), 'dot'), requireVector(b, span(1), 'dot')));
    }
    case 'cross': {
      const [x, y, z] = vCross(
        requireVector(arg(0), span(0), 'cross'),
        requireVector(arg(1), span(1), 'cross'),
      );
      return vectorValue(x, y, z);
    }
    case 'axis': {
      const q = requireQuat(arg(0), span(0), 'axis');
      const v = vectorPart(q);
      if (isZero(vDot(v, v))) throw evalFail('zero-quaternion', node, { op: 'axis' });
      const [x, y, z] = unitAxis(v, node);
      return vectorValue(x, y, z);
    }
    case 'angle': {
      // the rotation angle of q·p·q⁻¹: 2θ for q = ‖q‖[cos θ, n̂ sin θ]
      const q = requireQuat(arg(0), span(0), 'angle');
      return scalarValue(mul(int(2), polarParts(q, node).angle));
    }
  }
}
