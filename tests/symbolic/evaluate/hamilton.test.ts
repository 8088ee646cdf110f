// The Hamilton table (paper §2.1): all 16 products of 1, i, j, k through calculate(), checked
// against src/math's floating-point mul, and the rule names of hamilton.ts.
import { describe, expect, it } from 'vitest';
import { toNumber } from '../../../src/algebra';
import { calculate } from '../../../src/symbolic/engine';
import { unitProduct } from '../../../src/symbolic/evaluate/hamilton';
import { frame } from '../display-value';
import * as M from '../../../src/math';

const UNITS = [
  ['1', M.quat(1, 0, 0, 0)],
  ['i', M.quat(0, 1, 0, 0)],
  ['j', M.quat(0, 0, 1, 0)],
  ['k', M.quat(0, 0, 0, 1)],
] as const;

describe('Hamilton table', () => {
  for (const [a, qa] of UNITS)
    for (const [b, qb] of UNITS)
      it(`${a}·${b} agrees with src/math`, () => {
        const c = calculate(`${a}*${b}`);
        if (!c.ok) throw new Error(c.error.code);
        const f = M.mul(qa, qb);
        expect(frame(c.value).map((s) => toNumber(s))).toEqual([f.s, f.x, f.y, f.z].map((x) => x + 0));
      });

  it.each([
    ['i', 'j', 1, 'k', 'i·j = k'],
    ['j', 'k', 1, 'i', 'j·k = i'],
    ['k', 'i', 1, 'j', 'k·i = j'],
    ['j', 'i', -1, 'k', 'j·i = −k'],
    ['k', 'j', -1, 'i', 'k·j = −i'],
    ['i', 'k', -1, 'j', 'i·k = −j'],
    ['i', 'i', -1, '1', 'i² = −1'],
    ['j', 'j', -1, '1', 'j² = −1'],
    ['k', 'k', -1, '1', 'k² = −1'],
  ] as const)('%s·%s = %i·%s, named "%s"', (a, b, sign, unit, rule) => {
    expect(unitProduct(a, b)).toEqual({ sign, unit, rule });
  });

  it('a product with 1 needs no rule', () => {
    expect(unitProduct('1', 'k')).toEqual({ sign: 1, unit: 'k', rule: null });
    expect(unitProduct('j', '1')).toEqual({ sign: 1, unit: 'j', rule: null });
  });
});
