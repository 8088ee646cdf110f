import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY,
  ZERO,
  add,
  angleBetween,
  conj,
  dot,
  equals,
  exactEquals,
  exp,
  fromAxisAngle,
  inverse,
  log,
  mul,
  negate,
  norm,
  normSq,
  normalize,
  pow,
  quat,
  sameRotation,
  scale,
  sub,
  vec3,
} from '../../src/math';
import type { Quat } from '../../src/math';
import {
  arbAngle,
  arbNonZeroQuat,
  arbQuat,
  arbUnitQuat,
  arbUnitVec3,
  expectClose,
  expectQuatClose,
} from './helpers';

const i = quat(0, 1, 0, 0);
const j = quat(0, 0, 1, 0);
const k = quat(0, 0, 0, 1);
const minusOne = quat(-1, 0, 0, 0);

describe('the paper’s worked examples (§2), recomputed by hand', () => {
  it('§2.2 sum: [3, (3, 4, 5)] + [2, (4, 6, 8)] = [5, (7, 10, 13)] (the paper is right)', () => {
    expect(add(quat(3, 3, 4, 5), quat(2, 4, 6, 8))).toEqual(quat(5, 7, 10, 13));
  });

  it('§2.2 difference: [3, (3, 4, 5)] − [2, (4, 6, 8)] = [1, (−1, −2, −3)]', () => {
    expect(sub(quat(3, 3, 4, 5), quat(2, 4, 6, 8))).toEqual(quat(1, -1, -2, -3));
  });

  it('§2.3 product: (1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + 2j; the paper prints [1, (1, 1, 0)]', () => {
    // By hand: ji = −k and ki = j, so 1 + i + j − k + k + j = 1 + i + 2j.
    // By the formula: s = 1·1 − (0,1,1)·(1,0,0) = 1; v = (0,1,1)×(1,0,0) + 1·(1,0,0) + 1·(0,1,1) = (0,1,−1) + (1,0,0) + (0,1,1) = (1,2,0).
    const product = mul(quat(1, 0, 1, 1), quat(1, 1, 0, 0));
    expect(product).toEqual(quat(1, 1, 2, 0));
    expect(exactEquals(product, quat(1, 1, 1, 0))).toBe(false);
  });

  it('§2.4 conjugate: [1, (2, 3, 4)]* = [1, (−2, −3, −4)]', () => {
    expect(conj(quat(1, 2, 3, 4))).toEqual(quat(1, -2, -3, -4));
  });

  it('§2.5 norm: |[1, (2, 3, 4)]| = √30, and |q|² = q·q*', () => {
    expectClose(norm(quat(1, 2, 3, 4)), Math.sqrt(30), 1e-15);
    expect(normSq(quat(1, 2, 3, 4))).toBe(30);
    expectQuatClose(mul(quat(1, 2, 3, 4), conj(quat(1, 2, 3, 4))), quat(30, 0, 0, 0));
  });

  it('§2.6 inverse: [1, (2, 3, 4)]⁻¹ = [1, (−2, −3, −4)]/30; for a unit quaternion q⁻¹ = q*', () => {
    expectQuatClose(inverse(quat(1, 2, 3, 4)), quat(1 / 30, -2 / 30, -3 / 30, -4 / 30), 1e-15);
    const u = quat(0.5, 0.5, -0.5, 0.5);
    expectQuatClose(inverse(u), conj(u), 1e-15);
  });
});

describe('Hamilton’s rules (§2.1)', () => {
  const table: [string, Quat, Quat, Quat][] = [
    ['i·i', i, i, minusOne],
    ['j·j', j, j, minusOne],
    ['k·k', k, k, minusOne],
    ['i·j', i, j, k],
    ['j·k', j, k, i],
    ['k·i', k, i, j],
    ['j·i', j, i, quat(0, 0, 0, -1)],
    ['i·k', i, k, quat(0, 0, -1, 0)],
    ['k·j', k, j, quat(0, -1, 0, 0)],
    ['1·i', IDENTITY, i, i],
    [
      '(2 + 3i)·(4 − i) = 8 − 2i + 12i − 3i² = 11 + 10i',
      quat(2, 3, 0, 0),
      quat(4, -1, 0, 0),
      quat(11, 10, 0, 0),
    ],
  ];
  it.each(table)('%s', (_name, a, b, expected) => {
    expect(mul(a, b)).toEqual(expected);
  });

  it('i·j·k = −1', () => {
    expect(mul(mul(i, j), k)).toEqual(minusOne);
  });
});

describe('elementary operations (table)', () => {
  it.each([
    ['negate', negate(quat(1, -2, 3, -4)), quat(-1, 2, -3, 4)],
    ['scale', scale(quat(1, -2, 3, -4), 0.5), quat(0.5, -1, 1.5, -2)],
    ['normalize', normalize(quat(0, 3, 0, 4)), quat(0, 0.6, 0, 0.8)],
  ] as const)('%s', (_name, actual, expected) => {
    expectQuatClose(actual, expected, 1e-15);
  });

  it('dot is the 4D scalar product', () => {
    expect(dot(quat(1, 2, 3, 4), quat(5, 6, 7, 8))).toBe(5 + 12 + 21 + 32);
  });

  it('zero quaternion: inverse, normalize and log throw clear errors; 0^t', () => {
    expect(() => inverse(ZERO)).toThrow('inverse of the zero quaternion is undefined');
    expect(() => normalize(ZERO)).toThrow(/zero quaternion/);
    expect(() => log(ZERO)).toThrow(/zero quaternion/);
    expect(pow(ZERO, 2)).toEqual(ZERO);
    expect(() => pow(ZERO, -1)).toThrow(/zero quaternion/);
  });
});

describe('exp, log, pow (hand-computed values)', () => {
  it.each([
    ['exp(0) = 1', exp(ZERO), IDENTITY],
    ['exp(1) = e', exp(quat(1, 0, 0, 0)), quat(Math.E, 0, 0, 0)],
    ['exp(iπ/2) = i', exp(quat(0, Math.PI / 2, 0, 0)), i],
    ['exp(kπ) = −1', exp(quat(0, 0, 0, Math.PI)), minusOne],
    [
      'exp(1 + jπ/3) = e(1/2 + j√3/2)',
      exp(quat(1, 0, Math.PI / 3, 0)),
      quat(Math.E / 2, 0, (Math.E * Math.sqrt(3)) / 2, 0),
    ],
    ['log(i) = iπ/2', log(i), quat(0, Math.PI / 2, 0, 0)],
    ['log(2) = ln 2', log(quat(2, 0, 0, 0)), quat(Math.LN2, 0, 0, 0)],
    ['log(−1) = iπ (deterministic choice of axis)', log(minusOne), quat(0, Math.PI, 0, 0)],
    ['log(1 + i) = ln√2 + iπ/4', log(quat(1, 1, 0, 0)), quat(Math.log(Math.SQRT2), Math.PI / 4, 0, 0)],
    ['k^(1/2) = (1 + k)/√2', pow(k, 0.5), quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2)],
    ['(2)^3 = 8', pow(quat(2, 0, 0, 0), 3), quat(8, 0, 0, 0)],
    ['(−1)^(1/2) = i (the axis log(−1) uses)', pow(minusOne, 0.5), i],
    ['(−4)^(1/2) = 2i', pow(quat(-4, 0, 0, 0), 0.5), quat(0, 2, 0, 0)],
    ['exp of a tiny vector: exp(1e-10·i) = 1 + 1e-10·i', exp(quat(0, 1e-10, 0, 0)), quat(1, 1e-10, 0, 0)],
  ] as const)('%s', (_name, actual, expected) => {
    expectQuatClose(actual, expected, 1e-14);
  });

  it('exp keeps relative precision for tiny vector parts', () => {
    expect(exp(quat(0, 1e-10, 0, 0)).x / 1e-10).toBeCloseTo(1, 14);
    expect(log(quat(1, 1e-12, 0, 0)).x / 1e-12).toBeCloseTo(1, 12);
  });
});

describe('equals, exactEquals, sameRotation, angleBetween', () => {
  it('equals is relative for large and absolute for small values', () => {
    expect(equals(quat(1e6, 0, 0, 0), quat(1e6 + 1e-4, 0, 0, 0), 1e-9)).toBe(true);
    expect(equals(quat(1, 0, 0, 0), quat(1 + 1e-8, 0, 0, 0), 1e-9)).toBe(false);
    expect(equals(quat(0, 1e-12, 0, 0), ZERO, 1e-9)).toBe(true);
  });

  it('exactEquals compares with ===', () => {
    expect(exactEquals(quat(1, 2, 3, 4), quat(1, 2, 3, 4))).toBe(true);
    expect(exactEquals(quat(1, 2, 3, 4), quat(1, 2, 3, 4 + 1e-15))).toBe(false);
  });

  it('q and −q are the same rotation but not equal', () => {
    const q = normalize(quat(1, 2, 3, 4));
    expect(equals(q, negate(q))).toBe(false);
    expect(sameRotation(q, negate(q))).toBe(true);
    expect(sameRotation(q, conj(q))).toBe(false);
  });

  it.each([
    ['identity and 90° about z', IDENTITY, fromAxisAngle(vec3(0, 0, 1), Math.PI / 2), Math.PI / 2],
    ['identity and its negative', IDENTITY, minusOne, 0],
    ['180° about x and 180° about y: 180°', i, j, Math.PI],
    [
      '30° and −30° about z: 60°',
      fromAxisAngle(vec3(0, 0, 1), Math.PI / 6),
      fromAxisAngle(vec3(0, 0, 1), -Math.PI / 6),
      Math.PI / 3,
    ],
    ['a tiny angle of 1e-9 rad is resolved', IDENTITY, fromAxisAngle(vec3(1, 0, 0), 1e-9), 1e-9],
  ] as const)('angleBetween: %s', (_name, a, b, expected) => {
    expectClose(angleBetween(a, b), expected, 1e-12);
    expect(Math.abs(angleBetween(a, b) - expected) / Math.max(expected, 1e-300)).toBeLessThan(1e-6);
  });
});

describe('algebraic laws (fast-check)', () => {
  it('|pq| = |p||q|', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), (p, q) => {
        expectClose(norm(mul(p, q)), norm(p) * norm(q), 1e-12);
      }),
    );
  });

  it('associativity (pq)r = p(qr)', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), arbQuat(), (p, q, r) => {
        expectQuatClose(mul(mul(p, q), r), mul(p, mul(q, r)), 1e-12);
      }),
    );
  });

  it('distributivity p(q + r) = pq + pr and (q + r)p = qp + rp', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), arbQuat(), (p, q, r) => {
        expectQuatClose(mul(p, add(q, r)), add(mul(p, q), mul(p, r)), 1e-12);
        expectQuatClose(mul(add(q, r), p), add(mul(q, p), mul(r, p)), 1e-12);
      }),
    );
  });

  it('q·q⁻¹ = q⁻¹·q = 1', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        expectQuatClose(mul(q, inverse(q)), IDENTITY, 1e-12);
        expectQuatClose(mul(inverse(q), q), IDENTITY, 1e-12);
      }),
    );
  });

  it('(pq)* = q*p*', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), (p, q) => {
        expectQuatClose(conj(mul(p, q)), mul(conj(q), conj(p)), 1e-12);
      }),
    );
  });

  it('the product is not commutative in general, but pq − qp = 2·(vector cross product)', () => {
    fc.assert(
      fc.property(arbQuat(), arbQuat(), (p, q) => {
        const d = sub(mul(p, q), mul(q, p));
        expectQuatClose(
          d,
          quat(0, 2 * (p.y * q.z - p.z * q.y), 2 * (p.z * q.x - p.x * q.z), 2 * (p.x * q.y - p.y * q.x)),
          1e-12,
        );
      }),
    );
  });

  it('exp(log q) = q', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        expectQuatClose(exp(log(q)), q, 1e-12);
      }),
    );
  });

  it('log(exp q) = q when |v| < π', () => {
    fc.assert(
      fc.property(
        arbQuat(2).filter((q) => Math.hypot(q.x, q.y, q.z) < 3),
        (q) => {
          expectQuatClose(log(exp(q)), q, 1e-12);
        },
      ),
    );
  });

  it('pow: q² = q·q, q⁻¹ = q^(−1), (q^(1/2))² = q', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(3), (q) => {
        expectQuatClose(pow(q, 2), mul(q, q), 1e-10);
        expectQuatClose(pow(q, -1), inverse(q), 1e-10);
        const root = pow(q, 0.5);
        expectQuatClose(mul(root, root), q, 1e-10);
      }),
    );
  });

  it('pow of a unit rotation scales its angle: fromAxisAngle(n, θ)^t = fromAxisAngle(n, tθ)', () => {
    fc.assert(
      fc.property(arbUnitVec3(), arbAngle(), fc.double({ min: -3, max: 3, noNaN: true }), (n, theta, t) => {
        expectQuatClose(pow(fromAxisAngle(n, theta), t), fromAxisAngle(n, t * theta), 1e-10);
      }),
    );
  });

  it('sameRotation(q, −q) and angleBetween(q, q) = 0; angleBetween is symmetric', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), (p, q) => {
        expect(sameRotation(q, negate(q))).toBe(true);
        expect(angleBetween(q, q)).toBeLessThan(1e-7);
        expectClose(angleBetween(p, q), angleBetween(q, p), 1e-12);
        // independent formula: the angle of p⁻¹q is 2·acos(|p·q|)
        expectClose(angleBetween(p, q), 2 * Math.acos(Math.min(1, Math.abs(dot(p, q)))), 1e-6);
      }),
    );
  });
});
