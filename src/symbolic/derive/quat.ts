// The working of quat(M), Shepperd's method (../evaluate/matrix-quaternion.ts): M is checked to be a
// rotation (M·Mᵀ = I, det M = 1), the four squares 4s², 4x², 4y², 4z² are read off the diagonal, the
// largest gives its component by a square root, the other three come from the off-diagonal pairs.
import type { Scalar } from '../../algebra';
import { ONE, ZERO, int, toText } from '../../algebra';
import type { CallNode } from '../parse/ast';
import type { Display } from '../display/display';
import {
  callD,
  exact,
  fracD,
  matD,
  nameD,
  negD,
  powD,
  productD,
  rel,
  sqrtD,
  sumD,
  vecD,
} from '../display/display-build';
import {
  determinant3,
  rotationMatrixArgument,
  shepperd,
  type ShepperdCase,
} from '../evaluate/matrix-quaternion';
import type { Value } from '../evaluate/value';
import { fromQuat } from '../evaluate/value-ops';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand } from './context';
import { GIVEN, RESULT } from './generic';
import { quatDisplay } from './multiply';

const M = nameD('M');
const m = (r: number, c: number): Display => nameD(`m_${r}${c}`);
const four = (c: ShepperdCase): Display => productD([exact(int(4)), powD(nameD(c), 2)], false);
const DIAGONAL: Record<ShepperdCase, Display> = {
  s: sumD([exact(ONE), callD('tr', [M])]),
  x: sumD([exact(ONE), productD([exact(int(2)), m(1, 1)], false), negD(callD('tr', [M]))]),
  y: sumD([exact(ONE), productD([exact(int(2)), m(2, 2)], false), negD(callD('tr', [M]))]),
  z: sumD([exact(ONE), productD([exact(int(2)), m(3, 3)], false), negD(callD('tr', [M]))]),
};
/** 4·a·b in entries of M (the file comment of matrix-quaternion.ts) */
const PAIR: Record<string, Display> = {
  sx: sumD([m(3, 2), negD(m(2, 3))]),
  sy: sumD([m(1, 3), negD(m(3, 1))]),
  sz: sumD([m(2, 1), negD(m(1, 2))]),
  xy: sumD([m(1, 2), m(2, 1)]),
  xz: sumD([m(1, 3), m(3, 1)]),
  yz: sumD([m(2, 3), m(3, 2)]),
};
const ORDER: readonly ShepperdCase[] = ['s', 'x', 'y', 'z'];

export function deriveQuat(call: CallNode, ctx: DeriveContext): Value {
  const { rec } = ctx;
  const arg = call.args[0]!;
  rec.push('given', givenDisplay(call, ctx), GIVEN);
  // named M (or its variable's name in the explanations' formulas, which say M): typed out or computed
  const operand = introduceOperand(arg, ctx, 'M');
  const matrix = rotationMatrixArgument(operand.value, arg);
  const identity = [0, 1, 2].map((r) => [0, 1, 2].map((c) => exact(r === c ? ONE : ZERO)));
  rec.push('check', rel(productD([M, powD(M, nameD('T'))]), '=', matD(identity)), ORTHONORMAL);
  rec.push('check', rel(callD('det', [M]), '=', exact(determinant3(matrix))), DETERMINANT);
  const parts = shepperd(matrix);
  rec.push('formula', exact(parts.trace), TRACE, { lhs: callD('tr', [M]) });
  rec.push('formula', vecD(ORDER.map((c) => exact(parts.squares[c]))), SQUARES, {
    lhs: vecD(ORDER.map(four)),
  });
  const chosen = parts.chosen;
  rec.push(
    'formula',
    rel(fracD(sqrtD(DIAGONAL[chosen]), exact(int(2))), '=', exact(parts.root)),
    caseText(chosen, parts.squares[chosen]),
    {
      lhs: nameD(chosen),
    },
  );
  for (const c of ORDER) {
    if (c === chosen) continue;
    const key = [chosen, c].sort((a, b) => ORDER.indexOf(a) - ORDER.indexOf(b)).join('');
    rec.push(
      'formula',
      rel(fracD(PAIR[key]!, productD([exact(int(4)), nameD(chosen)], false)), '=', exact(parts.found[c])),
      pairText(chosen, c, parts.pairs[c]!),
      { lhs: nameD(c) },
    );
  }
  rec.push('simplify', quatDisplay(parts.found), COLLECT, { lhs: nameD('q') });
  if (parts.flipped) rec.push('sign-flip', quatDisplay(parts.result), FLIP, { lhs: nameD('q') });
  rec.push('result', quatDisplay(parts.result), RESULT);
  return fromQuat(parts.result);
}

const scalarText = (s: Scalar): string => toText(s, { angles: 'degrees' });

const ORTHONORMAL = {
  de: 'M ist eine Drehmatrix: die Zeilen haben die Länge 1 und stehen senkrecht aufeinander (M·Mᵀ = I) …',
  en: 'M is a rotation matrix: its rows have length 1 and are perpendicular (M·Mᵀ = I) …',
};
const DETERMINANT = {
  de: '… und det M = 1 (det M = −1 wäre eine Spiegelung, keine Drehung)',
  en: '… and det M = 1 (det M = −1 would be a reflection, not a rotation)',
};
const TRACE = { de: 'Die Spur: tr M = m₁₁ + m₂₂ + m₃₃', en: 'The trace: tr M = m₁₁ + m₂₂ + m₃₃' };
const SQUARES = {
  de: 'Aus der Diagonale von matrix(q) für eine Einheitsquaternion: 4s² = 1 + tr M, 4x² = 1 + 2m₁₁ − tr M, 4y² = 1 + 2m₂₂ − tr M, 4z² = 1 + 2m₃₃ − tr M (zusammen 4)',
  en: 'From the diagonal of matrix(q) for a unit quaternion: 4s² = 1 + tr M, 4x² = 1 + 2m₁₁ − tr M, 4y² = 1 + 2m₂₂ − tr M, 4z² = 1 + 2m₃₃ − tr M (together 4)',
};
function caseText(c: ShepperdCase, square: Scalar): { de: string; en: string } {
  const value = scalarText(square);
  if (c === 's')
    return {
      de: `Shepperd, Spur-Fall: 4s² = ${value} ist das größte der vier Quadrate, also s = √(1 + tr M)/2 (s > 0 gewählt; −q ist dieselbe Drehung)`,
      en: `Shepperd, trace case: 4s² = ${value} is the largest of the four squares, so s = √(1 + tr M)/2 (s > 0 chosen; −q is the same rotation)`,
    };
  return {
    de: `Shepperd, Diagonal-Fall: 4${c}² = ${value} ist das größte der vier Quadrate (es ist mindestens 1, die Division unten also sicher), also ${c} = √(4${c}²)/2`,
    en: `Shepperd, diagonal case: 4${c}² = ${value} is the largest of the four squares (it is at least 1, so the division below is safe), so ${c} = √(4${c}²)/2`,
  };
}
function pairText(chosen: ShepperdCase, c: ShepperdCase, pair: Scalar): { de: string; en: string } {
  const value = scalarText(pair);
  return {
    de: `Aus den Einträgen außerhalb der Diagonale: 4${chosen}${c} = ${value}, durch 4${chosen} teilen`,
    en: `From the entries off the diagonal: 4${chosen}${c} = ${value}; divide by 4${chosen}`,
  };
}
const COLLECT = { de: 'Die vier Komponenten zusammen', en: 'The four components together' };
const FLIP = {
  de: 's < 0: −q ist dieselbe Drehung (q und −q drehen jeden Punkt gleich); angegeben wird die mit s > 0',
  en: 's < 0: −q is the same rotation (q and −q turn every point alike); the one with s > 0 is given',
};
