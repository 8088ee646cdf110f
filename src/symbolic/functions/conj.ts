// conj(q) = q* = [s, −v] (paper §2.4); also written q* and q^*.
import type { Expr } from '../parse/ast';
import { conjValue } from '../evaluate/value-ops';
import { deriveConjugate } from '../derive/conjugate';
import { derivationRule } from '../derive/rule';
import { argSpan, defineFunction } from './define';

const conjugateForm = (n: Expr): Expr | null =>
  n.type === 'conjugate' || (n.type === 'call' && n.name === 'conj') ? n : null;

export const conj = defineFunction({
  name: 'conj',
  aliases: ['conjugate'],
  args: ['value'],
  evaluate: ([q], call) => conjValue(q, argSpan(call, 0)),
  derivation: derivationRule({ de: 'Konjugation', en: 'Conjugate' }, conjugateForm, deriveConjugate),
});
