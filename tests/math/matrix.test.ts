import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  detMat3,
  eulerToMat3,
  fromAxisAngle,
  fromMat3,
  fromMat4,
  isOrthonormal,
  mat4FromMat3,
  mul,
  mulMat3,
  orthonormalityError,
  quat,
  rotateVector,
  toMat3,
  toMat4,
  transposeMat3,
  vec3,
} from '../../src/math';
import type { FromMatrixResult, Mat3, Quat } from '../../src/math';
import {
  arbAngle,
  arbNonZeroQuat,
  arbUnitQuat,
  arbUnitVec3,
  columns,
  expectClose,
  expectMatClose,
  expectQuatClose,
  expectSameRotation,
  expectVec3Close,
} from './helpers';

const H = Math.SQRT1_2;

/** The matrix exactly as the paper prints it in §3.4, entry (1,3) included. */
function paperPrintedMatrix({ s, x, y, z }: Quat): Mat3 {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - s * z), s * (x * z - s * y),
    2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x),
    2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y),
  ]; // prettier-ignore
}

function quatOf(result: FromMatrixResult): Quat {
  if (!result.ok) throw new Error(`expected a rotation, got ${result.reason}`);
  return result.quat;
}

describe('§3.4 rotation matrix (hand-computed cases)', () => {
  const cases: [string, Quat, Mat3][] = [
    ['identity', quat(1, 0, 0, 0), [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['90° about z: x → y, y → −x', quat(H, 0, 0, H), [0, -1, 0, 1, 0, 0, 0, 0, 1]],
    ['180° about x (q = i)', quat(0, 1, 0, 0), [1, 0, 0, 0, -1, 0, 0, 0, -1]],
    ['120° about (1,1,1): x → y → z → x', quat(0.5, 0.5, 0.5, 0.5), [0, 0, 1, 1, 0, 0, 0, 1, 0]],
    ['180° about (1,1,0)/√2: R = 2nnᵀ − I', quat(0, H, H, 0), [0, 1, 0, 1, 0, 0, 0, 0, -1]],
  ];
  it.each(cases)('%s', (_name, q, expected) => {
    expectMatClose(toMat3(q), expected, 1e-15);
  });

  it('the paper’s entry (1,3) s(xz − sy) is wrong: for 120° about (1,1,1) it gives 0 where the turn needs 1', () => {
    const q = quat(0.5, 0.5, 0.5, 0.5);
    expect(paperPrintedMatrix(q)[2]).toBe(0);
    expect(toMat3(q)[2]).toBeCloseTo(1, 15);
    expectVec3Close(rotateVector(q, vec3(0, 0, 1)), vec3(1, 0, 0), 1e-15); // z → x: column 3 is (1, 0, 0)
  });

  it('every other entry the paper prints is right (random unit q)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const printed = paperPrintedMatrix(q);
        const ours = toMat3(q);
        for (let e = 0; e < 9; e++) if (e !== 2) expectClose(printed[e]!, ours[e]!, 1e-14);
        expectClose(ours[2], 2 * (q.x * q.z + q.s * q.y), 1e-14);
      }),
    );
  });

  it('toMat3 columns are the images of the basis vectors under q·p·q⁻¹', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        const [cx, cy, cz] = columns(toMat3(q));
        expectVec3Close(cx, rotateVector(q, vec3(1, 0, 0)), 1e-12);
        expectVec3Close(cy, rotateVector(q, vec3(0, 1, 0)), 1e-12);
        expectVec3Close(cz, rotateVector(q, vec3(0, 0, 1)), 1e-12);
      }),
    );
  });

  it('is orthonormal with det +1 for any non-zero q', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        const m = toMat3(q);
        expect(orthonormalityError(m)).toBeLessThan(1e-13);
        expectMatClose(mulMat3(transposeMat3(m), m), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-13);
        expectClose(detMat3(m), 1, 1e-13);
      }),
    );
  });

  it('toMat3(q₂·q₁) = toMat3(q₂)·toMat3(q₁) (the paper states R = R₁·R₂, which holds only for row vectors)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), (q1, q2) => {
        expectMatClose(toMat3(mul(q2, q1)), mulMat3(toMat3(q2), toMat3(q1)), 1e-13);
      }),
    );
  });

  it('toMat4 is row-major with the 3×3 block and last row (0, 0, 0, 1)', () => {
    const m = toMat4(quat(H, 0, 0, H));
    expectMatClose(m, [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-15);
    fc.assert(fc.property(arbUnitQuat(), (q) => expectMatClose(toMat4(q), mat4FromMat3(toMat3(q)), 0)));
  });

  it('the zero quaternion has no rotation matrix', () => {
    expect(() => toMat3(quat(0, 0, 0, 0))).toThrow(/zero quaternion/);
  });
});

describe('fromMat3 (Shepperd)', () => {
  it.each([
    ['identity (trace branch)', [1, 0, 0, 0, 1, 0, 0, 0, 1], quat(1, 0, 0, 0)],
    ['180° about x (m00 branch, trace −1)', [1, 0, 0, 0, -1, 0, 0, 0, -1], quat(0, 1, 0, 0)],
    ['180° about y (m11 branch, trace −1)', [-1, 0, 0, 0, 1, 0, 0, 0, -1], quat(0, 0, 1, 0)],
    ['180° about z (m22 branch, trace −1)', [-1, 0, 0, 0, -1, 0, 0, 0, 1], quat(0, 0, 0, 1)],
    ['180° about (1,1,0)/√2', [0, 1, 0, 1, 0, 0, 0, 0, -1], quat(0, H, H, 0)],
    ['90° about z', [0, -1, 0, 1, 0, 0, 0, 0, 1], quat(H, 0, 0, H)],
    ['120° about (1,1,1) (trace 0)', [0, 0, 1, 1, 0, 0, 0, 1, 0], quat(0.5, 0.5, 0.5, 0.5)],
  ] as [string, Mat3, Quat][])('%s', (_name, m, expected) => {
    expectSameRotation(quatOf(fromMat3(m)), expected, 1e-15);
  });

  it('returns s ≥ 0 and a unit quaternion', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        const r = quatOf(fromMat3(toMat3(q)));
        expect(r.s).toBeGreaterThanOrEqual(0);
        expectClose(Math.hypot(r.s, r.x, r.y, r.z), 1, 1e-15);
      }),
    );
  });

  it('quaternion → matrix → quaternion is the same rotation', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        expectSameRotation(quatOf(fromMat3(toMat3(q))), q, 1e-12);
      }),
    );
  });

  it('matrix → quaternion → matrix for matrices built as products of elementary rotations (no quaternions)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_SEQUENCES),
        arbAngle(),
        arbAngle(),
        arbAngle(),
        (sequence, a, b, c) => {
          const m = eulerToMat3({ sequence, convention: 'intrinsic', angles: [a, b, c] });
          expectMatClose(toMat3(quatOf(fromMat3(m))), m, 1e-12);
        },
      ),
    );
  });

  it('is accurate near trace −1 (turns by π − δ about random axes)', () => {
    fc.assert(
      fc.property(
        arbUnitVec3(),
        fc.constantFrom(0, 1e-12, 1e-8, 1e-4),
        fc.boolean(),
        (n, delta, negative) => {
          const q = fromAxisAngle(n, negative ? -(Math.PI - delta) : Math.PI - delta);
          const m = toMat3(q);
          const r = quatOf(fromMat3(m));
          expectSameRotation(r, q, 1e-12);
          expectMatClose(toMat3(r), m, 1e-12);
        },
      ),
    );
  });

  it('reports a non-orthonormal matrix', () => {
    const r = fromMat3([2, 0, 0, 0, 2, 0, 0, 0, 2]);
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.reason).toBe('not-orthonormal');
      expect(r.orthonormalityError).toBe(3);
      expect(r.det).toBe(8);
    }
    const sheared = fromMat3([1, 0.1, 0, 0, 1, 0, 0, 0, 1]);
    expect(sheared.ok === false && sheared.reason).toBe('not-orthonormal');
    const nan = fromMat3([NaN, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(nan.ok === false && nan.reason).toBe('not-orthonormal');
  });

  it('reports a reflection (det −1)', () => {
    const r = fromMat3([1, 0, 0, 0, 1, 0, 0, 0, -1]);
    expect(r).toEqual({ ok: false, reason: 'reflection', orthonormalityError: 0, det: -1 });
    expect(isOrthonormal([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBe(true);
  });

  it('the tolerance decides about slightly perturbed rotations', () => {
    const m = toMat3(fromAxisAngle(vec3(1, 2, 3), 1));
    const noisy = m.map((v, idx) => (idx === 4 ? v + 1e-8 : v)) as unknown as Mat3;
    expect(fromMat3(noisy).ok).toBe(true);
    expect(fromMat3(noisy, 1e-10).ok).toBe(false);
    expectSameRotation(quatOf(fromMat3(noisy)), fromAxisAngle(vec3(1, 2, 3), 1), 1e-7);
  });

  it('fromMat4 reads the upper-left block and ignores the translation', () => {
    const q = fromAxisAngle(vec3(0, 1, 0), 0.7);
    const m = [...toMat4(q)];
    m[3] = 5;
    m[7] = -2;
    m[11] = 9;
    expectQuatClose(quatOf(fromMat4(m as unknown as Parameters<typeof fromMat4>[0])), q, 1e-15);
  });
});
