// The size of every value, checked as it is made. The power's estimate (expansion-estimate.ts)
// refuses most large expansions before they are worked out; this catches the rest where they
// appear, with the position of the part that grew too large:
// - a function writes its argument into the atoms it makes (exp(q) has cos|v| and sin|v|, each
//   holding q's vector part), so nested calls double the atoms' text a level: exp(exp(…exp(i)…))
//   24 deep took a minute, 32 deep ran out of memory, 12 deep printed 2 MB;
// - products of values with long atoms, such as [cos((a+b+c+d)^14), …]^3 (4.5 MB from the CLI).
import type { Atom } from '../../algebra';
import type { Span } from '../parse/ast';
import { MAX_VALUE_CHARS } from '../parse/limits';
import { evalFail } from './eval-error';
import type { Value } from './value';
import { valueComponents } from './value';

/**
 * About the length of the value's text: per term its coefficient's digits, and a sign and an
 * exponent with each atom's key. Counted, not printed: every node of the input is measured.
 */
export function valueChars(value: Value): number {
  let chars = 0;
  for (const c of valueComponents(value))
    for (const poly of [c.num, c.den])
      for (const term of poly) {
        chars += digits(term.coef.num) + (term.coef.den === 1n ? 0 : digits(term.coef.den)) + 2;
        for (const f of term.factors) chars += f.atom.key.length + 2;
      }
  return chars;
}

/**
 * Decimal digits of |n|, from the bits (no decimal string is made): at least 6, so a small
 * coefficient counts as much as its sign, spaces and brackets in print (an overestimate).
 */
function digits(n: bigint): number {
  if (n < 1_000_000n && n > -1_000_000n) return 6;
  const bits = (n < 0n ? -n : n).toString(16).length * 4;
  return Math.ceil(bits * Math.log10(2)) || 1;
}

/** The characters of the keys of the value's distinct atoms (letters, roots, cos(…), …). */
export function atomChars(value: Value): number {
  const atoms = new Set<Atom>();
  for (const c of valueComponents(value))
    for (const poly of [c.num, c.den])
      for (const term of poly) for (const f of term.factors) atoms.add(f.atom);
  let chars = 0;
  for (const atom of atoms) chars += atom.key.length;
  return chars;
}

/**
 * The size a value is measured by: its text, and the text of each distinct atom once more (what
 * nesting multiplies and the derivation's steps repeat).
 */
export function valueSize(value: Value): number {
  const chars = valueChars(value);
  // every atom is in the text at least once, so the atoms count only when the text is long
  return chars <= MAX_VALUE_CHARS / 2 ? chars : chars + atomChars(value);
}

/** `value` when its size is within MAX_VALUE_CHARS; otherwise throws 'value-too-large' at `span`. */
export function withinValueLimit(value: Value, span: Span): Value {
  const size = valueSize(value);
  if (size <= MAX_VALUE_CHARS) return value;
  throw evalFail('value-too-large', span, {
    kilobytes: Math.ceil(size / 1000),
    limit: MAX_VALUE_CHARS / 1000,
  });
}
