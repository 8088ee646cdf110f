import { describe, expect, it } from 'vitest';
import {
  formatSignedUnit,
  hamiltonProduct,
  UNITS,
  type SignedUnit,
  type Unit,
} from '../../src/scene/hamilton-model';

const u = (text: string): SignedUnit => ({
  unit: text.replace('−', '') as Unit,
  negative: text.startsWith('−'),
});

// Hamilton's rules (paper §2.1), written out by hand: row a, column b gives a·b.
const TABLE: Record<Unit, Record<Unit, string>> = {
  '1': { '1': '1', i: 'i', j: 'j', k: 'k' },
  i: { '1': 'i', i: '−1', j: 'k', k: '−j' },
  j: { '1': 'j', i: '−k', j: '−1', k: 'i' },
  k: { '1': 'k', i: 'j', j: '−i', k: '−1' },
};

describe('Hamilton triangle', () => {
  it.each(UNITS.flatMap((a) => UNITS.map((b) => [a, b] as const)))('%s · %s follows the table', (a, b) => {
    const p = hamiltonProduct(u(a), u(b));
    expect(formatSignedUnit(p.result)).toBe(TABLE[a][b]);
  });

  it('names the rule: with the arrow positive, against it negative, squares −1', () => {
    expect(hamiltonProduct(u('i'), u('j')).rule).toBe('with-arrow');
    expect(hamiltonProduct(u('k'), u('i')).rule).toBe('with-arrow');
    expect(hamiltonProduct(u('j'), u('i')).rule).toBe('against-arrow');
    expect(hamiltonProduct(u('i'), u('k')).rule).toBe('against-arrow');
    expect(hamiltonProduct(u('j'), u('j')).rule).toBe('square');
    expect(hamiltonProduct(u('1'), u('k')).rule).toBe('identity');
    for (const a of ['i', 'j', 'k'] as const)
      for (const b of ['i', 'j', 'k'] as const) {
        const p = hamiltonProduct(u(a), u(b));
        if (p.rule === 'with-arrow') expect(p.result.negative).toBe(false);
        if (p.rule === 'against-arrow' || p.rule === 'square') expect(p.result.negative).toBe(true);
      }
  });

  it('signs of the factors multiply: (−i)·j = −k, (−j)·(−i) = −k, (−k)·k = 1', () => {
    expect(formatSignedUnit(hamiltonProduct(u('−i'), u('j')).result)).toBe('−k');
    expect(formatSignedUnit(hamiltonProduct(u('−j'), u('−i')).result)).toBe('−k');
    expect(formatSignedUnit(hamiltonProduct(u('−k'), u('k')).result)).toBe('1');
    expect(formatSignedUnit(hamiltonProduct(u('−1'), u('−1')).result)).toBe('1');
  });
});
