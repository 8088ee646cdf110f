// The paper check's three outcomes: right (proved equal exactly), wrong (different, exactly or at a
// numeric point), undecided (the exact algebra cannot prove it, but 20 random points agree).
import { describe, expect, it } from 'vitest';
import { NUMERIC_POINTS, judge, valueOf } from '../../src/paper/compare';

describe('paper check verdicts', () => {
  it('right when the exact difference is 0', () => {
    expect(judge(valueOf('(1 + i)(1 + j)'), valueOf('1 + i + j + k')).verdict).toBe('right');
  });

  it('wrong when the values differ, constant or symbolic', () => {
    expect(judge(valueOf('(1 + i)(1 + j)'), valueOf('1 + i + j - k')).verdict).toBe('wrong');
    expect(judge(valueOf('(a + bi)(c + di)'), valueOf('ac + bd + (ad + bc)i')).verdict).toBe('wrong');
  });

  it('undecided, leaning right, when only the numbers agree: √(2 + √3) is (√6 + √2)/2', () => {
    const judged = judge(valueOf('sqrt(2 + sqrt(3))'), valueOf('(sqrt(6) + sqrt(2))/2'));
    expect(judged).toEqual({ verdict: 'undecided', numericPoints: NUMERIC_POINTS });
  });

  it('a value that does not evaluate is wrong', () => {
    expect(judge(valueOf('1 +'), valueOf('1')).verdict).toBe('wrong');
  });
});
