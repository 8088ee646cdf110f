// Warnings about a reading the student may not expect. A letter the input never defines is a real
// number (a coefficient, as in (a + bi)(c + di)); where it stands for a quaternion — a product of
// such letters, or the operand of conj, inv, norm, q*, |q| … — the result quietly treats it as
// real: q·p comes out as pq, conj(q) as q. Nothing is wrong in the algebra, so it is a warning.
import type { Bilingual } from '../../i18n/lang';
import type { Expr } from '../parse/ast';
import { childrenOf } from '../parse/ast';
import type { Environment } from '../evaluate/environment';
import { stripGroups } from './context';

export interface Warning extends Bilingual {
  readonly code: 'undefined-symbol';
  readonly name: string;
}

/** The functions whose operand is meant to be a quaternion (and which accept a real number silently). */
const QUATERNION_OPERAND = new Set([
  'conj',
  'inv',
  'norm',
  'normalize',
  'matrix',
  'polar',
  'exp',
  'log',
  'axis',
  'angle',
]);

function undefinedSymbol(node: Expr, env: Environment): string | null {
  const n = stripGroups(node);
  return n.type === 'symbol' && !env.has(n.name) ? n.name : null;
}

function mentionsQuaternion(node: Expr): boolean {
  return node.type === 'unit' || node.type === 'quaternion' || childrenOf(node).some(mentionsQuaternion);
}

/**
 * Adds the undefined letters of a product of letters and defined names (q·p, q·p·q*) to `names`
 * and returns its number of factors, or returns 0 when a factor is anything else (a number: 2a is
 * a coefficient). One walk that stops at the first other factor: a product of 2000 letters is
 * read in linear time.
 */
function letterProduct(node: Expr, env: Environment, names: string[]): number {
  const n = stripGroups(node);
  if (n.type === 'binary' && n.op === '*') {
    const left = letterProduct(n.left, env, names);
    const right = left === 0 ? 0 : letterProduct(n.right, env, names);
    return right === 0 ? 0 : left + right;
  }
  if (n.type === 'conjugate') return letterProduct(n.arg, env, names);
  if (n.type !== 'symbol') return 0;
  if (!env.has(n.name)) names.push(n.name);
  return 1;
}

function collect(node: Expr, env: Environment, out: Set<string>, inQuaternionSum: boolean): void {
  const n = stripGroups(node);
  const operand =
    n.type === 'conjugate' || n.type === 'abs'
      ? n.arg
      : n.type === 'call' && QUATERNION_OPERAND.has(n.name)
        ? n.args[0]
        : undefined;
  const name = operand === undefined ? null : undefinedSymbol(operand, env);
  if (name !== null) out.add(name);
  if (!inQuaternionSum && n.type === 'binary' && n.op === '*') {
    const names: string[] = [];
    // a product of letters holds nothing else to warn about: its factors are not walked again
    if (letterProduct(n, env, names) > 1) {
      for (const l of names) out.add(l);
      return;
    }
  }
  for (const child of childrenOf(n)) collect(child, env, out, inQuaternionSum);
}

/**
 * The warnings for `node`: letters that the input never defines, used where a quaternion is
 * expected. In an expression with i, j or k the letters are coefficients, so products of letters
 * there are not warned about.
 * @example undefinedSymbolWarnings(parse('q·p'), env) // q and p: read as real numbers, which commute
 */
export function undefinedSymbolWarnings(node: Expr, env: Environment): Warning[] {
  const names = new Set<string>();
  collect(node, env, names, mentionsQuaternion(node));
  return [...names].map((name) => ({
    code: 'undefined-symbol',
    name,
    de: `${name} ist nicht definiert und wird deshalb als reelle Zahl gelesen (reelle Zahlen kommutieren); definiere die Quaternion, z. B. ${name} = a + bi + cj + dk`,
    en: `${name} is not defined, so it is read as a real number (and real numbers commute); define it, e.g. ${name} = a + bi + cj + dk`,
  }));
}
