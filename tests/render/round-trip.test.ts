// Property tests: for random Display trees, (1) every LaTeX output renders in KaTeX, and (2) the
// text output means what the tree means: the engine reads the text back to the same quaternion as a
// direct evaluation of the tree (quaternion arithmetic over exact scalars, written here
// independently of the engine). So a missing or wrong parenthesis in the text renderer is caught.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Scalar } from '../../src/algebra';
import { ONE, ZERO, add, equals, int, mul, neg as negS, ratio, symbol } from '../../src/algebra';
import type { Display } from '../../src/symbolic/display/display';
import { calculate } from '../../src/symbolic/engine';
import { displayToLatex } from '../../src/render/latex';
import { displayToText } from '../../src/render/text';
import { katexAccepts } from './katex-check';
import { conj, dotProd, e, group, neg, pow, prod, quat, sum, u } from './fixtures';

type Q = readonly [Scalar, Scalar, Scalar, Scalar];
const qAdd = (p: Q, q: Q): Q => [add(p[0], q[0]), add(p[1], q[1]), add(p[2], q[2]), add(p[3], q[3])];
const qNeg = (p: Q): Q => [negS(p[0]), negS(p[1]), negS(p[2]), negS(p[3])];
const qConj = (p: Q): Q => [p[0], negS(p[1]), negS(p[2]), negS(p[3])];
// Hamilton product (paper §2.3): [ss' − v·v', v × v' + s v' + s' v]
function qMul([a, b, c, d]: Q, [e2, f, g, h]: Q): Q {
  const m = mul;
  return [
    add(add(m(a, e2), negS(m(b, f))), add(negS(m(c, g)), negS(m(d, h)))),
    add(add(m(a, f), m(b, e2)), add(m(c, h), negS(m(d, g)))),
    add(add(m(a, g), negS(m(b, h))), add(m(c, e2), m(d, f))),
    add(add(m(a, h), m(b, g)), add(negS(m(c, f)), m(d, e2))),
  ];
}
const scalarQ = (s: Scalar): Q => [s, ZERO, ZERO, ZERO];

function evaluate(d: Display): Q {
  switch (d.type) {
    case 'exact':
      return scalarQ(d.value);
    case 'unit':
      return d.name === 'i'
        ? [ZERO, ONE, ZERO, ZERO]
        : d.name === 'j'
          ? [ZERO, ZERO, ONE, ZERO]
          : [ZERO, ZERO, ZERO, ONE];
    case 'sum':
      return d.terms.map(evaluate).reduce(qAdd);
    case 'neg':
      return qNeg(evaluate(d.arg));
    case 'product':
      return d.factors.map(evaluate).reduce(qMul);
    case 'power': {
      const n = Number((d.exponent as { value: Scalar }).value.num[0]?.coef.num ?? 0n);
      let r = scalarQ(ONE);
      for (let i = 0; i < n; i++) r = qMul(r, evaluate(d.base));
      return r;
    }
    case 'conjugate':
      return qConj(evaluate(d.arg));
    case 'group':
      return evaluate(d.arg);
    case 'quaternion':
      return qAdd(
        qAdd(evaluate(d.s), qMul(evaluate(d.x), [ZERO, ONE, ZERO, ZERO])),
        qAdd(qMul(evaluate(d.y), [ZERO, ZERO, ONE, ZERO]), qMul(evaluate(d.z), [ZERO, ZERO, ZERO, ONE])),
      );
    default:
      throw new Error(`not generated: ${d.type}`);
  }
}

const leaf: fc.Arbitrary<Display> = fc.oneof(
  fc.integer({ min: -3, max: 3 }).map((k) => e(int(k))),
  fc.constantFrom(
    e(ratio(1, 2)),
    e(ratio(-3, 2)),
    e(symbol('a')),
    e(symbol('b')),
    e(add(symbol('a'), int(-1))),
  ),
  fc.constantFrom(u('i'), u('j'), u('k')),
);

const tree = fc.letrec<{ d: Display }>((tie) => ({
  d: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    leaf,
    fc.array(tie('d'), { minLength: 2, maxLength: 3 }).map((t) => sum(...t)),
    tie('d').map(neg),
    fc
      .tuple(fc.array(tie('d'), { minLength: 2, maxLength: 3 }), fc.boolean())
      .map(([f, explicit]) => (explicit ? dotProd(...f) : prod(...f))),
    fc.tuple(tie('d'), fc.integer({ min: 0, max: 3 })).map(([b, k]) => pow(b, k)),
    tie('d').map(conj),
    tie('d').map(group),
    fc.tuple(leaf, leaf, leaf, leaf).map(([s, x, y, z]) => quat(s, x, y, z)),
  ),
})).d;

describe('renderers on random Display trees', () => {
  it('LaTeX always renders in KaTeX, in both notations and with marks', () => {
    fc.assert(
      fc.property(
        tree,
        fc.constantFrom('sum', 'bracket') as fc.Arbitrary<'sum' | 'bracket'>,
        (d, notation) => {
          katexAccepts(displayToLatex(d, { notation, marks: 'html' }));
          katexAccepts(displayToLatex(d, { notation, numbers: 'decimal', lang: 'de' }));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('the text reads back (through the engine) as the same value', () => {
    fc.assert(
      fc.property(tree, (d) => {
        const text = displayToText(d);
        const c = calculate(text);
        expect(c.ok, `${text}: ${c.ok ? '' : c.error.code}`).toBe(true);
        if (!c.ok) return;
        const v = c.value;
        const got: Q =
          v.kind === 'quaternion'
            ? [v.s, v.x, v.y, v.z]
            : v.kind === 'scalar'
              ? scalarQ(v.value)
              : scalarQ(int(999));
        const want = evaluate(d);
        expect(
          got.every((s, i) => equals(s, want[i]!)),
          `${text}`,
        ).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
