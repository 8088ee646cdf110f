// The derivations do not repeat the paper's slips as fixed sentences: the symbolic layer may not
// import the paper check (eslint.config.js LAYERS), so a working that touches a printed formula names
// the paper-check claim by id, and the verdict lives there. Every id it names must exist.
import { describe, expect, it } from 'vitest';
import { CHAPTERS } from '../../src/i18n/chapters';
import { paperCheck } from '../../src/paper/paper-check';
import { calculate } from '../../src/symbolic/engine';

const WORKINGS = [
  'matrix([s, (x, y, z)])',
  'matrix(cos(30°) - 0,5k)',
  'matrix(1 + i)',
  'polar(cos(30°) - 0,5k)',
  'rot(k, 90°) * rot(i, 90°)',
];

function explanations(input: string): string[] {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c.derivation.steps.flatMap((s) => [s.explanation.de, s.explanation.en]);
}

/** Claim ids named as „id“ (German) or “id” (English). */
function namedClaims(text: string): string[] {
  return [...text.matchAll(/[„“]([a-z0-9-]+)[“”]/g)].map((m) => m[1]!);
}

describe('derivation texts refer to the paper check', () => {
  const ids = new Set(paperCheck().map((c) => c.id));

  it.each(WORKINGS)('%s names only claims that exist, in both languages', (input) => {
    const texts = explanations(input);
    const named = texts.flatMap(namedClaims);
    for (const id of named) expect(ids, id).toContain(id);
    const de = texts.filter((_, n) => n % 2 === 0).flatMap(namedClaims);
    const en = texts.filter((_, n) => n % 2 === 1).flatMap(namedClaims);
    expect(de).toEqual(en);
  });

  it('the workings that touch a printed formula name its claim', () => {
    const named = (input: string) => explanations(input).flatMap(namedClaims);
    expect(named('matrix(cos(30°) - 0,5k)')).toContain('rotation-matrix');
    expect(named('matrix([s, (x, y, z)])')).toContain('rotation-matrix');
    expect(named('polar(cos(30°) - 0,5k)')).toEqual(expect.arrayContaining(['polar-form', 'unit-form']));
    expect(named('rot(k, 90°) * rot(i, 90°)')).toContain('composition-order');
  });

  it.each(WORKINGS)(
    '%s asserts no printed value of the paper (the misprint s(xz − sy), R = R₁·R₂)',
    (input) => {
      const all = explanations(input).join('\n');
      expect(all).not.toMatch(
        /s\(xz − sy\)|holds for row vectors|gilt für Zeilenvektoren|lacks the unit vector/,
      );
    },
  );

  it('the chapters show the paper notes of every section a working refers to', () => {
    // the aside of a section (src/ui/chapters/paper-notes.ts) lists its wrong claims with their notes
    const shown = new Set(
      JSON.stringify(CHAPTERS)
        .match(/"paperCheck":"[0-9.]+"/g)!
        .map((m) => m.slice(14, -1)),
    );
    const named = WORKINGS.flatMap((w) => explanations(w).flatMap(namedClaims));
    const claims = paperCheck();
    for (const id of named) expect(shown, id).toContain(claims.find((c) => c.id === id)!.section);
  });
});
