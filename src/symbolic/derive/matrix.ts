// The rotation matrix (paper §3.4), derived from q·p·q* with q = [s, (x, y, z)] and a general point
// p = ui + vj + wk (u, v, w so as not to clash with q's x, y, z): the coefficient of u, v, w in each
// component of p' is an entry; the unit condition s² + x² + y² + z² = 1 turns the diagonal into
// 1 − 2(y² + z²) etc. How the paper prints it is judged in src/paper (claim 'rotation-matrix'), not
// here: this layer may not import the paper check, so its texts refer to the claim by id.
// Then the user's q is put in: the matrix of q·p·q* divided by ‖q‖² (q⁻¹ = q*/‖q‖²), which is the
// unit form when ‖q‖² = 1 (decided with sin²u + cos²u = 1; with free symbols it cannot be decided).
import type { Scalar } from '../../algebra';
import {
  ONE,
  ZERO,
  add,
  div,
  freeSymbols,
  int,
  isZero,
  mul,
  simplifyTrig,
  sub,
  sum,
  symbol,
} from '../../algebra';
import type { Expr } from '../parse/ast';
import type { Display } from '../display/display';
import {
  conjD,
  exact,
  fracD,
  groupD,
  mark,
  matD,
  nameD,
  negD,
  normD,
  powD,
  productD,
  sumD,
  vecD,
} from '../display/display-build';
import type { DeriveContext } from './context';
import { freshName, givenDisplay, introduceOperand, operandOf } from './context';
import { GIVEN, RESULT } from './generic';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { qConj, qMul, qNormSq, quat4 } from '../evaluate/quaternion-exact';
import { conjugationMatrix, rotationMatrix } from '../evaluate/rotation-matrix';
import type { Value } from '../evaluate/value';
import { matrixValue } from '../evaluate/value';
import { requireQuat } from '../evaluate/value-ops';

const [S, X, Y, Z, U, V, W] = ['s', 'x', 'y', 'z', 'u', 'v', 'w'].map(symbol) as [
  Scalar,
  Scalar,
  Scalar,
  Scalar,
  Scalar,
  Scalar,
  Scalar,
];
const GENERIC_Q: Quat4 = quat4(S, X, Y, Z);
const POINT = [U, V, W] as const;

/** The columns: q·i·q*, q·j·q*, q·k·q* (the coefficients of u, v, w). */
function symbolicColumns(): Scalar[][] {
  const units = [quat4(ZERO, ONE, ZERO, ZERO), quat4(ZERO, ZERO, ONE, ZERO), quat4(ZERO, ZERO, ZERO, ONE)];
  return units.map((e) => {
    const r = qMul(qMul(GENERIC_Q, e), qConj(GENERIC_Q));
    return [r.x, r.y, r.z];
  });
}

function sq(name: string): Display {
  return powD(exact(symbol(name)), 2);
}

/** 1 − 2(a² + b²) */
function unitDiagonal(a: string, b: string): Display {
  return sumD([exact(ONE), negD(productD([exact(int(2)), groupD(sumD([sq(a), sq(b)]))], false))]);
}

/** 2(…) for an entry 2xy − 2sz */
function twice(entry: Scalar): Display {
  return productD([exact(int(2)), groupD(exact(div(entry, int(2))))], false);
}

export function deriveMatrix(node: Expr, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  const arg = operandOf(node);
  const { name, value } = introduceOperand(arg, ctx, 'q');
  const q = requireQuat(value, arg, 'matrix');
  const p = nameD(freshName(ctx.env, 'p'));
  const general = { type: 'pair', scalar: exact(S), vector: vecD([X, Y, Z].map(exact)) } as const;
  rec.push(
    'formula',
    productD([
      general,
      sumD([
        productD([exact(U), { type: 'unit', name: 'i' }], false),
        productD([exact(V), { type: 'unit', name: 'j' }], false),
        productD([exact(W), { type: 'unit', name: 'k' }], false),
      ]),
      conjD(general),
    ]),
    unitness(q) === 'unit' ? FORMULA : FORMULA_SCALED,
    {
      lhs: productD([name, p, conjD(name)]),
    },
  );

  // p' = q·p·q* for the general p, and its coefficients of u, v, w
  const columns = symbolicColumns();
  const full = qMul(qMul(GENERIC_Q, quat4(ZERO, U, V, W)), qConj(GENERIC_Q));
  const entries = [0, 1, 2].map((r) => [0, 1, 2].map((c) => columns[c]![r]!));
  const rows = [full.x, full.y, full.z];
  rows.forEach((component, r) => {
    const rebuilt = sum(POINT.map((t, c) => mul(entries[r]![c]!, t)));
    if (!isZero(sub(component, rebuilt))) throw new Error('matrix entries do not rebuild q·p·q*');
  });
  if (!isZero(full.s)) throw new Error('q·p·q* has a real part');
  const closed = conjugationMatrix(GENERIC_Q);
  if (!closed.every((row, r) => row.every((e, c) => isZero(sub(e, entries[r]![c]!)))))
    throw new Error('entries differ from the closed form');
  const collected = vecD(
    entries.map((row, r) =>
      sumD(row.map((e, c) => mark(`m${r}${c}`, productD([groupD(exact(e)), exact(POINT[c]!)], false)))),
    ),
  );
  const ids = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => `m${r}${c}`));
  rec.push('collect', collected, COLLECT, { touched: ids });
  rec.push(
    'matrix-entry',
    matD(entries.map((row, r) => row.map((e, c) => mark(`m${r}${c}`, exact(e))))),
    ENTRIES,
    {
      touched: ids,
    },
  );

  // the unit condition on the diagonal: s² + x² − y² − z² − (1 − 2(y² + z²)) = ‖q‖² − 1
  const unitCondition = sub(qNormSq(GENERIC_Q), ONE);
  const others: [string, string][] = [
    ['y', 'z'],
    ['x', 'z'],
    ['x', 'y'],
  ];
  const diagonalForm = (r: number): Scalar => {
    const [a, b] = others[r]!;
    return sub(ONE, mul(int(2), add(mul(symbol(a), symbol(a)), mul(symbol(b), symbol(b)))));
  };
  for (let r = 0; r < 3; r++)
    if (!isZero(sub(sub(entries[r]![r]!, diagonalForm(r)), unitCondition)))
      throw new Error('diagonal entry is not 1 − 2(…) under the unit condition');
  const paperForm = matD(
    entries.map((row, r) =>
      row.map((e, c) => mark(`m${r}${c}`, r === c ? unitDiagonal(...others[r]!) : twice(e))),
    ),
  );
  const unit = unitness(q);
  if (unit !== 'unit') {
    // q·p·q* is ‖q‖² times the rotation: divide before any unit form is used
    const normSquared = powD(normD(name), 2);
    const divided = productD([fracD(exact(ONE), normSquared), matD(entries.map((row) => row.map(exact)))]);
    rec.push('inverse', divided, DIVIDE[unit], { lhs: nameD(freshName(ctx.env, 'R')) });
  }
  if (unit !== 'not-unit')
    rec.push('pythagoras', paperForm, unit === 'unit' ? PYTHAGORAS : PYTHAGORAS_IF_UNIT, {
      touched: ['m00', 'm11', 'm22', 'm02'],
    });

  const m = rotationMatrix(q);
  rec.push('substitute', matD(m.map((row) => row.map(exact))), INSERT[unitness(q)], {
    lhs: nameD(freshName(ctx.env, 'R')),
  });
  rec.push('result', matD(m.map((row) => row.map(exact))), RESULT);
  return matrixValue(m);
}

/** Whether ‖q‖² = 1: 'unknown' when ‖q‖² − 1 is not 0 but has free symbols (s + ix + jy + kz). */
export function unitness(q: Quat4): 'unit' | 'not-unit' | 'unknown' {
  const excess = simplifyTrig(sub(qNormSq(q), ONE));
  if (isZero(excess)) return 'unit';
  return freeSymbols(excess).size > 0 ? 'unknown' : 'not-unit';
}

const FORMULA = {
  de: 'Die Matrix der Drehung p ↦ q·p·q*: q = [s, (x, y, z)] und einen allgemeinen Punkt p = ui + vj + wk einsetzen',
  en: 'The matrix of the rotation p ↦ q·p·q*: insert q = [s, (x, y, z)] and a general point p = ui + vj + wk',
};
const FORMULA_SCALED = {
  de: 'Die Matrix von p ↦ q·p·q*: für ‖q‖ ≠ 1 ist das die Drehung, gestreckt um den Faktor ‖q‖²; die Drehung selbst ist p ↦ q·p·q⁻¹ = q·p·q*/‖q‖². q = [s, (x, y, z)] und einen allgemeinen Punkt p = ui + vj + wk einsetzen',
  en: 'The matrix of p ↦ q·p·q*: for ‖q‖ ≠ 1 this is the rotation scaled by ‖q‖²; the rotation itself is p ↦ q·p·q⁻¹ = q·p·q*/‖q‖². Insert q = [s, (x, y, z)] and a general point p = ui + vj + wk',
};
const DIVIDE = {
  'not-unit': {
    de: 'q ist keine Einheitsquaternion: die Drehung p ↦ q·p·q⁻¹ mit q⁻¹ = q*/‖q‖² hat diese Matrix, geteilt durch ‖q‖² = s² + x² + y² + z² (die Form 1 − 2(y² + z²) des Papiers gilt erst für ‖q‖ = 1; wie das Papier die Matrix druckt, beurteilt die Papierprüfung: Aussage „rotation-matrix“)',
    en: "q is not a unit quaternion: the rotation p ↦ q·p·q⁻¹ with q⁻¹ = q*/‖q‖² has this matrix divided by ‖q‖² = s² + x² + y² + z² (the paper's form 1 − 2(y² + z²) holds only for ‖q‖ = 1; how the paper prints the matrix is judged by the paper check: claim “rotation-matrix”)",
  },
  unknown: {
    de: 'Die Drehung p ↦ q·p·q⁻¹ mit q⁻¹ = q*/‖q‖² hat diese Matrix, geteilt durch ‖q‖² = s² + x² + y² + z²',
    en: 'The rotation p ↦ q·p·q⁻¹ with q⁻¹ = q*/‖q‖² has this matrix divided by ‖q‖² = s² + x² + y² + z²',
  },
} as const;
const PYTHAGORAS_IF_UNIT = {
  de: 'Ist q eine Einheitsquaternion (‖q‖² = s² + x² + y² + z² = 1), so fällt die Division weg und s² + x² − y² − z² wird 1 − 2(y² + z²), ebenso die anderen Diagonaleinträge: die Form des Papiers. Wie das Papier die Einträge druckt, beurteilt die Papierprüfung: Aussage „rotation-matrix“',
  en: "If q is a unit quaternion (‖q‖² = s² + x² + y² + z² = 1), the division goes away and s² + x² − y² − z² becomes 1 − 2(y² + z²), likewise the other diagonal entries: the paper's form. How the paper prints the entries is judged by the paper check: claim “rotation-matrix”",
};
const COLLECT = {
  de: 'Ausmultiplizieren (wie bei q·p·q*) und jede Komponente nach u, v, w ordnen; der Realteil ist 0',
  en: 'Expand (as for q·p·q*) and order each component by u, v, w; the real part is 0',
};
const ENTRIES = {
  de: 'Die Koeffizienten von u, v, w in Zeile r sind die Einträge (r, 1), (r, 2), (r, 3): p′ = R·(u, v, w)',
  en: 'The coefficients of u, v, w in row r are the entries (r, 1), (r, 2), (r, 3): p′ = R·(u, v, w)',
};
const PYTHAGORAS = {
  de: 'Die Form des Papiers für eine Einheitsquaternion: ist s² + x² + y² + z² = 1, so wird s² + x² − y² − z² = 1 − 2(y² + z²), ebenso die anderen Diagonaleinträge. Wie das Papier die Einträge druckt, beurteilt die Papierprüfung: Aussage „rotation-matrix“',
  en: "The paper's form for a unit quaternion: if s² + x² + y² + z² = 1, then s² + x² − y² − z² becomes 1 − 2(y² + z²), and likewise the other diagonal entries. How the paper prints the entries is judged by the paper check: claim “rotation-matrix”",
};
const INSERT = {
  unit: {
    de: 'q einsetzen; ‖q‖ = 1, also gilt die Form für Einheitsquaternionen',
    en: 'Insert q; ‖q‖ = 1, so the unit form holds',
  },
  'not-unit': {
    de: 'q einsetzen; q ist keine Einheitsquaternion, daher die Matrix von q·p·q* durch ‖q‖² teilen (q⁻¹ = q*/‖q‖²)',
    en: 'Insert q; q is not a unit quaternion, so divide the matrix of q·p·q* by ‖q‖² (q⁻¹ = q*/‖q‖²)',
  },
  unknown: {
    de: 'q einsetzen; q muss keine Einheitsquaternion sein, daher die Matrix von q·p·q* durch ‖q‖² teilen (q⁻¹ = q*/‖q‖²)',
    en: 'Insert q; q need not be a unit quaternion, so divide the matrix of q·p·q* by ‖q‖² (q⁻¹ = q*/‖q‖²)',
  },
} as const;
