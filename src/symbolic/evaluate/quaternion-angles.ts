// The paper's Euler angles of a rotation (§3.4): α, β, γ with matrix(q) = Rx(γ)·Ry(β)·Rz(α)
// (euler-matrix.ts, the same convention as src/math/euler.ts `toPaperEuler`). Multiplying out,
//   M = ( cβ·cα               −cβ·sα               sβ     )
//       ( cγ·sα + sγ·sβ·cα    cγ·cα − sγ·sβ·sα     −sγ·cβ )
//       ( sγ·sα − cγ·sβ·cα    sγ·cα + cγ·sβ·sα     cγ·cβ  )
// so sin β = m₁₃, and for cos β > 0 the angle of (m₁₁, −m₁₂) is α and that of (m₃₃, −m₂₃) is γ.
// At β = ±90° (gimbal lock, paper §4) the first row and the last column vanish but m₁₃ and
//   m₂₁ = sin(α ± γ),  m₂₂ = cos(α ± γ)   (+ for β = 90°, − for β = −90°)
// so only α ± γ is determined; γ = 0 by convention (as toPaperEuler), and α is the angle of (m₂₂, m₂₁).
// Ranges: β ∈ [−90°, 90°], α, γ ∈ (−180°, 180°].
// Exact where the angles are multiples of 15°: the nearest such angles are tried and proved by
// comparing euler(α, β, γ) with M exactly; otherwise each angle is ±arccos(x/√(x² + y²)).
import type { Scalar } from '../../algebra';
import {
  freeSymbols,
  ONE,
  PI,
  arccos,
  div,
  equals,
  isZero,
  mul,
  neg,
  ratio,
  simplifyTrig,
  sub,
  sum,
  toNumber,
} from '../../algebra';
import { eulerMatrix } from './euler-matrix';
import { denestedSqrt } from './denest';
import type { Matrix3 } from './matrix-quaternion';
import type { Span } from '../parse/ast';
import { evalFail } from './eval-error';
import type { Quat4 } from './quaternion-exact';
import { qComponents, qIsZero } from './quaternion-exact';
import { rotationMatrix } from './rotation-matrix';

export type GimbalLock = 'none' | 'plus' | 'minus';

export interface PaperAngles {
  readonly alpha: Scalar;
  readonly beta: Scalar;
  readonly gamma: Scalar;
  /** β = +90° ('plus', α + γ known), −90° ('minus', α − γ known) or neither */
  readonly lock: GimbalLock;
  /**
   * How euler(α, β, γ) = M was checked for the k·15° angles: 'exact', or 'numeric' where M holds
   * trig atoms the algebra cannot reduce (cos²(22.5°) − sin²(22.5°) is cos 45°, which it does not
   * see); 'arccos' when the angles are no multiples of 15° and are given as ±arccos(…) forms.
   */
  readonly check: 'exact' | 'numeric' | 'arccos';
}

const entry = (m: Matrix3, r: number, c: number): Scalar => m[r - 1]![c - 1]!;
const number = (x: Scalar): number => toNumber(x) ?? Number.NaN;

/** k·15° nearest to the angle in radians, in (−180°, 180°]. */
function nearestFifteen(radians: number): Scalar {
  let k = Math.round((radians * 12) / Math.PI);
  if (k <= -12) k += 24;
  return isZero(ratio(k, 1)) ? ratio(0, 1) : mul(ratio(k, 12), PI);
}

/** The angle of the point (x, y) (both not 0), exact: ±arccos(x/√(x² + y²)), the sign of y. */
function exactAngle(y: Scalar, x: Scalar): Scalar {
  const radius = denestedSqrt(simplifyTrig(sum([mul(x, x), mul(y, y)])));
  const angle = arccos(simplifyTrig(div(x, radius)));
  return number(y) < 0 ? neg(angle) : angle;
}

/** The numeric angles (radians) before they are made exact. */
function numericAngles(m: Matrix3, lock: GimbalLock): [number, number, number] {
  const beta =
    lock === 'plus' ? Math.PI / 2 : lock === 'minus' ? -Math.PI / 2 : Math.asin(number(entry(m, 1, 3)));
  if (lock !== 'none') return [Math.atan2(number(entry(m, 2, 1)), number(entry(m, 2, 2))), beta, 0];
  return [
    Math.atan2(-number(entry(m, 1, 2)), number(entry(m, 1, 1))),
    beta,
    Math.atan2(-number(entry(m, 2, 3)), number(entry(m, 3, 3))),
  ];
}

/** How well euler(α, β, γ) matches M: exactly, to rounding (1e-12), or not. */
function matchesMatrix(m: Matrix3, alpha: Scalar, beta: Scalar, gamma: Scalar): 'exact' | 'numeric' | null {
  const differences = eulerMatrix(alpha, beta, gamma).flatMap((row, r) =>
    row.map((x, c) => simplifyTrig(sub(x, m[r]![c]!))),
  );
  if (differences.every(isZero)) return 'exact';
  return differences.every((d) => Math.abs(number(d)) < 1e-12) ? 'numeric' : null;
}

/** α, β, γ of a rotation matrix of numbers (M = matrix(q) of a quaternion q ≠ 0). */
export function paperAngles(m: Matrix3): PaperAngles {
  const sinBeta = simplifyTrig(entry(m, 1, 3));
  const lock: GimbalLock = equals(sinBeta, ONE) ? 'plus' : equals(sinBeta, neg(ONE)) ? 'minus' : 'none';
  const [a, b, g] = numericAngles(m, lock);
  const guess = { alpha: nearestFifteen(a), beta: nearestFifteen(b), gamma: nearestFifteen(g) };
  const check = matchesMatrix(m, guess.alpha, guess.beta, guess.gamma);
  if (check !== null) return { ...guess, lock, check };
  const zero = ratio(0, 1);
  if (lock !== 'none') {
    const beta = mul(ratio(lock === 'plus' ? 1 : -1, 2), PI);
    return { alpha: exactAngle(entry(m, 2, 1), entry(m, 2, 2)), beta, gamma: zero, lock, check: 'arccos' };
  }
  const cosBeta = denestedSqrt(
    simplifyTrig(sum([mul(entry(m, 1, 1), entry(m, 1, 1)), mul(entry(m, 1, 2), entry(m, 1, 2))])),
  );
  return {
    alpha: exactAngle(neg(entry(m, 1, 2)), entry(m, 1, 1)),
    beta: exactAngle(sinBeta, cosBeta),
    gamma: exactAngle(neg(entry(m, 2, 3)), entry(m, 3, 3)),
    lock,
    check: 'arccos',
  };
}

/** M = matrix(q) and its angles, for q ≠ 0 with numeric components; else an error at `span`. */
export function anglesOf(q: Quat4, span: Span): { matrix: Matrix3; angles: PaperAngles } {
  if (qIsZero(q)) throw evalFail('zero-quaternion', span, { op: 'angles' });
  if (qComponents(q).some((c) => freeSymbols(c).size > 0))
    throw evalFail('needs-numbers', span, { op: 'angles' });
  const matrix = rotationMatrix(q);
  return { matrix, angles: paperAngles(matrix) };
}
