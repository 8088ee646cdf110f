// A cheap one-line text of a Display, only to tell whether two steps would look the same (a step
// whose line does not visibly change is left out). Two displays that differ only in how the value
// is held — the vector (0, 0, 1) as typed or as a value, 1/2 as a fraction or as a number, i + j as
// a sum or as a quaternion — give the same text. It follows the sum notation s + ix + jy + kz and
// puts parentheses around every compound factor, so it may call two lines different that a
// renderer prints alike (the step stays), but not the other way round. The renderers are in
// src/render; this module must not depend on them (architecture: symbolic depends on algebra only).
import type { Scalar } from '../../algebra';
import { isOne, isZero, neg, toText } from '../../algebra';
import type { Display } from './display';

const COMPOUND = /\s[+−-]\s/u;

function wrap(t: string): string {
  return COMPOUND.test(t) || t.startsWith('−') ? `(${t})` : t;
}

function joinSum(terms: readonly string[]): string {
  if (terms.length === 0) return '0';
  return terms
    .map((t, n) => {
      if (n === 0) return t;
      return t.startsWith('−') ? ` − ${t.slice(1)}` : ` + ${t}`;
    })
    .join('');
}

function unitTerm(c: Scalar, u: string): string | null {
  if (isZero(c)) return null;
  if (isOne(c)) return u;
  if (isOne(neg(c))) return `−${u}`;
  const t = toText(c);
  return t.startsWith('−') && !COMPOUND.test(t) ? `−${wrap(t.slice(1))}${u}` : `${wrap(t)}${u}`;
}

function quaternionText(d: Extract<Display, { type: 'quaternion' }>): string {
  const parts = [d.s, d.x, d.y, d.z];
  if (parts.every((p) => p.type === 'exact')) {
    const [s, x, y, z] = parts.map((p) => p.value) as [Scalar, Scalar, Scalar, Scalar];
    const terms = [isZero(s) ? null : toText(s), unitTerm(x, 'i'), unitTerm(y, 'j'), unitTerm(z, 'k')];
    return joinSum(terms.filter((t): t is string => t !== null));
  }
  return `[${displayText(d.s)}, (${[d.x, d.y, d.z].map(displayText).join(', ')})]`;
}

function productText(factors: readonly Display[], explicit: boolean): string {
  const texts = factors.map((f, n) => {
    const t = displayText(f);
    return n === 0 && !COMPOUND.test(t) ? t : wrap(t);
  });
  return texts.join(explicit ? '·' : '');
}

/** One line of text for `d`; equal texts mean the two displays look alike. */
export function displayText(d: Display): string {
  switch (d.type) {
    case 'exact':
      return toText(d.value);
    case 'name':
    case 'unit':
      return d.name;
    case 'pi':
      return 'π';
    case 'sum':
      return joinSum(d.terms.map(displayText));
    case 'neg':
      return `−${wrap(displayText(d.arg))}`;
    case 'product':
      return productText(d.factors, d.explicit);
    case 'fraction':
      return `${wrap(displayText(d.num))}/${wrap(displayText(d.den))}`;
    case 'power':
      return `${wrap(displayText(d.base))}^${wrap(displayText(d.exponent))}`;
    case 'degrees':
      return `${wrap(displayText(d.arg))}°`;
    case 'conjugate':
      return `${wrap(displayText(d.arg))}*`;
    case 'norm':
      return `‖${displayText(d.arg)}‖`;
    case 'sqrt':
      return `√(${displayText(d.arg)})`;
    case 'call':
      return `${d.name}(${d.args.map(displayText).join(', ')})`;
    case 'group':
      return `(${displayText(d.arg)})`;
    case 'quaternion':
      return quaternionText(d);
    case 'pair':
      return `[${displayText(d.scalar)}, ${displayText(d.vector)}]`;
    case 'vector':
      return `(${d.items.map(displayText).join(', ')})`;
    case 'matrix':
      return `(${d.rows.map((row) => `(${row.map(displayText).join(', ')})`).join(', ')})`;
    case 'dot':
      return `${wrap(displayText(d.left))} · ${wrap(displayText(d.right))}`;
    case 'cross':
      return `${wrap(displayText(d.left))} × ${wrap(displayText(d.right))}`;
    case 'relation':
      return `${displayText(d.left)} ${d.op} ${displayText(d.right)}`;
    case 'mark':
      return displayText(d.arg);
  }
}

/** Whether two displays look alike (see the module comment). */
export function looksSame(a: Display, b: Display): boolean {
  return displayText(a) === displayText(b);
}
