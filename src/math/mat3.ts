/**
 * 3×3 and 4×4 matrices as readonly tuples in ROW-MAJOR order:
 * `Mat3` = [m00, m01, m02, m10, m11, m12, m20, m21, m22], entry (row r, column c) at index 3r + c;
 * `Mat4` likewise with index 4r + c. This is the order in which matrices are written on paper and
 * the argument order of three.js `Matrix4.set(...)` (three stores `elements` column-major inside).
 * Matrices act on column vectors: v' = M·v.
 */
import { vec3 } from './vec3';
import type { Vec3 } from './vec3';

/** 3×3 matrix, row-major: entry (r, c) is at index 3r + c. */
export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];

/** 4×4 matrix, row-major: entry (r, c) is at index 4r + c. */
// prettier-ignore
export type Mat4 = readonly [
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
];

/**
 * Matrices the `…To` functions write into: mutable tuples of the same layout, so one is a Mat3 or
 * Mat4 wherever a matrix is read. Plain arrays of doubles rather than Float32Array: no rounding to
 * single precision, and the engine stores them unboxed all the same.
 */
export type MutableMat3 = [number, number, number, number, number, number, number, number, number];
// prettier-ignore
export type MutableMat4 = [
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
];

/** A new 3×3 identity matrix to write into. */
export function createMat3(): MutableMat3 {
  return [1, 0, 0, 0, 1, 0, 0, 0, 1];
}

/** A new 4×4 identity matrix to write into. */
export function createMat4(): MutableMat4 {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** Coordinate axes by name, as in the Euler sequences ('X' = 0, 'Y' = 1, 'Z' = 2). */
export type AxisName = 'X' | 'Y' | 'Z';

/** The 3×3 identity matrix. */
export const IDENTITY_MAT3: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** Entry (r, c) of a row-major 3×3 matrix (r, c ∈ {0, 1, 2}). */
export function entry3(m: Mat3, r: number, c: number): number {
  return m[3 * r + c] as number;
}

/** Product a·b of 3×3 matrices: (ab)ᵣ꜀ = Σₖ aᵣₖ·bₖ꜀. */
export function mulMat3(a: Mat3, b: Mat3): Mat3 {
  // indexed reads, not array destructuring (which goes through the iterator protocol)
  // prettier-ignore
  const a0 = a[0], a1 = a[1], a2 = a[2], a3 = a[3], a4 = a[4], a5 = a[5], a6 = a[6], a7 = a[7], a8 = a[8];
  // prettier-ignore
  const b0 = b[0], b1 = b[1], b2 = b[2], b3 = b[3], b4 = b[4], b5 = b[5], b6 = b[6], b7 = b[7], b8 = b[8];
  return [
    a0 * b0 + a1 * b3 + a2 * b6,
    a0 * b1 + a1 * b4 + a2 * b7,
    a0 * b2 + a1 * b5 + a2 * b8,
    a3 * b0 + a4 * b3 + a5 * b6,
    a3 * b1 + a4 * b4 + a5 * b7,
    a3 * b2 + a4 * b5 + a5 * b8,
    a6 * b0 + a7 * b3 + a8 * b6,
    a6 * b1 + a7 * b4 + a8 * b7,
    a6 * b2 + a7 * b5 + a8 * b8,
  ];
}

/** Transpose Mᵀ (for a rotation matrix this is its inverse). */
export function transposeMat3(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** Determinant by the rule of Sarrus: +1 for a rotation, −1 for a reflection. */
export function detMat3(m: Mat3): number {
  return (
    m[0] * (m[4] * m[8] - m[5] * m[7]) -
    m[1] * (m[3] * m[8] - m[5] * m[6]) +
    m[2] * (m[3] * m[7] - m[4] * m[6])
  );
}

/** M·v for a column vector v. */
export function mulMat3Vec3(m: Mat3, v: Vec3): Vec3 {
  return vec3(
    m[0] * v.x + m[1] * v.y + m[2] * v.z,
    m[3] * v.x + m[4] * v.y + m[5] * v.z,
    m[6] * v.x + m[7] * v.y + m[8] * v.z,
  );
}

/**
 * Largest deviation max |(MᵀM − I)ᵣ꜀| of M from orthonormality (0 for an exact rotation or
 * reflection); NaN entries give NaN. Written out (6 dot products of columns) because `fromMat3` runs it
 * on every call.
 */
export function orthonormalityError(m: Mat3): number {
  // prettier-ignore
  const a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6], h = m[7], i = m[8];
  // (MᵀM)ᵣ꜀ = column r · column c; columns are (a, d, g), (b, e, h), (c, f, i)
  const e00 = Math.abs(a * a + d * d + g * g - 1);
  const e11 = Math.abs(b * b + e * e + h * h - 1);
  const e22 = Math.abs(c * c + f * f + i * i - 1);
  const e01 = Math.abs(a * b + d * e + g * h);
  const e02 = Math.abs(a * c + d * f + g * i);
  const e12 = Math.abs(b * c + e * f + h * i);
  return Math.max(e00, e11, e22, e01, e02, e12);
}

/** True when MᵀM = I within `tolerance` per entry (rotations and reflections both pass; see `detMat3`). */
export function isOrthonormal(m: Mat3, tolerance = 1e-9): boolean {
  return orthonormalityError(m) <= tolerance;
}

/**
 * Elementary rotation by `angle` (radians, counter-clockwise looking down the axis towards the
 * origin, right-hand rule) about a coordinate axis, as in the paper's M = Rx(γ)·Ry(β)·Rz(α) (§3.4):
 * Rx(θ) = [[1,0,0],[0,c,−s],[0,s,c]], Ry(θ) = [[c,0,s],[0,1,0],[−s,0,c]], Rz(θ) = [[c,−s,0],[s,c,0],[0,0,1]].
 */
export function axisRotationMat3(axis: AxisName, angle: number): Mat3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  switch (axis) {
    case 'X':
      return [1, 0, 0, 0, c, -s, 0, s, c];
    case 'Y':
      return [c, 0, s, 0, 1, 0, -s, 0, c];
    case 'Z':
      return [c, -s, 0, s, c, 0, 0, 0, 1];
  }
}

/** Embeds a 3×3 matrix as the upper-left block of a 4×4 affine matrix (no translation, last row 0 0 0 1). */
export function mat4FromMat3(m: Mat3): Mat4 {
  return [m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1];
}

/** The upper-left 3×3 block of a 4×4 matrix (the rotation/scale part of an affine transform). */
export function mat3FromMat4(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/** Product a·b of 4×4 matrices. */
export function mulMat4(a: Mat4, b: Mat4): Mat4 {
  const out: number[] = new Array<number>(16);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      out[4 * r + c] =
        a[4 * r]! * b[c]! +
        a[4 * r + 1]! * b[4 + c]! +
        a[4 * r + 2]! * b[8 + c]! +
        a[4 * r + 3]! * b[12 + c]!;
    }
  }
  return out as unknown as Mat4;
}

/** Transpose of a 4×4 matrix (turns row-major into column-major and back). */
export function transposeMat4(m: Mat4): Mat4 {
  return [
    m[0],
    m[4],
    m[8],
    m[12],
    m[1],
    m[5],
    m[9],
    m[13],
    m[2],
    m[6],
    m[10],
    m[14],
    m[3],
    m[7],
    m[11],
    m[15],
  ];
}
