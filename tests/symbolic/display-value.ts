// Test helper: a Display evaluated back to a Value, so a test can check that every step of a
// derivation shows the value it claims (an independent reading of the Display, not the engine's
// evaluator of the AST). Returns null when the display names something unknown (a generic name
// such as v' or p) or is not a value (a relation).
import type { Scalar } from '../../src/algebra';
import * as A from '../../src/algebra';
import type { Display } from '../../src/symbolic/display/display';
import type { Value } from '../../src/symbolic/evaluate/value';
import { matrixValue, quaternionValue, scalarValue, vectorValue } from '../../src/symbolic/evaluate/value';
import {
  addValues,
  asScalar,
  conjValue,
  divValues,
  invValue,
  mulValues,
  negValue,
  normValue,
  powValue,
  requireQuat,
} from '../../src/symbolic/evaluate/value-ops';

const span = { start: 0, end: 0 };

class Unknown extends Error {}

function scalarOf(v: Value): Scalar {
  const s = asScalar(v);
  if (s === null) throw new Unknown('not a scalar');
  return s;
}

function vectorOf(v: Value): readonly [Scalar, Scalar, Scalar] {
  if (v.kind === 'vector') return v.items;
  if (v.kind === 'quaternion' && A.isZero(v.s)) return [v.x, v.y, v.z];
  throw new Unknown('not a vector');
}

function ev(d: Display, names: ReadonlyMap<string, Value>): Value {
  switch (d.type) {
    case 'exact':
      return scalarValue(d.value);
    case 'name': {
      const v = names.get(d.name);
      if (v === undefined) throw new Unknown(d.name);
      return v;
    }
    case 'unit':
      return quaternionValue(
        A.ZERO,
        d.name === 'i' ? A.ONE : A.ZERO,
        d.name === 'j' ? A.ONE : A.ZERO,
        d.name === 'k' ? A.ONE : A.ZERO,
      );
    case 'pi':
      return scalarValue(A.PI);
    case 'sum':
      return d.terms.map((t) => ev(t, names)).reduce((a, b) => addValues(a, b, '+', span));
    case 'neg':
      return negValue(ev(d.arg, names));
    case 'product':
      return d.factors.map((f) => ev(f, names)).reduce((a, b) => mulValues(a, b, span));
    case 'fraction':
      return divValues(ev(d.num, names), ev(d.den, names), span);
    case 'power': {
      const n = A.asRational(scalarOf(ev(d.exponent, names)));
      if (n === null || n.den !== 1n) throw new Unknown('exponent');
      const base = ev(d.base, names);
      return Number(n.num) === -1 ? invValue(base, span) : powValue(base, Number(n.num), span);
    }
    case 'degrees':
      return scalarValue(A.fromDegrees(scalarOf(ev(d.arg, names))));
    case 'conjugate':
      return conjValue(ev(d.arg, names), span);
    case 'norm':
      return scalarValue(normValue(ev(d.arg, names), span));
    case 'sqrt':
      // √ of equal radicands: cos²2 + sin²2 under a root is 1 (a root is taken of a value)
      return scalarValue(A.sqrt(A.simplifyTrig(scalarOf(ev(d.arg, names)))));
    case 'call': {
      const args = d.args.map((a) => ev(a, names));
      const x = (): Scalar => scalarOf(args[0]!);
      switch (d.name) {
        case 'cos':
          return scalarValue(A.cos(x()));
        case 'sin':
          return scalarValue(A.sin(x()));
        case 'tan':
          return scalarValue(A.tan(x()));
        case 'arccos':
          return scalarValue(A.arccos(x()));
        case 'conj':
          return conjValue(args[0]!, span);
        case 'inv':
          return invValue(args[0]!, span);
        case 'R_x':
        case 'R_y':
        case 'R_z': {
          // the elementary rotations, written out here by hand (right-handed, column vectors)
          const c = A.cos(x());
          const s = A.sin(x());
          const n = A.neg(s);
          const [o, l] = [A.ZERO, A.ONE];
          const rows =
            d.name === 'R_x'
              ? [
                  [l, o, o],
                  [o, c, n],
                  [o, s, c],
                ]
              : d.name === 'R_y'
                ? [
                    [c, o, s],
                    [o, l, o],
                    [n, o, c],
                  ]
                : [
                    [c, n, o],
                    [s, c, o],
                    [o, o, l],
                  ];
          return matrixValue(rows);
        }
        default:
          throw new Unknown(d.name);
      }
    }
    case 'group':
    case 'mark':
      return ev(d.arg, names);
    case 'quaternion':
      return quaternionValue(
        ...([d.s, d.x, d.y, d.z].map((c) => scalarOf(ev(c, names))) as [Scalar, Scalar, Scalar, Scalar]),
      );
    case 'pair': {
      const s = scalarOf(ev(d.scalar, names));
      const [x, y, z] = vectorOf(ev(d.vector, names));
      return quaternionValue(s, x, y, z);
    }
    case 'vector': {
      const [x, y, z] = d.items.map((c) => scalarOf(ev(c, names)));
      return vectorValue(x!, y!, z!);
    }
    case 'matrix':
      return matrixValue(d.rows.map((row) => row.map((c) => scalarOf(ev(c, names)))));
    case 'dot': {
      const a = vectorOf(ev(d.left, names));
      const b = vectorOf(ev(d.right, names));
      return scalarValue(A.sum(a.map((c, n) => A.mul(c, b[n]!))));
    }
    case 'cross': {
      const a = vectorOf(ev(d.left, names));
      const b = vectorOf(ev(d.right, names));
      return vectorValue(
        A.sub(A.mul(a[1], b[2]), A.mul(a[2], b[1])),
        A.sub(A.mul(a[2], b[0]), A.mul(a[0], b[2])),
        A.sub(A.mul(a[0], b[1]), A.mul(a[1], b[0])),
      );
    }
    case 'relation':
      throw new Unknown('relation');
  }
}

export function displayValue(d: Display, names: ReadonlyMap<string, Value> = new Map()): Value | null {
  try {
    return ev(d, names);
  } catch (e) {
    if (e instanceof Unknown) return null;
    throw e;
  }
}

/** Components in a common frame (a vector as [0, v], a scalar as [s, 0, 0, 0]). */
export function frame(v: Value): readonly Scalar[] {
  if (v.kind === 'matrix') return v.rows.flat();
  const q = requireQuat(v, span, 'frame');
  return [q.s, q.x, q.y, q.z];
}

export function sameValue(a: Value, b: Value): boolean {
  if ((a.kind === 'matrix') !== (b.kind === 'matrix')) return false;
  const x = frame(a);
  const y = frame(b);
  return x.length === y.length && x.every((c, n) => A.isZero(A.simplifyTrig(A.sub(c, y[n]!))));
}

/** The ids of all marks in a display. */
export function markIds(d: Display, out: Set<string> = new Set()): Set<string> {
  if (d.type === 'mark') out.add(d.id);
  for (const value of Object.values(d) as unknown[]) {
    if (Array.isArray(value)) {
      for (const item of value as unknown[]) {
        if (Array.isArray(item)) (item as Display[]).forEach((x) => markIds(x, out));
        else if (item !== null && typeof item === 'object' && 'type' in item) markIds(item as Display, out);
      }
    } else if (value !== null && typeof value === 'object' && 'type' in value && d.type !== 'exact')
      markIds(value as Display, out);
  }
  return out;
}
