// norm(q) = ‖q‖ = √(s² + x² + y² + z²) (paper §2.5); also written |q| and ‖q‖.
import type { Expr } from '../parse/ast';
import { scalarValue } from '../evaluate/value';
import { normValue } from '../evaluate/value-ops';
import { deriveNorm } from '../derive/norm';
import { derivationRule } from '../derive/rule';
import { argSpan, defineFunction } from './define';

const normForm = (n: Expr): Expr | null =>
  n.type === 'abs' || (n.type === 'call' && n.name === 'norm') ? n : null;

export const norm = defineFunction({
  name: 'norm',
  aliases: ['abs', 'length'],
  args: ['value'],
  evaluate: ([q], call) => scalarValue(normValue(q, argSpan(call, 0))),
  derivation: derivationRule({ de: 'Betrag', en: 'Norm' }, normForm, deriveNorm),
});
