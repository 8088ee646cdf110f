// How a claim of the paper is judged: the printed value is parsed by our own parser and evaluated,
// the engine's value comes from calculate(), and `ok` is exact equality of the two values (component
// by component, with sin²u + cos²u = 1 applied).
import { isZero, simplifyTrig, sub, toDecimal, toText } from '../algebra';
import type { Bilingual } from '../i18n/lang';
import type { Value } from '../symbolic';
import { calculate, exactlyEqual, valueFrame, valueToText } from '../symbolic';

export interface PaperClaim {
  readonly section: string;
  /** what the paper claims */
  readonly claim: Bilingual;
  /** what the paper prints (close to verbatim) */
  readonly printed: string;
  /** the engine's result, as plain text, computed when the claims are built */
  readonly computed: string;
  readonly ok: boolean;
  readonly note: Bilingual;
}

/** The value of an input, or null when it does not evaluate (which makes a claim fail visibly). */
export function valueOf(input: string): Value | null {
  const c = calculate(input);
  return c.ok ? c.value : null;
}

export function text(v: Value | null): string {
  return v === null ? '—' : valueToText(v, toText);
}

/** Exact equality of two values (with the Pythagorean identity for trig atoms). */
export function sameValue(a: Value | null, b: Value | null): boolean {
  return a !== null && b !== null && exactlyEqual(a, b);
}

/** Do the printed decimals agree with the exact values rounded to as many digits as printed? */
export function agreesWhenRounded(exact: Value | null, printed: Value | null, digits: number): boolean {
  if (exact === null || printed === null) return false;
  const a = valueFrame(exact);
  const b = valueFrame(printed);
  return a.length === b.length && a.every((x, n) => toDecimal(x, digits) === toDecimal(b[n]!, digits));
}

export interface Comparison {
  readonly section: string;
  readonly claim: Bilingual;
  readonly printed: string;
  /** the printed value in our language */
  readonly printedInput: string;
  /** what the engine computes for the same thing */
  readonly engineInput: string;
  readonly note: (ok: boolean, engine: Value | null, printed: Value | null) => Bilingual;
}

export function compare(c: Comparison): PaperClaim {
  const engine = valueOf(c.engineInput);
  const printed = valueOf(c.printedInput);
  const ok = sameValue(engine, printed);
  return {
    section: c.section,
    claim: c.claim,
    printed: c.printed,
    computed: text(engine),
    ok,
    note: c.note(ok, engine, printed),
  };
}

export const RIGHT: Bilingual = { de: 'Nachgerechnet: stimmt.', en: 'Recomputed: right.' };
export const right =
  (extra?: Bilingual) =>
  (ok: boolean): Bilingual =>
    ok ? (extra ?? RIGHT) : { de: 'Nachgerechnet: weicht ab.', en: 'Recomputed: differs.' };
export const wrong =
  (why: Bilingual) =>
  (ok: boolean): Bilingual =>
    ok ? { de: `Entgegen der Erwartung stimmt es. ${why.de}`, en: `Unexpectedly right. ${why.en}` } : why;

/** A claim about a whole matrix, judged entry by entry (the note names the entries that differ). */
export function matrixClaim(
  section: string,
  claim: Bilingual,
  printed: string,
  entries: readonly (readonly string[])[],
  bindings: string,
  engineInput: string,
  note: (ok: boolean, bad: string[]) => Bilingual,
): PaperClaim {
  const engine = valueOf(engineInput);
  const bad: string[] = [];
  entries.forEach((row, r) =>
    row.forEach((entry, c) => {
      const printedValue = valueOf(bindings === '' ? entry : `${bindings}; ${entry}`);
      const exact = engine?.kind === 'matrix' ? engine.rows[r]?.[c] : undefined;
      const same =
        printedValue !== null &&
        exact !== undefined &&
        printedValue.kind === 'scalar' &&
        isZero(simplifyTrig(sub(printedValue.value, exact)));
      if (!same) bad.push(`(${r + 1}, ${c + 1})`);
    }),
  );
  const ok = engine !== null && bad.length === 0;
  return { section, claim, printed, computed: text(engine), ok, note: note(ok, bad) };
}
