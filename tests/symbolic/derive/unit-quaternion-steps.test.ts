// Unit-ness decided with sin²u + cos²u = 1: the matrix derivation does not call a rotation quaternion
// "not a unit quaternion", says "need not be" when free symbols leave it open, and norms and inverses
// of rotation quaternions come out without cos² + sin² left over.
import { describe, expect, it } from 'vitest';
import { ONE, equals, isOne } from '../../../src/algebra';
import { calculate } from '../../../src/symbolic/engine';
import type { Calculation } from '../../../src/symbolic/engine';
import { valueComponents } from '../../../src/symbolic/evaluate/value';

function ok(input: string): Extract<Calculation, { ok: true }> {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c;
}

function insertStep(input: string) {
  const step = [...ok(input).derivation.steps].reverse().find((s) => s.rule === 'substitute');
  if (step === undefined) throw new Error(`${input}: no substitute step`);
  return step.explanation;
}

describe('matrix(q): the unit condition', () => {
  it.each(['matrix(rot((0,0,1), θ))', 'matrix(rot((1,0,0),45°)·rot((0,1,0),90°))'])(
    '%s is a unit quaternion (by sin² + cos² = 1)',
    (input) => {
      const { en, de } = insertStep(input);
      expect(en).not.toMatch(/not a unit|need not/);
      expect(en).toContain('‖q‖ = 1');
      expect(de).not.toContain('keine Einheitsquaternion');
    },
  );

  it('1 + i is not a unit quaternion (‖q‖² = 2)', () => {
    expect(insertStep('matrix(1 + i)').en).toContain('q is not a unit quaternion');
    expect(insertStep('matrix(1 + i)').de).toContain('q ist keine Einheitsquaternion');
    // the division by ‖q‖² comes before the unit form, which is not used for this q at all, and
    // p ↦ q·p·q* is not called the rotation
    const steps = ok('matrix(1 + i)').derivation.steps;
    const divide = steps.findIndex((s) => s.rule === 'inverse');
    expect(divide).toBeGreaterThan(0);
    expect(steps[divide]!.explanation.en).toContain('divided by ‖q‖²');
    expect(steps.some((s) => s.rule === 'pythagoras')).toBe(false);
    expect(steps.find((s) => s.rule === 'formula')!.explanation.en).toContain('the rotation scaled by ‖q‖²');
    expect(steps.map((s) => s.explanation.en).join('\n')).not.toContain(
      'The matrix of the rotation p ↦ q·p·q*',
    );
  });

  it('s + ix + jy + kz need not be a unit quaternion', () => {
    const { en, de } = insertStep('matrix(s + ix + jy + kz)');
    expect(en).toContain('q need not be a unit quaternion');
    expect(de).toContain('q muss keine Einheitsquaternion sein');
  });

  it("the paper's step is labelled as the unit form, after the division by ‖q‖²", () => {
    const steps = ok('matrix(s + ix + jy + kz)').derivation.steps;
    const paper = steps.findIndex((s) => s.rule === 'pythagoras');
    expect(steps.findIndex((s) => s.rule === 'inverse')).toBeLessThan(paper);
    expect(steps[paper]?.explanation.en).toMatch(
      /^If q is a unit quaternion \(‖q‖² = s² \+ x² \+ y² \+ z² = 1\), the division goes away/,
    );
    expect(steps[paper]?.explanation.de).toMatch(/^Ist q eine Einheitsquaternion/);
    const unit = ok('matrix(rot((0, 0, 1), 60°))').derivation.steps.find((s) => s.rule === 'pythagoras');
    expect(unit?.explanation.en).toMatch(/^The paper's form for a unit quaternion: if/);
    expect(unit?.explanation.de).toMatch(/^Die Form des Papiers für eine Einheitsquaternion: ist/);
  });

  it('the entry (3, 3) of the rotation about z is cos²(θ/2) + sin²(θ/2) = 1', () => {
    const v = ok('matrix(rot((0,0,1), θ))').value;
    if (v.kind !== 'matrix') throw new Error('not a matrix');
    expect(isOne(v.rows[2]![2]!)).toBe(true);
  });
});

describe('norm and inverse with sin² + cos² = 1', () => {
  it('norm(cos(θ) + sin(θ)k) = 1', () => {
    const v = ok('norm(cos(θ) + sin(θ)k)').value;
    expect(v.kind === 'scalar' && equals(v.value, ONE)).toBe(true);
  });

  it('inv(rot((0,0,1), θ)) is the conjugate cos(θ/2) − sin(θ/2)k, no cos² + sin² denominator', () => {
    const inv = valueComponents(ok('inv(rot((0,0,1), θ))').value);
    const expected = valueComponents(ok('cos(θ/2) - sin(θ/2)k').value);
    inv.forEach((c, n) => expect(equals(c, expected[n]!)).toBe(true));
    const check = ok('inv(rot((0,0,1), θ))').derivation.steps.find((s) => s.rule === 'check');
    expect(check?.expr.type === 'relation' && check.expr.right.type === 'quaternion').toBe(true);
  });
});
