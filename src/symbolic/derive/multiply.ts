// Multiplication in full (paper §2.3), the heart of the calculator:
//   stage 1: write both factors as sums of four terms, distribute all 16 products, reduce each unit
//            product with the Hamilton rules, drop zero terms, collect by 1, i, j, k, simplify;
//   stage 2: the same product by the formula [s s' − v·v', v × v' + s v' + s' v] with v·v' and
//            v × v' worked out, ending in the same result (asserted here);
//   stage 3: the other order q'·q, to show that the order matters (q·q' − q'·q = 2 v × v').
// The paper's own example (1 + 0i + j + k)(1 + i + 0j + 0k) drops j·1 and k·1 in its second line and
// ends at 1 + i + j; the expansion here keeps all 16 products and ends at 1 + i + 2j.
import type { Scalar } from '../../algebra';
import { ZERO, add, int, isZero, mul, neg, simplifyTrig, termCount, toText } from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Display } from '../display/display';
import type { Basis } from '../display/display-build';
import {
  BASIS,
  basisTerm,
  crossD,
  dotD,
  exact,
  groupD,
  mark,
  negD,
  productD,
  rel,
  signed,
  sumD,
  unit,
  vecD,
} from '../display/display-build';
import { StepRecorder, sameDisplay } from './derivation';
import { unitProduct } from '../evaluate/hamilton';
import type { Quat4 } from '../evaluate/quaternion-exact';
import {
  qComponents,
  qEquals,
  qMap,
  qMul,
  qSub,
  quat4,
  vCross,
  vDot,
  vectorPart,
} from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { quaternionValue } from '../evaluate/value';
import { valueToDisplay } from '../display/display-value';
import type { BinaryNode } from '../parse/ast';
import type { DeriveContext } from './context';
import { boundName, givenDisplay, isLiteral, operandName, sourceText } from './context';
import { GIVEN, RESULT } from './generic';
import { evaluate } from '../evaluate/evaluate';
import { fromQuat, requireQuat } from '../evaluate/value-ops';
import { showTrigNormalForm } from './angle-sum';

export interface ExpandOptions {
  /** prefix of the mark ids, unique within one derivation */
  readonly prefix: string;
  /** what the first line is the value of (q · p) */
  readonly lhs?: Display;
  /** applied to the check against the formula (the result is brought into the trig normal form anyway) */
  readonly simplify?: (s: Scalar) => Scalar;
}

interface Product {
  readonly id: string;
  readonly coef: Scalar;
  readonly unit: Basis;
  readonly rule: string | null;
}

export function quatDisplay(q: Quat4): Display {
  return valueToDisplay(quaternionValue(q.s, q.x, q.y, q.z));
}

function listRules(rules: readonly string[]): string {
  return rules.join(', ');
}

/**
 * Stage 1 of a product a·b, recorded into `rec`; returns the collected result, which is checked
 * against the formula product (a mismatch is a bug and throws).
 */
export function expandProduct(a: Quat4, b: Quat4, rec: StepRecorder, options: ExpandOptions): Quat4 {
  const p = options.prefix;
  const ca = qComponents(a);
  const cb = qComponents(b);
  const asSum = (c: readonly Scalar[], side: string): Display =>
    groupD(sumD(c.map((x, n) => mark(`${p}${side}${n}`, basisTerm(x, BASIS[n]!)))));
  const factorIds = [0, 1, 2, 3].flatMap((n) => [`${p}a${n}`, `${p}b${n}`]);
  rec.push('write-as-sum', productD([asSum(ca, 'a'), asSum(cb, 'b')]), WRITE_AS_SUM, {
    lhs: options.lhs,
    touched: factorIds,
  });

  const pairs: { id: string; m: number; n: number }[] = [];
  for (let m = 0; m < 4; m++) for (let n = 0; n < 4; n++) pairs.push({ id: `${p}p${m}${n}`, m, n });
  const distributed = pairs.map(({ id, m, n }) =>
    mark(id, productD([basisTerm(ca[m]!, BASIS[m]!), basisTerm(cb[n]!, BASIS[n]!)])),
  );
  rec.push('distribute', sumD(distributed), DISTRIBUTE, { touched: pairs.map((x) => x.id) });

  const products: Product[] = pairs.map(({ id, m, n }) => {
    const u = unitProduct(BASIS[m]!, BASIS[n]!);
    const c = mul(ca[m]!, cb[n]!);
    return { id, coef: u.sign === 1 ? c : neg(c), unit: u.unit, rule: u.rule };
  });
  const reduced = products.map((x) => mark(x.id, basisTerm(x.coef, x.unit)));
  const changed = products.filter((x, i) => !sameDisplay(reduced[i]!, distributed[i]!)).map((x) => x.id);
  const rules = [...new Set(products.filter((x) => x.rule !== null && !isZero(x.coef)).map((x) => x.rule!))];
  rec.push('hamilton', sumD(reduced), hamiltonText(rules), { touched: changed });

  const nonzero = products.filter((x) => !isZero(x.coef));
  if (nonzero.length < products.length)
    rec.push('drop-zero', sumD(nonzero.map((x) => mark(x.id, basisTerm(x.coef, x.unit)))), DROP_ZERO);

  const byUnit = BASIS.map((u) => nonzero.filter((x) => x.unit === u));
  const collected: Display[] = [];
  const coefficients: Scalar[] = [];
  byUnit.forEach((group, n) => {
    const u = BASIS[n]!;
    const total = group.reduce((acc, x) => add(acc, x.coef), ZERO);
    coefficients.push(total);
    if (group.length === 0) return;
    const id = `${p}c${n}`;
    if (group.length === 1) {
      collected.push(mark(id, basisTerm(group[0]!.coef, u)));
      return;
    }
    const inner = groupD(sumD(group.map((x) => signed(x.coef))));
    collected.push(mark(id, u === '1' ? inner : productD([inner, unit(u)], false)));
  });
  const collectIds = byUnit.flatMap((g, n) => (g.length > 0 ? [`${p}c${n}`] : []));
  rec.push('collect', sumD(collected), COLLECT, { touched: collectIds });

  const result = quat4(coefficients[0]!, coefficients[1]!, coefficients[2]!, coefficients[3]!);
  const simplified = sumD(
    coefficients.flatMap((c, n) => (isZero(c) ? [] : [mark(`${p}c${n}`, basisTerm(c, BASIS[n]!))])),
  );
  // simplifying is a step only where collecting left something to combine: (1 + 1)j, (−1 + 1)k
  const combined = byUnit.map(
    (g, n) =>
      g.length > 1 && termCount(coefficients[n]!) !== g.reduce((acc, x) => acc + termCount(x.coef), 0),
  );
  const simplifiedIds = combined.flatMap((c, n) => (c && !isZero(coefficients[n]!) ? [`${p}c${n}`] : []));
  if (combined.some((c) => c)) rec.push('simplify', simplified, SIMPLIFY, { touched: simplifiedIds });

  const byFormula = qMul(a, b);
  const check = options.simplify ? mapQ(qSub(byFormula, result), options.simplify) : qSub(byFormula, result);
  if (!qComponents(check).every(isZero)) throw new Error('expansion and formula disagree');
  return showTrigNormalForm(rec, result, p);
}

function mapQ(q: Quat4, f: (s: Scalar) => Scalar): Quat4 {
  return quat4(f(q.s), f(q.x), f(q.y), f(q.z));
}

/** Stage 2: the formula [s s' − v·v', v × v' + s v' + s' v] with v·v' and v × v' worked out. */
export function productByFormula(a: Quat4, b: Quat4, rec: StepRecorder, lhs: Display): Quat4 {
  const v = vectorPart(a);
  const w = vectorPart(b);
  const vd = vecD(v.map(exact));
  const wd = vecD(w.map(exact));
  const generic = {
    type: 'pair',
    scalar: sumD([productD([nameSym('s'), nameSym("s'")], false), negD(dotD(nameSym('v'), nameSym("v'")))]),
    vector: sumD([
      crossD(nameSym('v'), nameSym("v'")),
      productD([nameSym('s'), nameSym("v'")], false),
      productD([nameSym("s'"), nameSym('v')], false),
    ]),
  } as const satisfies Display;
  rec.push('formula', generic, FORMULA, { lhs });
  rec.push(
    'substitute',
    {
      type: 'pair',
      scalar: sumD([productD([exact(a.s), exact(b.s)]), negD(mark('f-dot', dotD(vd, wd)))]),
      vector: sumD([mark('f-cross', crossD(vd, wd)), productD([exact(a.s), wd]), productD([exact(b.s), vd])]),
    },
    SUBSTITUTE_FORMULA,
    { touched: ['f-dot', 'f-cross'] },
  );
  const dot = vDot(v, w);
  const prod = (x: Scalar, y: Scalar): Display => productD([exact(x), exact(y)]);
  rec.push(
    'dot-product',
    rel(sumD([prod(v[0], w[0]), prod(v[1], w[1]), prod(v[2], w[2])]), '=', exact(dot)),
    DOT,
    {
      lhs: dotD(vd, wd),
    },
  );
  const cross = vCross(v, w);
  const diff = (x: Display, y: Display): Display => sumD([x, negD(y)]);
  rec.push(
    'cross-product',
    rel(
      vecD([
        diff(prod(v[1], w[2]), prod(v[2], w[1])),
        diff(prod(v[2], w[0]), prod(v[0], w[2])),
        diff(prod(v[0], w[1]), prod(v[1], w[0])),
      ]),
      '=',
      vecD(cross.map(exact)),
    ),
    CROSS,
    { lhs: crossD(vd, wd) },
  );
  rec.push(
    'substitute',
    {
      type: 'pair',
      scalar: sumD([exact(mul(a.s, b.s)), negD(mark('f-dot', exact(dot)))]),
      vector: sumD([
        mark('f-cross', vecD(cross.map(exact))),
        productD([exact(a.s), wd]),
        productD([exact(b.s), vd]),
      ]),
    },
    INSERT_PARTS,
    { lhs, touched: ['f-dot', 'f-cross'] },
  );
  const result = qMap(qMul(a, b), simplifyTrig);
  rec.push('simplify', quatDisplay(result), SIMPLIFY);
  return result;
}

function nameSym(name: string): Display {
  return { type: 'name', name };
}

export interface MultiplyNames {
  readonly left: Display;
  readonly right: Display;
}

/** All three stages for a·b; returns a·b. */
export function deriveProductStages(a: Quat4, b: Quat4, names: MultiplyNames, rec: StepRecorder): Quat4 {
  const lhs = productD([names.left, names.right]);
  rec.stage(STAGE_EXPAND);
  const expanded = expandProduct(a, b, rec, { prefix: '', lhs });
  rec.stage(STAGE_FORMULA);
  const byFormula = productByFormula(a, b, rec, lhs);
  if (!qEquals(expanded, byFormula)) throw new Error('stage 1 and stage 2 disagree');
  rec.push('check', rel(quatDisplay(expanded), '=', quatDisplay(byFormula)), SAME_RESULT);

  rec.stage(STAGE_ORDER);
  const reversed = qMap(qMul(b, a), simplifyTrig);
  const rlhs = productD([names.right, names.left]);
  rec.push('order-matters', quatDisplay(reversed), ORDER_OTHER, { lhs: rlhs });
  const differ = !qEquals(reversed, byFormula);
  const twiceCross = vCross(vectorPart(a), vectorPart(b)).map((x) => toText(mul(x, int(2))));
  rec.push('check', rel(lhs, differ ? '≠' : '=', rlhs), differ ? orderDiffers(twiceCross) : ORDER_SAME);
  return byFormula;
}

const WRITE_AS_SUM: Bilingual = {
  de: 'Beide Faktoren als Summe von vier Termen schreiben, s + xi + yj + zk; Koeffizienten 0 bleiben sichtbar',
  en: 'Write both factors as sums of four terms, s + xi + yj + zk; zero coefficients stay visible',
};
const DISTRIBUTE: Bilingual = {
  de: 'Ausmultiplizieren: jeder Term des linken Faktors mal jeder Term des rechten (16 Produkte); die Reihenfolge der Einheiten bleibt erhalten, denn Quaternionen kommutieren nicht',
  en: 'Distribute: every term of the left factor times every term of the right one (16 products); the order of the units is kept, since quaternions do not commute',
};
function hamiltonText(rules: readonly string[]): Bilingual {
  if (rules.length === 0)
    return {
      de: 'Koeffizienten multiplizieren; jedes Produkt enthält die 1, keine Hamilton-Regel nötig',
      en: 'Multiply the coefficients; every product contains 1, no Hamilton rule is needed',
    };
  return {
    de: `Koeffizienten multiplizieren und Hamilton-Regeln anwenden: ${listRules(rules)}`,
    en: `Multiply the coefficients and apply the Hamilton rules: ${listRules(rules)}`,
  };
}
const DROP_ZERO: Bilingual = {
  de: 'Terme mit Koeffizient 0 weglassen',
  en: 'Drop the terms with coefficient 0',
};
const COLLECT: Bilingual = { de: 'Nach 1, i, j, k zusammenfassen', en: 'Collect by 1, i, j, k' };
const SIMPLIFY: Bilingual = { de: 'Koeffizienten vereinfachen', en: 'Simplify the coefficients' };
const FORMULA: Bilingual = {
  de: "Dasselbe Produkt mit der Formel q·q' = [ss' − v·v', v × v' + s v' + s' v] (§2.3)",
  en: "The same product by the formula q·q' = [ss' − v·v', v × v' + s v' + s' v] (§2.3)",
};
const SUBSTITUTE_FORMULA: Bilingual = {
  de: 'Realteile s, s′ und Vektorteile v, v′ einsetzen',
  en: 'Insert the real parts s, s′ and the vector parts v, v′',
};
const DOT: Bilingual = {
  de: "Skalarprodukt: v·v' = xx' + yy' + zz'",
  en: "Dot product: v·v' = xx' + yy' + zz'",
};
const CROSS: Bilingual = {
  de: "Kreuzprodukt: v × v' = (yz' − zy', zx' − xz', xy' − yx')",
  en: "Cross product: v × v' = (yz' − zy', zx' − xz', xy' − yx')",
};
const INSERT_PARTS: Bilingual = {
  de: 'Skalar- und Kreuzprodukt einsetzen',
  en: 'Insert the dot and the cross product',
};
const SAME_RESULT: Bilingual = {
  de: 'Beide Wege ergeben dieselbe Quaternion',
  en: 'Both ways give the same quaternion',
};
const ORDER_OTHER: Bilingual = {
  de: 'Dieselben Faktoren in der anderen Reihenfolge',
  en: 'The same factors in the other order',
};
const ORDER_SAME: Bilingual = {
  de: "Hier ist die Reihenfolge egal: v × v' = 0 (parallele Vektorteile oder ein reeller Faktor)",
  en: "Here the order does not matter: v × v' = 0 (parallel vector parts or a real factor)",
};
function orderDiffers(twiceCross: readonly string[]): Bilingual {
  const v = `(${twiceCross.join(', ')})`;
  return {
    de: `Die Reihenfolge zählt: die Vektorteile unterscheiden sich um 2 v × v' = ${v}, denn das Kreuzprodukt wechselt das Vorzeichen`,
    en: `The order matters: the vector parts differ by 2 v × v' = ${v}, because the cross product changes sign`,
  };
}
const STAGE_EXPAND: Bilingual = { de: '1. Ausmultiplizieren', en: '1. Expand' };
const STAGE_FORMULA: Bilingual = { de: '2. Mit der Formel', en: '2. By the formula' };
const STAGE_ORDER: Bilingual = { de: '3. Die Reihenfolge zählt', en: '3. Order matters' };

/** q·q' for two quaternion-valued operands (a real factor is a scaling: see derive.ts). */
export function deriveMultiply(node: BinaryNode, ctx: DeriveContext): Value {
  const { rec, env } = ctx;
  const a = requireQuat(evaluate(node.left, env), node.left, '*');
  const b = requireQuat(evaluate(node.right, env), node.right, '*');
  rec.push('given', givenDisplay(node, ctx), GIVEN);
  if (!isLiteral(node.left, env) || !isLiteral(node.right, env))
    rec.push('substitute', productD([quatDisplay(a), quatDisplay(b)]), substituteOperands(node, ctx));
  const left = operandName(node.left, env, 'q');
  const rightFallback = boundName(node.left, env) === "q'" || left.type !== 'name' ? 'p' : `${left.name}'`;
  const right = operandName(node.right, env, rightFallback);
  const result = deriveProductStages(a, b, { left, right }, rec);
  rec.push('result', quatDisplay(result), RESULT);
  return fromQuat(result);
}

function substituteOperands(node: BinaryNode, ctx: DeriveContext): Bilingual {
  const parts = [node.left, node.right].filter((n) => !isLiteral(n, ctx.env)).map((n) => sourceText(n, ctx));
  return {
    de: `Die Faktoren einsetzen bzw. ausrechnen: ${parts.join(', ')}`,
    en: `Substitute or compute the factors: ${parts.join(', ')}`,
  };
}
