// The trig normal form (product-to-sum, src/algebra/scalar/trig-linear.ts, chosen by simplifyTrig):
// the textbook identities by name, exact values where the angles add up to multiples of 15°
// (expected values computed here from Math.cos/Math.sin or by hand, never from the engine), and
// properties: every rewrite keeps the decimal value at random angles and is never longer.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import { unlessTooLarge } from './arbitraries';
import {
  ONE,
  PI,
  add,
  arccos,
  cos,
  div,
  equals,
  fromDegrees,
  int,
  isZero,
  linearize,
  mul,
  neg,
  pow,
  ratio,
  simplifyTrig,
  sin,
  sqrt,
  sqrtOf,
  squareRootUpToSign,
  sub,
  symbol,
  tan,
  termCount,
  toInfix,
  toNumber,
} from '../../src/algebra';

const theta = symbol('θ');
const phi = symbol('φ');
const a = symbol('a');
const b = symbol('b');
const deg = (d: number): Scalar => fromDegrees(int(d));
const sq = (x: Scalar): Scalar => mul(x, x);
const text = (x: Scalar): string => toInfix(simplifyTrig(x));
const rad = (d: number): number => (d * Math.PI) / 180;

describe('textbook identities', () => {
  it.each([
    ['cos²θ − sin²θ = cos(2θ)', sub(sq(cos(theta)), sq(sin(theta))), 'cos(2*θ)'],
    ['1 − 2 sin²θ = cos(2θ)', sub(ONE, mul(int(2), sq(sin(theta)))), 'cos(2*θ)'],
    ['2 cos²θ − 1 = cos(2θ)', sub(mul(int(2), sq(cos(theta))), ONE), 'cos(2*θ)'],
    ['2 sin θ cos θ = sin(2θ)', mul(int(2), mul(sin(theta), cos(theta))), 'sin(2*θ)'],
    ['cos²θ + sin²θ = 1', add(sq(cos(theta)), sq(sin(theta))), '1'],
    ['cos a cos b − sin a sin b = cos(a + b)', sub(mul(cos(a), cos(b)), mul(sin(a), sin(b))), 'cos(a + b)'],
    ['cos a cos b + sin a sin b = cos(a − b)', add(mul(cos(a), cos(b)), mul(sin(a), sin(b))), 'cos(a - b)'],
    ['sin a cos b + cos a sin b = sin(a + b)', add(mul(sin(a), cos(b)), mul(cos(a), sin(b))), 'sin(a + b)'],
    ['sin a cos b − cos a sin b = sin(a − b)', sub(mul(sin(a), cos(b)), mul(cos(a), sin(b))), 'sin(a - b)'],
    [
      'cos³θ − 3 cos θ sin²θ = cos(3θ) (de Moivre)',
      sub(pow(cos(theta), 3), mul(int(3), mul(cos(theta), sq(sin(theta))))),
      'cos(3*θ)',
    ],
    [
      '3 cos²θ sin θ − sin³θ = sin(3θ) (de Moivre)',
      sub(mul(int(3), mul(sq(cos(theta)), sin(theta))), pow(sin(theta), 3)),
      'sin(3*θ)',
    ],
    [
      'cos²(θ/2) − sin²(θ/2) = cos θ',
      sub(sq(cos(div(theta, int(2)))), sq(sin(div(theta, int(2))))),
      'cos(θ)',
    ],
  ])('%s', (_, x, expected) => {
    expect(text(x)).toBe(expected);
  });

  it('a quarter turn inside the angle: cos(θ + π/2) = −sin θ, sin(π/2 − θ) = cos θ, cos(θ + π) = −cos θ', () => {
    const quarter = div(PI, int(2));
    expect(equals(cos(add(theta, quarter)), neg(sin(theta)))).toBe(true);
    expect(equals(sin(sub(quarter, theta)), cos(theta))).toBe(true);
    expect(equals(cos(add(theta, PI)), neg(cos(theta)))).toBe(true);
    expect(equals(sin(add(theta, mul(ratio(3, 2), PI))), neg(cos(theta)))).toBe(true);
    expect(equals(tan(add(theta, PI)), tan(theta))).toBe(true);
  });
});

describe('angles that add up to multiples of 15° come out exact', () => {
  // (left, right) half angles: cos l cos r − sin l sin r = cos(l + r), sin l cos r + cos l sin r = sin(l + r)
  it.each([
    [25, 20, '√2/2 (45°)'],
    [10, 20, '√3/2 and 1/2 (30°)'],
    [5, 10, '(√6 + √2)/4 (15°)'],
    [40, 35, '(√6 − √2)/4 (75°)'],
    [50, 70, '−1/2 (120°)'],
    [100, 80, '−1 (180°)'],
  ])('cos %i° cos %i° − sin sin, and the sine: %s', (l, r) => {
    const c = simplifyTrig(sub(mul(cos(deg(l)), cos(deg(r))), mul(sin(deg(l)), sin(deg(r)))));
    const s = simplifyTrig(add(mul(sin(deg(l)), cos(deg(r))), mul(cos(deg(l)), sin(deg(r)))));
    // exact: no trig atom left, and the decimal value of cos(l + r), sin(l + r)
    for (const x of [c, s]) expect(toInfix(x)).not.toMatch(/cos|sin/);
    expect(toNumber(c)).toBeCloseTo(Math.cos(rad(l + r)), 12);
    expect(toNumber(s)).toBeCloseTo(Math.sin(rad(l + r)), 12);
  });

  it('the exact forms by hand: cos 45° = √2/2, cos 15° = (√6 + √2)/4, sin 75° likewise', () => {
    expect(text(sub(mul(cos(deg(25)), cos(deg(20))), mul(sin(deg(25)), sin(deg(20)))))).toBe('sqrt(2)/2');
    expect(
      equals(
        simplifyTrig(sub(mul(cos(deg(5)), cos(deg(10))), mul(sin(deg(5)), sin(deg(10))))),
        mul(ratio(1, 4), add(sqrtOf(6), sqrtOf(2))),
      ),
    ).toBe(true);
    expect(
      equals(
        simplifyTrig(add(mul(sin(deg(35)), cos(deg(40))), mul(cos(deg(35)), sin(deg(40))))),
        mul(ratio(1, 4), add(sqrtOf(6), sqrtOf(2))),
      ),
    ).toBe(true);
  });

  it('powers: cos³10° − 3 cos 10° sin²10° = cos 30° = √3/2 (rot(n, 20°)³ is rot(n, 60°))', () => {
    const c = cos(deg(10));
    const s = sin(deg(10));
    expect(equals(simplifyTrig(sub(pow(c, 3), mul(int(3), mul(c, sq(s))))), div(sqrtOf(3), int(2)))).toBe(
      true,
    );
    expect(equals(simplifyTrig(sub(mul(int(3), mul(sq(c), s)), pow(s, 3))), ratio(1, 2))).toBe(true);
  });

  it('sin 10° and cos 80° are one value: sin 10° − cos 40° cos 40° + sin 40° sin 40° = 0', () => {
    const x = add(sin(deg(10)), sub(mul(sin(deg(40)), sin(deg(40))), mul(cos(deg(40)), cos(deg(40)))));
    expect(isZero(simplifyTrig(x))).toBe(true);
  });
});

describe('square roots, arccos of a cosine', () => {
  it('√(sin²2) = sin 2 (positive), √(cos²2) = −cos 2 (cos 2 < 0); √(a²) stays a root', () => {
    expect(toInfix(sqrt(sq(sin(int(2)))))).toBe('sin(2)');
    expect(toInfix(sqrt(sq(cos(int(2)))))).toBe('-cos(2)');
    expect(toInfix(sqrt(sq(a)))).toBe('sqrt(a^2)');
  });

  it('squareRootUpToSign: a² + 2ab + b² → a + b, θ²/4 → θ/2, a² + b² → none', () => {
    expect(toInfix(squareRootUpToSign(add(add(sq(a), mul(int(2), mul(a, b))), sq(b)))!)).toBe('a + b');
    expect(toInfix(squareRootUpToSign(div(sq(theta), int(4)))!)).toBe('θ/2');
    expect(squareRootUpToSign(add(sq(a), sq(b)))).toBeNull();
  });

  it('arccos(cos 2) = 2, arccos(−cos 2) = π − 2, arccos(cos 4) and arccos(cos θ) stay', () => {
    expect(toInfix(arccos(cos(int(2))))).toBe('2');
    expect(toInfix(arccos(neg(cos(int(2)))))).toBe('pi - 2');
    expect(toInfix(arccos(cos(int(4))))).toMatch(/^arccos/);
    expect(toInfix(arccos(cos(theta)))).toMatch(/^arccos/);
  });
});

/** Random polynomials in cos and sin of a few angles, with symbolic and exact coefficients. */
const angle = fc.oneof(
  fc.constantFrom(theta, phi, div(theta, int(2)), add(theta, phi), sub(theta, phi)),
  fc.integer({ min: -36, max: 36 }).map((k) => deg(5 * k)),
);
const trigFactor = fc
  .tuple(fc.boolean(), angle, fc.integer({ min: 1, max: 3 }))
  .map(([c, x, n]) => pow(c ? cos(x) : sin(x), n));
const coefficient = fc.oneof(
  fc.integer({ min: -4, max: 4 }).map((n) => int(n)),
  fc.constantFrom(a, b, sqrtOf(2), div(sqrtOf(3), int(2))),
);
const trigTerm = fc
  .tuple(coefficient, fc.array(trigFactor, { minLength: 1, maxLength: 3 }))
  .map(([c, fs]) => fs.reduce(mul, c));
const trigPolynomial = fc.array(trigTerm, { minLength: 1, maxLength: 4 }).map((ts) => ts.reduce(add));

describe('properties at random angles', () => {
  const values = (t: number, f: number) => ({ θ: t, φ: f, a: 0.7, b: -1.3 });
  const randomAngle = fc.double({ min: -7, max: 7, noNaN: true });

  it('simplifyTrig and linearize keep the value, and simplifyTrig never gets longer (unless exact)', () => {
    fc.assert(
      fc.property(trigPolynomial, randomAngle, randomAngle, (x, t, f) => {
        const before = toNumber(x, values(t, f))!;
        const simplified = simplifyTrig(x);
        const linear = unlessTooLarge(() => linearize(x)) ?? x; // over MAX_HARMONICS it is not tried
        // never longer, except for an exact form (no cos or sin left), which may have up to 2n + 2 terms
        const exact = !/cos|sin/.test(toInfix(simplified));
        expect(termCount(simplified)).toBeLessThanOrEqual(exact ? 2 * termCount(x) + 2 : termCount(x));
        const tolerance = 1e-9 * Math.max(1, Math.abs(before)) * 100;
        expect(Math.abs(toNumber(simplified, values(t, f))! - before)).toBeLessThan(tolerance);
        expect(Math.abs(toNumber(linear, values(t, f))! - before)).toBeLessThan(tolerance);
      }),
      { numRuns: 150 },
    );
  });

  it('x − x in another form is 0: the normal form of p·(cos²u + sin²u) − p', () => {
    fc.assert(
      fc.property(trigPolynomial, angle, (p, u) => {
        const x = sub(mul(p, add(sq(cos(u)), sq(sin(u)))), p);
        expect(isZero(simplifyTrig(x))).toBe(true);
      }),
      { numRuns: 80 },
    );
  });

  // Angles whose cos and sin are atoms, either all symbolic (with exact offsets) or all numeric:
  // with an exact factor such as cos 15° the relation between cos 10° and cos 5° is an algebraic
  // one, outside this normal form, and so is that between cos(θ + 35°) and cos(θ + 5°).
  const symbolicAngle = fc.constantFrom(
    theta,
    phi,
    div(theta, int(2)),
    add(theta, phi),
    add(theta, deg(30)),
    sub(phi, deg(45)),
  );
  const numericAngle = fc
    .integer({ min: -36, max: 36 })
    .filter((k) => k % 3 !== 0)
    .map((k) => deg(5 * k));
  const pairOfAngles = fc.oneof(fc.tuple(symbolicAngle, symbolicAngle), fc.tuple(numericAngle, numericAngle));

  it('angle addition at random angles: cos l cos r − sin l sin r − cos(l + r) = 0, likewise sin', () => {
    fc.assert(
      fc.property(pairOfAngles, ([l, r]) => {
        const c = sub(sub(mul(cos(l), cos(r)), mul(sin(l), sin(r))), cos(add(l, r)));
        const s = sub(add(mul(sin(l), cos(r)), mul(cos(l), sin(r))), sin(add(l, r)));
        expect(isZero(simplifyTrig(c))).toBe(true);
        expect(isZero(simplifyTrig(s))).toBe(true);
      }),
      { numRuns: 120 },
    );
  });

  it('the quarter-turn shift keeps the value at random angles', () => {
    fc.assert(
      fc.property(fc.integer({ min: -8, max: 8 }), randomAngle, (k, t) => {
        const x = add(theta, mul(ratio(k, 2), PI));
        const v = t + (k * Math.PI) / 2;
        expect(toNumber(cos(x), { θ: t })).toBeCloseTo(Math.cos(v), 9);
        expect(toNumber(sin(x), { θ: t })).toBeCloseTo(Math.sin(v), 9);
      }),
      { numRuns: 60 },
    );
  });
});
