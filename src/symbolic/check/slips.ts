// What a wrong line of working most likely got wrong, in the slips of quaternion arithmetic: a
// product in the other order, a Hamilton rule with the wrong sign, a dropped product of two terms,
// one part with the wrong sign, a missing factor 2. Each guess is recomputed and compared exactly;
// when none matches, the message says only that the line differs (its difference is shown beside it).
import type { Scalar } from '../../algebra';
import { ZERO, int, isZero, mul, neg, simplifyTrig, sub, toText } from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Basis } from '../evaluate/hamilton';
import { BASIS } from '../display/display-build';
import { unitProduct } from '../evaluate/hamilton';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { qMul, qScale, qSub, quat4 } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { fromQuat, toQuat } from '../evaluate/value-ops';
import { exactlyEqual, frame } from './compare';

/** The task's value and, when its last statement is a product, its factors (value and source text). */
export interface TaskShape {
  readonly value: Value;
  readonly factors: readonly { readonly value: Value; readonly text: string }[];
}

const PART_NAME: Record<Basis, Bilingual> = {
  '1': { de: 'der Skalarteil', en: 'the scalar part' },
  i: { de: 'der i-Teil', en: 'the i part' },
  j: { de: 'der j-Teil', en: 'the j part' },
  k: { de: 'der k-Teil', en: 'the k part' },
};

const FIELD = { '1': 's', i: 'x', j: 'y', k: 'z' } as const;
const component = (q: Quat4, u: Basis): Scalar => q[FIELD[u]];

function basisQuat(c: Scalar, u: Basis): Quat4 {
  return quat4(u === '1' ? c : ZERO, u === 'i' ? c : ZERO, u === 'j' ? c : ZERO, u === 'k' ? c : ZERO);
}

/** The term a_u·b_v·(u·v) of the product a·b, with the rule it uses. */
interface TermProduct {
  readonly u: Basis;
  readonly v: Basis;
  readonly value: Quat4;
  readonly rule: string | null;
}

function termProducts(a: Quat4, b: Quat4): TermProduct[] {
  return BASIS.flatMap((u) =>
    BASIS.flatMap((v) => {
      const c = mul(component(a, u), component(b, v));
      if (isZero(c)) return [];
      const p = unitProduct(u, v);
      return [{ u, v, value: basisQuat(p.sign === 1 ? c : neg(c), p.unit), rule: p.rule }];
    }),
  );
}

// guesses are compared exactly: a slip is named only when it explains the line exactly
const same = exactlyEqual;
const termName = (t: TermProduct): string => `${t.u}·${t.v}`;

function otherOrder(task: TaskShape, line: Value): Bilingual | null {
  const { factors } = task;
  if (factors.length < 2 || factors.length > 3) return null;
  const quats = factors.map((f) => toQuat(f.value));
  if (quats.some((q) => q === null)) return null;
  const orders =
    factors.length === 2
      ? [[1, 0]]
      : [
          [0, 2, 1],
          [1, 0, 2],
          [1, 2, 0],
          [2, 0, 1],
          [2, 1, 0],
        ];
  for (const order of orders) {
    const product = order.map((n) => quats[n]!).reduce((x, y) => qMul(x, y));
    if (!same(fromQuat(product), line)) continue;
    const written = order.map((n) => factors[n]!.text).join(' · ');
    return {
      de: `Das ist ${written}, die Faktoren in anderer Reihenfolge: Quaternionen sind nicht kommutativ (i·j = k, aber j·i = −k).`,
      en: `That is ${written}, the factors in another order: quaternions do not commute (i·j = k, but j·i = −k).`,
    };
  }
  return null;
}

function productSlip(task: TaskShape, line: Value): Bilingual | null {
  if (task.factors.length !== 2) return null;
  const [a, b] = task.factors.map((f) => toQuat(f.value));
  const value = toQuat(task.value);
  if (!a || !b || !value) return null;
  const terms = termProducts(a, b);
  for (const t of terms) {
    if (t.rule === null || !same(fromQuat(qSub(value, qScale(t.value, int(2)))), line)) continue;
    return {
      de: `Im Produkt ${termName(t)} ist das Vorzeichen falsch: nach Hamilton gilt ${t.rule}.`,
      en: `The product ${termName(t)} has the wrong sign: Hamilton's rule is ${t.rule}.`,
    };
  }
  const dropped = (missing: readonly TermProduct[]): Bilingual => {
    const names = missing.map(termName).join(', ');
    return {
      de: `Es ${missing.length === 1 ? 'fehlt das Produkt' : 'fehlen die Produkte'} ${names}: beim Ausmultiplizieren gibt es 4 · 4 = 16 Produkte.`,
      en: `The product${missing.length === 1 ? '' : 's'} ${names} ${missing.length === 1 ? 'is' : 'are'} missing: multiplied out there are 4 · 4 = 16 products.`,
    };
  };
  for (const t of terms) if (same(fromQuat(qSub(value, t.value)), line)) return dropped([t]);
  for (let m = 0; m < terms.length; m++)
    for (let n = m + 1; n < terms.length; n++)
      if (same(fromQuat(qSub(qSub(value, terms[m]!.value), terms[n]!.value)), line))
        return dropped([terms[m]!, terms[n]!]);
  return null;
}

const equalScalar = (a: Scalar, b: Scalar): boolean => isZero(simplifyTrig(sub(a, b)));

function signOrFactor(task: TaskShape, line: Value): Bilingual | null {
  const want = frame(task.value);
  const got = frame(line);
  if (want.length !== got.length) return null;
  if (want.every((w, n) => equalScalar(w, mul(int(2), got[n]!))))
    return {
      de: 'Es fehlt ein Faktor 2: das Doppelte wäre richtig.',
      en: 'A factor 2 is missing: twice this would be right.',
    };
  if (want.length !== 4) return null;
  const wrong = [0, 1, 2, 3].filter((n) => !equalScalar(want[n]!, got[n]!));
  const n = wrong[0];
  if (wrong.length !== 1 || n === undefined || !equalScalar(want[n]!, neg(got[n]!))) return null;
  const part = PART_NAME[BASIS[n]!];
  return {
    de: `Ein Vorzeichen stimmt nicht: ${part.de} ist ${toText(want[n]!)}.`,
    en: `A sign is wrong: ${part.en} is ${toText(want[n]!)}.`,
  };
}

/**
 * The most likely slip of a wrong line; when none explains it, only that it differs: the difference
 * itself is the checked line's `difference`, shown beside the message (typeset on the page, as text
 * by the CLI), not repeated in it. `sameShape`: whether the line's value has the task's shape.
 */
export function describeSlip(task: TaskShape, line: Value, sameShape: boolean): Bilingual {
  const slip = otherOrder(task, line) ?? productSlip(task, line) ?? signOrFactor(task, line);
  if (slip !== null) return slip;
  if (!sameShape)
    return {
      de: `Das ist ${kindDe(line)}, gesucht ist ${kindDe(task.value)}.`,
      en: `That is ${kindEn(line)}, but the task's value is ${kindEn(task.value)}.`,
    };
  return DIFFERS;
}

const DIFFERS: Bilingual = {
  de: 'Weicht von der Aufgabe ab (keiner der üblichen Fehler erklärt es).',
  en: 'Differs from the task (none of the usual slips explains it).',
};

const KIND_DE: Record<Value['kind'], string> = {
  scalar: 'ein Skalar',
  quaternion: 'eine Quaternion',
  vector: 'ein Vektor',
  matrix: 'eine Matrix',
};
const KIND_EN: Record<Value['kind'], string> = {
  scalar: 'a scalar',
  quaternion: 'a quaternion',
  vector: 'a vector',
  matrix: 'a matrix',
};
const kindDe = (v: Value): string => KIND_DE[v.kind];
const kindEn = (v: Value): string => KIND_EN[v.kind];
