// Steps whose line does not visibly change are left out: compared as text (display-text.ts), not as trees.
import { describe, expect, it } from 'vitest';
import { ONE, ZERO, int, ratio, symbol } from '../../../src/algebra';
import { looksSame } from '../../../src/symbolic/display/step-key';
import { exact, groupD, productD, sumD, vecD } from '../../../src/symbolic/display/display-build';
import { calculate } from '../../../src/symbolic/engine';

function steps(input: string) {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c.derivation.steps;
}

describe('looksSame', () => {
  it('a value and the same value as typed look alike', () => {
    expect(looksSame(vecD([ZERO, ZERO, ONE].map(exact)), vecD([ZERO, ZERO, ONE].map(exact)))).toBe(true);
    expect(looksSame({ type: 'fraction', num: exact(ONE), den: exact(int(2)) }, exact(ratio(1, 2)))).toBe(
      true,
    );
    const iPlusJ = sumD([
      { type: 'unit', name: 'i' },
      { type: 'unit', name: 'j' },
    ]);
    const q = { type: 'quaternion', s: exact(ZERO), x: exact(ONE), y: exact(ONE), z: exact(ZERO) } as const;
    expect(looksSame(iPlusJ, q)).toBe(true);
  });

  it('(a + b)c and a + bc do not', () => {
    const [a, b, c] = ['a', 'b', 'c'].map((n) => exact(symbol(n))) as [
      ReturnType<typeof exact>,
      ReturnType<typeof exact>,
      ReturnType<typeof exact>,
    ];
    expect(looksSame(productD([sumD([a, b]), c], false), sumD([a, productD([b, c], false)]))).toBe(false);
    expect(looksSame(groupD(a), a)).toBe(false);
  });
});

describe('no step that repeats the line before', () => {
  it('rot((0,0,1), θ) has no "Compute <argument>" step', () => {
    expect(steps('rot((0,0,1), θ)').map((s) => s.explanation.en)).toEqual(['Given', 'Result']);
  });

  it('exp(i+j) shows its working (|v|, n̂, the formula), but no "Compute i+j" step', () => {
    const labels = steps('exp(i+j)').map((s) => s.explanation.en);
    expect(labels).not.toContain('Compute i+j');
    expect(steps('exp(i+j)').map((s) => s.rule)).toEqual([
      'given',
      'substitute',
      'formula',
      'norm',
      'axis-normalize',
      'formula',
      'simplify',
      'result',
    ]);
  });

  it('q = 1+i; p = 2j + 6k: a Given line and no identical Compute line', () => {
    const labels = steps('q = 1+i; p = 2j + 6k; q·p').map((s) => s.explanation.en);
    expect(labels).toContain('Given: q');
    expect(labels).toContain('Given: p');
    expect(labels).not.toContain('Compute q');
    expect(labels).not.toContain('Compute p');
  });

  it('q = cos(30°) − 0,5k keeps its Compute q step (the line changes)', () => {
    expect(steps('q = cos(30°) - 0,5k; q').map((s) => s.explanation.en)).toContain('Compute q');
  });
});
