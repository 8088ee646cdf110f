// The out-parameter twins (`…To`) against their immutable functions: on random inputs each twin
// writes exactly (bit for bit) what the immutable function returns (fromMat3 normalizes on top),
// returns its `out`, overwrites every field of a used `out`, and works when `out` is one of its
// inputs (all quaternion and vector twins allow that, as gl-matrix does). The immutable functions
// themselves are checked against independent values in the other test files.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  createEulerResult,
  createMat3,
  createMat4,
  createQuat,
  createVec3,
  evaluateSquadSpline,
  evaluateSquadSplineTo,
  fromEuler,
  fromEulerTo,
  fromMat3,
  fromMat3To,
  mul,
  mulTo,
  nlerp,
  nlerpTo,
  normalize,
  rotateVectorFast,
  rotateVectorFastTo,
  slerp,
  slerpTo,
  squadSpline,
  toEuler,
  toEulerTo,
  toMat3,
  toMat3To,
  toMat4,
  toMat4To,
} from '../../src/math';
import type { EulerConvention, MutableQuat, Quat } from '../../src/math';
import { arbAngle, arbNonZeroQuat, arbQuat, arbUnitQuat, arbVec3, expectQuatClose } from './helpers';

/** A copy of a quaternion as a MutableQuat, so a test can alias it as `out`. */
const copy = (q: Quat): MutableQuat => ({ s: q.s, x: q.x, y: q.y, z: q.z });
const arbT = () => fc.double({ min: 0, max: 1, noNaN: true });
const arbSequence = () => fc.constantFrom(...EULER_SEQUENCES);
const arbConvention = () => fc.constantFrom<EulerConvention>('intrinsic', 'extrinsic');

describe('quaternion twins write what the immutable function returns', () => {
  it('mulTo(out, a, b) = mul(a, b), also with out = a and out = b', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), (a, b) => {
        const expected = mul(a, b);
        const out = createQuat();
        expect(mulTo(out, a, b)).toBe(out);
        expect(out).toEqual(expected);
        const left = copy(a);
        expect(mulTo(left, left, b)).toEqual(expected);
        const right = copy(b);
        expect(mulTo(right, a, right)).toEqual(expected);
        const self = copy(a);
        expect(mulTo(self, self, self)).toEqual(mul(a, a));
      }),
    );
  });

  it('slerpTo and nlerpTo equal slerp and nlerp, also with out = a and out = b', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        for (const [twin, plain] of [
          [slerpTo, slerp],
          [nlerpTo, nlerp],
        ] as const) {
          let expected: Quat;
          try {
            expected = plain(a, b, t);
          } catch {
            continue; // nlerp of opposite quaternions at t = 1/2: tested in interpolate.test.ts
          }
          const out = createQuat();
          expect(twin(out, a, b, t)).toBe(out);
          expect(out).toEqual(expected);
          const left = copy(a);
          expect(twin(left, left, b, t)).toEqual(expected);
          const right = copy(b);
          expect(twin(right, a, right, t)).toEqual(expected);
        }
      }),
    );
  });

  it('evaluateSquadSplineTo(out, spline, u) = evaluateSquadSpline(spline, u)', () => {
    fc.assert(
      fc.property(fc.array(arbUnitQuat(), { minLength: 2, maxLength: 5 }), arbT(), (keys, t) => {
        const spline = squadSpline(keys);
        const u = t * (keys.length - 1);
        const out = createQuat();
        expect(evaluateSquadSplineTo(out, spline, u)).toBe(out);
        expect(out).toEqual(evaluateSquadSpline(spline, u));
      }),
    );
  });

  it('fromMat3To(out, m) is the quaternion fromMat3 returns for a rotation matrix, before its normalization', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const m = toMat3(q);
        const checked = fromMat3(m);
        expect(checked.ok).toBe(true);
        if (!checked.ok) return;
        const out = createQuat();
        expect(fromMat3To(out, m)).toBe(out);
        // fromMat3 = normalize(fromMat3To); for a matrix orthonormal to rounding that changes only
        // the last bits, and the same rotation with s ≥ 0 comes out
        expect(normalize(out)).toEqual(checked.quat);
        expectQuatClose(out, checked.quat, 1e-15);
        expect(out.s).toBeGreaterThanOrEqual(0);
      }),
    );
  });

  it('fromMat3To skips the check: a reflection gives some quaternion instead of a report', () => {
    const reflection = [1, 0, 0, 0, 1, 0, 0, 0, -1] as const;
    expect(fromMat3(reflection).ok).toBe(false);
    const out = fromMat3To(createQuat(), reflection);
    expect(Number.isFinite(out.s + out.x + out.y + out.z)).toBe(true);
  });

  it('fromEulerTo(out, e) = fromEuler(e) for every sequence and convention', () => {
    fc.assert(
      fc.property(
        arbSequence(),
        arbConvention(),
        fc.tuple(arbAngle(), arbAngle(), arbAngle()),
        (sequence, convention, angles) => {
          const e = { sequence, convention, angles };
          const out = copy(fromEuler(e)); // a used object: every field must be overwritten
          out.s = 7;
          expect(fromEulerTo(out, e)).toBe(out);
          expect(out).toEqual(fromEuler(e));
        },
      ),
    );
  });

  it('toEulerTo(out, q, …) = toEuler(q, …), reusing out.angles', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), arbSequence(), arbConvention(), (q, sequence, convention) => {
        const out = createEulerResult();
        out.singular = true;
        const angles = out.angles;
        expect(toEulerTo(out, q, sequence, convention)).toBe(out);
        expect(out.angles).toBe(angles);
        expect(out).toEqual(toEuler(q, sequence, convention));
      }),
    );
  });
});

describe('vector and matrix twins', () => {
  it('rotateVectorFastTo(out, q, v) = rotateVectorFast(q, v), also with out = v', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbVec3(), (q, v) => {
        const expected = rotateVectorFast(q, v);
        const out = createVec3();
        expect(rotateVectorFastTo(out, q, v)).toBe(out);
        expect(out).toEqual(expected);
        const same = { x: v.x, y: v.y, z: v.z };
        expect(rotateVectorFastTo(same, q, same)).toEqual(expected);
      }),
    );
  });

  it('toMat3To and toMat4To equal toMat3 and toMat4 and overwrite every entry', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        const m3 = createMat3().fill(NaN);
        expect(toMat3To(m3, q)).toBe(m3);
        expect(m3).toEqual(toMat3(q));
        const m4 = createMat4().fill(NaN);
        expect(toMat4To(m4, q)).toBe(m4);
        expect(m4).toEqual(toMat4(q));
      }),
    );
  });

  it('the matrix twins refuse the zero quaternion as the immutable ones do', () => {
    const zero = { s: 0, x: 0, y: 0, z: 0 };
    expect(() => toMat3To(createMat3(), zero)).toThrow('not a rotation');
    expect(() => toMat4To(createMat4(), zero)).toThrow('not a rotation');
  });
});
