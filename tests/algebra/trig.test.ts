import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import {
  ONE,
  PI,
  add,
  asPiMultiple,
  cos,
  div,
  equals,
  fromDegrees,
  int,
  isRational,
  mul,
  neg,
  pow,
  rat,
  ratio,
  sin,
  sqrtOf,
  sub,
  symbol,
  tan,
  toDegreesIfNice,
  toInfix,
  toNumber,
} from '../../src/algebra';

const DEG = Math.PI / 180;
const multiplesOf15 = Array.from({ length: 97 }, (_, i) => (i - 48) * 15); // −720° … 720°

function closeTo(x: Scalar, expected: number): void {
  const v = toNumber(x);
  expect(v).not.toBeNull();
  expect(Math.abs(v! - expected)).toBeLessThan(1e-12);
}

describe('exact cos, sin, tan at every multiple of 15° (−720° … 720°)', () => {
  it.each(multiplesOf15)('%i°: exact, and equal to Math.cos/sin/tan', (d) => {
    const angle = fromDegrees(int(d));
    const c = cos(angle);
    const s = sin(angle);
    // no atom left: a sum of rational multiples of roots
    expect(c.num.every((t) => t.factors.length === 0)).toBe(true);
    expect(s.num.every((t) => t.factors.length === 0)).toBe(true);
    closeTo(c, Math.cos(d * DEG));
    closeTo(s, Math.sin(d * DEG));
    if (Math.abs(Math.cos(d * DEG)) < 1e-9)
      expect(() => tan(angle)).toThrow(expect.objectContaining({ code: 'tan-undefined' }));
    else closeTo(tan(angle), Math.tan(d * DEG));
  });

  it.each(multiplesOf15)('%i°: the same in radians (kπ/12)', (d) => {
    const radians = mul(ratio(d, 180), PI);
    expect(equals(cos(radians), cos(fromDegrees(int(d))))).toBe(true);
    expect(equals(sin(radians), sin(fromDegrees(int(d))))).toBe(true);
  });

  it.each(multiplesOf15)(
    '%i°: sin² + cos² = 1, cos 2x = 2cos²x − 1, sin 2x = 2 sin x cos x, exactly',
    (d) => {
      const x = fromDegrees(int(d));
      const c = cos(x);
      const s = sin(x);
      expect(equals(add(mul(s, s), mul(c, c)), ONE)).toBe(true);
      const twoX = fromDegrees(int(2 * d));
      expect(equals(cos(twoX), sub(mul(int(2), mul(c, c)), ONE))).toBe(true);
      expect(equals(sin(twoX), mul(int(2), mul(s, c)))).toBe(true);
      if (!equals(c, int(0))) expect(equals(mul(tan(x), c), s)).toBe(true);
    },
  );

  // Worked by hand with the half-angle formula: cos²15° = (1 + cos 30°)/2 = (2 + √3)/4, and
  // ((√6 + √2)/4)² = (6 + 2 + 2√12)/16 = (8 + 4√3)/16 = (2 + √3)/4; sin 15° = √((1 − cos 30°)/2) =
  // (√6 − √2)/4 likewise; tan 15° = (√6 − √2)/(√6 + √2) = (8 − 4√3)/4 = 2 − √3.
  const r6 = sqrtOf(6);
  const r2 = sqrtOf(2);
  const r3 = sqrtOf(3);
  const quarter = (x: Scalar): Scalar => mul(ratio(1, 4), x);
  it.each([
    ['cos 15°', () => cos(fromDegrees(int(15))), quarter(add(r6, r2))],
    ['sin 15°', () => sin(fromDegrees(int(15))), quarter(sub(r6, r2))],
    ['cos 75°', () => cos(fromDegrees(int(75))), quarter(sub(r6, r2))],
    ['cos 105°', () => cos(fromDegrees(int(105))), quarter(sub(r2, r6))],
    ['sin −15°', () => sin(fromDegrees(int(-15))), quarter(sub(r2, r6))],
    ['cos 30°', () => cos(fromDegrees(int(30))), mul(ratio(1, 2), r3)],
    ['sin 60°', () => sin(fromDegrees(int(60))), mul(ratio(1, 2), r3)],
    ['cos 45°', () => cos(fromDegrees(int(45))), mul(ratio(1, 2), r2)],
    ['cos 60°', () => cos(fromDegrees(int(60))), ratio(1, 2)],
    ['cos 120°', () => cos(fromDegrees(int(120))), ratio(-1, 2)],
    ['sin 210°', () => sin(fromDegrees(int(210))), ratio(-1, 2)],
    ['cos 180°', () => cos(fromDegrees(int(180))), int(-1)],
    ['cos 390°', () => cos(fromDegrees(int(390))), mul(ratio(1, 2), r3)],
    ['tan 15°', () => tan(fromDegrees(int(15))), sub(int(2), r3)],
    ['tan 75°', () => tan(fromDegrees(int(75))), add(int(2), r3)],
    ['tan 30°', () => tan(fromDegrees(int(30))), mul(ratio(1, 3), r3)],
    ['tan 135°', () => tan(fromDegrees(int(135))), int(-1)],
    ['tan −60°', () => tan(fromDegrees(int(-60))), neg(r3)],
  ])('%s', (_, make, expected) => {
    expect(equals(make(), expected)).toBe(true);
  });

  it('cos 15° prints as (√6 + √2)/4 and tan 15° as 2 − √3', () => {
    expect(toInfix(cos(fromDegrees(int(15))))).toBe('(sqrt(6) + sqrt(2))/4');
    expect(toInfix(sin(fromDegrees(int(15))))).toBe('(sqrt(6) - sqrt(2))/4');
    expect(toInfix(tan(fromDegrees(int(15))))).toBe('2 - sqrt(3)');
  });

  it('tan at 90°, 270°, −90° is tan-undefined with the angle', () => {
    for (const d of [90, 270, -90, 450]) {
      try {
        tan(fromDegrees(int(d)));
        expect.unreachable();
      } catch (e) {
        expect(e).toMatchObject({ code: 'tan-undefined', params: { angle: `${d}°` } });
      }
    }
  });
});

describe('other angles stay atoms', () => {
  const theta = symbol('θ');
  it('cos(22.5°) = cos(π/8) is an atom with the right decimal value', () => {
    const c = cos(fromDegrees(ratio(45, 2)));
    expect(toInfix(c)).toBe('cos(pi/8)');
    expect(isRational(c)).toBe(false);
    closeTo(c, Math.cos(Math.PI / 8));
  });

  it('reduces rational multiples of π to [0, π/2] by symmetry', () => {
    const at = (q: [number, number]): Scalar => mul(ratio(q[0], q[1]), PI);
    expect(toInfix(cos(at([7, 8])))).toBe('-cos(pi/8)');
    expect(toInfix(cos(at([-1, 8])))).toBe('cos(pi/8)');
    expect(toInfix(cos(at([15, 8])))).toBe('cos(pi/8)');
    expect(toInfix(sin(at([9, 8])))).toBe('-sin(pi/8)');
    expect(toInfix(sin(at([7, 8])))).toBe('sin(pi/8)');
    expect(toInfix(sin(at([-1, 8])))).toBe('-sin(pi/8)');
    expect(toInfix(tan(at([5, 8])))).toBe('-tan(3*pi/8)');
    expect(toInfix(tan(at([9, 8])))).toBe('tan(pi/8)');
  });

  it('the reduction keeps the decimal value for random rational multiples of π', () => {
    fc.assert(
      fc.property(fc.integer({ min: -200, max: 200 }), fc.integer({ min: 1, max: 48 }), (p, q) => {
        const angle = mul(ratio(p, q), PI);
        const x = (p / q) * Math.PI;
        closeTo(cos(angle), Math.cos(x));
        closeTo(sin(angle), Math.sin(x));
        if (Math.abs(Math.cos(x)) > 1e-3) {
          const v = toNumber(tan(angle))!;
          expect(Math.abs(v - Math.tan(x))).toBeLessThan(1e-9 * Math.max(1, Math.abs(v)));
        }
      }),
    );
  });

  it('symbolic angles: cos(−θ) = cos θ, sin(−θ) = −sin θ, tan(−θ) = −tan θ', () => {
    expect(equals(cos(neg(theta)), cos(theta))).toBe(true);
    expect(equals(sin(neg(theta)), neg(sin(theta)))).toBe(true);
    expect(equals(tan(neg(theta)), neg(tan(theta)))).toBe(true);
    const a = symbol('a');
    const b = symbol('b');
    expect(equals(sin(sub(b, a)), neg(sin(sub(a, b))))).toBe(true);
    expect(toInfix(cos(div(theta, int(2))))).toBe('cos(θ/2)');
    expect(toInfix(cos(div(neg(theta), int(2))))).toBe('cos(θ/2)');
    expect(toNumber(cos(theta))).toBeNull();
    expect(toNumber(cos(theta), { θ: 0.3 })).toBeCloseTo(Math.cos(0.3), 15);
  });

  it('cos 1 (radians, not a multiple of π) stays an atom', () => {
    expect(toInfix(cos(int(1)))).toBe('cos(1)');
    expect(toInfix(sin(int(-1)))).toBe('-sin(1)');
    closeTo(cos(int(1)), Math.cos(1));
  });
});

describe('degrees', () => {
  it('fromDegrees(d) = d·π/180', () => {
    expect(toInfix(fromDegrees(int(30)))).toBe('pi/6');
    expect(toInfix(fromDegrees(symbol('α')))).toBe('pi*α/180');
    expect(equals(fromDegrees(int(180)), PI)).toBe(true);
  });

  it('toDegreesIfNice for rational multiples of π only', () => {
    expect(toDegreesIfNice(div(PI, int(8)))).toEqual(rat(45, 2));
    expect(toDegreesIfNice(mul(int(-3), PI))).toEqual(rat(-540));
    expect(toDegreesIfNice(int(0))).toEqual(rat(0));
    expect(toDegreesIfNice(symbol('θ'))).toBeNull();
    expect(toDegreesIfNice(int(1))).toBeNull();
    expect(toDegreesIfNice(pow(PI, 2))).toBeNull();
    expect(asPiMultiple(mul(ratio(1, 12), PI))).toEqual(rat(1, 12));
  });
});
