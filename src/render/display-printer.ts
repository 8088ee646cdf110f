/**
 * The one walk over a Display tree, shared by the LaTeX and the text renderer: precedence,
 * parentheses, signs, the two quaternion notations and zero components are decided here once; a
 * Style supplies the symbols of the output language. (Like src/algebra/print-core.ts for scalars.)
 */
import type { Scalar } from '../algebra';
import { ONE, equals, isOne, isZero, neg as negScalar, toDecimal, asRational } from '../algebra';
import type { Display, Unit } from '../symbolic';
import type { ResolvedOptions } from './options';
import type { Piece } from './piece';
import { Prec, piece } from './piece';
import type { ExactShape } from './exact-shape';
import { exactInfo } from './exact-shape';

export interface Style {
  /** the unary minus as printed at the start of a text ('-' or '−'); also what the algebra prints */
  readonly unaryMinus: string;
  readonly plus: string;
  readonly minus: string;
  /** the explicit multiplication dot: the paper's `k · i` */
  readonly dot: string;
  readonly cross: string;
  readonly conjugate: string;
  readonly degree: string;
  readonly relation: Readonly<Record<'=' | '≠' | '≈', string>>;
  /** How tightly an exact value of a shape binds (a fraction bar closes in LaTeX, not in text). */
  shapePrec(shape: ExactShape): Prec;
  exact(value: Scalar, o: ResolvedOptions): string;
  /** a decimal like '1,73' as this output writes it */
  decimal(text: string): string;
  name(name: string): Piece;
  unit(u: Unit): string;
  readonly pi: string;
  /** parentheses around a full text */
  paren(text: string): string;
  /** the text between two factors of an implicit product */
  juxtapose(left: Piece, right: Piece): string;
  fraction(num: Piece, den: Piece): Piece;
  /** base already made superscriptable, exponent as Display and as Piece */
  power(base: string, exponent: Display, exponentPiece: Piece): string;
  /** cos²(x): a trig function raised to a positive integer power before its argument */
  trigPower(fn: string, n: number, args: string): string;
  norm(text: string): string;
  sqrt(arg: Piece): Piece;
  call(name: string, args: readonly string[]): string;
  /** argument list in parentheses */
  args(items: readonly string[], o: ResolvedOptions): string;
  /** the bracket notation [s, v] around a vector part already rendered */
  bracket(s: string, v: string, o: ResolvedOptions): string;
  vector(items: readonly string[], o: ResolvedOptions): string;
  matrix(rows: readonly (readonly string[])[], o: ResolvedOptions): string;
  mark(body: string, id: string, o: ResolvedOptions): string;
  /** braces a symbol before a superscript where the output language needs it */
  scriptBase(p: Piece): string;
}

export function fullText(p: Piece, style: Style): string {
  return (p.sign ? style.unaryMinus : '') + p.body;
}

const TRIG = new Set(['cos', 'sin', 'tan']);

export class DisplayPrinter {
  constructor(
    private readonly style: Style,
    private readonly o: ResolvedOptions,
  ) {}

  text(d: Display): string {
    return fullText(this.piece(d), this.style);
  }

  private full(p: Piece): string {
    return fullText(p, this.style);
  }

  private parenPiece(p: Piece): Piece {
    return piece(this.style.paren(this.full(p)), Prec.atom);
  }

  /** Ready to take a superscript: q, (a + b), {x'} */
  private base(p: Piece): string {
    if (p.sign || p.prec < Prec.atom) return this.style.paren(this.full(p));
    return this.style.scriptBase(p);
  }

  piece(d: Display): Piece {
    const s = this.style;
    switch (d.type) {
      case 'exact':
        return this.exact(d.value);
      case 'name':
        return s.name(d.name);
      case 'unit':
        return piece(s.unit(d.name), Prec.atom);
      case 'pi':
        return piece(s.pi, Prec.atom);
      case 'sum':
        return this.sum(d.terms);
      case 'neg': {
        const a = this.piece(d.arg);
        // −(v·w) = (−v)·w, so a dot or cross product needs no parentheses after a minus
        const inner = a.sign || a.prec < Prec.vectorOp ? this.parenPiece(a) : a;
        return { ...inner, sign: true };
      }
      case 'product':
        return this.product(d.factors, d.explicit);
      case 'fraction':
        return s.fraction(this.piece(d.num), this.piece(d.den));
      case 'power':
        return this.power(d.base, d.exponent);
      case 'degrees':
        return piece(this.base(this.piece(d.arg)) + s.degree, Prec.scripted);
      case 'conjugate':
        return piece(this.base(this.piece(d.arg)) + s.conjugate, Prec.scripted);
      case 'norm':
        return piece(s.norm(this.text(d.arg)), Prec.atom);
      case 'sqrt':
        return s.sqrt(this.piece(d.arg));
      case 'call':
        return piece(
          s.call(
            d.name,
            d.args.map((a) => this.text(a)),
          ),
          Prec.closed,
        );
      case 'group':
        return piece(s.paren(this.text(d.arg)), Prec.atom);
      case 'quaternion':
        return this.quaternion(d);
      case 'pair':
        return piece(s.bracket(this.text(d.scalar), this.text(d.vector), this.o), Prec.atom);
      case 'vector':
        return piece(
          s.vector(
            d.items.map((a) => this.text(a)),
            this.o,
          ),
          Prec.atom,
        );
      case 'matrix':
        return piece(
          s.matrix(
            d.rows.map((r) => r.map((a) => this.text(a))),
            this.o,
          ),
          Prec.atom,
        );
      case 'dot':
      case 'cross': {
        const l = this.piece(d.left);
        const r = this.piece(d.right);
        const left = l.prec < Prec.product ? this.parenPiece(l) : l;
        const right = r.prec < Prec.product || r.sign ? this.parenPiece(r) : r;
        const op = d.type === 'dot' ? s.dot : s.cross;
        return { body: left.body + op + right.body, sign: left.sign, prec: Prec.vectorOp };
      }
      case 'relation': {
        const side = (x: Display): string => {
          const p = this.piece(x);
          return p.prec <= Prec.relation ? s.paren(this.full(p)) : this.full(p);
        };
        return piece(`${side(d.left)} ${s.relation[d.op]} ${side(d.right)}`, Prec.relation);
      }
      case 'mark': {
        const p = this.piece(d.arg);
        return { ...p, body: s.mark(p.body, d.id, this.o) };
      }
    }
  }

  private exact(value: Scalar): Piece {
    const s = this.style;
    if (this.o.numbers === 'decimal') {
      const text = toDecimal(value, this.o.digits, { decimalSeparator: this.o.decimalSeparator });
      if (text !== null) {
        const negative = text.startsWith('-');
        return { body: s.decimal(negative ? text.slice(1) : text), sign: negative, prec: Prec.atom };
      }
    }
    const info = exactInfo(value);
    const printed = s.exact(value, this.o);
    const negative = printed.startsWith(s.unaryMinus);
    const slashed = info.shape === 'over' && s.shapePrec('over') === Prec.product;
    const extra: Partial<Piece> = { openRight: info.openRight, ...(slashed ? { slashed } : {}) };
    const p = info.symbolName === null ? null : s.name(info.symbolName);
    return {
      body: negative ? printed.slice(s.unaryMinus.length) : printed,
      sign: negative,
      prec: s.shapePrec(info.shape),
      ...extra,
      ...(p?.braceBeforeScript ? { braceBeforeScript: true } : {}),
    };
  }

  private sum(terms: readonly Display[]): Piece {
    const s = this.style;
    if (terms.length === 0) return piece('0', Prec.atom);
    if (terms.length === 1) return this.piece(terms[0]!);
    const pieces = terms.map((t) => {
      const p = this.piece(t);
      return p.prec <= Prec.relation ? this.parenPiece(p) : p;
    });
    const first = pieces[0]!;
    let body = first.body;
    for (const p of pieces.slice(1)) body += (p.sign ? s.minus : s.plus) + p.body;
    return { body, sign: first.sign, prec: Prec.sum };
  }

  private product(factors: readonly Display[], explicit: boolean): Piece {
    const s = this.style;
    if (factors.length === 0) return piece('1', Prec.atom);
    if (factors.length === 1) return this.piece(factors[0]!);
    const pieces = factors.map((f, i) => {
      const p = this.piece(f);
      const last = i === factors.length - 1;
      const needsParens = p.prec < Prec.product || (i > 0 && p.sign) || (!last && p.openRight);
      if (needsParens) return this.parenPiece(p);
      // (b/(a² + b²))·i, never b/(a² + b²)i: the sign of a first factor stays in front, −(1/3)·i
      return p.slashed === true && !last
        ? { ...piece(s.paren(p.body), Prec.atom), sign: p.sign, slashed: true }
        : p;
    });
    const first = pieces[0]!;
    let body = first.body;
    for (let i = 1; i < pieces.length; i++) {
      const left = pieces[i - 1]!;
      const right = pieces[i]!;
      body += (explicit ? s.dot : s.juxtapose(left, right)) + right.body;
    }
    return {
      body,
      sign: first.sign,
      prec: Prec.product,
      openRight: pieces[pieces.length - 1]!.openRight ?? false,
    };
  }

  private power(base: Display, exponent: Display): Piece {
    const s = this.style;
    const n = exponent.type === 'exact' ? asRational(exponent.value) : null;
    const positiveInteger = n !== null && n.den === 1n && n.num > 0n && n.num <= 1000n;
    if (base.type === 'call' && TRIG.has(base.name) && positiveInteger) {
      const args = s.args(
        base.args.map((a) => this.text(a)),
        this.o,
      );
      return piece(s.trigPower(base.name, Number(n.num), args), Prec.closed);
    }
    return piece(s.power(this.base(this.piece(base)), exponent, this.piece(exponent)), Prec.scripted);
  }

  private quaternion(q: Extract<Display, { type: 'quaternion' }>): Piece {
    if (this.o.notation === 'bracket') {
      return piece(
        this.style.bracket(
          this.text(q.s),
          this.style.vector(
            [q.x, q.y, q.z].map((c) => this.text(c)),
            this.o,
          ),
          this.o,
        ),
        Prec.atom,
      );
    }
    return this.piece({ type: 'sum', terms: quaternionTerms(q, this.o.showZeros) });
  }
}

/** A component without its marks, and a function that puts them back around a term. */
function unwrapMarks(d: Display): { inner: Display; rewrap: (t: Display) => Display } {
  if (d.type !== 'mark') return { inner: d, rewrap: (t) => t };
  const { inner, rewrap } = unwrapMarks(d.arg);
  return { inner, rewrap: (t) => ({ type: 'mark', id: d.id, arg: rewrap(t) }) };
}

const MINUS_ONE = negScalar(ONE);

/** coefficient·unit with 1·i = i and (−1)·i = −i */
function unitTerm(c: Display, u: Unit): Display {
  const unit: Display = { type: 'unit', name: u };
  if (c.type === 'exact') {
    if (isOne(c.value)) return unit;
    if (equals(c.value, MINUS_ONE)) return { type: 'neg', arg: unit };
  }
  if (c.type === 'neg') return { type: 'neg', arg: unitTerm(c.arg, u) };
  return { type: 'product', factors: [c, unit], explicit: false };
}

function isZeroDisplay(d: Display): boolean {
  return d.type === 'exact' && isZero(d.value);
}

/** The terms of s + xi + yj + zk, zero components left out unless `showZeros` (then 1 + 0i + j + k). */
export function quaternionTerms(
  q: Extract<Display, { type: 'quaternion' }>,
  showZeros: boolean,
): readonly Display[] {
  const out: Display[] = [];
  const parts: readonly [Display, Unit | null][] = [
    [q.s, null],
    [q.x, 'i'],
    [q.y, 'j'],
    [q.z, 'k'],
  ];
  for (const [c, u] of parts) {
    const { inner, rewrap } = unwrapMarks(c);
    if (!showZeros && isZeroDisplay(inner)) continue;
    out.push(rewrap(u === null ? inner : unitTerm(inner, u)));
  }
  return out.length > 0 ? out : [q.s];
}
