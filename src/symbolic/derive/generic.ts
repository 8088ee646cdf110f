// The fallback for any expression without a derivation of its own: the expression as given, the
// variables substituted, then each sub-expression computed in order (innermost first), one step
// each, and the result. A literal (1 + 0,5k, [3, (3, 4, 5)]) is read in one step.
import type { Expr } from '../parse/ast';
import { childrenOf } from '../parse/ast';
import type { Display } from '../display/display';
import { astToDisplay } from '../display/display-ast';
import { groupD, mark } from '../display/display-build';
import type { DeriveContext } from './context';
import { isLiteral, sourceText, stripGroups } from './context';
import { evaluate } from '../evaluate/evaluate';
import type { Value } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';

/** Most 'evaluate' steps before the derivation jumps to the result. */
export const MAX_GENERIC_STEPS = 40;

/** The sub-expressions computed one step each, innermost first: maximal literals, then operations. */
function evaluationOrder(node: Expr, ctx: DeriveContext, out: Expr[]): void {
  if (node.type === 'group') return evaluationOrder(node.arg, ctx, out);
  if (node.type === 'symbol') return; // substituted
  if (isLiteral(node, ctx.env)) {
    if (node.type !== 'number' && node.type !== 'unit' && node.type !== 'constant') out.push(node);
    return;
  }
  for (const child of childrenOf(node)) evaluationOrder(child, ctx, out);
  out.push(node);
}

function valueDisplay(v: Value): Display {
  return valueToDisplay(v);
}

/** Records the steps of `node` and returns its value. */
export function deriveGeneric(node: Expr, ctx: DeriveContext, options: { lhs?: Display } = {}): Value {
  const { rec, env } = ctx;
  const value = evaluate(node, env);
  rec.push('given', astToDisplay(node, env), GIVEN, { lhs: options.lhs });
  const names = boundNames(node, ctx);
  if (names.length > 0) {
    const substituted = astToDisplay(node, env, (n) =>
      n.type === 'symbol' && env.has(n.name) ? groupD(valueDisplay(env.get(n.name)!.value)) : undefined,
    );
    rec.push('substitute', substituted, substituteText(names));
  }
  const order: Expr[] = [];
  evaluationOrder(node, ctx, order);
  const done = new Map<Expr, Display>();
  const replace = (n: Expr): Display | undefined => {
    if (n.type === 'symbol' && env.has(n.name)) return groupD(valueDisplay(env.get(n.name)!.value));
    return done.get(n);
  };
  const top = stripGroups(node);
  order.slice(0, MAX_GENERIC_STEPS).forEach((sub, index) => {
    if (sub === top) return; // the whole expression is the result step
    const id = `e${index}`;
    done.set(sub, mark(id, valueDisplay(evaluate(sub, env))));
    const text = sourceText(sub, ctx);
    rec.pushIfChanged(
      'evaluate',
      astToDisplay(node, env, replace),
      {
        de: `${text} ausrechnen`,
        en: `Compute ${text}`,
      },
      { touched: [id] },
    );
  });
  rec.push('result', valueDisplay(value), RESULT);
  return value;
}

function boundNames(node: Expr, ctx: DeriveContext): string[] {
  const out = new Set<string>();
  const walk = (n: Expr): void => {
    if (n.type === 'symbol' && ctx.env.has(n.name)) out.add(n.name);
    childrenOf(n).forEach(walk);
  };
  walk(node);
  return [...out];
}

export function substituteText(names: readonly string[]): { de: string; en: string } {
  const list = names.join(', ');
  return { de: `Einsetzen: ${list}`, en: `Substitute ${list}` };
}

export const GIVEN = { de: 'Gegeben', en: 'Given' };
export const RESULT = { de: 'Ergebnis', en: 'Result' };
