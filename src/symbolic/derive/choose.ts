// Chooses the derivation for an expression by its shape (as KaTeX picks a function's handler): the
// first rule whose pattern matches works it out; anything no rule takes gets the generic
// step-by-step evaluation.
import type { Bilingual } from '../../i18n/lang';
import type { Expr } from '../parse/ast';
import type { Value } from '../evaluate/value';
import type { DeriveContext } from './context';
import { stripGroups } from './context';
import { deriveGeneric } from './generic';
import type { DerivationRule, FoundRotation } from './rule';

export interface Derived {
  readonly value: Value;
  readonly title: Bilingual;
  /** the rotation's q and p when the rule that applied found q·p·q* */
  readonly rotation: FoundRotation | null;
}

export const GENERIC_TITLE: Bilingual = { de: 'Auswertung', en: 'Evaluation' };

/** Records the derivation of `node` into ctx.rec by the first rule that applies. */
export function derive(node: Expr, ctx: DeriveContext, rules: readonly DerivationRule[]): Derived {
  const n = stripGroups(node);
  for (const rule of rules) {
    const outcome = rule.attempt(n, ctx);
    if (outcome !== null)
      return { value: outcome.value, title: rule.title, rotation: outcome.rotation ?? null };
  }
  return { value: deriveGeneric(node, ctx), title: GENERIC_TITLE, rotation: null };
}
