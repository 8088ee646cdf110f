// Spherical linear interpolation, exactly (Shoemake 1985), in the parts its derivation shows.
import type { Scalar } from '../../algebra';
import { ONE, arccos, cos, div, isZero, mul, neg, simplifyTrig, sin, sqrt, toNumber } from '../../algebra';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import type { Quat4 } from './quaternion-exact';
import {
  dot4,
  fromParts,
  qConj,
  qIsZero,
  qMap,
  qMul,
  qNeg,
  qNormSq,
  qScale,
  vScale,
  vectorPart,
} from './quaternion-exact';

/** 'short': on the shorter arc, flipping b̂ when â·b̂ < 0; 'long': on the great arc as given. */
export type SlerpArc = 'short' | 'long';

export interface SlerpParts {
  readonly an: Quat4;
  readonly bn: Quat4;
  /** â·b̂ as given */
  readonly dot: Scalar;
  /** the sign of â·b̂: null when free symbols leave it open (then the arc is taken as given) */
  readonly negative: boolean | null;
  /** whether b̂ was replaced by −b̂ (q and −q are the same rotation) */
  readonly flipped: boolean;
  /** b̂ after the flip */
  readonly target: Quat4;
  /** cos Ω = â·(target) */
  readonly cosOmega: Scalar;
  readonly omega: Scalar;
  readonly result: Quat4;
}

function unit(q: Quat4, span: Span): Quat4 {
  if (qIsZero(q)) throw evalFail('zero-quaternion', span, { op: 'slerp' });
  return qScale(q, div(ONE, sqrt(qNormSq(q))));
}

/** Whether an exact number is negative; null when it has free symbols. */
function isNegative(x: Scalar): boolean | null {
  if (isZero(x)) return false;
  const n = toNumber(x);
  return n === null ? null : n < 0;
}

/**
 * slerp(a, b, t) = sin((1 − t)Ω)/sin Ω · â + sin(tΩ)/sin Ω · b̂ with cos Ω = â·b̂, on the normalized
 * inputs. On the shorter arc b̂ is replaced by −b̂ when â·b̂ < 0 (the same rotation, nearer), as
 * three.js, gl-matrix and src/math do; equal or opposite inputs give â. Computed in the equal form
 * â·(â*·b̂)^t = â·(cos tΩ + n̂ sin tΩ), where â*·b̂ = cos Ω + n̂ sin Ω: the weights are then never
 * formed, so slerp(1, rot(k, 90°), 1/2) comes out as cos 22.5° + sin 22.5°·k rather than
 * (1 + √2)·sin 22.5° + sin 22.5°·k.
 */
export function slerpParts(a: Quat4, b: Quat4, t: Scalar, span: Span, arc: SlerpArc): SlerpParts {
  const an = unit(a, span);
  const bn = unit(b, span);
  const dot = dot4(an, bn);
  const negative = isNegative(dot);
  const flipped = arc === 'short' && negative === true;
  const target = flipped ? qNeg(bn) : bn;
  const cosOmega = flipped ? neg(dot) : dot;
  const omega = arccos(cosOmega);
  const sinOmega = sin(omega);
  const parts = { an, bn, dot, negative, flipped, target, cosOmega, omega };
  if (isZero(sinOmega)) {
    // Ω = 0: â and the target are the same point; Ω = π (only on the long arc): no unique great arc
    if (!isZero(omega)) throw evalFail('slerp-opposite', span);
    return { ...parts, result: an };
  }
  const axis = vScale(vectorPart(qMul(qConj(an), target)), div(ONE, sinOmega));
  const tOmega = mul(t, omega);
  const result = qMap(qMul(an, fromParts(cos(tOmega), vScale(axis, sin(tOmega)))), simplifyTrig);
  return { ...parts, result };
}
