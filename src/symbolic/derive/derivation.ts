// A derivation is data: a list of steps, each with the rule it applies, the expression after it, the
// marks it touched (for highlighting) and its explanation in German and English. LaTeX, text, JSON,
// slides and the step player are all views of the same list (docs: architecture.md).
import type { Bilingual } from '../../i18n/lang';
import type { Display } from '../display/display';
import { looksSame } from '../display/step-key';

export type RuleId =
  | 'given'
  | 'substitute'
  | 'evaluate'
  | 'write-as-sum'
  | 'distribute'
  | 'hamilton'
  | 'drop-zero'
  | 'collect'
  | 'simplify'
  | 'formula'
  | 'dot-product'
  | 'cross-product'
  | 'componentwise'
  | 'conjugate'
  | 'norm'
  | 'unit-check'
  | 'inverse'
  | 'check'
  | 'half-angle'
  | 'axis-normalize'
  | 'polar'
  | 'rotation-check'
  | 'matrix-entry'
  | 'matrix-product'
  | 'pythagoras'
  | 'compose'
  | 'euler'
  | 'order-matters'
  | 'normalize'
  | 'sign-flip'
  | 'angle'
  | 'weights'
  | 'parity'
  | 'angle-sum'
  | 'trig-identity'
  | 'de-moivre'
  | 'power'
  | 'result';

export interface Step {
  readonly rule: RuleId;
  /** when the step starts a new line of working: what `expr` is the value of (q · p, ‖q‖, θ) */
  readonly lhs?: Display;
  /** the expression after the step */
  readonly expr: Display;
  /** ids of `mark` nodes in `expr` that this step changed or used */
  readonly touched: readonly string[];
  readonly explanation: Bilingual;
  /** the heading of a stage that starts at this step ("1. q · p") */
  readonly stage?: Bilingual;
}

export interface Derivation {
  readonly title: Bilingual;
  readonly steps: readonly Step[];
}

export interface StepOptions {
  readonly lhs?: Display | undefined;
  readonly touched?: readonly string[];
  readonly stage?: Bilingual | undefined;
}

/** One step; `touched` defaults to none. */
export function step(rule: RuleId, expr: Display, explanation: Bilingual, options: StepOptions = {}): Step {
  return {
    rule,
    ...(options.lhs !== undefined ? { lhs: options.lhs } : {}),
    expr,
    touched: options.touched ?? [],
    explanation,
    ...(options.stage !== undefined ? { stage: options.stage } : {}),
  };
}

/** Collects steps; a stage heading given with `stage()` is attached to the next step pushed. */
export class StepRecorder {
  private readonly list: Step[] = [];
  private pendingStage: Bilingual | undefined;

  stage(heading: Bilingual): void {
    this.pendingStage = heading;
  }

  push(rule: RuleId, expr: Display, explanation: Bilingual, options: StepOptions = {}): void {
    const stage = options.stage ?? this.pendingStage;
    this.pendingStage = undefined;
    this.list.push(step(rule, expr, explanation, { ...options, stage }));
  }

  /**
   * Pushes only when `expr` looks different from the previous step's expression (no step whose line
   * does not visibly change): compared as text, since (0, 0, 1) typed and (0, 0, 1) as a value differ
   * as trees but not on the page.
   */
  pushIfChanged(rule: RuleId, expr: Display, explanation: Bilingual, options: StepOptions = {}): void {
    const last = this.list[this.list.length - 1];
    if (last !== undefined && options.lhs === undefined && looksSame(last.expr, expr)) return;
    this.push(rule, expr, explanation, options);
  }

  append(steps: readonly Step[]): void {
    for (const s of steps) {
      if (this.pendingStage !== undefined && s.stage === undefined) {
        this.list.push({ ...s, stage: this.pendingStage });
        this.pendingStage = undefined;
      } else this.list.push(s);
    }
  }

  get steps(): readonly Step[] {
    return this.list;
  }

  get last(): Step | undefined {
    return this.list[this.list.length - 1];
  }
}

/** Structural equality of two displays, ignoring marks (a mark only highlights). */
export function sameDisplay(a: Display, b: Display): boolean {
  return displayKey(a) === displayKey(b);
}

function displayKey(d: Display): string {
  return JSON.stringify(d, (key, value: unknown) => {
    if (typeof value === 'bigint') return value.toString();
    if (key === 'id') return undefined;
    return value;
  });
}
