/**
 * Plain data at the boundary (as compute-engine keeps it): a value as `{ kind, text, latex, components, numeric }`
 * and a derivation's steps as data. `components` are exact infix strings (`sqrt(3)/2`, `a*e - b*f`)
 * in the order s, x, y, z (a matrix row by row); `numeric` their decimal values, or null when any
 * component has a free symbol.
 */
import { toNumber } from '../algebra';
import type { Bilingual, Lang } from '../i18n/lang';
import type { Value } from '../symbolic';
import { valueComponents } from '../symbolic';
import { valueToDisplay } from '../symbolic';
import type { Derivation, RuleId } from '../symbolic';
import { componentTexts } from './components';
import type { RenderOptions } from './options';
import { displayToLatex } from './latex';
import { displayToText } from './text';

export interface ValueJson {
  readonly kind: Value['kind'];
  readonly text: string;
  readonly latex: string;
  readonly components: readonly string[];
  readonly numeric: readonly number[] | null;
}

export interface StepJson {
  readonly rule: RuleId;
  readonly stage?: Bilingual;
  readonly lhs?: { readonly latex: string; readonly text: string };
  readonly latex: string;
  readonly text: string;
  readonly explanation: Bilingual;
  readonly touched: readonly string[];
}

export interface DerivationJson {
  readonly title: Bilingual;
  readonly steps: readonly StepJson[];
}

/** Exports are plain LaTeX (no \htmlClass) and exact. */
function exportOptions(opts: Lang | Partial<RenderOptions>): Partial<RenderOptions> {
  const o = typeof opts === 'string' ? { lang: opts } : opts;
  return { ...o, marks: 'none' };
}

/** @example valueToJson(quaternionValue(ONE, ONE, ZERO, ZERO)).components // ['1', '1', '0', '0'] */
export function valueToJson(value: Value, opts: Lang | Partial<RenderOptions> = {}): ValueJson {
  const o = exportOptions(opts);
  const components = valueComponents(value);
  const numbers = components.map((c) => toNumber(c));
  const numeric = numbers.every((n): n is number => n !== null && Number.isFinite(n)) ? numbers : null;
  const display = valueToDisplay(value);
  return {
    kind: value.kind,
    text: displayToText(display, o),
    latex: displayToLatex(display, o),
    components: componentTexts(value),
    numeric,
  };
}

/** The steps as data: rule, stage, lhs, LaTeX and text of the expression, explanation, touched marks. */
export function derivationToJson(der: Derivation, opts: Lang | Partial<RenderOptions> = {}): DerivationJson {
  const base = exportOptions(opts);
  return {
    title: der.title,
    steps: der.steps.map((st) => {
      const o = { ...base, showZeros: base.showZeros === true || st.rule === 'write-as-sum' };
      return {
        rule: st.rule,
        ...(st.stage !== undefined ? { stage: st.stage } : {}),
        ...(st.lhs !== undefined
          ? { lhs: { latex: displayToLatex(st.lhs, o), text: displayToText(st.lhs, o) } }
          : {}),
        latex: displayToLatex(st.expr, o),
        text: displayToText(st.expr, o),
        explanation: st.explanation,
        touched: st.touched,
      };
    }),
  };
}
