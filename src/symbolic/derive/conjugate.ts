// The conjugate (paper §2.4): q* = [s, −v], the sign of the vector part flipped.
import type { Scalar } from '../../algebra';
import { ZERO, isZero } from '../../algebra';
import type { Expr } from '../parse/ast';
import type { Display } from '../display/display';
import { conjD, exact, mark, quatD, vecD } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand, operandOf } from './context';
import { minusTerm } from './add';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import type { Value } from '../evaluate/value';
import { valueComponents } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';

export function deriveConjugate(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  const value = evaluate(node, ctx.env);
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const { name, value: operand } = introduceOperand(operandOf(node), ctx, 'q');
  const flip = (c: readonly Scalar[], offset: number): Display[] =>
    c.map((x, n) => mark(`c${n + offset}`, isZero(x) ? exact(ZERO) : minusTerm(x)));
  const c = valueComponents(operand);
  let shown: Display;
  if (operand.kind === 'quaternion') {
    const [x, y, z] = flip(c.slice(1), 1);
    shown = quatD(exact(c[0]!), x!, y!, z!);
  } else if (operand.kind === 'vector') shown = vecD(flip([...c], 1));
  else shown = exact(c[0]!);
  rec.push('conjugate', shown, CONJUGATE, {
    lhs: conjD(name),
    touched: operand.kind === 'scalar' ? [] : ['c1', 'c2', 'c3'],
  });
  rec.pushIfChanged('simplify', valueToDisplay(value), SIGNS);
  rec.push('result', valueToDisplay(value), RESULT);
  return value;
}

const CONJUGATE = {
  de: 'Konjugieren: q* = [s, −v], der Realteil bleibt, der Vektorteil wechselt das Vorzeichen (§2.4)',
  en: 'Conjugate: q* = [s, −v], the real part stays, the vector part changes sign (§2.4)',
};
const SIGNS = { de: 'Vorzeichen ausrechnen', en: 'Work out the signs' };
