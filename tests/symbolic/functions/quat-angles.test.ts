// quat(M) and angles(q), the conversions back from a matrix and to the paper's Euler angles.
// Expected values come from elsewhere: three.js (setFromRotationMatrix, makeRotationFromQuaternion,
// Euler 'XYZ' = the paper's Rx(γ)·Ry(β)·Rz(α)), src/math's float toPaperEuler, and angles given
// as k·15° in the test itself. The exact results are compared exactly.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion } from 'three';
import type { Scalar } from '../../../src/algebra';
import { PI, equals, isZero, mul, ratio, toNumber } from '../../../src/algebra';
import { calculate } from '../../../src/symbolic/engine';
import type { Value } from '../../../src/symbolic/evaluate/value';
import { valueComponents } from '../../../src/symbolic/evaluate/value';
import { exactlyEqual } from '../../../src/symbolic/check/compare';
import { formatError } from '../../../src/i18n/errors';
import { toPaperEuler } from '../../../src/math/euler';
import { quat as mathQuat } from '../../../src/math/quat';

function value(input: string): Value {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${JSON.stringify(c.error)}`);
  return c.value;
}
const numbers = (v: Value): number[] => valueComponents(v).map((s) => toNumber(s) ?? Number.NaN);
const steps = (input: string): string => {
  const c = calculate(input);
  return c.ok ? c.derivation.steps.map((s) => s.explanation.en).join('\n') : '';
};

/** three.js's quaternion of a row-major 3×3 matrix, as [s, x, y, z] with s ≥ 0. */
function threeQuat(m: readonly number[]): number[] {
  const q = new Quaternion().setFromRotationMatrix(
    new Matrix4().set(m[0]!, m[1]!, m[2]!, 0, m[3]!, m[4]!, m[5]!, 0, m[6]!, m[7]!, m[8]!, 0, 0, 0, 0, 1),
  );
  const sign = q.w < 0 ? -1 : 1;
  return [q.w, q.x, q.y, q.z].map((c) => sign * c);
}

/** three.js's row-major rotation matrix of a quaternion. */
function threeMatrix(s: number, x: number, y: number, z: number): number[] {
  const e = new Matrix4().makeRotationFromQuaternion(new Quaternion(x, y, z, s).normalize()).elements;
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
}

const close = (a: readonly number[], b: readonly number[], eps = 1e-9): boolean =>
  a.length === b.length && a.every((x, n) => Math.abs(x - b[n]!) < eps);

const literal = (m: readonly number[]): string =>
  `((${m.slice(0, 3).join(', ')}), (${m.slice(3, 6).join(', ')}), (${m.slice(6).join(', ')}))`;

describe('quat(M), Shepperd', () => {
  it.each([
    ['90° about x (trace case)', [1, 0, 0, 0, 0, -1, 0, 1, 0], 'trace case'],
    ['180° about x (diagonal case x)', [1, 0, 0, 0, -1, 0, 0, 0, -1], 'diagonal case: 4x²'],
    ['180° about y', [-1, 0, 0, 0, 1, 0, 0, 0, -1], 'diagonal case: 4y²'],
    ['180° about z', [-1, 0, 0, 0, -1, 0, 0, 0, 1], 'diagonal case: 4z²'],
    ['120° about (1, 1, 1)', [0, 0, 1, 1, 0, 0, 0, 1, 0], 'trace case'],
    ['180° about (1, 1, 0)', [0, 1, 0, 1, 0, 0, 0, 0, -1], 'diagonal case: 4x²'],
  ])('%s: the quaternion three.js finds, exactly, by the case shown', (_, m, kase) => {
    const q = value(`quat(${literal(m)})`);
    expect(close(numbers(q), threeQuat(m))).toBe(true);
    expect(valueComponents(q).every((c) => toNumber(c) !== null)).toBe(true);
    expect(steps(`quat(${literal(m)})`)).toContain(kase);
  });

  it('an exact surd result: 90° about x is √2/2 + (√2/2)i', () => {
    const half = value('sqrt(2)/2');
    const q = value('quat(((1, 0, 0), (0, 0, -1), (0, 1, 0)))');
    expect(exactlyEqual(q, value('sqrt(2)/2 + sqrt(2)/2 i'))).toBe(true);
    expect(half.kind).toBe('scalar');
  });

  it('gives the representative with s > 0 and says so when the method finds the other', () => {
    const q = value('quat(matrix(rot((1, 0, 0), 210°)))');
    expect(exactlyEqual(q, value('-rot((1, 0, 0), 210°)'))).toBe(true);
    expect(steps('quat(matrix(rot((1, 0, 0), 210°)))')).toContain('s < 0');
  });

  it('property: quat(matrix(q)) = ±q/‖q‖ exactly for integer q, and agrees with three.js', () => {
    const component = fc.integer({ min: -6, max: 6 });
    fc.assert(
      fc.property(fc.tuple(component, component, component, component), ([s, x, y, z]) => {
        fc.pre(s !== 0 || x !== 0 || y !== 0 || z !== 0);
        const q = `(${s} + ${x}i + ${y}j + ${z}k)`;
        const back = value(`quat(matrix(${q}))`);
        const unit = value(`normalize${q}`);
        expect(exactlyEqual(back, unit) || exactlyEqual(back, value(`-normalize${q}`))).toBe(true);
        expect(close(numbers(back), threeQuat(threeMatrix(s, x, y, z)), 1e-9)).toBe(true);
      }),
      { numRuns: 30 },
    );
  }, 30_000);

  it('rejects a reflection and a matrix that is not orthonormal, at the argument, in both languages', () => {
    for (const [input, en, de] of [
      [
        'quat(((1, 0, 0), (0, 1, 0), (0, 0, -1)))',
        'det M = −1, not 1 (a reflection)',
        'det M = −1, nicht 1 (eine Spiegelung)',
      ],
      [
        'quat(((1, 1, 0), (0, 1, 0), (0, 0, 1)))',
        'row 1 does not have length 1',
        'Zeile 1 hat nicht die Länge 1',
      ],
      [
        'quat(((0.6, 0.8, 0), (0.6, 0.8, 0), (0, 0, 1)))',
        'rows 1 and 2 are not perpendicular',
        'die Zeilen 1 und 2 stehen nicht senkrecht',
      ],
    ] as const) {
      const c = calculate(input);
      expect(c.ok).toBe(false);
      if (c.ok) continue;
      expect(c.error.start).toBe(5);
      expect(c.error.end).toBe(input.length - 1);
      expect(formatError(c.error, 'en')).toContain(en);
      expect(formatError(c.error, 'de')).toContain(de);
    }
  });

  it('rejects a quaternion argument and a matrix with variables', () => {
    const wrongKind = calculate('quat(1 + i)');
    expect(!wrongKind.ok && wrongKind.error.code).toBe('type-mismatch');
    const symbolic = calculate('quat(matrix(a + bi))');
    expect(!symbolic.ok && symbolic.error.code).toBe('needs-numbers');
  });
});

/** k·15° in radians, exactly. */
const fifteen = (k: number): Scalar => mul(ratio(k, 12), PI);

describe('angles(q), the paper’s α, β, γ', () => {
  it('property: angles(quat(euler(α, β, γ))) = (α, β, γ) exactly for multiples of 15° (|β| < 90°)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -11, max: 12 }),
        fc.integer({ min: -5, max: 5 }),
        fc.integer({ min: -11, max: 12 }),
        (a, b, g) => {
          const v = value(`angles(quat(euler(${15 * a}°, ${15 * b}°, ${15 * g}°)))`);
          const [alpha, beta, gamma] = valueComponents(v);
          expect(equals(alpha!, fifteen(a)) || (a === 0 && isZero(alpha!))).toBe(true);
          expect(equals(beta!, fifteen(b)) || (b === 0 && isZero(beta!))).toBe(true);
          expect(equals(gamma!, fifteen(g)) || (g === 0 && isZero(gamma!))).toBe(true);
        },
      ),
      { numRuns: 30 },
    );
  }, 30_000);

  it('agrees with src/math toPaperEuler and with three.js Euler XYZ for integer q; euler(angles(q)) = matrix(q)', () => {
    const component = fc.integer({ min: -5, max: 5 });
    fc.assert(
      fc.property(fc.tuple(component, component, component, component), ([s, x, y, z]) => {
        fc.pre(s !== 0 || x !== 0 || y !== 0 || z !== 0);
        const got = numbers(value(`angles(${s} + ${x}i + ${y}j + ${z}k)`));
        const expected = toPaperEuler(mathQuat(s, x, y, z));
        fc.pre(!expected.singular);
        expect(close(got, [expected.alpha, expected.beta, expected.gamma], 1e-9)).toBe(true);
        // three.js: intrinsic XYZ (γ, β, α) is the paper's Rx(γ)·Ry(β)·Rz(α)
        const e = new Matrix4().makeRotationFromEuler(new Euler(got[2], got[1], got[0], 'XYZ')).elements;
        const fromAngles = [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
        expect(close(fromAngles, threeMatrix(s, x, y, z), 1e-9)).toBe(true);
      }),
      { numRuns: 40 },
    );
  });

  it('euler(angles(q)) = matrix(q) exactly where the angles are multiples of 15°', () => {
    const q = 'rot((0, 1, 0), 60°)·rot((0, 0, 1), 30°)'; // Ry(60°)·Rz(30°) = euler(30°, 60°, 0)
    const [a, b, g] = valueComponents(value(`angles(${q})`));
    const deg = (s: Scalar): number => Math.round(((toNumber(s) ?? Number.NaN) * 180) / Math.PI);
    expect(exactlyEqual(value(`euler(${deg(a!)}°, ${deg(b!)}°, ${deg(g!)}°)`), value(`matrix(${q})`))).toBe(
      true,
    );
    expect([a, b, g].map((s) => deg(s!))).toEqual([30, 60, 0]);
    expect(steps(`angles(${q})`)).toContain('exactly M');
  });

  it('k·15° angles from half angles the algebra cannot reduce: exact angles, the check said to be numeric', () => {
    const q = 'rot((0, 1, 0), 45°)·rot((0, 0, 1), 30°)';
    const [a, b, g] = valueComponents(value(`angles(${q})`));
    expect(equals(a!, fifteen(2)) && equals(b!, fifteen(3)) && isZero(g!)).toBe(true);
    expect(steps(`angles(${q})`)).toMatch(/exactly M|checked numerically/);
  });

  it.each([
    ['euler(30°, 90°, 15°)', [45, 90, 0], 'only α + γ'],
    ['euler(30°, -90°, 15°)', [15, -90, 0], 'only α − γ'],
  ])('gimbal lock %s: γ = 0 and α carries what is determined', (m, expected, text) => {
    const v = value(`angles(quat(${m}))`);
    expect(
      valueComponents(v).every(
        (c, n) => equals(c, fifteen(expected[n]! / 15)) || (expected[n] === 0 && isZero(c)),
      ),
    ).toBe(true);
    expect(steps(`angles(quat(${m}))`)).toContain(text);
    expect(steps(`angles(quat(${m}))`)).toContain('by convention γ = 0');
  });

  it('rejects 0 and variables, at the argument', () => {
    const zero = calculate('angles(0)');
    expect(!zero.ok && zero.error.code).toBe('zero-quaternion');
    const symbolic = calculate('angles(a + bi)');
    expect(!symbolic.ok && [symbolic.error.code, symbolic.error.start]).toEqual(['needs-numbers', 7]);
  });
});
