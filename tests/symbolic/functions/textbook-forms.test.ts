// exp, log and powers in textbook form with their working, and angles that add when rotations
// about one axis are composed. Expected values are computed independently: by hand (noted beside
// them) or with the floating-point quaternions of src/math; never from the engine's own output.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { toNumber, toText } from '../../../src/algebra';
import * as M from '../../../src/math';
import { calculate, valueComponents } from '../../../src/symbolic';

function ok(input: string) {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c;
}
const exactly = (input: string): string[] => valueComponents(ok(input).value).map((x) => toText(x));
const numbers = (input: string, values: Record<string, number> = {}): number[] =>
  valueComponents(ok(input).value).map((x) => toNumber(x, values)!);
const rules = (input: string): string[] => ok(input).derivation.steps.map((s) => s.rule);
const components = (q: M.Quat): number[] => [q.s, q.x, q.y, q.z];
const rad = (d: number): number => (d * Math.PI) / 180;
function expectClose(actual: readonly number[], expected: readonly number[], digits = 9): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((a, n) => expect(a).toBeCloseTo(expected[n]!, digits));
}

describe('angles add: rotations about one axis', () => {
  it('rot(n, 50°)·rot(n, 40°) is rot(n, 90°) = √2/2 + √2/2·k, exact', () => {
    // cos 45° = sin 45° = √2/2 (right isosceles triangle)
    expect(exactly('rot((0,0,1), 50°)*rot((0,0,1), 40°)')).toEqual(['√2/2', '0', '0', '√2/2']);
  });

  it('rot(n, 20°)³ is rot(n, 60°) = √3/2 + 1/2·n, by de Moivre with its working', () => {
    // cos 30° = √3/2, sin 30° = 1/2
    expect(exactly('rot((1,0,0), 20°)^3')).toEqual(['√3/2', '1/2', '0', '0']);
    expect(rules('rot((1,0,0), 20°)^3')).toEqual([
      'given',
      'substitute',
      'polar',
      'de-moivre',
      'evaluate',
      'simplify',
      'check',
      'result',
    ]);
  });

  it('cos(θ)^2 - sin(θ)^2 is cos(2θ), 2 sin θ cos θ is sin(2θ)', () => {
    expect(exactly('cos(θ)^2 - sin(θ)^2')).toEqual(['cos(2θ)']);
    expect(exactly('2*sin(θ)*cos(θ)')).toEqual(['sin(2θ)']);
  });

  it('rot(n, 10°)·rot(n, 20°) is (√6 + √2)/4 + (√6 − √2)/4·n (cos 15°, sin 15° by the half angle)', () => {
    expect(exactly('rot((0,1,0), 10°)*rot((0,1,0), 20°)')).toEqual(['(√6 + √2)/4', '0', '(√6 − √2)/4', '0']);
  });

  it('random angles about one axis: the product is rot(n, α + β) (src/math), exact at multiples of 30°', () => {
    fc.assert(
      fc.property(fc.integer({ min: -72, max: 72 }), fc.integer({ min: -72, max: 72 }), (a, b) => {
        const n = M.vec3(0, 0, 1);
        const expected = M.fromAxisAngle(n, rad(5 * (a + b)));
        const got = numbers(`rot((0,0,1), ${5 * a}°)*rot((0,0,1), ${5 * b}°)`);
        expectClose(got, components(expected));
        if ((a + b) % 6 === 0)
          for (const c of exactly(`rot((0,0,1), ${5 * a}°)*rot((0,0,1), ${5 * b}°)`))
            expect(c).not.toMatch(/cos|sin/);
      }),
      { numRuns: 20 },
    );
  }, 30_000);
});

describe('exp in textbook form', () => {
  it('exp(a·i) = cos a + sin a·i, not cos(√(a²)) + …', () => {
    expect(exactly('exp(a*i)')).toEqual(['cos a', 'sin a', '0', '0']);
    expect(exactly('exp(θ*(0,0,1))')).toEqual(['cos θ', '0', '0', 'sin θ']);
  });

  it('exp(θ·n̂) = cos θ + n̂ sin θ for a unit axis n̂ = (1, 1, 1)/√3, at random θ', () => {
    fc.assert(
      fc.property(fc.double({ min: -6, max: 6, noNaN: true }), (t) => {
        const n = 1 / Math.sqrt(3);
        const expected = [Math.cos(t), n * Math.sin(t), n * Math.sin(t), n * Math.sin(t)];
        expectClose(numbers('exp(θ*(1,1,1)/sqrt(3))', { θ: t }), expected);
      }),
      { numRuns: 30 },
    );
  });

  it('exp of random quaternions agrees with src/math', () => {
    const small = fc.integer({ min: -3, max: 3 });
    fc.assert(
      fc.property(small, small, small, small, (s, x, y, z) => {
        const expected = M.exp(M.quat(s / 2, x, y, z));
        expectClose(numbers(`exp(${s}/2 + ${x}i + ${y}j + ${z}k)`), components(expected), 7);
      }),
      { numRuns: 30 },
    );
  });

  it('the working names the parity rule where |v| = √(a²) is replaced by a', () => {
    expect(rules('exp(a*i)')).toContain('parity');
    expect(rules('exp(2i)')).not.toContain('parity');
  });
});

describe('log in textbook form', () => {
  it('log(exp(2i)) = 2i: arccos(cos 2) = 2 because 2 lies in [0, π]', () => {
    expect(exactly('log(exp(2i))')).toEqual(['0', '2', '0', '0']);
    const angle = ok('log(exp(2i))').derivation.steps.find((s) => s.rule === 'angle')!;
    expect(angle.explanation.en).toContain('arccos(cos x) = x');
  });

  it('log(exp(4i)) is not 4i: 4 > π, the angle is 2π − 4 about −i', () => {
    // exp(4i) = cos 4 + i sin 4 with sin 4 < 0: angle arccos(cos 4) = 2π − 4, axis −i
    expectClose(numbers('log(exp(4i))'), [0, -(2 * Math.PI - 4), 0, 0]);
  });

  it('log of random quaternions agrees with src/math, and exp(log q) = q', () => {
    const small = fc.integer({ min: -3, max: 3 });
    fc.assert(
      fc.property(small, small, small, small, (s, x, y, z) => {
        fc.pre(x !== 0 || y !== 0 || z !== 0);
        const q = `${s} + ${x}i + ${y}j + ${z}k`;
        expectClose(numbers(`log(${q})`), components(M.log(M.quat(s, x, y, z))), 7);
        expectClose(numbers(`exp(log(${q}))`), [s, x, y, z], 7);
      }),
      { numRuns: 25 },
    );
  });
});

describe('powers with their working', () => {
  it('(1 + i)³ = −2 + 2i by de Moivre: √2³(cos 135° + i sin 135°); by hand (1 + i)² = 2i, 2i(1 + i) = −2 + 2i', () => {
    expect(exactly('(1 + i)^3')).toEqual(['-2', '2', '0', '0'].map((x) => x.replace('-', '−')));
    const r = rules('(1 + i)^3');
    expect(r).toContain('de-moivre');
    expect(r.length).toBeGreaterThan(4);
  });

  it('(1 + 2i + 3j + 4k)³ by repeated products: q² = −28 + 4i + 6j + 8k, q³ = −86 − 52i − 78j − 104k', () => {
    // by hand: q² = [1 − 29, 2·(2, 3, 4)]; q³ = [−28 − (4, 6, 8)·(2, 3, 4), −28·(2, 3, 4) + (4, 6, 8)]
    expect(exactly('(1 + 2i + 3j + 4k)^3')).toEqual(['−86', '−52', '−78', '−104']);
    expect(rules('(1 + 2i + 3j + 4k)^3').filter((x) => x === 'power')).toHaveLength(2);
  });

  it('random quaternions to random powers agree with repeated float products (src/math)', () => {
    const small = fc.integer({ min: -2, max: 2 });
    fc.assert(
      fc.property(small, small, small, small, fc.integer({ min: -4, max: 9 }), (s, x, y, z, n) => {
        fc.pre((s !== 0 || x !== 0 || y !== 0 || z !== 0) && n !== 0 && n !== 1);
        let q = M.quat(s, x, y, z);
        if (n < 0) q = M.inverse(q);
        let p = M.quat(1, 0, 0, 0);
        for (let k = 0; k < Math.abs(n); k++) p = M.mul(p, q);
        const got = numbers(`(${s} + ${x}i + ${y}j + ${z}k)^(${n})`);
        got.forEach((g, c) => expect(g).toBeCloseTo(components(p)[c]!, 6));
      }),
      { numRuns: 40 },
    );
  });
});
