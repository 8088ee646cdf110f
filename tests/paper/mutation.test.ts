// The mutation test of the paper check: each claim's transcription of the printed value is broken on
// purpose (src/paper/mutate.ts: add 1 to the first component, or flip the sign of the first non-zero
// one, computed for whatever the value is, never written per claim) and the check must notice. A
// right claim must stop being right; for every claim the printed value the comparison used must
// change. A wrong claim may only become right if the broken value is the engine's value.
import { describe, expect, it } from 'vitest';
import type { Mutation } from '../../src/paper/mutate';
import { addOne, flipSign } from '../../src/paper/mutate';
import { computePaperCheck, paperCheck } from '../../src/paper/paper-check';

const MUTATIONS: readonly (readonly [string, Mutation])[] = [
  ['add 1 to the first component', addOne],
  ['flip the sign of the first non-zero component', flipSign],
];

describe('paper check: breaking each transcription', () => {
  const original = paperCheck();

  it('every claim has a distinct id', () => {
    expect(new Set(original.map((c) => c.id)).size).toBe(original.length);
  });

  describe.each(MUTATIONS)('%s', (_name, mutation) => {
    const mutated = computePaperCheck({ mutatePrinted: mutation });

    it('gives the same claims in the same order', () => {
      expect(mutated.map((c) => c.id)).toEqual(original.map((c) => c.id));
    });

    it.each(original.map((c, n) => [c.id, n] as const))('%s: the comparison sees the change', (_id, n) => {
      const before = original[n]!;
      const after = mutated[n]!;
      // the engine's side is untouched, the printed side is what changed
      expect(after.printedValue).not.toBe(before.printedValue);
      if (before.verdict === 'right') expect(after.verdict).not.toBe('right');
      if (before.verdict === 'wrong' && after.verdict === 'right')
        expect(after.printedValue).toBe(after.computed);
      // the note follows the verdict: a right claim's note is not kept once it is broken
      if (after.verdict !== before.verdict) expect(after.note).not.toEqual(before.note);
    });
  });
});
