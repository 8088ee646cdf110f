// slerp on the shorter arc, as three.js, gl-matrix and src/math take it, with its working; slerplong
// on the great arc as given. Expected values are worked out by hand from the definition
// slerp(a, b, t) = sin((1 − t)Ω)/sin Ω·â + sin(tΩ)/sin Ω·b̂ with cos Ω = â·b̂, or taken from src/math.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { toNumber, toText } from '../../../src/algebra';
import * as M from '../../../src/math';
import { calculate, valueComponents } from '../../../src/symbolic';
import { displayValue } from '../display-value';

function value(input: string): number[] {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return valueComponents(c.value).map((x) => toNumber(x)!);
}

function exactly(input: string): string[] {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return valueComponents(c.value).map((x) => toText(x));
}

const rules = (input: string): string[] => {
  const c = calculate(input);
  if (!c.ok) throw new Error(input);
  return c.derivation.steps.map((s) => s.rule);
};

describe('slerp takes the shorter arc', () => {
  it('halfway between rot(k, 30°) and rot(k, 330°) is 1, not the half turn k', () => {
    // rot(k, 330°) = cos 165° + sin 165°·k has â·b̂ = cos 15° cos 165° + sin 15° sin 165° = cos 150° < 0:
    // −b̂ = rot(k, −30°), and halfway between rot(k, 30°) and rot(k, −30°) is rot(k, 0°) = 1
    expect(exactly('slerp(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/2)')).toEqual(['1', '0', '0', '0']);
    expect(value('slerplong(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/2)')).toEqual([0, 0, 0, 1]);
  });

  it('1 and −1 are the same rotation: slerp between them is 1; slerplong has no unique arc', () => {
    expect(exactly('slerp(1, -1, 1/2)')).toEqual(['1', '0', '0', '0']);
    const long = calculate('slerplong(1, -1, 1/2)');
    expect(long.ok ? null : long.error.code).toBe('slerp-opposite');
  });

  it('agrees with src/math slerp on random rotations (multiples of 15°, so the engine is exact)', () => {
    const axis = fc.constantFrom('(1,0,0)', '(0,1,0)', '(0,0,1)', '(1,1,0)', '(0,1,-1)');
    const angle = fc.integer({ min: -23, max: 23 }).map((n) => n * 15);
    fc.assert(
      fc.property(axis, angle, axis, angle, fc.constantFrom('1/3', '1/2', '3/4'), (na, a, nb, b, t) => {
        const got = value(`slerp(rot(${na}, ${a}°), rot(${nb}, ${b}°), ${t})`);
        const axisOf = (s: string) =>
          M.normalizeVec3(M.vec3(...(JSON.parse(`[${s.slice(1, -1)}]`) as [number, number, number])));
        const qa = M.fromAxisAngle(axisOf(na), (a * Math.PI) / 180);
        const qb = M.fromAxisAngle(axisOf(nb), (b * Math.PI) / 180);
        const [p, q] = t.split('/').map(Number) as [number, number];
        // at â·b̂ = 0 both arcs are 90°: either is right, and rounding decides for src/math
        fc.pre(Math.abs(M.dot(qa, qb)) > 1e-9);
        const want = M.slerp(qa, qb, p / q);
        got.forEach((x, n) => expect(x).toBeCloseTo([want.s, want.x, want.y, want.z][n]!, 9));
      }),
      { numRuns: 40 },
    );
  });
});

describe('the working of slerp', () => {
  it('shows the dot product, the flip, Ω, the weights and the weighted sum', () => {
    expect(rules('slerp(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/3)')).toEqual([
      'given',
      'substitute',
      'substitute',
      'dot-product',
      'sign-flip',
      'angle',
      'weights',
      'weights',
      'formula',
      'simplify',
      'result',
    ]);
    // inputs that are not unit quaternions are normalized first; no flip when â·b̂ ≥ 0
    expect(rules('slerp(1 + i, 2j, 1/3)')).toEqual([
      'given',
      'substitute',
      'substitute',
      'normalize',
      'normalize',
      'dot-product',
      'angle',
      'weights',
      'weights',
      'formula',
      'simplify',
      'result',
    ]);
  });

  it.each([
    'slerp(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/3)',
    'slerp(1, rot((0,0,1), 90°), 1/2)',
    'slerp(1 + i, 2j, 1/3)',
    'slerplong(rot(i, 40°), -rot(j, 100°), 1/4)',
  ])('%s: the weighted sum is the result, in value', (input) => {
    const c = calculate(input);
    if (!c.ok) throw new Error(input);
    const sum = c.derivation.steps.find((s) => s.rule === 'formula')!;
    const shown = displayValue(sum.expr, new Map())!;
    const got = valueComponents(shown).map((x) => toNumber(x)!);
    value(input).forEach((x, n) => expect(got[n]).toBeCloseTo(x, 12));
  });

  it('says why it flips, in both languages, and warns when the sign of â·b̂ is open', () => {
    const c = calculate('slerp(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/2)');
    if (!c.ok) throw new Error('rejected');
    const flip = c.derivation.steps.find((s) => s.rule === 'sign-flip')!;
    expect(flip.explanation.en).toContain('same rotation');
    expect(flip.explanation.de).toContain('dieselbe Drehung');
    const open = calculate('slerp(a + bi, c + dj, 1/2)');
    if (!open.ok) throw new Error('rejected');
    expect(open.derivation.steps.find((s) => s.rule === 'sign-flip')?.explanation.en).toContain('depends on');
  });
});
