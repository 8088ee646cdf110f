// inv(q) = q⁻¹ = q*/‖q‖² (paper §2.6); also written q^-1.
import type { Expr } from '../parse/ast';
import { invValue } from '../evaluate/value-ops';
import { stripGroups } from '../derive/context';
import { deriveInverse } from '../derive/inverse';
import { derivationRule } from '../derive/rule';
import { defineFunction } from './define';

function isMinusOne(e: Expr): boolean {
  const n = stripGroups(e);
  if (n.type !== 'unary' || n.op !== '-') return false;
  const arg = stripGroups(n.arg);
  return arg.type === 'number' && arg.value === '1';
}

const inverseForm = (n: Expr): Expr | null =>
  (n.type === 'call' && n.name === 'inv') || (n.type === 'power' && isMinusOne(n.exponent)) ? n : null;

export const inv = defineFunction({
  name: 'inv',
  aliases: ['inverse'],
  args: ['value'],
  evaluate: ([q], call) => invValue(q, call),
  derivation: derivationRule({ de: 'Inverse', en: 'Inverse' }, inverseForm, deriveInverse),
});
