// How a claim of the paper is judged: the printed value is parsed by our own parser and evaluated,
// the engine's value comes from calculate(), and `ok` is exact equality of the two values (component
// by component, with sin²u + cos²u = 1 applied).
import type { Scalar } from '../algebra';
import { freeSymbols, isZero, simplifyTrig, sub, toDecimal, toNumber, toText } from '../algebra';
import { exactDifference } from '../symbolic';
import type { Bilingual } from '../i18n/lang';
import type { Value } from '../symbolic';
import { calculate, exactlyEqual, valueFrame, valueToText } from '../symbolic';
import type { CheckOptions } from './mutate';
import { printedValueOf } from './mutate';
import type { ClaimNotes } from './notes';
import { noteFor } from './notes';

export interface PaperClaim {
  /** a stable name of the claim (derivation texts and the chapters refer to it) */
  readonly id: string;
  readonly section: string;
  /** what the paper claims */
  readonly claim: Bilingual;
  /** what the paper prints (close to verbatim) */
  readonly printed: string;
  /** the engine's result, as plain text, computed when the claims are built */
  readonly computed: string;
  /** the transcription of the printed value as our parser reads it, evaluated (plain text) */
  readonly printedValue: string;
  /** verdict === 'right' (kept for the JSON contract) */
  readonly ok: boolean;
  /**
   * right: proved equal exactly; wrong: they differ (exactly, or at a numeric point); undecided: the
   * exact algebra could not prove equality, but they agree numerically at `numericPoints` random
   * points (it leans to right)
   */
  readonly verdict: Verdict;
  /** for 'undecided': at how many random points of the symbols the two agreed numerically */
  readonly numericPoints?: number;
  /** chosen by the verdict (./notes.ts), so it can never contradict it */
  readonly note: Bilingual;
}

export type Verdict = 'right' | 'wrong' | 'undecided';

/** Random points checked when the exact comparison cannot decide. */
export const NUMERIC_POINTS = 20;

/** A deterministic spread of values in ±[0.3, 1.7] for the symbols, so a check repeats exactly. */
function samplePoints(names: readonly string[]): Map<string, number>[] {
  let seed = 20261215;
  const next = (): number => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  return Array.from(
    { length: NUMERIC_POINTS },
    () => new Map(names.map((n) => [n, (next() < 0.5 ? -1 : 1) * (0.3 + 1.4 * next())])),
  );
}

/** The verdict on differences a − b already simplified: exactly 0, numerically 0, or not. */
export function verdictOfDifferences(diff: readonly Scalar[]): { verdict: Verdict; numericPoints?: number } {
  if (diff.every(isZero)) return { verdict: 'right' };
  const names = [...new Set(diff.flatMap((d) => [...freeSymbols(d)]))];
  const vanishes = samplePoints(names).every((values) =>
    diff.every((d) => {
      const x = toNumber(d, values);
      return x !== null && Math.abs(x) < 1e-9;
    }),
  );
  return vanishes ? { verdict: 'undecided', numericPoints: NUMERIC_POINTS } : { verdict: 'wrong' };
}

/** The verdict on two values (null: one of them did not evaluate, which is wrong). */
export function judge(a: Value | null, b: Value | null): { verdict: Verdict; numericPoints?: number } {
  const diff = a === null || b === null ? null : exactDifference(a, b);
  return diff === null ? { verdict: 'wrong' } : verdictOfDifferences(diff);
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
  readonly id: string;
  readonly section: string;
  readonly claim: Bilingual;
  readonly printed: string;
  /** the printed value in our language */
  readonly printedInput: string;
  /** what the engine computes for the same thing */
  readonly engineInput: string;
  /** the note for each verdict (./notes.ts) */
  readonly notes?: ClaimNotes;
}

export function compare(c: Comparison, options: CheckOptions = {}): PaperClaim {
  const engine = valueOf(c.engineInput);
  const printed = printedValueOf(c.printedInput, options);
  const judged = judge(engine, printed);
  return {
    id: c.id,
    section: c.section,
    claim: c.claim,
    printed: c.printed,
    computed: text(engine),
    printedValue: text(printed),
    ok: judged.verdict === 'right',
    ...judged,
    note: noteFor(judged, { engine: text(engine), printed: text(printed) }, c.notes),
  };
}

/** One entry of a matrix claim: its position, the printed formula and the two values. */
export interface MatrixEntry {
  readonly position: string;
  readonly printed: string;
  readonly printedValue: string;
  readonly computed: string;
}

export interface MatrixClaim {
  readonly id: string;
  readonly section: string;
  readonly claim: Bilingual;
  readonly printed: string;
  readonly entries: readonly (readonly string[])[];
  /** definitions the entries need (the test quaternion's s, x, y, z), or '' */
  readonly bindings: string;
  readonly engineInput: string;
  readonly rightNote?: Bilingual;
  /** the note when entries differ (given those entries) */
  readonly wrongNote: (bad: readonly MatrixEntry[]) => Bilingual;
}

/** The difference of one printed entry from the engine's, or null when either is missing. */
function entryDifference(printedValue: Value | null, exact: Scalar | undefined): Scalar | null {
  return printedValue !== null && exact !== undefined && printedValue.kind === 'scalar'
    ? simplifyTrig(sub(printedValue.value, exact))
    : null;
}

/** A claim about a whole matrix, judged entry by entry (the note names the entries that differ). */
export function matrixClaim(m: MatrixClaim, options: CheckOptions = {}): PaperClaim {
  const engine = valueOf(m.engineInput);
  const bad: MatrixEntry[] = [];
  const differences: Scalar[] = [];
  const printedRows: Scalar[][] = [];
  m.entries.forEach((row, r) => {
    printedRows.push([]);
    row.forEach((entry, c) => {
      const printedValue = printedValueOf(m.bindings === '' ? entry : `${m.bindings}; ${entry}`, options);
      if (printedValue?.kind === 'scalar') printedRows[r]!.push(printedValue.value);
      const exact = engine?.kind === 'matrix' ? engine.rows[r]?.[c] : undefined;
      const difference = entryDifference(printedValue, exact);
      if (difference === null || verdictOfDifferences([difference]).verdict === 'wrong')
        bad.push({
          position: `(${r + 1}, ${c + 1})`,
          printed: entry,
          printedValue: text(printedValue),
          computed: exact === undefined ? '—' : toText(exact),
        });
      else differences.push(difference);
    });
  });
  const judged =
    engine === null || bad.length > 0 ? { verdict: 'wrong' as const } : verdictOfDifferences(differences);
  const values = { engine: text(engine), printed: text({ kind: 'matrix', rows: printedRows }) };
  return {
    id: m.id,
    section: m.section,
    claim: m.claim,
    printed: m.printed,
    computed: values.engine,
    printedValue: values.printed,
    ok: judged.verdict === 'right',
    ...judged,
    note: noteFor(judged, values, { right: m.rightNote, wrong: () => m.wrongNote(bad) }),
  };
}
