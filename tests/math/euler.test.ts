import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  PROPER_EULER_SEQUENCES,
  TAIT_BRYAN_SEQUENCES,
  axisRotationMat3,
  degToRad,
  eulerToMat3,
  fromEuler,
  fromPaperEuler,
  mulMat3,
  paperEuler,
  quat,
  toEuler,
  toMat3,
  toPaperEuler,
} from '../../src/math';
import type { EulerConvention, EulerSequence, Mat3 } from '../../src/math';
import { arbUnitQuat, expectClose, expectMatClose, expectQuatClose, expectSameRotation } from './helpers';

const H = Math.SQRT1_2;
const CONVENTIONS: readonly EulerConvention[] = ['intrinsic', 'extrinsic'];
const ALL = EULER_SEQUENCES.flatMap((sequence) =>
  CONVENTIONS.map((convention) => [sequence, convention] as const),
);
const isProper = (s: EulerSequence) => s[0] === s[2];
const reversed = (s: EulerSequence) => `${s[2]}${s[1]}${s[0]}` as EulerSequence;

/** The matrix M exactly as the paper prints it in §3.4 (α about z, β about y, γ about x). */
function paperPrintedEulerMatrix(alpha: number, beta: number, gamma: number): Mat3 {
  const [ca, sa, cb, sb, cg, sg] = [
    Math.cos(alpha),
    Math.sin(alpha),
    Math.cos(beta),
    Math.sin(beta),
    Math.cos(gamma),
    Math.sin(gamma),
  ];
  return [
    cb * ca, -cb * sa, sb,
    sg * sb * ca + cg * sa, -sg * sb * sa + cg * ca, -sg * cb,
    -cg * sb * ca + sg * sa, cg * sb * sa + sg * ca, cg * cb,
  ]; // prettier-ignore
}

/** Difference of two angles modulo 2π, in [0, π]. */
const angleDistance = (a: number, b: number) => {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
};

const arbOuter = () => fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** Middle angle away from gimbal lock: (−π/2, π/2) for Tait–Bryan, (0, π) for proper Euler, margin 0.01. */
const arbMiddle = (sequence: EulerSequence) =>
  isProper(sequence)
    ? fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true })
    : fc.double({ min: -Math.PI / 2 + 0.01, max: Math.PI / 2 - 0.01, noNaN: true });

describe('the paper’s Euler matrix M = Rx(γ)·Ry(β)·Rz(α) (§3.4)', () => {
  it('the printed M equals the product of the three elementary matrices and the quaternion’s matrix', () => {
    fc.assert(
      fc.property(arbOuter(), arbOuter(), arbOuter(), (alpha, beta, gamma) => {
        const product = mulMat3(
          axisRotationMat3('X', gamma),
          mulMat3(axisRotationMat3('Y', beta), axisRotationMat3('Z', alpha)),
        );
        expectMatClose(paperPrintedEulerMatrix(alpha, beta, gamma), product, 1e-14);
        expectMatClose(toMat3(fromPaperEuler(alpha, beta, gamma)), product, 1e-14);
        expectMatClose(eulerToMat3(paperEuler(alpha, beta, gamma)), product, 1e-14);
      }),
    );
  });

  it('is extrinsic ZYX [α, β, γ] and the same rotation as intrinsic XYZ [γ, β, α]', () => {
    expect(paperEuler(0.1, 0.2, 0.3)).toEqual({
      sequence: 'ZYX',
      convention: 'extrinsic',
      angles: [0.1, 0.2, 0.3],
    });
    fc.assert(
      fc.property(arbOuter(), arbOuter(), arbOuter(), (alpha, beta, gamma) => {
        expectQuatClose(
          fromPaperEuler(alpha, beta, gamma),
          fromEuler({ sequence: 'XYZ', convention: 'intrinsic', angles: [gamma, beta, alpha] }),
          1e-14,
        );
      }),
    );
  });

  it('round trip α, β, γ → q → α, β, γ away from β = ±90°', () => {
    fc.assert(
      fc.property(arbOuter(), arbMiddle('ZYX'), arbOuter(), (alpha, beta, gamma) => {
        const r = toPaperEuler(fromPaperEuler(alpha, beta, gamma));
        expect(r.singular).toBe(false);
        expect(angleDistance(r.alpha, alpha)).toBeLessThan(1e-9);
        expectClose(r.beta, beta, 1e-9);
        expect(angleDistance(r.gamma, gamma)).toBeLessThan(1e-9);
      }),
    );
  });

  it('§4 gimbal lock: 45° about x with 90° about y is singular; only γ + α matters, reported with γ = 0', () => {
    // By hand: Ry(90°) maps z to x, so Ry(90°)·Rz(α) = Rx(α)·Ry(90°) and M = Rx(γ + α)·Ry(90°).
    const locked = toPaperEuler(fromPaperEuler(0, degToRad(90), degToRad(45)));
    expect(locked.singular).toBe(true);
    expect(locked.gamma).toBe(0);
    expectClose(locked.alpha, degToRad(45), 1e-12);
    expectClose(locked.beta, degToRad(90), 1e-7);
    for (const [alpha, gamma] of [
      [0.3, 0.5],
      [0.8, 0],
      [0, 0.8],
      [-1, 1.8],
    ] as const) {
      const r = toPaperEuler(fromPaperEuler(alpha, Math.PI / 2, gamma));
      expect(r.singular).toBe(true);
      expectClose(r.alpha, 0.8, 1e-12);
      expect(r.gamma).toBe(0);
    }
    // at β = −90°, Ry(−90°) maps z to −x: M = Rx(γ − α)·Ry(−90°), reported as α' = α − γ
    const down = toPaperEuler(fromPaperEuler(0.3, -Math.PI / 2, 0.5));
    expect(down.singular).toBe(true);
    expectClose(down.alpha, -0.2, 1e-12);
  });
});

describe('fromEuler, hand-computed', () => {
  it.each([
    ['intrinsic XYZ [0, 0, 90°] is 90° about z', 'XYZ', 'intrinsic', [0, 0, Math.PI / 2], quat(H, 0, 0, H)],
    [
      'intrinsic ZYX [90°, 90°, 0] = qz·qy = ½(1 − i + j + k)',
      'ZYX',
      'intrinsic',
      [Math.PI / 2, Math.PI / 2, 0],
      quat(0.5, -0.5, 0.5, 0.5),
    ],
    [
      'extrinsic ZYX [90°, 90°, 0] = qy·qz = ½(1 + i + j + k)',
      'ZYX',
      'extrinsic',
      [Math.PI / 2, Math.PI / 2, 0],
      quat(0.5, 0.5, 0.5, 0.5),
    ],
    [
      'intrinsic ZXZ [90°, 0, 90°] is 180° about z',
      'ZXZ',
      'intrinsic',
      [Math.PI / 2, 0, Math.PI / 2],
      quat(0, 0, 0, 1),
    ],
    ['intrinsic XYX [0, 180°, 0] is 180° about y', 'XYX', 'intrinsic', [0, Math.PI, 0], quat(0, 0, 1, 0)],
  ] as const)('%s', (_name, sequence, convention, angles, expected) => {
    expectSameRotation(fromEuler({ sequence, convention, angles }), expected, 1e-15);
  });

  it('lists exactly 6 Tait–Bryan and 6 proper Euler sequences', () => {
    expect(new Set(EULER_SEQUENCES).size).toBe(12);
    expect(TAIT_BRYAN_SEQUENCES.every((s) => new Set(s).size === 3)).toBe(true);
    expect(PROPER_EULER_SEQUENCES.every((s) => s[0] === s[2] && s[0] !== s[1])).toBe(true);
  });
});

describe.each(ALL)('%s %s', (sequence, convention) => {
  it('the quaternion’s matrix is the product of the elementary matrices', () => {
    fc.assert(
      fc.property(arbOuter(), arbOuter(), arbOuter(), (a, b, c) => {
        const e = { sequence, convention, angles: [a, b, c] } as const;
        expectMatClose(toMat3(fromEuler(e)), eulerToMat3(e), 1e-14);
      }),
    );
  });

  it('extrinsic [a, b, c] is intrinsic of the reversed sequence [c, b, a]', () => {
    fc.assert(
      fc.property(arbOuter(), arbOuter(), arbOuter(), (a, b, c) => {
        const other: EulerConvention = convention === 'intrinsic' ? 'extrinsic' : 'intrinsic';
        expectQuatClose(
          fromEuler({ sequence, convention, angles: [a, b, c] }),
          fromEuler({ sequence: reversed(sequence), convention: other, angles: [c, b, a] }),
          1e-14,
        );
      }),
    );
  });

  it('Euler → quaternion → Euler gives the angles back away from the singularity', () => {
    fc.assert(
      fc.property(arbOuter(), arbMiddle(sequence), arbOuter(), (a, b, c) => {
        const r = toEuler(fromEuler({ sequence, convention, angles: [a, b, c] }), sequence, convention);
        expect(r.singular).toBe(false);
        expect(r.sequence).toBe(sequence);
        expect(r.convention).toBe(convention);
        expect(angleDistance(r.angles[0], a)).toBeLessThan(1e-9);
        expectClose(r.angles[1], b, 1e-9);
        expect(angleDistance(r.angles[2], c)).toBeLessThan(1e-9);
      }),
    );
  });

  it('quaternion → Euler → quaternion is the same rotation, angles in their ranges', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const r = toEuler(q, sequence, convention);
        expectSameRotation(fromEuler(r), q, r.singular ? 1e-6 : 1e-10);
        const [a, b, c] = r.angles;
        expect(Math.abs(a)).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(c)).toBeLessThanOrEqual(Math.PI);
        if (isProper(sequence)) expect(b >= 0 && b <= Math.PI).toBe(true);
        else expect(Math.abs(b)).toBeLessThanOrEqual(Math.PI / 2);
      }),
    );
  });

  it('at gimbal lock the result is flagged, deterministic, has angles[2] = 0, and is the same rotation', () => {
    const locks = isProper(sequence) ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2];
    fc.assert(
      fc.property(arbOuter(), fc.constantFrom(...locks), arbOuter(), (a, b, c) => {
        const q = fromEuler({ sequence, convention, angles: [a, b, c] });
        const r = toEuler(q, sequence, convention);
        expect(r.singular).toBe(true);
        expect(r.angles[2]).toBe(0);
        expect(toEuler(quat(-q.s, -q.x, -q.y, -q.z), sequence, convention)).toEqual(r);
        expectSameRotation(fromEuler(r), q, 1e-9);
      }),
    );
  });
});

describe('singularity tolerance', () => {
  it('β within the tolerance of 90° is singular, outside it is not', () => {
    const q = fromEuler({ sequence: 'XYZ', convention: 'intrinsic', angles: [0.2, Math.PI / 2 - 1e-9, 0.3] });
    expect(toEuler(q, 'XYZ').singular).toBe(true);
    const strict = toEuler(q, 'XYZ', 'intrinsic', 1e-12);
    expect(strict.singular).toBe(false);
    // So close to the lock each outer angle alone is ill-conditioned, but the rotation rebuilt from
    // them is still exact to rounding (a matrix-based extraction would lose about 1e-16/cos β ≈ 1e-7 here).
    expectSameRotation(fromEuler(strict), q, 1e-14);
  });

  it('the middle angle is accurate to rounding near the lock and on both sides of cos θ₂ = ±0.9', () => {
    // θ₂ (the proper sequence's middle angle, β + π/2 for Tait–Bryan) from acos where |cos θ₂| ≤ 0.9
    // and from atan2 nearer the lock, where acos would lose about half the digits (1e-8 at 1e-16
    // from the lock): the angle put in must come back to within a few rounding errors either way.
    const switchAt = Math.acos(0.9);
    const thetas = [1e-7, 1e-4, switchAt - 1e-9, switchAt + 1e-9, 1, Math.PI - switchAt, Math.PI - 1e-6];
    for (const sequence of EULER_SEQUENCES)
      for (const theta of thetas) {
        const middle = isProper(sequence) ? theta : theta - Math.PI / 2;
        const q = fromEuler({ sequence, convention: 'intrinsic', angles: [0.3, middle, -0.2] });
        const r = toEuler(q, sequence, 'intrinsic', 0);
        expect(Math.abs(r.angles[1] - middle), `${sequence} θ₂ = ${theta}`).toBeLessThan(2e-15);
      }
  });

  it('a tiny or huge multiple of a rotation gives the unit quaternion’s angles and flag', () => {
    // toEuler accepts any non-zero quaternion; the lock test must not underflow or overflow with it.
    const q = quat(0.7, 0.1, 0.5, 0.3);
    for (const sequence of EULER_SEQUENCES)
      for (const scale of [1e-100, 1e-60, 1e60]) {
        const unit = toEuler(q, sequence);
        const scaled = toEuler(quat(q.s * scale, q.x * scale, q.y * scale, q.z * scale), sequence);
        expect(scaled.singular, `${sequence} × ${scale}`).toBe(unit.singular);
        for (let i = 0; i < 3; i++) expectClose(scaled.angles[i]!, unit.angles[i]!, 1e-12);
      }
  });

  it('the zero quaternion has no Euler angles', () => {
    expect(() => toEuler(quat(0, 0, 0, 0), 'XYZ')).toThrow(/zero quaternion/);
  });
});
