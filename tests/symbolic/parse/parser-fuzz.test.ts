import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { FUNCTIONS as DEFINITIONS, parse } from '../../../src/symbolic';
import { childrenOf, type Expr, type Program } from '../../../src/symbolic/parse/ast';
import { MAX_INPUT_LENGTH } from '../../../src/symbolic/parse/limits';

// ---- invariants of any result ---------------------------------------------------------------------

/** Checks a result against the contract; returns a description of the first violation, or null. */
function violation(input: string, result: ReturnType<typeof parse>): string | null {
  if (!result.ok) {
    const { start, end } = result.error;
    if (!(
      Number.isInteger(start) &&
      Number.isInteger(end) &&
      0 <= start &&
      start <= end &&
      end <= input.length
    )) {
      return `error range [${start}, ${end}) outside the input of length ${input.length}`;
    }
    return result.error.code === 'internal-error'
      ? `internal error: ${String(result.error.params.detail)}`
      : null;
  }
  const check = (node: Expr, lo: number, hi: number): string | null => {
    if (!(lo <= node.start && node.start <= node.end && node.end <= hi)) {
      return `${node.type} [${node.start}, ${node.end}) outside its parent [${lo}, ${hi})`;
    }
    // cos²(x): the exponent is written inside the call, between its name and its argument
    const trigPower =
      node.type === 'power' &&
      node.base.type === 'call' &&
      node.exponent.start >= node.base.nameEnd &&
      node.exponent.end <= node.base.end;
    let cursor = node.start;
    for (const child of childrenOf(node)) {
      if (child.start < cursor && !trigPower) return `children of ${node.type} overlap or are out of order`;
      const inner = check(child, node.start, node.end);
      if (inner) return inner;
      cursor = child.end;
    }
    return null;
  };
  for (const statement of result.program.statements) {
    const inner = check(statement.value, statement.start, statement.end);
    if (inner) return inner;
  }
  return null;
}

function expectContract(input: string): void {
  let result: ReturnType<typeof parse> | undefined;
  expect(() => (result = parse(input))).not.toThrow();
  expect(violation(input, result ?? parse(input))).toBeNull();
}

const ALPHABET = [
  ...'0123456789abijkpqsxyzce',
  ..." +-*/^()[]|,;=.'_",
  '\n',
  '°',
  '√',
  'π',
  '·',
  '⋅',
  '−',
  '²',
  '⁻',
  '¹',
  '₁',
  'θ',
  '‖',
  '×',
  '$',
  '\u3000',
  '😀',
];

const TOKENS = [
  ...ALPHABET,
  'cos',
  'sin',
  'conj',
  'rot',
  'slerp',
  'sqrt',
  'normalize',
  'deg',
  'pi',
  'theta',
  '0,5',
  '1.5',
  'q*',
  '^*',
  '**',
  '(0,0,1)',
  '[1, (0, 1, 1)]',
  'foo(',
  'q =',
  ', ',
  '* ',
];

describe('the parser never throws and always keeps its contract', () => {
  it('random strings over the alphabet of the language', () => {
    fc.assert(
      fc.property(fc.array(fc.constantFrom(...ALPHABET), { maxLength: 60 }), (chars) => {
        expectContract(chars.join(''));
      }),
      { numRuns: 3000 },
    );
  }, 30_000);

  it('random token soups', () => {
    const spacing = fc.constantFrom('', '', ' ', '  ');
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.constantFrom(...TOKENS), spacing), { maxLength: 40 }), (parts) => {
        expectContract(parts.map(([token, space]) => token + space).join(''));
      }),
      { numRuns: 3000 },
    );
  }, 30_000);

  it('deep nesting of every kind finishes with a result, not a stack overflow', () => {
    const opener = fc.constantFrom('(', '[', '|', '-', '√', '2^', 'cos(', '‖', '√(', 'q^-');
    fc.assert(
      fc.property(fc.array(opener, { minLength: 1, maxLength: 400 }), fc.boolean(), (openers, close) => {
        const closers = openers
          .map((o) => (o.endsWith('(') ? ')' : o === '[' ? ']' : o === '|' || o === '‖' ? o : ''))
          .reverse()
          .join('');
        expectContract(openers.join('') + 'x' + (close ? closers : ''));
      }),
      { numRuns: 300 },
    );
  }, 30_000);

  it('long inputs near and beyond the length limit finish quickly', () => {
    const unit = fc.constantFrom('x', 'q*', '1+', '(i)', '-', 'ab', '2^', '|x|', ', ', ';', '·');
    fc.assert(
      fc.property(
        unit,
        fc.integer({ min: MAX_INPUT_LENGTH - 20, max: MAX_INPUT_LENGTH + 20 }),
        (piece, length) => {
          const input = piece.repeat(Math.ceil(length / piece.length)).slice(0, length);
          const t0 = performance.now();
          expectContract(input);
          // a guard against hangs (the benchmark measures speed): generous, since test files run in parallel
          expect(performance.now() - t0).toBeLessThan(2000);
        },
      ),
      { numRuns: 100 },
    );
  }, 30_000);

  it('the deepest tree a long input can give is still walkable by a recursive consumer', () => {
    for (const input of [
      'x'.repeat(MAX_INPUT_LENGTH),
      '1+'.repeat(MAX_INPUT_LENGTH / 2 - 1) + '1',
      'q*'.repeat(1000),
    ]) {
      const result = parse(input);
      expect(result.ok).toBe(true);
      if (result.ok) expect(shape(result.program)).toBeTruthy();
    }
  });
});

// ---- well-formed expressions from the grammar -----------------------------------------------------

/** The tree without source positions: what two parses of the same expression must agree on. */
function shape(value: unknown): unknown {
  if (Array.isArray(value)) return value.map(shape);
  if (value === null || typeof value !== 'object') return value;
  const out: Record<string, unknown> = {};
  for (const [key, v] of Object.entries(value)) {
    if (key !== 'start' && key !== 'end' && key !== 'nameStart' && key !== 'nameEnd') out[key] = shape(v);
  }
  return out;
}

/** A generated expression: its source and the tree (without positions) it must parse to. */
interface Gen {
  readonly src: string;
  readonly ast: Record<string, unknown>;
}

const sym = (base: string, subscript: string | null, primes: number): Gen => ({
  src: base + (subscript === null ? '' : `_${subscript}`) + "'".repeat(primes),
  ast: {
    type: 'symbol',
    name: base + (subscript === null ? '' : `_${subscript}`) + "'".repeat(primes),
    base,
    subscript,
    primes,
  },
});

const numberGen: fc.Arbitrary<Gen> = fc.oneof(
  fc.nat({ max: 999 }).map((n) => ({ src: String(n), ast: { type: 'number', value: String(n) } })),
  fc.tuple(fc.nat({ max: 99 }), fc.nat({ max: 9 }), fc.integer({ min: 1, max: 9 })).map(([i, d, last]) => {
    const value = `${i}.${d}${last}`;
    return { src: value, ast: { type: 'number', value } };
  }),
);

const symbolGen: fc.Arbitrary<Gen> = fc
  .tuple(
    fc.constantFrom('a', 'b', 'q', 'p', 's', 'x', 'y', 'z', 'e', 'θ', 'α', 'Q'),
    fc.option(fc.constantFrom('1', '2', '12'), { freq: 4 }),
    fc.nat({ max: 2 }),
  )
  .map(([base, sub, primes]) => sym(base, sub, primes));

const unitGen: fc.Arbitrary<Gen> = fc
  .constantFrom('i', 'j', 'k')
  .map((name) => ({ src: name, ast: { type: 'unit', name } }));

const constantGen: fc.Arbitrary<Gen> = fc
  .constantFrom('π', 'pi')
  .map((src) => ({ src, ast: { type: 'constant', name: 'pi' } }));

const leafGen = fc.oneof(numberGen, symbolGen, unitGen, constantGen);

/** `arb` one time in five, `otherwise` else. */
function rarely<T, U>(arb: fc.Arbitrary<T>, otherwise: U): fc.Arbitrary<T | U> {
  return fc.oneof({ arbitrary: fc.constant(otherwise), weight: 4 }, { arbitrary: arb, weight: 1 });
}

const FUNCTIONS = DEFINITIONS.map((f) => f.name);
const ARITY = new Map(DEFINITIONS.map((f) => [f.name, f.arity]));

const grammar = fc.letrec<{
  sum: Gen;
  product: Gen;
  unary: Gen;
  chain: Gen;
  primary: Gen;
  exponent: Gen;
}>((tie) => ({
  sum: fc.oneof(
    { maxDepth: 4, depthIdentifier: 'sum' },
    tie('product'),
    fc.tuple(tie('sum'), fc.constantFrom('+', '-', '−'), tie('product')).map(([l, op, r]) => ({
      src: `${l.src} ${op} ${r.src}`,
      ast: { type: 'binary', op: op === '+' ? '+' : '-', left: l.ast, right: r.ast, implicit: false },
    })),
  ),
  product: fc.oneof(
    { maxDepth: 4, depthIdentifier: 'product' },
    tie('unary'),
    fc.tuple(tie('product'), fc.constantFrom('*', '·', '⋅', '/'), tie('unary')).map(([l, op, r]) => ({
      src: `${l.src} ${op} ${r.src}`,
      ast: { type: 'binary', op: op === '/' ? '/' : '*', left: l.ast, right: r.ast, implicit: false },
    })),
    // juxtaposition: the right operand starts with neither a digit nor a bar
    fc
      .tuple(tie('product'), tie('chain'))
      .filter(([, r]) => !/^[0-9|‖]/.test(r.src))
      .map(([l, r]) => ({
        src: `${l.src} ${r.src}`,
        ast: { type: 'binary', op: '*', left: l.ast, right: r.ast, implicit: true },
      })),
  ),
  unary: fc.oneof(
    { maxDepth: 3, depthIdentifier: 'unary' },
    tie('chain'),
    fc.tuple(fc.constantFrom('-', '+'), tie('unary')).map(([op, arg]) => ({
      src: `${op}${arg.src}`,
      ast: { type: 'unary', op, arg: arg.ast },
    })),
    // a one-argument function without parentheses: `cos θ`, `√3`
    fc
      .tuple(
        fc.constantFrom('cos', 'sin', 'tan', 'norm', '√'),
        fc.oneof(numberGen, symbolGen, constantGen),
        fc.boolean(),
      )
      .map(([name, arg, degrees]) => {
        const operand = degrees ? { type: 'degrees', arg: arg.ast } : arg.ast;
        const src = `${name}${name === '√' ? '' : ' '}${arg.src}${degrees ? '°' : ''}`;
        return { src, ast: { type: 'call', name: name === '√' ? 'sqrt' : name, args: [operand] } };
      }),
  ),
  // a primary with postfix operators: at most one `^ exponent`, then superscripts, °, conjugates
  chain: fc
    .tuple(
      tie('primary'),
      rarely(fc.array(fc.constantFrom('°', '*', '^*', '²', '⁻¹'), { minLength: 1, maxLength: 2 }), []),
      rarely(tie('exponent'), null),
      rarely(fc.array(fc.constantFrom('°', '*', '^*', '³'), { minLength: 1, maxLength: 2 }), []),
    )
    .map(([base, before, exponent, after]) => {
      let src = base.src;
      let ast = base.ast;
      const apply = (op: string): void => {
        if (op === '°') ast = { type: 'degrees', arg: ast };
        else if (op === '*' || op === '^*') ast = { type: 'conjugate', arg: ast };
        else if (op === '⁻¹')
          ast = {
            type: 'power',
            base: ast,
            exponent: { type: 'unary', op: '-', arg: { type: 'number', value: '1' } },
          };
        else ast = { type: 'power', base: ast, exponent: { type: 'number', value: op === '²' ? '2' : '3' } };
        // two superscripts in a row would read as one number: keep them apart
        src += /[²³¹⁻]$/.test(src) && /^[²³⁻]/.test(op) ? ` ${op}` : op;
      };
      before.forEach(apply);
      if (exponent !== null) {
        src += `^${exponent.src}`;
        ast = { type: 'power', base: ast, exponent: exponent.ast };
      }
      after.forEach(apply);
      return { src, ast };
    }),
  exponent: fc.oneof(
    { maxDepth: 2, depthIdentifier: 'exponent' },
    tie('primary'),
    fc.tuple(fc.constantFrom('-', '+'), tie('exponent')).map(([op, arg]) => ({
      src: `${op}${arg.src}`,
      ast: { type: 'unary', op, arg: arg.ast },
    })),
    fc.tuple(tie('primary'), tie('exponent')).map(([base, exponent]) => ({
      src: `${base.src}^${exponent.src}`,
      ast: { type: 'power', base: base.ast, exponent: exponent.ast },
    })),
  ),
  primary: fc.oneof(
    { maxDepth: 3, depthIdentifier: 'nest' },
    { arbitrary: leafGen, weight: 6 },
    tie('sum').map((e) => ({ src: `(${e.src})`, ast: { type: 'group', arg: e.ast, bracket: '(' } })),
    tie('sum').map((e) => ({ src: `[${e.src}]`, ast: { type: 'group', arg: e.ast, bracket: '[' } })),
    fc.tuple(tie('sum'), fc.constantFrom('|', '‖')).map(([e, bar]) => ({
      src: `${bar}${e.src}${bar}`,
      ast: { type: 'abs', arg: e.ast, delimiter: bar },
    })),
    fc.tuple(tie('sum'), tie('sum'), tie('sum')).map((items) => ({
      src: `(${items.map((e) => e.src).join(', ')})`,
      ast: { type: 'vector', items: items.map((e) => e.ast) },
    })),
    fc.tuple(tie('sum'), tie('sum')).map(([s, v]) => ({
      src: `[${s.src}, ${v.src}]`,
      ast: { type: 'quaternion', scalar: s.ast, vector: v.ast, form: 'pair' },
    })),
    fc.tuple(tie('sum'), tie('sum'), tie('sum'), tie('sum')).map(([s, x, y, z]) => ({
      src: `[${s.src}, ${x.src}, ${y.src}, ${z.src}]`,
      ast: {
        type: 'quaternion',
        scalar: s.ast,
        vector: { type: 'vector', items: [x.ast, y.ast, z.ast] },
        form: 'components',
      },
    })),
    fc.constantFrom(...FUNCTIONS).chain((name) =>
      fc.array(tie('sum'), { minLength: ARITY.get(name), maxLength: ARITY.get(name) }).map((args) => ({
        src: `${name}(${args.map((a) => a.src).join(', ')})`,
        ast: { type: 'call', name, args: args.map((a) => a.ast) },
      })),
    ),
    tie('sum').map((e) => ({ src: `√(${e.src})`, ast: { type: 'call', name: 'sqrt', args: [e.ast] } })),
  ),
}));

const statementGen: fc.Arbitrary<Gen> = fc.oneof(
  grammar.sum.map((e) => ({ src: e.src, ast: { type: 'expression', value: e.ast } })),
  fc.tuple(symbolGen, grammar.sum).map(([target, e]) => ({
    src: `${target.src} = ${e.src}`,
    ast: {
      type: 'assign',
      name: target.ast.name,
      target: target.ast,
      value: e.ast,
    },
  })),
);

const programGen = fc
  .tuple(fc.array(statementGen, { minLength: 1, maxLength: 3 }), fc.constantFrom('; ', '\n', ';\n'))
  .map(([statements, sep]) => ({
    src: statements.map((s) => s.src).join(sep),
    ast: { type: 'program', statements: statements.map((s) => s.ast) },
  }))
  // stay inside the limits (they have their own tests above)
  .filter(({ src }) => src.length <= MAX_INPUT_LENGTH / 2);

// ---- printing a tree back to source -----------------------------------------------------------------

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** `2` → '²', `-1` → '⁻¹' when the exponent is a whole-number literal; otherwise null. */
function superscriptOf(e: Expr): string | null {
  const digits = (n: Expr): string | null =>
    n.type === 'number' && /^[0-9]+$/.test(n.value)
      ? [...n.value].map((d) => SUPERSCRIPT[Number(d)]).join('')
      : null;
  if (e.type === 'unary' && e.op === '-') {
    const d = digits(e.arg);
    return d === null ? null : `⁻${d}`;
  }
  return digits(e);
}

/** Source text for a tree the parser built (calls always with parentheses). */
function print(e: Expr): string {
  switch (e.type) {
    case 'number':
      return e.value;
    case 'unit':
      return e.name;
    case 'symbol':
      return e.base + (e.subscript === null ? '' : `_${e.subscript}`) + "'".repeat(e.primes);
    case 'constant':
      return 'π';
    case 'degrees':
      return `${print(e.arg)}°`;
    case 'conjugate':
      return `${print(e.arg)}*`;
    case 'unary':
      return `${e.op}${print(e.arg)}`;
    case 'binary':
      return e.implicit ? `${print(e.left)} ${print(e.right)}` : `${print(e.left)} ${e.op} ${print(e.right)}`;
    case 'power': {
      const base = print(e.base);
      const sup = superscriptOf(e.exponent);
      if (sup !== null) return /[⁰¹²³⁴⁵⁶⁷⁸⁹]$/.test(base) ? `${base} ${sup}` : `${base}${sup}`;
      return `${base}^${printExponent(e.exponent)}`;
    }
    case 'call':
      return `${e.name}(${e.args.map(print).join(', ')})`;
    case 'abs':
      return `${e.delimiter}${print(e.arg)}${e.delimiter}`;
    case 'quaternion':
      return e.form === 'pair'
        ? `[${print(e.scalar)}, ${print(e.vector)}]`
        : `[${print(e.scalar)}, ${e.vector.type === 'vector' ? e.vector.items.map(print).join(', ') : print(e.vector)}]`;
    case 'vector':
      return `(${e.items.map(print).join(', ')})`;
    case 'group':
      return e.bracket === '(' ? `(${print(e.arg)})` : `[${print(e.arg)}]`;
  }
}

/** An exponent after `^`: signs and a right-nested power chain, no superscripts. */
function printExponent(e: Expr): string {
  if (e.type === 'unary') return `${e.op}${printExponent(e.arg)}`;
  if (e.type === 'power') return `${print(e.base)}^${printExponent(e.exponent)}`;
  return print(e);
}

function printProgram(program: Program): string {
  return program.statements
    .map((s) => (s.type === 'assign' ? `${print(s.target)} = ${print(s.value)}` : print(s.value)))
    .join('; ');
}

describe('well-formed expressions from the grammar', () => {
  it('parse to the tree they were generated from', () => {
    fc.assert(
      fc.property(programGen, ({ src, ast }) => {
        const result = parse(src);
        if (!result.ok) throw new Error(`${JSON.stringify(result.error)} ${src}`);
        expect(shape(result.program)).toEqual(ast);
        expect(violation(src, result)).toBeNull();
      }),
      { numRuns: 1000 },
    );
  }, 30_000);

  it('print back and re-parse to the same tree', () => {
    fc.assert(
      fc.property(programGen, ({ src }) => {
        const first = parse(src);
        if (!first.ok) throw new Error(`${JSON.stringify(first.error)} ${src}`);
        const printed = printProgram(first.program);
        const second = parse(printed);
        if (!second.ok) throw new Error(`${JSON.stringify(second.error)} ${printed}`);
        expect(shape(second.program)).toEqual(shape(first.program));
      }),
      { numRuns: 1000 },
    );
  }, 30_000);

  it('whatever a token soup parses to also prints back and re-parses to the same tree', () => {
    fc.assert(
      fc.property(fc.array(fc.constantFrom(...TOKENS), { maxLength: 12 }), (parts) => {
        const first = parse(parts.join(''));
        if (!first.ok) return;
        const printed = printProgram(first.program);
        const second = parse(printed);
        if (!second.ok) throw new Error(`${parts.join('')} → ${printed}: ${JSON.stringify(second.error)}`);
        expect(shape(second.program)).toEqual(shape(first.program));
      }),
      { numRuns: 5000 },
    );
  }, 30_000);
});
