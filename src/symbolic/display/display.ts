// The expressions a derivation shows. A step's expression is plain readonly data (like KaTeX's parse
// nodes); LaTeX, text, JSON, slides and the step player are all functions over it, so they cannot
// disagree. Unlike the parser's AST these nodes carry no source positions; instead any node can be
// wrapped in a `mark` whose id a step names in `touched`, so a view can highlight those terms.
import type { Scalar } from '../../algebra';

export type Unit = 'i' | 'j' | 'k';

export type Display =
  /** An exact value, printed by the algebra's printers (√3/2, a·e − b·f, cos θ). */
  | { readonly type: 'exact'; readonly value: Scalar }
  /** A variable as the user named it (q, p, q₁) — not a free symbol of a value. */
  | { readonly type: 'name'; readonly name: string }
  /** One of the imaginary units. */
  | { readonly type: 'unit'; readonly name: Unit }
  /** The constant π (kept apart from `exact` so that an unevaluated angle prints as typed). */
  | { readonly type: 'pi' }
  /** n-ary sum; a term that is a `neg` is printed with a minus sign instead of "+ −". */
  | { readonly type: 'sum'; readonly terms: readonly Display[] }
  /** Negation of one term. */
  | { readonly type: 'neg'; readonly arg: Display }
  /** n-ary product; `explicit` prints a multiplication dot (the paper's `k · i`), else juxtaposition. */
  | { readonly type: 'product'; readonly factors: readonly Display[]; readonly explicit: boolean }
  | { readonly type: 'fraction'; readonly num: Display; readonly den: Display }
  | { readonly type: 'power'; readonly base: Display; readonly exponent: Display }
  /** Angle in degrees, printed with ° (cos(30°)). */
  | { readonly type: 'degrees'; readonly arg: Display }
  /** Conjugate q*. */
  | { readonly type: 'conjugate'; readonly arg: Display }
  /** ‖q‖ */
  | { readonly type: 'norm'; readonly arg: Display }
  | { readonly type: 'sqrt'; readonly arg: Display }
  /** A named function applied to arguments: cos, sin, tan, exp, log, normalize, rot, slerp, … */
  | { readonly type: 'call'; readonly name: string; readonly args: readonly Display[] }
  /** Parentheses the derivation wants shown (the renderers add the ones precedence needs by themselves). */
  | { readonly type: 'group'; readonly arg: Display }
  /**
   * A quaternion with its four components in the paper's order s, x, y, z. The renderers print it
   * in the notation the user chose: `s + ix + jy + kz` or `[s, (x, y, z)]`.
   */
  | {
      readonly type: 'quaternion';
      readonly s: Display;
      readonly x: Display;
      readonly y: Display;
      readonly z: Display;
    }
  /**
   * The bracket notation [s, v] with a vector part that is one expression (v × v' + s v' + s' v,
   * sin(θ/2)·n̂); printed as [s, v] in both notations.
   */
  | { readonly type: 'pair'; readonly scalar: Display; readonly vector: Display }
  /** A column vector (x, y, z). */
  | { readonly type: 'vector'; readonly items: readonly Display[] }
  | { readonly type: 'matrix'; readonly rows: readonly (readonly Display[])[] }
  /** The dot product of two 3-vectors, v · v' (a scalar; kept apart from `product`, which is the quaternion product). */
  | { readonly type: 'dot'; readonly left: Display; readonly right: Display }
  /** The cross product of two 3-vectors, v × v'. */
  | { readonly type: 'cross'; readonly left: Display; readonly right: Display }
  /** A relation: `left op right`, e.g. i · j = k, ‖q‖ = 1, q · q⁻¹ = 1. */
  | {
      readonly type: 'relation';
      readonly op: '=' | '≠' | '≈';
      readonly left: Display;
      readonly right: Display;
    }
  /** Highlightable wrapper: a step's `touched` lists these ids. */
  | { readonly type: 'mark'; readonly id: string; readonly arg: Display };
