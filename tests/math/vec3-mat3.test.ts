import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY_MAT3,
  addVec3,
  axisRotationMat3,
  cross,
  detMat3,
  dotVec3,
  entry3,
  equalsVec3,
  isOrthonormal,
  lengthVec3,
  mat3FromMat4,
  mat4FromMat3,
  mulMat3,
  mulMat3Vec3,
  mulMat4,
  normalizeVec3,
  orthonormalityError,
  scaleVec3,
  subVec3,
  transposeMat3,
  transposeMat4,
  vec3,
} from '../../src/math';
import type { Mat3, Mat4 } from '../../src/math';
import { arbAngle, arbVec3, expectClose, expectMatClose, expectVec3Close } from './helpers';

describe('vec3 (hand-computed)', () => {
  it.each([
    ['x × y = z', cross(vec3(1, 0, 0), vec3(0, 1, 0)), vec3(0, 0, 1)],
    ['y × z = x', cross(vec3(0, 1, 0), vec3(0, 0, 1)), vec3(1, 0, 0)],
    ['z × x = y', cross(vec3(0, 0, 1), vec3(1, 0, 0)), vec3(0, 1, 0)],
    ['(1,2,3) × (4,5,6) = (−3, 6, −3)', cross(vec3(1, 2, 3), vec3(4, 5, 6)), vec3(-3, 6, -3)],
    ['add', addVec3(vec3(1, 2, 3), vec3(4, 5, 6)), vec3(5, 7, 9)],
    ['sub', subVec3(vec3(1, 2, 3), vec3(4, 5, 6)), vec3(-3, -3, -3)],
    ['scale', scaleVec3(vec3(1, -2, 3), -2), vec3(-2, 4, -6)],
    ['normalize (3, 0, 4)', normalizeVec3(vec3(3, 0, 4)), vec3(0.6, 0, 0.8)],
  ])('%s', (_name, actual, expected) => {
    expectVec3Close(actual, expected, 1e-15);
  });

  it('dot, length, equality, zero vector', () => {
    expect(dotVec3(vec3(1, 2, 3), vec3(4, 5, 6))).toBe(32);
    expect(lengthVec3(vec3(2, 3, 6))).toBe(7);
    expect(equalsVec3(vec3(1, 2, 3), vec3(1, 2, 3 + 1e-12))).toBe(true);
    expect(equalsVec3(vec3(1, 2, 3), vec3(1, 2, 3.001))).toBe(false);
    expect(() => normalizeVec3(vec3(0, 0, 0))).toThrow(/zero vector/);
  });

  it('a × b is orthogonal to a and b', () => {
    fc.assert(
      fc.property(arbVec3(), arbVec3(), (a, b) => {
        const c = cross(a, b);
        expectClose(dotVec3(c, a), 0, 1e-11);
        expectClose(dotVec3(c, b), 0, 1e-11);
      }),
    );
  });
});

describe('mat3 / mat4 (hand-computed)', () => {
  const A: Mat3 = [1, 2, 3, 4, 5, 6, 7, 8, 10];
  const B: Mat3 = [0, 1, 0, 0, 0, 1, 1, 0, 0];

  it('product, transpose, determinant, entries', () => {
    // rows of A times columns of B (B permutes columns: (AB)ᵣ꜀ = A(r, c−1 mod 3))
    expect(mulMat3(A, B)).toEqual([3, 1, 2, 6, 4, 5, 10, 7, 8]);
    expect(transposeMat3(A)).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 10]);
    expect(detMat3(A)).toBe(-3); // 1(50−48) − 2(40−42) + 3(32−35) = 2 + 4 − 9
    expect(detMat3(B)).toBe(1);
    expect(entry3(A, 2, 1)).toBe(8);
    expect(mulMat3Vec3(A, vec3(1, 0, -1))).toEqual(vec3(-2, -2, -3));
  });

  it('elementary rotations turn counter-clockwise (right-hand rule)', () => {
    const q = Math.PI / 2;
    expectVec3Close(mulMat3Vec3(axisRotationMat3('Z', q), vec3(1, 0, 0)), vec3(0, 1, 0), 1e-15);
    expectVec3Close(mulMat3Vec3(axisRotationMat3('X', q), vec3(0, 1, 0)), vec3(0, 0, 1), 1e-15);
    expectVec3Close(mulMat3Vec3(axisRotationMat3('Y', q), vec3(0, 0, 1)), vec3(1, 0, 0), 1e-15);
  });

  it('elementary rotations are orthonormal with det 1; a shear is not orthonormal', () => {
    fc.assert(
      fc.property(fc.constantFrom('X', 'Y', 'Z' as const), arbAngle(), (axis, angle) => {
        const m = axisRotationMat3(axis, angle);
        expect(isOrthonormal(m)).toBe(true);
        expectClose(detMat3(m), 1, 1e-15);
        expectMatClose(mulMat3(m, transposeMat3(m)), IDENTITY_MAT3, 1e-15);
      }),
    );
    expect(orthonormalityError([1, 0.5, 0, 0, 1, 0, 0, 0, 1])).toBe(0.5);
    expect(isOrthonormal([1, 0.5, 0, 0, 1, 0, 0, 0, 1])).toBe(false);
  });

  it('4×4 helpers: embedding, extraction, product, transpose', () => {
    const m4 = mat4FromMat3(A);
    expect(m4).toEqual([1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 10, 0, 0, 0, 0, 1]);
    expect(mat3FromMat4(m4)).toEqual(A);
    expect(mulMat4(m4, mat4FromMat3(B))).toEqual(mat4FromMat3(mulMat3(A, B)));
    const t: Mat4 = [1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]; // translation (5, 6, 7)
    expect(transposeMat4(t)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]);
    expect(mulMat4(t, t)).toEqual([1, 0, 0, 10, 0, 1, 0, 12, 0, 0, 1, 14, 0, 0, 0, 1]);
  });
});
