import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY,
  angleBetween,
  dot,
  evaluateSquadSpline,
  fromAxisAngle,
  inverse,
  mul,
  negate,
  nlerp,
  pow,
  quat,
  slerp,
  slerpNoFlip,
  squad,
  squadControlPoint,
  squadSpline,
  vec3,
} from '../../src/math';
import type { Quat } from '../../src/math';
import { arbUnitQuat, arbUnitVec3, expectClose, expectQuatClose, expectSameRotation } from './helpers';

const arbT = () => fc.double({ min: 0, max: 1, noNaN: true });
const z90 = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
const unitNorm = (q: Quat) => Math.hypot(q.s, q.x, q.y, q.z);

describe('slerp', () => {
  it('halfway from the identity to 90° about z is 45° about z: [cos 22.5°, (0, 0, sin 22.5°)]', () => {
    const c = Math.cos(Math.PI / 8);
    const s = Math.sin(Math.PI / 8);
    expectQuatClose(slerp(IDENTITY, z90, 0.5), quat(c, 0, 0, s), 1e-15);
  });

  it('takes the shorter way: towards −q it still turns 45°, slerpNoFlip goes the long way (135°)', () => {
    expectSameRotation(slerp(IDENTITY, negate(z90), 0.5), fromAxisAngle(vec3(0, 0, 1), Math.PI / 4), 1e-15);
    expectClose(angleBetween(IDENTITY, slerpNoFlip(IDENTITY, negate(z90), 0.5)), (3 * Math.PI) / 4, 1e-14);
  });

  it('hits both ends (b itself, or −b when that is nearer), with a unit result', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        expectQuatClose(slerp(a, b, 0), a, 1e-12);
        expectQuatClose(slerp(a, b, 1), dot(a, b) < 0 ? negate(b) : b, 1e-12);
        expectClose(unitNorm(slerp(a, b, t)), 1, 1e-15);
      }),
    );
  });

  it('turns at constant angular speed: angle(a, slerp(a, b, t)) = t·angle(a, b)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        const total = angleBetween(a, b);
        expectClose(angleBetween(a, slerp(a, b, t)), t * total, 1e-9);
        expectClose(angleBetween(slerp(a, b, t), b), (1 - t) * total, 1e-9);
      }),
    );
  });

  it('equals a·(a⁻¹b)^t (Dam et al. 1998, eq. 6.9) on the shorter side', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        const near = dot(a, b) < 0 ? negate(b) : b;
        expectQuatClose(slerp(a, b, t), mul(a, pow(mul(inverse(a), near), t)), 1e-9);
      }),
    );
  });

  it('is stable for nearly equal and equal inputs', () => {
    fc.assert(
      fc.property(
        arbUnitQuat(),
        arbUnitVec3(),
        fc.constantFrom(0, 1e-15, 1e-10, 1e-7, 1e-4),
        arbT(),
        (a, n, eps, t) => {
          const b = mul(a, fromAxisAngle(n, eps));
          const r = slerp(a, b, t);
          expect(Number.isFinite(r.s + r.x + r.y + r.z)).toBe(true);
          expectQuatClose(r, mul(a, fromAxisAngle(n, t * eps)), 1e-15);
        },
      ),
    );
  });
});

describe('nlerp', () => {
  it('hits both ends, is unit, and agrees with slerp at t = 1/2', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        expectQuatClose(nlerp(a, b, 0), a, 1e-12);
        expectQuatClose(nlerp(a, b, 1), dot(a, b) < 0 ? negate(b) : b, 1e-12);
        expectClose(unitNorm(nlerp(a, b, t)), 1, 1e-15);
        expectQuatClose(nlerp(a, b, 0.5), slerp(a, b, 0.5), 1e-12);
      }),
    );
  });

  it('does not turn at constant speed (the reason for slerp): 170° turn at t = 1/4', () => {
    const b = fromAxisAngle(vec3(0, 1, 0), (170 * Math.PI) / 180);
    const angle = angleBetween(IDENTITY, nlerp(IDENTITY, b, 0.25));
    expect(Math.abs(angle - 0.25 * angleBetween(IDENTITY, b))).toBeGreaterThan(0.05);
  });
});

describe('squad (Shoemake; Dam, Koch, Lillholm 1998)', () => {
  it('passes through its end keys and is unit', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbUnitQuat(), arbUnitQuat(), arbT(), (q0, q1, s0, s1, h) => {
        expectQuatClose(squad(q0, q1, s0, s1, 0), q0, 1e-12);
        expectQuatClose(squad(q0, q1, s0, s1, 1), q1, 1e-12);
        expectClose(unitNorm(squad(q0, q1, s0, s1, h)), 1, 1e-14);
      }),
    );
  });

  it('with sᵢ = qᵢ it is slerp (the two inner slerps coincide)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b0, h) => {
        const b = dot(a, b0) < 0 ? negate(b0) : b0;
        expectQuatClose(squad(a, b, a, b, h), slerp(a, b, h), 1e-12);
      }),
    );
  });

  it('control point of evenly spaced keys on one great circle is the key itself (log r + log r⁻¹ = 0)', () => {
    fc.assert(
      fc.property(
        arbUnitQuat(),
        arbUnitVec3(),
        fc.double({ min: 0.1, max: 1.5, noNaN: true }),
        (q, n, angle) => {
          const r = fromAxisAngle(n, angle);
          expectQuatClose(squadControlPoint(mul(q, inverse(r)), q, mul(q, r)), q, 1e-12);
        },
      ),
    );
  });

  it('a spline through evenly spaced keys turns at constant angular speed', () => {
    const step = fromAxisAngle(vec3(1, 2, 2), 0.6);
    const keys = [IDENTITY, step, mul(step, step), mul(mul(step, step), step)];
    const spline = squadSpline(keys);
    for (const u of [0, 0.3, 1, 1.5, 2.25, 3])
      expectClose(angleBetween(IDENTITY, evaluateSquadSpline(spline, u)), 0.6 * u, 1e-12);
  });

  it('a spline hits every key, is C¹ at inner keys, and aligns keys to one hemisphere', () => {
    fc.assert(
      // Consecutive keys less than ~170° apart as rotations (|qᵢ·qᵢ₊₁| > cos 85°): at exactly 180° the
      // direction of the turn between them is undefined and so is the spline.
      fc.property(
        fc
          .array(arbUnitQuat(), { minLength: 3, maxLength: 6 })
          .filter((ks) => ks.every((q, i) => i === 0 || Math.abs(dot(ks[i - 1]!, q)) > 0.09)),
        (keys) => {
          const spline = squadSpline(keys);
          keys.forEach((key, i) => {
            expectSameRotation(evaluateSquadSpline(spline, i), key, 1e-10);
            if (i > 0) expect(dot(spline.keys[i - 1]!, spline.keys[i]!)).toBeGreaterThanOrEqual(0);
          });
          // one-sided derivatives at the inner keys (finite differences) agree
          const d = 1e-6;
          for (let i = 1; i < keys.length - 1; i++) {
            const at = evaluateSquadSpline(spline, i);
            const left = evaluateSquadSpline(spline, i - d);
            const right = evaluateSquadSpline(spline, i + d);
            for (const c of ['s', 'x', 'y', 'z'] as const) {
              expect(Math.abs((right[c] - at[c]) / d - (at[c] - left[c]) / d)).toBeLessThan(
                1e-3 * Math.max(1, Math.abs((right[c] - left[c]) / (2 * d))),
              );
            }
          }
        },
      ),
      { numRuns: 50 },
    );
  });

  it('clamps u to the key range and needs at least two keys', () => {
    const spline = squadSpline([IDENTITY, z90]);
    expectQuatClose(evaluateSquadSpline(spline, -1), IDENTITY, 1e-15);
    expectQuatClose(evaluateSquadSpline(spline, 5), z90, 1e-15);
    expect(() => squadSpline([IDENTITY])).toThrow(/two keyframes/);
  });
});
