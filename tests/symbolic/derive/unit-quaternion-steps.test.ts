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
      expect(de).not.toContain('kein Einheitsquaternion');
    },
  );

  it('1 + i is not a unit quaternion (‖q‖² = 2)', () => {
    expect(insertStep('matrix(1 + i)').en).toContain('q is not a unit quaternion');
    expect(insertStep('matrix(1 + i)').de).toContain('q ist kein Einheitsquaternion');
  });

  it('s + ix + jy + kz need not be a unit quaternion', () => {
    const { en, de } = insertStep('matrix(s + ix + jy + kz)');
    expect(en).toContain('q need not be a unit quaternion');
    expect(de).toContain('q muss kein Einheitsquaternion sein');
  });

  it("the paper's step is labelled as the unit form", () => {
    const step = ok('matrix(s + ix + jy + kz)').derivation.steps.find((s) => s.rule === 'pythagoras');
    expect(step?.explanation.en).toMatch(/^The paper's form for a unit quaternion: if/);
    expect(step?.explanation.de).toMatch(/^Die Form des Papiers für ein Einheitsquaternion: ist/);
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
