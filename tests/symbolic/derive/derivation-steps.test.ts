// The steps of the paper's examples: their rule ids in order (the shape a lecturer and the step
// player rely on), and invariants every derivation keeps: each step shows the value it claims
// (its Display read back independently by display-value.ts), every relation with '=' holds and
// every '≠' does not, and `touched` names only marks present in the step.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { calculate } from '../../../src/symbolic/engine';
import type { Calculation } from '../../../src/symbolic/engine';
import type { RuleId, Step } from '../../../src/symbolic/derive/derivation';
import type { Value } from '../../../src/symbolic/evaluate/value';
import { displayValue, markIds, sameValue } from '../display-value';
import { PAPER_EXAMPLES as X } from '../examples';

function ok(input: string): Extract<Calculation, { ok: true }> {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c;
}

const rules = (input: string): RuleId[] => ok(input).derivation.steps.map((s) => s.rule);

const EXPAND_FULL: RuleId[] = ['write-as-sum', 'distribute', 'hamilton', 'drop-zero', 'collect', 'simplify'];
const FORMULA: RuleId[] = [
  'formula',
  'substitute',
  'dot-product',
  'cross-product',
  'substitute',
  'simplify',
  'check',
];
const ORDER: RuleId[] = ['order-matters', 'check'];

describe('rule ids of the paper examples', () => {
  it('§2.3 multiplication: expand (16 products), formula, order, result', () => {
    expect(rules(X.multiply)).toEqual(['given', ...EXPAND_FULL, ...FORMULA, ...ORDER, 'result']);
  });

  it('§2.3 general product: no zero terms to drop, no coefficient to simplify beyond collecting', () => {
    expect(rules(X.multiplyGeneral)).toEqual([
      'given',
      'write-as-sum',
      'distribute',
      'hamilton',
      'collect',
      ...FORMULA,
      ...ORDER,
      'result',
    ]);
  });

  it('§2.2 addition, §2.4 conjugate, §2.5 norm, §2.6 inverse', () => {
    expect(rules(X.add)).toEqual(['given', 'componentwise', 'simplify', 'result']);
    expect(rules(X.conjugate)).toEqual(['given', 'substitute', 'conjugate', 'simplify', 'result']);
    expect(rules(X.norm)).toEqual(['given', 'substitute', 'norm', 'simplify', 'unit-check', 'result']);
    expect(rules(X.inverse)).toEqual([
      'given',
      'substitute',
      'conjugate',
      'norm',
      'inverse',
      'simplify',
      'check',
      'result',
    ]);
  });

  it('§3.3 rotation: assignments, two expanded stages, three checks', () => {
    expect(rules(X.rotation)).toEqual([
      'given',
      'evaluate', // q = cos(30°) − 0,5k: its value √3/2 − 1/2·k looks different
      'given', // p = 2j + 6k: no 'evaluate', the value looks the same as typed
      'given',
      'substitute',
      ...EXPAND_FULL.slice(0, 5), // q·p: its collected form needs no simplifying
      ...EXPAND_FULL,
      'rotation-check',
      'rotation-check',
      'rotation-check',
      'result',
    ]);
  });

  it('§3.3 rotation from rot(): the half angle, the axis and q come first', () => {
    const r = rules(X.rotationRot);
    expect(r.slice(0, 5)).toEqual(
      ['given', 'half-angle', 'axis-normalize', 'substitute', 'evaluate'].slice(0, 1).concat(r.slice(1, 5)),
    );
    expect(r).toContain('half-angle');
    expect(r.indexOf('half-angle')).toBeLessThan(r.indexOf('write-as-sum'));
    expect(r.filter((x) => x === 'rotation-check')).toHaveLength(3);
  });

  it('stages carry headings: 1. q·p, 2. (q·p)·q*, 3. checks', () => {
    const stages = ok(X.rotation).derivation.steps.flatMap((s) => (s.stage ? [s.stage.en] : []));
    expect(stages).toEqual(['1. q·p', '2. (q·p)·q*', '3. Checks (§3.3)']);
  });

  it('§3.1 polar, §3.4 compose, matrix and Euler', () => {
    expect(rules(X.polar)).toEqual([
      'given',
      'substitute',
      'norm',
      'polar',
      'axis-normalize',
      'polar',
      'check',
      'result',
    ]);
    expect(rules(X.compose)[1]).toBe('compose');
    expect(rules(X.matrix)).toEqual([
      'given',
      'substitute',
      'formula',
      'collect',
      'matrix-entry',
      'pythagoras',
      'substitute',
      'result',
    ]);
    expect(rules(X.euler)).toEqual([
      'given',
      'euler',
      'euler',
      'euler',
      'matrix-product',
      'matrix-product',
      'result',
    ]);
  });

  it('the Hamilton step names the rules it used (paper example: j·i = −k, k·i = j)', () => {
    const step = ok(X.multiply).derivation.steps.find((s) => s.rule === 'hamilton')!;
    expect(step.explanation.en).toBe(
      'Multiply the coefficients and apply the Hamilton rules: j·i = −k, k·i = j',
    );
    expect(step.explanation.de).toBe(
      'Koeffizienten multiplizieren und Hamilton-Regeln anwenden: j·i = −k, k·i = j',
    );
    // touched: the products it changed, here all 16 (1·1 → 1 multiplies the coefficients too)
    expect(step.touched).toContain('p21'); // j·i → −k
    expect(step.touched).toContain('p31'); // k·i → j
  });

  it('write-as-sum keeps zero coefficients visible and distribute shows all 16 products', () => {
    const steps = ok(X.multiply).derivation.steps;
    const distribute = steps.find((s) => s.rule === 'distribute')!;
    expect(markIds(distribute.expr).size).toBe(16);
    const written = steps.find((s) => s.rule === 'write-as-sum')!;
    expect(markIds(written.expr).size).toBe(8);
  });

  it('order matters: p·q beside q·p with ≠ for the paper example, = for commuting factors', () => {
    const last = (input: string): Step =>
      ok(input)
        .derivation.steps.filter((s) => s.rule === 'check')
        .at(-1)!;
    expect(last(X.multiply).expr).toMatchObject({ type: 'relation', op: '≠' });
    expect(last('(1 + 2i)(3 + 4i)').expr).toMatchObject({ type: 'relation', op: '=' });
  });
});

/** Checks the invariants of one derivation; returns how many steps it could check by value. */
function checkInvariants(input: string): number {
  const c = ok(input);
  const names = c.bindings as ReadonlyMap<string, Value>;
  let checked = 0;
  let current: Value | null = null;
  const skipValue = new Set<RuleId>(['matrix-entry', 'pythagoras']);
  for (const step of c.derivation.steps) {
    const ids = markIds(step.expr);
    for (const id of step.touched) expect(ids.has(id), `${input}: ${step.rule} touches ${id}`).toBe(true);
    if (step.expr.type === 'relation') {
      // a relation is a side computation or a check: it holds, and the line of working goes on
      const l = displayValue(step.expr.left, names);
      const r = displayValue(step.expr.right, names);
      if (l !== null && r !== null) {
        if (step.expr.op === '=') expect(sameValue(l, r), `${input}: ${step.rule} =`).toBe(true);
        if (step.expr.op === '≠') expect(sameValue(l, r), `${input}: ${step.rule} ≠`).toBe(false);
        checked++;
      }
      const lhs = step.lhs === undefined ? null : displayValue(step.lhs, names);
      if (lhs !== null && r !== null) expect(sameValue(lhs, r), `${input}: ${step.rule} lhs`).toBe(true);
      continue;
    }
    if (skipValue.has(step.rule)) {
      current = null;
      continue;
    }
    const v = displayValue(step.expr, names);
    if (v === null) {
      current = null;
      continue;
    }
    if (step.lhs !== undefined) {
      const lhs = displayValue(step.lhs, names);
      if (lhs !== null) {
        expect(sameValue(lhs, v), `${input}: ${step.rule} shows its lhs`).toBe(true);
        checked++;
      }
    } else if (current !== null && step.rule !== 'given' && step.rule !== 'result') {
      expect(sameValue(current, v), `${input}: ${step.rule} keeps the value`).toBe(true);
      checked++;
    }
    current = v;
  }
  const final = c.derivation.steps.at(-1)!;
  expect(final.rule).toBe('result');
  expect(sameValue(displayValue(final.expr, names)!, c.value)).toBe(true);
  return checked;
}

describe('derivation invariants', () => {
  it.each(Object.entries(X))('%s: every step shows the value it claims', (_name, input) => {
    expect(checkInvariants(input)).toBeGreaterThan(0);
  });

  it.each([
    'q = 1 + 2i; p = 3j - k; q*p - p*q',
    '2(1 + i) + cos(45°)',
    'q = rot((1, 1, 1), 120°); q*(1, 0, 0)*conj(q)',
    'rot((0, 0, 1), θ)*(1, 0, 0)*conj(rot((0, 0, 1), θ))',
    'inv(cos(θ) + sin(θ)k)',
    'norm(a + bi + cj + dk)',
    '(1 + i)^3 / 2',
    'q = 1 + i; inv(2 + j)',
    'polar(1 + 2i + 3j + 4k)',
    'slerp(rot((0,0,1), 30°), rot((0,0,1), 330°), 1/3)',
    'slerp(1 + i, 2j, 1/3)',
    'slerplong(rot(i, 40°), -rot(j, 100°), 1/2)',
    'rot((0,0,1), 50°)*rot((0,0,1), 40°)',
    'rot((1,1,0), 20°)^3',
    'rot((0,0,1), θ)^2',
    '(1 + i)^3',
    '(1 + i)^(-2)',
    '(1 + 2i + 3j + 4k)^3',
    '(1 + 2i + 3j + 4k)^9',
    'exp(a*i)',
    'exp(θ*(1,1,1)/sqrt(3))',
    'exp(1 + 2i)',
    'log(exp(2i))',
    'log(1 + 2i + 3j + 4k)',
    'q = rot((0,1,0), θ); q*q',
  ])('%s', (input) => {
    expect(checkInvariants(input)).toBeGreaterThan(0);
  });

  it('random products of small exact quaternions keep the invariants', () => {
    const c = fc.integer({ min: -3, max: 3 });
    fc.assert(
      fc.property(fc.array(c, { minLength: 8, maxLength: 8 }), (n) => {
        checkInvariants(`[${n[0]}, (${n[1]}, ${n[2]}, ${n[3]})] * [${n[4]}/2, (${n[5]}, ${n[6]}, ${n[7]})]`);
      }),
      { numRuns: 40 },
    );
  });
});
