/**
 * Quaternion ↔ rotation matrix (paper §3.4). Matrices are row-major and act on column vectors
 * (see `mat3.ts`), so toMat3(q)·v = q·v·q⁻¹ and toMat3(q₂·q₁) = toMat3(q₂)·toMat3(q₁).
 */
import { createQuat, normalize } from './quat';
import type { MutableQuat, Quat } from './quat';
import { createMat3, createMat4, detMat3, mat3FromMat4, orthonormalityError } from './mat3';
import type { Mat3, Mat4, MutableMat3, MutableMat4 } from './mat3';

/**
 * Rotation matrix of q·p·q⁻¹ for q = [s, (x, y, z)] (Shoemake 1985; Dam et al. 1998, §4.3):
 *
 *     | 1 − 2(y² + z²)   2(xy − sz)       2(xz + sy)     |
 *     | 2(xy + sz)       1 − 2(x² + z²)   2(yz − sx)     |
 *     | 2(xz − sy)       2(yz + sx)       1 − 2(x² + y²) |
 *
 * The paper (§3.4) prints `s(xz − sy)` in row 1, column 3; the right entry is 2(xz + sy)
 * (the rotation matrix is R = I + 2s[u]× + 2[u]×², and its (1,3) entry is 2(xz + sy)).
 * Every other printed entry is right. Any non-zero q works: 2 is replaced by 2/|q|².
 * @throws Error for the zero quaternion.
 */
export function toMat3(q: Quat): Mat3 {
  return toMat3To(createMat3(), q);
}

/** {@link toMat3} written into `out` (returned). @throws Error for the zero quaternion. */
export function toMat3To(out: MutableMat3, q: Quat): MutableMat3 {
  writeRotation(out, q, 3);
  return out;
}

/**
 * 4×4 homogeneous rotation matrix (row-major, no translation): the entries of {@link toMat3} in the
 * upper-left block, last row and column (0, 0, 0, 1).
 * @throws Error for the zero quaternion.
 */
export function toMat4(q: Quat): Mat4 {
  return toMat4To(createMat4(), q);
}

/** {@link toMat4} written into `out` (returned). @throws Error for the zero quaternion. */
export function toMat4To(out: MutableMat4, q: Quat): MutableMat4 {
  writeRotation(out, q, 4);
  out[3] = 0;
  out[7] = 0;
  out[11] = 0;
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/**
 * The rotation matrix of q (the formula above) into the upper-left 3×3 block of a row-major matrix
 * whose rows are `stride` entries apart (3 for a Mat3, 4 for a Mat4), so both share one formula.
 */
function writeRotation(out: number[], q: Quat, stride: 3 | 4): void {
  const s = q.s,
    x = q.x,
    y = q.y,
    z = q.z;
  const n2 = s * s + x * x + y * y + z * z;
  if (n2 === 0) throw new Error('the zero quaternion is not a rotation');
  const k = 2 / n2;
  const r1 = stride,
    r2 = 2 * stride;
  out[0] = 1 - k * (y * y + z * z);
  out[1] = k * (x * y - s * z);
  out[2] = k * (x * z + s * y);
  out[r1] = k * (x * y + s * z);
  out[r1 + 1] = 1 - k * (x * x + z * z);
  out[r1 + 2] = k * (y * z - s * x);
  out[r2] = k * (x * z - s * y);
  out[r2 + 1] = k * (y * z + s * x);
  out[r2 + 2] = 1 - k * (x * x + y * y);
}

/** Why a matrix is not accepted as a rotation. */
export type NotRotationReason = 'not-orthonormal' | 'reflection';

/** Result of {@link fromMat3}: the quaternion, or why the matrix is not a rotation. */
export type FromMatrixResult =
  | { readonly ok: true; readonly quat: Quat }
  | {
      readonly ok: false;
      readonly reason: NotRotationReason;
      /** max |(MᵀM − I)ᵣ꜀|, how far M is from orthonormal. */
      readonly orthonormalityError: number;
      /** det M: +1 for a rotation, −1 for a reflection. */
      readonly det: number;
    };

/** Default tolerance of {@link fromMat3}: max deviation of MᵀM from I per entry. */
export const DEFAULT_MATRIX_TOLERANCE = 1e-6;

/**
 * Unit quaternion of a rotation matrix by Shepperd's method (Shepperd 1978, "Quaternion from
 * rotation matrix", J. Guidance and Control 1(3)): of the four candidates
 * 4s² = 1 + tr, 4x² = 1 + m00 − m11 − m22, 4y² = 1 − m00 + m11 − m22, 4z² = 1 − m00 − m11 + m22
 * it takes one that is at least 1: 4s² = 1 + tr when tr > 0, else the one of the largest diagonal
 * entry m_ii (then 1 + 2m_ii − tr ≥ 1 − tr/3 ≥ 1, as m_ii ≥ tr/3); it is the rule of three.js and
 * needs one comparison where the largest of the four needs three. So the square root is at least
 * 1/2 and the divisions below are never by a small number, whatever the trace (also for 180°
 * turns, where tr = −1 and s = 0). The other three
 * components come from the off-diagonal sums and differences:
 * 4sx = m21 − m12, 4sy = m02 − m20, 4sz = m10 − m01, 4xy = m01 + m10, 4xz = m02 + m20, 4yz = m12 + m21.
 * The result is normalized and has s ≥ 0 (q and −q are the same rotation).
 *
 * The input is checked first: a matrix with max |(MᵀM − I)ᵣ꜀| > tolerance is reported as
 * 'not-orthonormal', one with det < 0 as 'reflection'; neither is silently turned into a rotation.
 * @example fromMat3([0, -1, 0, 1, 0, 0, 0, 0, 1]) // { ok: true, quat: [√2/2, (0, 0, √2/2)] }
 */
export function fromMat3(m: Mat3, tolerance: number = DEFAULT_MATRIX_TOLERANCE): FromMatrixResult {
  const error = orthonormalityError(m);
  if (!(error <= tolerance))
    return { ok: false, reason: 'not-orthonormal', orthonormalityError: error, det: detMat3(m) };
  const det = detMat3(m);
  if (det < 0) return { ok: false, reason: 'reflection', orthonormalityError: error, det };
  // Normalized: M is orthonormal only within the tolerance, so Shepperd's q is unit only within it.
  return { ok: true, quat: normalize(fromMat3To(createQuat(), m)) };
}

/**
 * The quaternion of a rotation matrix written into `out` (returned), by Shepperd's method as in
 * {@link fromMat3} (s ≥ 0) but WITHOUT its checks and its final normalization: m must be a rotation
 * to rounding (per-frame code that built m itself), then q is unit to rounding. A matrix that is
 * not a rotation gives some quaternion, not an error.
 *
 * Shepperd's candidates 4s², 4x², 4y², 4z² and the sums 4sx, …, 4yz (see {@link fromMat3}) are the
 * entries of the symmetric matrix 4·q·qᵀ (rows and columns s, x, y, z), whose row c is 4c·q.
 * The branches only pick the row of the chosen component c and its diagonal entry d = 4c²; one tail
 * divides the row by 4c (c = ±√d/2). So the function is 348 bytes of V8 bytecode (Node 20 and
 * Chromium 156 alike), under V8's limit for inlining into a caller (460,
 * `--max-inlined-bytecode-size`). The earlier form, with a root in each branch, was 544: every call
 * was a real call, which is why it was no faster than three.js's `setFromRotationMatrix` (also over
 * the limit); with the limit raised, both forms take the same time.
 * The other three components are bit for bit those of the earlier form; c itself, d·(±0.5/√d)
 * instead of ±√d/2, is within 2 ulp of 1 of it (tests/math/fast-formulas.test.ts).
 */
export function fromMat3To(out: MutableQuat, m: Mat3): MutableQuat {
  // indexed reads, not array destructuring (which goes through the iterator protocol)
  // prettier-ignore
  const m00 = m[0], m01 = m[1], m02 = m[2], m10 = m[3], m11 = m[4], m12 = m[5], m20 = m[6], m21 = m[7], m22 = m[8];
  const trace = m00 + m11 + m22;
  // d = 4c² and the row (rs, rx, ry, rz) = 4c·(s, x, y, z) of the component c that Shepperd picks
  let d: number, rs: number, rx: number, ry: number, rz: number;
  if (trace > 0) {
    d = 1 + trace;
    rs = d;
    rx = m21 - m12;
    ry = m02 - m20;
    rz = m10 - m01;
  } else if (m00 >= m11 && m00 >= m22) {
    d = 1 + m00 - m11 - m22;
    rs = m21 - m12;
    rx = d;
    ry = m01 + m10;
    rz = m02 + m20;
  } else if (m11 >= m22) {
    d = 1 - m00 + m11 - m22;
    rs = m02 - m20;
    rx = m01 + m10;
    ry = d;
    rz = m12 + m21;
  } else {
    d = 1 - m00 - m11 + m22;
    rs = m10 - m01;
    rx = m02 + m20;
    ry = m12 + m21;
    rz = d;
  }
  // k = 1/(4c). q and −q are the same rotation: s ≥ 0, so c, and with it k, takes the sign of
  // rs = 4sc (rs = d > 0 where c = s); then s = rs·k ≥ 0 and the other components follow. One
  // choice of a constant for all four cases, no sign fix of four components at the end.
  const k = (rs < 0 ? -0.5 : 0.5) / Math.sqrt(d);
  out.s = rs * k;
  out.x = rx * k;
  out.y = ry * k;
  out.z = rz * k;
  return out;
}

/** {@link fromMat3} applied to the upper-left 3×3 block of a 4×4 matrix (the translation is ignored). */
export function fromMat4(m: Mat4, tolerance: number = DEFAULT_MATRIX_TOLERANCE): FromMatrixResult {
  return fromMat3(mat3FromMat4(m), tolerance);
}
