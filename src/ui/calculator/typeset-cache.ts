// The typeset formulas of the working, kept by their LaTeX (derivation-typeset.ts uses it), the least
// recently used given up first. Clearing all of them at the limit, as before, made one key in a few
// dozen (each key of §3.3 brings over ten new formulas, the limit is 400) typeset again even the
// lines it did not change; evicting the oldest keeps the lines that every key shows.

export interface TypesetCache<T> {
  /** The formula typeset for `latex`, now the most recently used; undefined when none is kept. */
  get(latex: string): T | undefined;
  has(latex: string): boolean;
  /** Keeps `typeset` for `latex`, giving up the least recently used one beyond `limit`. */
  set(latex: string, typeset: T): void;
  readonly size: number;
}

export function createTypesetCache<T>(limit: number): TypesetCache<T> {
  // A Map iterates in insertion order: re-inserting on use keeps the least recently used first.
  const kept = new Map<string, T>();
  return {
    get(latex) {
      const typeset = kept.get(latex);
      if (typeset === undefined) return undefined;
      kept.delete(latex);
      kept.set(latex, typeset);
      return typeset;
    },
    has: (latex) => kept.has(latex),
    set(latex, typeset) {
      kept.delete(latex);
      kept.set(latex, typeset);
      for (const oldest of kept.keys()) {
        if (kept.size <= limit) break;
        kept.delete(oldest);
      }
    },
    get size() {
      return kept.size;
    },
  };
}
