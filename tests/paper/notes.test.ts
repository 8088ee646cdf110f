// The notes follow the computed verdict: noteFor picks the text by verdict, so the explanation of a
// slip appears only when the comparison finds it, and a broken right claim gets the general
// "differs" note with both computed values.
import { describe, expect, it } from 'vitest';
import { compare } from '../../src/paper/compare';
import { addOne } from '../../src/paper/mutate';
import { RIGHT, differs, noteFor, undecided } from '../../src/paper/notes';
import { computePaperCheck, paperCheck } from '../../src/paper/paper-check';

const VALUES = { engine: '[1, (1, 2, 0)]', printed: '[1, (1, 1, 0)]' };
const SLIP = { de: 'Falsch: X.', en: 'Wrong: X.' };
const FINE = { de: 'Stimmt: Y.', en: 'Right: Y.' };

describe('paper check notes', () => {
  it('noteFor picks the text of the verdict, never the other one', () => {
    const notes = { right: FINE, wrong: SLIP };
    expect(noteFor({ verdict: 'right' }, VALUES, notes)).toEqual(FINE);
    expect(noteFor({ verdict: 'wrong' }, VALUES, notes)).toEqual(SLIP);
    expect(noteFor({ verdict: 'undecided', numericPoints: 20 }, VALUES, notes)).toEqual(
      undecided(20, VALUES),
    );
  });

  it('without a text of its own a verdict gets the general note, naming the computed values', () => {
    expect(noteFor({ verdict: 'right' }, VALUES, { wrong: SLIP })).toEqual(RIGHT);
    const general = noteFor({ verdict: 'wrong' }, VALUES, { right: FINE });
    expect(general).toEqual(differs(VALUES));
    expect(general.en).toContain(VALUES.engine);
    expect(general.de).toContain(VALUES.printed);
    expect(undecided(20, VALUES).en).toMatch(/^Undecided: .*20 random points/);
  });

  it('a note that names a value names the computed one', () => {
    const claim = (id: string) => paperCheck().find((c) => c.id === id)!;
    for (const id of ['product-example', 'rotation-quaternion', 'length-of-rotated-point']) {
      expect(claim(id).note.en, id).toContain(claim(id).computed);
      expect(claim(id).note.de, id).toContain(claim(id).computed);
    }
    expect(claim('length-of-rotated-point').note.en).toContain(claim('length-of-rotated-point').printedValue);
    expect(claim('polar-form').note.en).toContain(claim('polar-form').printedValue);
    // x = 2 cos 30° = √3; the paper's 1,73 as printed
    expect(claim('rotation-result').note.en).toMatch(/= √3 ≈ 1\.7320508; 1\.73 agrees/);
    expect(claim('rotation-result').note.de).toMatch(/= √3 ≈ 1,7320508; 1,73 stimmt/);
    // at [2/9, (4/9, 5/9, 6/9)]: s(xz − sy) = (2/9)(14/81) = 28/729, 2(xz + sy) = 2·34/81 = 68/81
    expect(claim('rotation-matrix').note.en).toContain('s(xz - sy) = 28/729, right 2(xz + sy) = 68/81');
  });

  it('broken right claims lose their "right" note; broken wrong claims keep no "right" text', () => {
    const original = paperCheck();
    computePaperCheck({ mutatePrinted: addOne }).forEach((after, n) => {
      const before = original[n]!;
      if (after.verdict === 'wrong') expect(after.note.en).not.toMatch(/right\.$|: right\./);
      if (before.verdict === 'right') expect(after.note.en).toMatch(/^Recomputed: differs|^Differs/);
    });
  });

  it('every note is bilingual and not empty', () => {
    for (const c of paperCheck()) {
      expect(c.note.de.length, c.id).toBeGreaterThan(0);
      expect(c.note.en.length, c.id).toBeGreaterThan(0);
      expect(c.note.de, c.id).not.toBe(c.note.en);
    }
  });

  it('a claim that only agrees numerically gets the undecided note, not its right or wrong text', () => {
    // √(2 + √3) = (√6 + √2)/2: ((√6 + √2)/2)² = (8 + 2√12)/4 = 2 + √3, beyond the exact comparison
    const claim = compare({
      id: 'nested-root',
      section: '0',
      claim: { de: 'Test', en: 'Test' },
      printed: '(√6 + √2)/2',
      printedInput: '(sqrt(6) + sqrt(2))/2',
      engineInput: 'sqrt(2 + sqrt(3))',
      notes: { right: FINE, wrong: SLIP },
    });
    expect(claim.verdict).toBe('undecided');
    expect(claim.ok).toBe(false);
    expect(claim.note.en).toMatch(/^Undecided: not proved exactly, numerically equal at 20 random points/);
    expect(claim.note.de).toMatch(/^Unentschieden: /);
    expect(claim.note.en).not.toContain(SLIP.en);
  });
});
