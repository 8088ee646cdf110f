// Two rotations in a row (paper §3.4): q₂·(q₁·p·q₁*)·q₂* = (q₂·q₁)·p·(q₂·q₁)*, because
// (q₂·q₁)* = q₁*·q₂*. So q = q₂·q₁ applies the right factor q₁ first. With column vectors
// (v' = R v, the convention of this engine and of the matrices in §3.4) that is the matrix R₂·R₁.
// The paper's order is judged in src/paper (claim 'composition-order'); the text names the claim.
import { ONE, arccos, int, isZero, mul, simplifyTrig, sub } from '../../algebra';
import type { BinaryNode } from '../parse/ast';
import type { Display } from '../display/display';
import { callD, conjD, exact, groupD, nameD, productD, rel, vecD } from '../display/display-build';
import type { DeriveContext } from './context';
import { freshName, givenDisplay, operandName, resolve } from './context';
import { expandProduct, quatDisplay } from './multiply';
import { angleDisplay, showRotQuaternion } from './rotation';
import { GIVEN, RESULT } from './generic';
import { polarForm } from './power';
import { evaluate } from '../evaluate/evaluate';
import { unitAxis } from '../evaluate/rotation-formulas';
import { qNormSq, vDot, vectorPart } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { fromQuat, requireQuat } from '../evaluate/value-ops';

export function deriveCompose(node: BinaryNode, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  const n = node;
  const q2 = requireQuat(evaluate(n.left, env), n.left, '*');
  const q1 = requireQuat(evaluate(n.right, env), n.right, '*');
  const name2 = operandName(n.left, env, 'q_2');
  const name1 = operandName(n.right, env, 'q_1');
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const p = nameD(freshName(env, 'p'));
  const both = groupD(productD([name2, name1]));
  const statement: Display = rel(
    productD([name2, groupD(productD([name1, p, conjD(name1)])), conjD(name2)]),
    '=',
    productD([both, p, conjD(both)]),
  );
  rec.push('compose', statement, COMPOSE);
  for (const [side, name] of [
    [n.right, name1],
    [n.left, name2],
  ] as const) {
    const call = resolve(side, env);
    if (call.type === 'call' && call.name === 'rot') showRotQuaternion(call, name, ctx);
    rec.push('simplify', quatDisplay(requireQuat(evaluate(side, env), side, '*')), EXACT, { lhs: name });
  }
  const product = expandProduct(q2, q1, rec, {
    prefix: '',
    lhs: productD([name2, name1]),
    simplify: simplifyTrig,
  });
  const v = vectorPart(product);
  const unit = isZero(simplifyTrig(sub(qNormSq(product), ONE)));
  if (!isZero(vDot(v, v)) && unit) {
    // the polar form where its angle is known (cos(α) with α = 10° + θ/2 gives 20° + θ), else arccos
    const polar = polarForm(product);
    const axis = polar?.axis ?? unitAxis(v, node);
    const angle = mul(int(2), polar?.alpha ?? arccos(product.s));
    rec.push('compose', callD('rot', [vecD(axis.map(exact)), angleDisplay(angle)]), AGAIN_ROTATION, {
      lhs: productD([name2, name1]),
    });
  }
  rec.push('result', quatDisplay(product), RESULT);
  return fromQuat(product);
}

const COMPOSE = {
  de: 'Erst q₁, dann q₂: q₂(q₁ p q₁*)q₂* = (q₂q₁) p (q₂q₁)*, denn (q₂q₁)* = q₁*q₂*. Das Produkt q₂·q₁ wendet den rechten Faktor zuerst an; mit Spaltenvektoren (v′ = R v) ist das R₂·R₁ (die Reihenfolge R = R₁·R₂ im Papier beurteilt die Papierprüfung: Aussage „composition-order“)',
  en: 'First q₁, then q₂: q₂(q₁ p q₁*)q₂* = (q₂q₁) p (q₂q₁)*, since (q₂q₁)* = q₁*q₂*. The product q₂·q₁ applies the right factor first; with column vectors (v′ = R v) that is R₂·R₁ (the order R = R₁·R₂ in the paper is judged by the paper check: claim “composition-order”)',
};
const EXACT = { de: 'Exakt ausgerechnet', en: 'Worked out exactly' };
const AGAIN_ROTATION = {
  de: 'Das Produkt ist wieder eine Drehung: Achse n̂ = v/|v|, Winkel 2·arccos(s)',
  en: 'The product is again a rotation: axis n̂ = v/|v|, angle 2·arccos(s)',
};
