// A real quaternion in polar(q) and angle(q) (issue 11): polar(−2) must not print a zero vector as n̂
// while saying "any axis", and angle(−1) = 2π must say that −1 is the identity rotation.
import { describe, expect, it } from 'vitest';
import { calculate } from '../../../src/symbolic/engine';
import { displayToText } from '../../../src/render/text';
import { PI, equals, int, mul, toNumber } from '../../../src/algebra';

function steps(input: string) {
  const c = calculate(input);
  if (!c.ok) throw new Error(JSON.stringify(c.error));
  return c;
}

describe('real quaternions: axis and angle', () => {
  it('polar(−2): the axis is said to be arbitrary and the chosen unit n̂ = (0, 0, 1) is printed', () => {
    const c = steps('polar(-2)');
    const axis = c.derivation.steps.find((s) => s.rule === 'axis-normalize')!;
    expect(displayToText(axis.lhs!)).toBe('n̂');
    expect(displayToText(axis.expr)).toBe('(0, 0, 1)');
    expect(axis.explanation.en).toContain('the axis is arbitrary');
    expect(axis.explanation.de).toContain('die Achse beliebig');
    const text = c.derivation.steps.map((s) => displayToText(s.expr)).join('\n');
    expect(text).not.toContain('(0, 0, 0)');
  });

  it('angle(−1) = 2π, explained as the identity rotation (q and −q are one rotation)', () => {
    const c = steps('angle(-1)');
    expect(c.value.kind === 'scalar' && equals(c.value.value, mul(int(2), PI))).toBe(true);
    const words = c.derivation.steps.map((s) => s.explanation.en).join('\n');
    expect(words).toContain('identity rotation');
    expect(words).toContain('q and −q are one rotation');
    expect(c.derivation.steps.map((s) => s.explanation.de).join('\n')).toContain('identische Drehung');
  });

  it('angle above 180°: the same rotation from −q by 360° − 2θ', () => {
    const c = steps('angle(rot((0, 0, 1), 300°))');
    expect(
      c.value.kind === 'scalar' && Math.abs((toNumber(c.value.value) ?? 0) - (5 * Math.PI) / 3),
    ).toBeLessThan(1e-12);
    const other = c.derivation.steps.find((s) =>
      s.explanation.en.startsWith('The same rotation read from −q'),
    );
    expect(other && displayToText(other.expr)).toBe('60°');
  });
});
