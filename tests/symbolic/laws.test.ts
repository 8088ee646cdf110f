// Algebraic laws of the exact quaternions under fast-check: associativity, distributivity,
// (pq)* = q*p*, ‖pq‖² = ‖p‖²‖q‖², q·q⁻¹ = 1 for q ≠ 0; the same laws end to end through calculate()
// on typed-out inputs; and the Hamilton product agrees with src/math in floating point.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Scalar } from '../../src/algebra';
import { int, isZero, mul, ratio, sqrtOf, sub, toNumber } from '../../src/algebra';
import type { Quat4 } from '../../src/symbolic/evaluate/quaternion-exact';
import {
  Q_ONE,
  qAdd,
  qConj,
  qEquals,
  qInverse,
  qIsZero,
  qMul,
  qNormSq,
  qSub,
  quat4,
  vCross,
} from '../../src/symbolic/evaluate/quaternion-exact';
import { calculate } from '../../src/symbolic/engine';
import { valueComponents } from '../../src/symbolic/evaluate/value';
import * as M from '../../src/math';

const small = fc.integer({ min: -6, max: 6 });
/** a + b√2 with small rationals: exact values beyond ℚ */
const scalar: fc.Arbitrary<Scalar> = fc
  .tuple(small, fc.integer({ min: 1, max: 4 }), small)
  .map(([a, d, b]) => (b === 0 ? ratio(a, d) : sub(ratio(a, d), mul(int(b), sqrtOf(2)))));
const quat: fc.Arbitrary<Quat4> = fc
  .tuple(scalar, scalar, scalar, scalar)
  .map(([s, x, y, z]) => quat4(s, x, y, z));
const RUNS = { numRuns: 60 };

describe('laws on exact quaternions', () => {
  it('associativity (pq)r = p(qr)', () => {
    fc.assert(
      fc.property(quat, quat, quat, (p, q, r) => qEquals(qMul(qMul(p, q), r), qMul(p, qMul(q, r)))),
      RUNS,
    );
  });
  it('distributivity p(q + r) = pq + pr and (q + r)p = qp + rp', () => {
    fc.assert(
      fc.property(
        quat,
        quat,
        quat,
        (p, q, r) =>
          qEquals(qMul(p, qAdd(q, r)), qAdd(qMul(p, q), qMul(p, r))) &&
          qEquals(qMul(qAdd(q, r), p), qAdd(qMul(q, p), qMul(r, p))),
      ),
      RUNS,
    );
  });
  it('(pq)* = q* p*', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => qEquals(qConj(qMul(p, q)), qMul(qConj(q), qConj(p)))),
      RUNS,
    );
  });
  it('‖pq‖² = ‖p‖²‖q‖²', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => isZero(sub(qNormSq(qMul(p, q)), mul(qNormSq(p), qNormSq(q))))),
      RUNS,
    );
  });
  it('q·q⁻¹ = q⁻¹·q = 1 for q ≠ 0', () => {
    fc.assert(
      fc.property(
        quat.filter((q) => !qIsZero(q)),
        (q) => qEquals(qMul(q, qInverse(q)), Q_ONE) && qEquals(qMul(qInverse(q), q), Q_ONE),
      ),
      RUNS,
    );
  });
  it('pq − qp = [0, 2 v×v′]: the cross product is the only part that depends on the order', () => {
    fc.assert(
      fc.property(quat, quat, (p, q) => {
        const d = qSub(qMul(p, q), qMul(q, p));
        const c = vCross([p.x, p.y, p.z], [q.x, q.y, q.z]).map((x) => mul(int(2), x));
        return isZero(d.s) && isZero(sub(d.x, c[0]!)) && isZero(sub(d.y, c[1]!)) && isZero(sub(d.z, c[2]!));
      }),
      RUNS,
    );
  });
});

const digit = fc.integer({ min: -5, max: 5 });
const typed = fc.tuple(digit, digit, digit, digit);
const text = ([s, x, y, z]: readonly number[]): string => `[${s}, (${x}, ${y}, ${z})]`;

function value(input: string): number[] {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return valueComponents(c.value).map((s) => toNumber(s)!);
}

describe('laws end to end through calculate()', () => {
  it('the product agrees with src/math mul', () => {
    fc.assert(
      fc.property(typed, typed, (a, b) => {
        const f = M.mul(M.quat(...a), M.quat(...b));
        expect(value(`${text(a)} * ${text(b)}`)).toEqual([f.s, f.x, f.y, f.z].map((x) => x + 0));
      }),
      { numRuns: 30 },
    );
  });
  it('conj(p*q) = conj(q)*conj(p) and q*inv(q) = 1', () => {
    fc.assert(
      fc.property(typed, typed, (a, b) => {
        expect(value(`conj(${text(a)} * ${text(b)})`)).toEqual(value(`conj(${text(b)}) * conj(${text(a)})`));
        if (a.some((c) => c !== 0)) expect(value(`${text(a)} * inv(${text(a)})`)).toEqual([1, 0, 0, 0]);
      }),
      { numRuns: 30 },
    );
  });
});
