// The faster formulas of fromEuler, toEuler, slerp and fromMat3To against the formulas they
// replaced, written out here as references (a second, independent computation of the same
// quantity): one table of comparisons, each the same numbers within its stated bound on random
// inputs and on the edges (gimbal lock, the switch of slerp's angle formula, 180° turns).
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
import type { EulerAngles, EulerConvention, EulerSequence, Mat3, Quat } from '../../src/math';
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
const arbT = () => fc.double({ min: 0, max: 1, noNaN: true });

const components = (q: Quat) => [q.s, q.x, q.y, q.z];

/** Distance of two angles on the circle (so π and −π are 0 apart). */
function angleDistance(a: number, b: number): number {
  const d = Math.abs(a - b);
  return Math.min(d, 2 * Math.PI - d);
}

/** q₁·q₂·q₃ (intrinsic) or q₃·q₂·q₁ (extrinsic) of the elementary rotations [cos(θ/2), sin(θ/2)·e_axis]. */
function elementaryProduct({ sequence, convention, angles }: EulerAngles): Quat {
  const [q1, q2, q3] = angles.map((angle, n) => {
    const c = Math.cos(angle / 2),
      s = Math.sin(angle / 2),
      axis = sequence[n];
    return quat(c, axis === 'X' ? s : 0, axis === 'Y' ? s : 0, axis === 'Z' ? s : 0);
  }) as [Quat, Quat, Quat];
  return convention === 'intrinsic' ? mul(mul(q1, q2), q3) : mul(mul(q3, q2), q1);
}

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

/**
 * The previous slerp weights, Ω by atan2 everywhere, in slerp's usual case (the one whose angle
 * formula changed); null for the rare cases (Ω < 1e-9, normalized result), which did not change.
 */
function referenceSlerp(a: Quat, b: Quat, t: number): number[] | null {
  const sign = a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1;
  const [bs, bx, by, bz] = [sign * b.s, sign * b.x, sign * b.y, sign * b.z];
  const d2 = (a.s - bs) ** 2 + (a.x - bx) ** 2 + (a.y - by) ** 2 + (a.z - bz) ** 2;
  const p2 = (a.s + bs) ** 2 + (a.x + bx) ** 2 + (a.y + by) ** 2 + (a.z + bz) ** 2;
  if (!(d2 > 1e-18 && p2 > 0.5)) return null;
  const root = Math.sqrt(d2 * p2);
  const omega = Math.atan2(2 * root, p2 - d2);
  const wa = (Math.sin((1 - t) * omega) * 2) / root,
    wb = (Math.sin(t * omega) * 2) / root;
  return [wa * a.s + wb * bs, wa * a.x + wb * bx, wa * a.y + wb * by, wa * a.z + wb * bz];
}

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

/** toEuler's answer as numbers: the gimbal-lock flag (1 or 0; a wrong one is 1 off) and the angles. */
const eulerNumbers = (r: { singular: boolean; angles: readonly number[] }) => [
  Number(r.singular),
  ...r.angles,
];

interface EulerInput {
  readonly q: Quat;
  readonly sequence: EulerSequence;
  readonly convention: EulerConvention;
}

/** The middle angles at and 1e-9 off gimbal lock: 0 and π proper, ±π/2 Tait–Bryan. */
const locksOf = (sequence: EulerSequence) =>
  (PROPER_EULER_SEQUENCES as readonly string[]).includes(sequence)
    ? [0, Math.PI, 1e-9, Math.PI - 1e-9]
    : [Math.PI / 2, -Math.PI / 2, Math.PI / 2 - 1e-9];

/**
 * One formula against its reference: on every input both give numbers, compared one by one by
 * `distance` (|a − b| unless given) and at most `bound` apart; with `identicalExcept`, all but that
 * many are moreover the same double (Object.is, signed zeros too). `edges` are checked on every run,
 * before the random inputs; a reference answers null for an input it does not cover.
 */
interface Comparison<I> {
  readonly title: string;
  readonly inputs: fc.Arbitrary<I>;
  readonly edges?: readonly I[];
  readonly numRuns: number;
  readonly actual: (input: I) => readonly number[];
  readonly expected: (input: I) => readonly number[] | null;
  readonly bound: number;
  readonly distance?: (a: number, b: number) => number;
  readonly identicalExcept?: number;
}

function comparison<I>(c: Comparison<I>): { readonly title: string; readonly run: () => void } {
  const distance = c.distance ?? ((a: number, b: number) => Math.abs(a - b));
  const check = (input: I) => {
    const expected = c.expected(input);
    if (expected === null) return;
    const actual = c.actual(input);
    const shown = `${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`;
    expect(actual.length).toBe(expected.length);
    expect(
      actual.every((a, n) => distance(a, expected[n]!) <= c.bound),
      `${shown}, bound ${c.bound}`,
    ).toBe(true);
    if (c.identicalExcept !== undefined)
      expect(actual.filter((a, n) => !Object.is(a, expected[n])).length, shown).toBeLessThanOrEqual(
        c.identicalExcept,
      );
  };
  return {
    title: c.title,
    run: () =>
      fc.assert(fc.property(c.inputs, check), {
        numRuns: c.numRuns,
        examples: (c.edges ?? []).map((edge): [I] => [edge]),
      }),
  };
}

const COMPARISONS = [
  comparison<EulerAngles>({
    title:
      'fromEuler is the Hamilton product of its three elementary rotations, bit for bit (zeros aside), for all 24 sequences and conventions, also at 0, ±π/2, ±π',
    inputs: fc
      .tuple(arbSequence(), arbConvention(), arbEulerAngle(), arbEulerAngle(), arbEulerAngle())
      .map(([sequence, convention, a1, a2, a3]) => ({ sequence, convention, angles: [a1, a2, a3] })),
    numRuns: 2000,
    actual: (e) => components(fromEuler(e)),
    expected: (e) => components(elementaryProduct(e)),
    bound: 0,
  }),
  // measured for both toEuler rows: at most 2.5 ulp of π over 480 000 random and edge-case inputs
  comparison<EulerInput>({
    title:
      'toEuler by complex products is the sum-and-difference formula within 4 ulp of π on random rotations',
    inputs: fc
      .tuple(arbUnitQuat(), arbSequence(), arbConvention())
      .map(([q, sequence, convention]) => ({ q, sequence, convention })),
    numRuns: 3000,
    actual: ({ q, sequence, convention }) => eulerNumbers(toEuler(q, sequence, convention)),
    expected: ({ q, sequence, convention }) => eulerNumbers(referenceEuler(q, sequence, convention)),
    bound: 4 * ULP_PI,
    distance: angleDistance,
  }),
  comparison<EulerInput>({
    title: 'toEuler is the sum-and-difference formula within 4 ulp of π at gimbal lock and 1e-9 off it',
    inputs: fc
      .tuple(arbSequence(), arbConvention(), arbEulerAngle(), fc.nat(), arbEulerAngle())
      .map(([sequence, convention, a1, lock, a3]) => {
        const locks = locksOf(sequence);
        const q = fromEuler({ sequence, convention, angles: [a1, locks[lock % locks.length]!, a3] });
        return { q, sequence, convention };
      }),
    numRuns: 4000,
    actual: ({ q, sequence, convention }) => eulerNumbers(toEuler(q, sequence, convention)),
    expected: ({ q, sequence, convention }) => eulerNumbers(referenceEuler(q, sequence, convention)),
    bound: 4 * ULP_PI,
    distance: angleDistance,
  }),
  // measured for both slerp rows: at most 3 ulp of 1 per component over 300 000 random and nearby pairs
  comparison<readonly [Quat, Quat, number]>({
    title: 'slerp with acos away from 0 and π is the atan2 form within 4 ulp of 1 on random pairs',
    inputs: fc.tuple(arbUnitQuat(), arbUnitQuat(), arbT()),
    numRuns: 3000,
    actual: ([a, b, t]) => components(slerp(a, b, t)),
    expected: ([a, b, t]) => referenceSlerp(a, b, t),
    bound: 4 * ULP_1,
  }),
  comparison<readonly [Quat, Quat, number]>({
    title: 'slerp is the atan2 form within 4 ulp of 1 on both sides of the switch at cos Ω = 0.9',
    inputs: fc.tuple(arbT(), fc.double({ min: -1e-6, max: 1e-6, noNaN: true })).map(([t, offset]) => {
      const half = Math.acos(0.9) / 2 + offset; // rotation by 2Ω about z: a·b = cos Ω ≈ 0.9
      return [quat(1, 0, 0, 0), quat(Math.cos(half * 2), 0, 0, Math.sin(half * 2)), t] as const;
    }),
    numRuns: 100,
    actual: ([a, b, t]) => components(slerp(a, b, t)),
    expected: ([a, b, t]) => referenceSlerp(a, b, t),
    bound: 4 * ULP_1,
  }),
  // measured: the one differing component at most 1 ulp of 1 off over 2.6 million random and edge inputs
  comparison<Mat3>({
    title:
      'fromMat3To with one root in the tail is the four-branch form: three components bit for bit, the fourth within 2 ulp of 1, also on the 180° turns',
    inputs: arbUnitQuat().map(toMat3),
    edges: [
      quat(0, 1, 0, 0),
      quat(0, 0, 1, 0),
      quat(0, 0, 0, 1),
      quat(0, Math.SQRT1_2, -Math.SQRT1_2, 0),
    ].map(toMat3),
    numRuns: 3000,
    actual: (m) => components(fromMat3To(createQuat(), m)),
    expected: (m) => components(referenceFromMat3(m)),
    bound: 2 * ULP_1,
    identicalExcept: 1,
  }),
];

describe('the fast formulas equal the formulas they replaced', () => {
  for (const c of COMPARISONS) it(c.title, c.run);
});

describe('toEuler', () => {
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
