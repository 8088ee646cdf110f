// Pins the verdict of every paper claim (the verdicts themselves are computed in paper-check.ts by
// evaluating the printed value with our parser and comparing exactly). The expected verdicts come
// from recomputing each claim by hand (the comment beside each).
import { describe, expect, it } from 'vitest';
import { paperCheck, sameValue } from '../../src/paper/paper-check';
import { calculate } from '../../src/symbolic/engine';

const VERDICTS: readonly (readonly [string, string, boolean])[] = [
  ['2.2', 'Example of the addition', true], // 3+2, 3+4, 4+6, 5+8
  ['2.2', 'Subtraction: q − q′ = [s − s′, v − v′]', true],
  ['2.3', 'Formula of the multiplication (expanded)', true],
  ['2.3', "Formula q·q' = [ss' − v·v', v × v' + s v' + s' v]", true],
  ['2.3', 'Example of the multiplication', false], // 1 + i + 2j, not 1 + i + j
  ['2.4', 'Example of the conjugate', true],
  ['2.5', 'Norm ‖q‖ = √(s² + x² + y² + z²)', true],
  ['2.6', 'Inverse q⁻¹ = q*/‖q‖²', true],
  ['2.6', 'For unit quaternions q⁻¹ = q*', true],
  ['3.1', 'Polar form q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)', false], // n̂ is missing
  ['3.1', 'Unit form q = [cos θ, n̂ sin θ]', true],
  ['3.3', 'Quaternion of the rotation by 60° about (0, 0, −1)', false], // lacks sin 30°
  ['3.3', 'Second form of q', true],
  ['3.3', 'Second line of the working (q·p)', false], // cos 30° instead of 2j cos 30°
  ['3.3', 'Third line of the working (q·p)', true],
  ['3.3', 'Last but one line of the working', true], // = √3 i + j + 6k
  ['3.3', 'Result of the rotation', false], // 1,73 is rounded √3
  ['3.3', 'Check: length of p', true],
  ['3.3', 'Check: length of the rotated point', false], // squares forgotten
  ['3.4', 'q = q₂·q₁ represents the rotation R = R₁·R₂', false], // column vectors: R₂·R₁
  ['3.4', 'Proof of the composition, second line', false], // p dropped
  ['3.4', 'Rotation matrix of a quaternion', false], // entry (1, 3)
  ['3.4', 'Euler matrix M = Rx(γ)·Ry(β)·Rz(α)', true],
];

describe('paper check', () => {
  const claims = paperCheck();

  it('has exactly the claims pinned here, in order', () => {
    expect(claims.map((c) => [c.section, c.claim.en])).toEqual(VERDICTS.map(([s, c]) => [s, c]));
  });

  it.each(VERDICTS)('%s %s: ok = %s', (section, claim, ok) => {
    const found = claims.find((c) => c.section === section && c.claim.en === claim)!;
    expect(found.ok).toBe(ok);
    expect(found.note.de.length).toBeGreaterThan(0);
    expect(found.note.en.length).toBeGreaterThan(0);
    expect(found.printed.length).toBeGreaterThan(0);
    expect(found.computed).not.toBe('—');
  });

  it('computed is the engine result: §3.3 shows √3, §2.3 shows 1 + i + 2j', () => {
    expect(claims.find((c) => c.claim.en === 'Result of the rotation')!.computed).toBe('[0, (√3, 1, 6)]');
    expect(claims.find((c) => c.claim.en === 'Example of the multiplication')!.computed).toBe(
      '[1, (1, 2, 0)]',
    );
  });

  it('notes name the slip: the rounding of √3, the entry (1, 3), the convention', () => {
    const note = (claim: string): string => claims.find((c) => c.claim.en === claim)!.note.en;
    expect(note('Result of the rotation')).toMatch(/√3 ≈ 1\.7320508.*agrees to two decimals/);
    expect(note('Rotation matrix of a quaternion')).toContain('(1, 3)');
    expect(note('q = q₂·q₁ represents the rotation R = R₁·R₂')).toContain('row vectors');
  });

  it('sameValue compares exactly (√3 ≠ 1,73) and across kinds (vector = pure quaternion)', () => {
    const v = (input: string) => {
      const c = calculate(input);
      return c.ok ? c.value : null;
    };
    expect(sameValue(v('(sqrt(3), 1, 6)'), v('sqrt(3) i + j + 6k'))).toBe(true);
    expect(sameValue(v('(1.73, 1, 6)'), v('sqrt(3) i + j + 6k'))).toBe(false);
    expect(sameValue(v('cos(θ)^2 + sin(θ)^2'), v('1'))).toBe(true);
    expect(sameValue(null, v('1'))).toBe(false);
  });
});
