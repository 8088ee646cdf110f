/**
 * Shared test helpers for the quaternion module: close-enough comparisons that print both values,
 * fast-check arbitraries for quaternions, vectors and angles, and a seeded random source.
 */
import fc from 'fast-check';
import { expect } from 'vitest';
import { quat, sameRotation, vec3 } from '../../src/math';
import type { Mat3, Quat, Vec3 } from '../../src/math';

const show = (q: Quat) => `[${q.s}, (${q.x}, ${q.y}, ${q.z})]`;

/** Absolute-or-relative closeness, as the module's `equals`: |a − b| ≤ eps·max(1, |a|, |b|). */
function near(a: number, b: number, eps: number): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Fails unless every component of a and b is within eps (relative for large values). */
export function expectQuatClose(actual: Quat, expected: Quat, eps = 1e-9): void {
  const ok =
    near(actual.s, expected.s, eps) &&
    near(actual.x, expected.x, eps) &&
    near(actual.y, expected.y, eps) &&
    near(actual.z, expected.z, eps);
  expect(ok, `${show(actual)} ≉ ${show(expected)} (eps ${eps})`).toBe(true);
}

/** Fails unless a and b are the same rotation (a ≈ b or a ≈ −b); checked independently of `sameRotation`. */
export function expectSameRotation(actual: Quat, expected: Quat, eps = 1e-9): void {
  const flip = (q: Quat) => quat(-q.s, -q.x, -q.y, -q.z);
  const ok = [expected, flip(expected)].some(
    (e) =>
      near(actual.s, e.s, eps) &&
      near(actual.x, e.x, eps) &&
      near(actual.y, e.y, eps) &&
      near(actual.z, e.z, eps),
  );
  expect(ok, `${show(actual)} is not the rotation ${show(expected)} (eps ${eps})`).toBe(true);
  // and the module's own test agrees
  expect(sameRotation(actual, expected, eps * 10)).toBe(true);
}

export function expectVec3Close(actual: Vec3, expected: Vec3, eps = 1e-9): void {
  const ok =
    near(actual.x, expected.x, eps) && near(actual.y, expected.y, eps) && near(actual.z, expected.z, eps);
  expect(ok, `(${actual.x}, ${actual.y}, ${actual.z}) ≉ (${expected.x}, ${expected.y}, ${expected.z})`).toBe(
    true,
  );
}

export function expectMatClose(actual: readonly number[], expected: readonly number[], eps = 1e-9): void {
  expect(actual.length).toBe(expected.length);
  const ok = actual.every((a, i) => near(a, expected[i]!, eps));
  expect(ok, `[${actual.join(', ')}] ≉ [${expected.join(', ')}]`).toBe(true);
}

export function expectClose(actual: number, expected: number, eps = 1e-9): void {
  expect(near(actual, expected, eps), `${actual} ≉ ${expected} (eps ${eps})`).toBe(true);
}

/** Columns of a row-major 3×3 matrix as vectors (the images of e_x, e_y, e_z). */
export function columns(m: Mat3): [Vec3, Vec3, Vec3] {
  return [vec3(m[0], m[3], m[6]), vec3(m[1], m[4], m[7]), vec3(m[2], m[5], m[8])];
}

/** A finite double in [−max, max] without NaN, for components. */
export const arbComponent = (max = 10) => fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true });

/** Any quaternion with components in [−max, max]. */
export const arbQuat = (max = 10) =>
  fc
    .tuple(arbComponent(max), arbComponent(max), arbComponent(max), arbComponent(max))
    .map(([s, x, y, z]) => quat(s, x, y, z));

/** A quaternion with norm in [0.1, …], safely away from 0 (so inverses are well conditioned). */
export const arbNonZeroQuat = (max = 10) => arbQuat(max).filter((q) => Math.hypot(q.s, q.x, q.y, q.z) > 0.1);

/** A unit quaternion, normalized in the test (not by the module under test). */
export const arbUnitQuat = () =>
  arbNonZeroQuat(1).map((q) => {
    const n = Math.hypot(q.s, q.x, q.y, q.z);
    return quat(q.s / n, q.x / n, q.y / n, q.z / n);
  });

export const arbVec3 = (max = 10) =>
  fc.tuple(arbComponent(max), arbComponent(max), arbComponent(max)).map(([x, y, z]) => vec3(x, y, z));

/** A unit vector, normalized in the test. */
export const arbUnitVec3 = () =>
  arbVec3(1)
    .filter((v) => Math.hypot(v.x, v.y, v.z) > 0.1)
    .map((v) => {
      const n = Math.hypot(v.x, v.y, v.z);
      return vec3(v.x / n, v.y / n, v.z / n);
    });

/** An angle in [−π, π]. */
export const arbAngle = () => fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

/** mulberry32: a small seeded PRNG (Tommy Ettinger's public-domain generator), uniform in [0, 1). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
