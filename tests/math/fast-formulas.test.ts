// The faster formulas of toEuler, fromEuler, slerp and fromMat3To against the formulas they
// replaced, written out here as references (a second, independent computation of the same
// quantity): the same result within the stated bound, and the same on the gimbal-lock edges.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  PROPER_EULER_SEQUENCES,
  createQuat,
  fromEuler,
  fromMat3To,
  mul,
  quat,
  slerp,
  toEuler,
  toMat3,
} from '../../src/math';
import type { EulerConvention, EulerSequence, Mat3, Quat } from '../../src/math';
import { arbUnitQuat } from './helpers';

const ULP_1 = 2 ** -52; // spacing of doubles in [1, 2)
const ULP_PI = 2 * ULP_1; // spacing in [2, 4), where π is
const AXIS: Record<string, number> = { X: 0, Y: 1, Z: 2 };
const arbSequence = () => fc.constantFrom(...EULER_SEQUENCES);
const arbConvention = () => fc.constantFrom<EulerConvention>('intrinsic', 'extrinsic');
/** Angles in [−2π, 2π], often exactly one of the gimbal-lock or axis values. */
const arbEulerAngle = () =>
  fc.oneof(
    fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true }),
    fc.constantFrom(0, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI, 1e-9, Math.PI / 2 - 1e-9),
  );

/** Same number, where 0 and −0 count as equal (`===`, component by component). */
const sameComponents = (a: Quat, b: Quat) => a.s === b.s && a.x === b.x && a.y === b.y && a.z === b.z;

/** Distance of two angles on the circle (so π and −π are 0 apart). */
function angleDistance(a: number, b: number): number {
  const d = Math.abs(a - b);
  return Math.min(d, 2 * Math.PI - d);
}

describe('fromEuler is the Hamilton product of its three elementary rotations', () => {
  const elementary = (axis: string, angle: number): Quat => {
    const c = Math.cos(angle / 2),
      s = Math.sin(angle / 2);
    return quat(c, axis === 'X' ? s : 0, axis === 'Y' ? s : 0, axis === 'Z' ? s : 0);
  };
  it('bit for bit (0 ulp) for all 24 sequences and conventions, also at 0, ±π/2, ±π', () => {
    fc.assert(
      fc.property(
        arbSequence(),
        arbConvention(),
        arbEulerAngle(),
        arbEulerAngle(),
        arbEulerAngle(),
        (sequence, convention, a1, a2, a3) => {
          const [q1, q2, q3] = [
            elementary(sequence[0]!, a1),
            elementary(sequence[1]!, a2),
            elementary(sequence[2]!, a3),
          ];
          const expected = convention === 'intrinsic' ? mul(mul(q1, q2), q3) : mul(mul(q3, q2), q1);
          const actual = fromEuler({ sequence, convention, angles: [a1, a2, a3] });
          expect(
            sameComponents(actual, expected),
            `${JSON.stringify(actual)} ≠ ${JSON.stringify(expected)}`,
          ).toBe(true);
        },
      ),
      { numRuns: 2000 },
    );
  });
});

/**
 * The previous toEuler formula (Bernardes and Viollet 2022 with a sign-normalized q, the outer angles
 * as wrapped sum and difference of atan2(b, a) and atan2(d, c), the middle one by acos or atan2).
 */
function referenceEuler(q: Quat, sequence: EulerSequence, convention: EulerConvention) {
  const intrinsic = convention === 'intrinsic';
  const seq = intrinsic ? `${sequence[2]}${sequence[1]}${sequence[0]}` : sequence;
  const i = AXIS[seq[0]!]!,
    j = AXIS[seq[1]!]!,
    k = 3 - i - j;
  const proper = seq[2] === seq[0];
  const sigma = (j - i + 3) % 3 === 1 ? 1 : -1;
  const v = [q.x, q.y, q.z];
  const flip =
    q.s < 0 || (q.s === 0 && (q.x < 0 || (q.x === 0 && (q.y < 0 || (q.y === 0 && q.z < 0))))) ? -1 : 1;
  const w = flip * q.s,
    vi = flip * v[i]!,
    vj = flip * v[j]!,
    vk = flip * sigma * v[k]!;
  const [a, b, c, d] = proper ? [w, vi, vj, vk] : [w - vj, vi + vk, vj + w, vk - vi];
  const ab2 = a * a + b * b,
    cd2 = c * c + d * d,
    sum2 = ab2 + cd2;
  const cos = (ab2 - cd2) / sum2;
  const theta2 = Math.abs(cos) <= 0.9 ? Math.acos(cos) : 2 * Math.atan2(Math.sqrt(cd2), Math.sqrt(ab2));
  const wrap = (x: number) => (x > Math.PI ? x - 2 * Math.PI : x <= -Math.PI ? x + 2 * Math.PI : x);
  const halfSum = Math.atan2(b, a),
    halfDiff = Math.atan2(d, c);
  const singular = 4 * (ab2 / sum2) * (cd2 / sum2) <= 1e-14;
  let phi1 = halfSum - halfDiff,
    phi3 = halfSum + halfDiff;
  if (singular && theta2 < Math.PI / 2) [phi1, phi3] = intrinsic ? [0, 2 * halfSum] : [2 * halfSum, 0];
  else if (singular) [phi1, phi3] = intrinsic ? [0, 2 * halfDiff] : [-2 * halfDiff, 0];
  const angles = [wrap(phi1), proper ? theta2 : theta2 - Math.PI / 2, wrap(proper ? phi3 : sigma * phi3)];
  return { singular, angles: intrinsic ? [angles[2]!, angles[1]!, angles[0]!] : angles };
}

describe('toEuler by complex products equals the sum-and-difference formula', () => {
  // measured: at most 2.5 ulp of π over 480 000 random and edge-case inputs
  const bound = 4 * ULP_PI;
  const check = (q: Quat, sequence: EulerSequence, convention: EulerConvention) => {
    const actual = toEuler(q, sequence, convention);
    const expected = referenceEuler(q, sequence, convention);
    expect(actual.singular).toBe(expected.singular);
    for (let n = 0; n < 3; n++)
      expect(
        angleDistance(actual.angles[n]!, expected.angles[n]!),
        `angle ${n} of ${JSON.stringify(actual)}`,
      ).toBeLessThanOrEqual(bound);
  };

  it('within 4 ulp of π on random rotations', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbSequence(), arbConvention(), (q, s, c) => check(q, s, c)),
      { numRuns: 3000 },
    );
  });

  it('within 4 ulp of π at and near gimbal lock (middle angle ±π/2 resp. 0 and π, exactly and 1e-9 off)', () => {
    fc.assert(
      fc.property(
        arbSequence(),
        arbConvention(),
        arbEulerAngle(),
        arbEulerAngle(),
        arbEulerAngle(),
        (sequence, convention, a1, a2, a3) => {
          const proper = (PROPER_EULER_SEQUENCES as readonly string[]).includes(sequence);
          const locks = proper
            ? [0, Math.PI, 1e-9, Math.PI - 1e-9]
            : [Math.PI / 2, -Math.PI / 2, Math.PI / 2 - 1e-9];
          for (const middle of [a2, ...locks])
            check(fromEuler({ sequence, convention, angles: [a1, middle, a3] }), sequence, convention);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('q and −q give bit-identical angles, and a zero angle is +0', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbSequence(), arbConvention(), (q, sequence, convention) => {
        expect(toEuler(quat(-q.s, -q.x, -q.y, -q.z), sequence, convention)).toEqual(
          toEuler(q, sequence, convention),
        );
      }),
    );
    for (const sequence of EULER_SEQUENCES)
      for (const angle of toEuler(quat(1, 0, 0, 0), sequence).angles)
        if (angle === 0) expect(Object.is(angle, -0), sequence).toBe(false);
  });
});

/**
 * The previous slerp weights, Ω by atan2 everywhere, in slerp's usual case (the one whose angle
 * formula changed); null for the rare cases (Ω < 1e-9, normalized result), which did not change.
 */
function referenceSlerp(a: Quat, b: Quat, t: number): Quat | null {
  const sign = a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1;
  const [bs, bx, by, bz] = [sign * b.s, sign * b.x, sign * b.y, sign * b.z];
  const d2 = (a.s - bs) ** 2 + (a.x - bx) ** 2 + (a.y - by) ** 2 + (a.z - bz) ** 2;
  const p2 = (a.s + bs) ** 2 + (a.x + bx) ** 2 + (a.y + by) ** 2 + (a.z + bz) ** 2;
  if (!(d2 > 1e-18 && p2 > 0.5)) return null;
  const root = Math.sqrt(d2 * p2);
  const omega = Math.atan2(2 * root, p2 - d2);
  const wa = (Math.sin((1 - t) * omega) * 2) / root,
    wb = (Math.sin(t * omega) * 2) / root;
  return quat(wa * a.s + wb * bs, wa * a.x + wb * bx, wa * a.y + wb * by, wa * a.z + wb * bz);
}

describe('slerp with acos away from 0 and π equals the atan2 form', () => {
  // measured: at most 3 ulp of 1 per component over 300 000 random and nearby pairs
  const bound = 4 * ULP_1;
  const within = (actual: Quat, expected: Quat | null) =>
    expected === null ||
    Math.max(
      Math.abs(actual.s - expected.s),
      Math.abs(actual.x - expected.x),
      Math.abs(actual.y - expected.y),
      Math.abs(actual.z - expected.z),
    ) <= bound;
  const arbT = () => fc.double({ min: 0, max: 1, noNaN: true });

  it('within 4 ulp of 1 per component on random pairs', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbT(), (a, b, t) => {
        expect(within(slerp(a, b, t), referenceSlerp(a, b, t))).toBe(true);
      }),
      { numRuns: 3000 },
    );
  });

  it('within 4 ulp of 1 on both sides of the switch at cos Ω = 0.9', () => {
    fc.assert(
      fc.property(arbT(), fc.double({ min: -1e-6, max: 1e-6, noNaN: true }), (t, offset) => {
        const half = Math.acos(0.9) / 2 + offset; // rotation by 2Ω about z: a·b = cos Ω ≈ 0.9
        const b = quat(Math.cos(half * 2), 0, 0, Math.sin(half * 2));
        const a = quat(1, 0, 0, 0);
        expect(within(slerp(a, b, t), referenceSlerp(a, b, t))).toBe(true);
      }),
    );
  });
});

/** The previous fromMat3To: Shepperd's method with the sign of q fixed at the end. */
function referenceFromMat3(m: Mat3): Quat {
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
  const trace = m00 + m11 + m22;
  let s: number, x: number, y: number, z: number;
  if (trace > 0) {
    s = 0.5 * Math.sqrt(1 + trace);
    [x, y, z] = [(m21 - m12) * (0.25 / s), (m02 - m20) * (0.25 / s), (m10 - m01) * (0.25 / s)];
  } else if (m00 >= m11 && m00 >= m22) {
    x = 0.5 * Math.sqrt(1 + m00 - m11 - m22);
    [s, y, z] = [(m21 - m12) * (0.25 / x), (m01 + m10) * (0.25 / x), (m02 + m20) * (0.25 / x)];
  } else if (m11 >= m22) {
    y = 0.5 * Math.sqrt(1 - m00 + m11 - m22);
    [s, x, z] = [(m02 - m20) * (0.25 / y), (m01 + m10) * (0.25 / y), (m12 + m21) * (0.25 / y)];
  } else {
    z = 0.5 * Math.sqrt(1 - m00 - m11 + m22);
    [s, x, y] = [(m10 - m01) * (0.25 / z), (m02 + m20) * (0.25 / z), (m12 + m21) * (0.25 / z)];
  }
  const k = s < 0 ? -1 : 1;
  return quat(s * k, x * k, y * k, z * k);
}

describe('fromMat3To with one root in the tail equals the four-branch form with the final sign flip', () => {
  // measured: the chosen component at most 1 ulp of 1 off over 2.6 million random and edge inputs
  it('three components bit for bit (Object.is), the fourth within 2 ulp of 1, also on the 180° turns', () => {
    const close = (a: Quat, b: Quat) => {
      const pairs = [a.s, b.s, a.x, b.x, a.y, b.y, a.z, b.z];
      let differing = 0;
      for (let n = 0; n < 8; n += 2) {
        if (Object.is(pairs[n], pairs[n + 1])) continue;
        differing++;
        if (!(Math.abs(pairs[n]! - pairs[n + 1]!) <= 2 * ULP_1)) return false;
      }
      return differing <= 1;
    };
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const m = toMat3(q);
        expect(close(fromMat3To(createQuat(), m), referenceFromMat3(m))).toBe(true);
      }),
      { numRuns: 3000 },
    );
    for (const q of [
      quat(0, 1, 0, 0),
      quat(0, 0, 1, 0),
      quat(0, 0, 0, 1),
      quat(0, Math.SQRT1_2, -Math.SQRT1_2, 0),
    ]) {
      const m = toMat3(q);
      expect(close(fromMat3To(createQuat(), m), referenceFromMat3(m))).toBe(true);
    }
  });
});
