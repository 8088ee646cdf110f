// The Euler matrix of the paper (§3.4): M = Rx(γ)·Ry(β)·Rz(α), each elementary rotation shown,
// then the products. With column vectors M v applies Rz(α) first, then Ry(β), then Rx(γ), as the
// paper says; its printed M matches this product (paper-check.ts verifies it).
import type { Scalar } from '../../algebra';
import type { CallNode, Expr } from '../parse/ast';
import type { Display } from '../display/display';
import { callD, groupD, matD, productD, exact } from '../display/display-build';
import type { DeriveContext } from './context';
import { givenDisplay } from './context';
import { angleDisplay } from './rotation';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import type { Axis } from '../evaluate/euler-matrix';
import { axisRotation, eulerMatrix } from '../evaluate/euler-matrix';
import type { Value } from '../evaluate/value';
import { matrixValue } from '../evaluate/value';
import { matrixProduct, requireScalar } from '../evaluate/value-ops';

function matrixDisplay(m: readonly (readonly Scalar[])[]): Display {
  return matD(m.map((row) => row.map(exact)));
}

export function deriveEuler(node: Expr, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  const call = node as CallNode;
  const [alpha, beta, gamma] = call.args.map((a) => requireScalar(evaluate(a, env), a, 'euler'));
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const named = (axis: Axis, angle: Scalar): Display => callD(`R_${axis}`, [angleDisplay(angle)]);
  const rx = named('x', gamma!);
  const ry = named('y', beta!);
  const rz = named('z', alpha!);
  for (const [axis, angle, lhs] of [
    ['z', alpha!, rz],
    ['y', beta!, ry],
    ['x', gamma!, rx],
  ] as const) {
    rec.push('euler', matrixDisplay(axisRotation(axis, angle)), ELEMENTARY[axis], { lhs });
  }
  const yz = matrixProduct(axisRotation('y', beta!), axisRotation('z', alpha!));
  rec.push('matrix-product', matrixDisplay(yz), ROW_BY_COLUMN, { lhs: productD([ry, rz]) });
  const m = matrixProduct(axisRotation('x', gamma!), yz);
  rec.push('matrix-product', matrixDisplay(m), ORDER, { lhs: productD([rx, groupD(productD([ry, rz]))]) });
  const value = matrixValue(eulerMatrix(alpha!, beta!, gamma!));
  rec.push('result', matrixDisplay(value.rows), RESULT);
  return value;
}

const ELEMENTARY: Record<Axis, { de: string; en: string }> = {
  z: { de: 'Drehung um die z-Achse um α', en: 'Rotation about the z axis by α' },
  y: { de: 'Drehung um die y-Achse um β', en: 'Rotation about the y axis by β' },
  x: { de: 'Drehung um die x-Achse um γ', en: 'Rotation about the x axis by γ' },
};
const ROW_BY_COLUMN = { de: 'Ry(β)·Rz(α): Zeile mal Spalte', en: 'Ry(β)·Rz(α): row times column' };
const ORDER = {
  de: 'M = Rx(γ)·Ry(β)·Rz(α) (§3.4); für Spaltenvektoren wirkt Rz(α) zuerst, dann Ry(β), zuletzt Rx(γ)',
  en: 'M = Rx(γ)·Ry(β)·Rz(α) (§3.4); for column vectors Rz(α) acts first, then Ry(β), then Rx(γ)',
};
