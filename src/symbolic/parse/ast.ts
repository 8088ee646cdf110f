// The syntax tree of the quaternion language: plain readonly data, a discriminated union on `type`
// (as KaTeX's src/types/nodes.ts). The parser (./parser) builds it; evaluation, derivations and the
// LaTeX/text renderers are functions over it. Nothing here evaluates anything: a number literal keeps
// its exact decimal text, symbols are names, and the tree keeps the user's grouping (`group`) so a
// renderer can reproduce what was typed.
//
// Every node carries `start` and `end`: UTF-16 code unit offsets into the parsed input, `end`
// exclusive, so `input.slice(node.start, node.end)` is the node's source text.

/** Source range of a node: UTF-16 offsets, end exclusive. */
export interface Span {
  readonly start: number;
  readonly end: number;
}

/** The imaginary units; never symbols, never assignable. */
export type UnitName = 'i' | 'j' | 'k';

/**
 * A number literal. `value` is the exact decimal text, normalised: decimal comma turned into '.',
 * no leading zeros before the integer digit, no trailing zeros after the point, no point without
 * digits after it: `0,50` → '0.5', `007` → '7', `.5` → '0.5', `2.0` → '2'. It always matches
 * /^(0|[1-9][0-9]*)(\.[0-9]*[1-9])?$/. There is no exponent notation (`e` is a symbol: `2e` = 2·e).
 */
export interface NumberNode extends Span {
  readonly type: 'number';
  readonly value: string;
}

/** An imaginary unit i, j or k. */
export interface UnitNode extends Span {
  readonly type: 'unit';
  readonly name: UnitName;
}

/**
 * A symbol: one letter (a–z, A–Z except the units i, j, k; or a Greek letter, typed as θ or spelled
 * `theta`), an optional subscript of digits and optional primes. `name` is the canonical spelling
 * `base` + (`_` + subscript) + primes: `q1`, `q_1` and `q₁` are all 'q_1'; `x''` is "x''"; `theta` is 'θ'.
 */
export interface SymbolNode extends Span {
  readonly type: 'symbol';
  readonly name: string;
  /** the letter, Greek letters as the Greek character */
  readonly base: string;
  /** the subscript digits, or null */
  readonly subscript: string | null;
  /** the number of primes */
  readonly primes: number;
}

/** π, typed as `π` or `pi`. */
export interface ConstantNode extends Span {
  readonly type: 'constant';
  readonly name: 'pi';
}

/** An angle in degrees: postfix `°` or `deg` (`30°`, `30deg`, `(45/2)°`). */
export interface DegreesNode extends Span {
  readonly type: 'degrees';
  readonly arg: Expr;
}

export interface UnaryNode extends Span {
  readonly type: 'unary';
  readonly op: '-' | '+';
  readonly arg: Expr;
}

/**
 * `+ - * /`. `*` stands for `*`, `·` and `⋅`; `implicit` marks a product written by juxtaposition
 * (`2i`, `xi`, `(1 + j)(1 + i)`).
 */
export interface BinaryNode extends Span {
  readonly type: 'binary';
  readonly op: '+' | '-' | '*' | '/';
  readonly left: Expr;
  readonly right: Expr;
  readonly implicit: boolean;
}

/**
 * `q^2`, `q^-1`, `q²`, `q⁻¹`, and `cos²(x)`: there the base is the call, whose span covers the whole
 * `cos²(x)`, so the exponent lies inside its base's span (the only overlap of sibling spans).
 */
export interface PowerNode extends Span {
  readonly type: 'power';
  readonly base: Expr;
  readonly exponent: Expr;
}

/** The conjugate written as postfix `*` (`q*`) or `q^*`; `conj(q)` is a `call`. */
export interface ConjugateNode extends Span {
  readonly type: 'conjugate';
  readonly arg: Expr;
}

/**
 * A function call; the number of arguments has been checked against the function's syntax. `√3`, `√(x)`
 * are calls of `sqrt` (nameStart/nameEnd then cover the `√`).
 */
export interface CallNode extends Span {
  readonly type: 'call';
  /** a function of the language (../functions) */
  readonly name: string;
  readonly args: readonly Expr[];
  readonly nameStart: number;
  readonly nameEnd: number;
}

/** The norm written with bars: `|q|` or `‖q‖`. */
export interface AbsNode extends Span {
  readonly type: 'abs';
  readonly arg: Expr;
  readonly delimiter: '|' | '‖';
}

/**
 * The bracket notation. `[s, (x, y, z)]` and the paper's `[s, v]` have form 'pair' (`vector` is the
 * second entry: a `vector` node, or any expression such as a symbol v); `[s, x, y, z]` has form
 * 'components' and `vector` is a `vector` node spanning x … z.
 */
export interface QuaternionNode extends Span {
  readonly type: 'quaternion';
  readonly scalar: Expr;
  readonly vector: Expr;
  readonly form: 'pair' | 'components';
}

/** A 3-tuple `(x, y, z)`: a rotation axis, a point. */
export interface VectorNode extends Span {
  readonly type: 'vector';
  readonly items: readonly [Expr, Expr, Expr];
}

/**
 * Explicit grouping, kept so a renderer reproduces it: `(…)`, or `[…]` around a single expression
 * (the paper's `[cos(30°) - 0,5k]` and `[2 · j + 6 · k]`), which is only a grouping.
 */
export interface GroupNode extends Span {
  readonly type: 'group';
  readonly arg: Expr;
  readonly bracket: '(' | '[';
}

export type Expr =
  | NumberNode
  | UnitNode
  | SymbolNode
  | ConstantNode
  | DegreesNode
  | UnaryNode
  | BinaryNode
  | PowerNode
  | ConjugateNode
  | CallNode
  | AbsNode
  | QuaternionNode
  | VectorNode
  | GroupNode;

/** `q = …`: `name` is the canonical symbol name (as SymbolNode.name), `target` the same symbol as a node. */
export interface AssignStatement extends Span {
  readonly type: 'assign';
  readonly name: string;
  readonly nameStart: number;
  readonly nameEnd: number;
  readonly target: SymbolNode;
  readonly value: Expr;
}

export interface ExpressionStatement extends Span {
  readonly type: 'expression';
  readonly value: Expr;
}

export type Statement = AssignStatement | ExpressionStatement;

/** The whole input (start 0, end input.length); empty statements are dropped, so it may have none. */
export interface Program extends Span {
  readonly type: 'program';
  readonly statements: readonly Statement[];
}

/** The direct sub-expressions of a node, in source order (for generic walks). */
export function childrenOf(node: Expr): readonly Expr[] {
  switch (node.type) {
    case 'number':
    case 'unit':
    case 'symbol':
    case 'constant':
      return [];
    case 'degrees':
    case 'unary':
    case 'conjugate':
    case 'abs':
    case 'group':
      return [node.arg];
    case 'binary':
      return [node.left, node.right];
    case 'power':
      return [node.base, node.exponent];
    case 'call':
      return node.args;
    case 'quaternion':
      return [node.scalar, node.vector];
    case 'vector':
      return node.items;
  }
}
