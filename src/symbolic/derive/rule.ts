// A derivation rule: which expressions it applies to and how it works them out (as KaTeX pairs a
// function's parser with its builder). `match` returns the narrowed pattern the rule needs, so
// `derive` gets exactly that shape and no caller has to cast.
import type { Bilingual } from '../../i18n/lang';
import type { CallNode, Expr } from '../parse/ast';
import type { Value } from '../evaluate/value';
import type { DeriveContext } from './context';

/** A rotation q·p·q* found while deriving: its q and p, for the 3D view. */
export interface FoundRotation {
  readonly q: Value;
  readonly p: Value;
}

export interface DerivationOutcome {
  readonly value: Value;
  readonly rotation?: FoundRotation;
}

/** One way of working an expression out; the chooser tries the rules in order. */
export interface DerivationRule {
  readonly title: Bilingual;
  /** Records the working into ctx.rec, or returns null (recording nothing) when `node` has another shape. */
  attempt(node: Expr, ctx: DeriveContext): DerivationOutcome | null;
}

/**
 * @example derivationRule(TITLE, (n) => (n.type === 'abs' ? n : null), deriveNorm)
 */
export function derivationRule<P>(
  title: Bilingual,
  match: (node: Expr, ctx: DeriveContext) => P | null,
  derive: (pattern: P, ctx: DeriveContext) => Value | DerivationOutcome,
): DerivationRule {
  return {
    title,
    attempt(node, ctx) {
      const pattern = match(node, ctx);
      if (pattern === null) return null;
      const result = derive(pattern, ctx);
      return 'kind' in result ? { value: result } : result;
    },
  };
}

/** The node itself when it is a call of `name`, else null. */
export function callOf(name: string): (node: Expr) => CallNode | null {
  return (node) => (node.type === 'call' && node.name === name ? node : null);
}
