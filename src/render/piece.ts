/**
 * A rendered sub-expression together with what its surroundings need to know to place it without
 * changing its meaning: how tightly it binds and whether it starts with a minus sign. The minus is
 * kept apart from the body, so a sum can print `a − b` instead of `a + −b` and a product can lift
 * the sign of its first factor (−2i) while a later factor gets parentheses (2·(−i)).
 */

/** Binding strength, loosest first. */
export const Prec = {
  /** a = b */
  relation: 0,
  /** a + b */
  sum: 1,
  /** v · w, v × w (never a bare factor of a quaternion product) */
  vectorOp: 2,
  /** a b, a · b, and in text also a/b */
  product: 3,
  /** closed on both sides but not to be raised to a power: \frac{a}{b}, √3, cos(x) */
  closed: 4,
  /** carries a superscript already: q², q*, 30° */
  scripted: 5,
  /** takes a superscript as it is: q, 2, (a + b), ‖q‖ */
  atom: 6,
} as const;

export type Prec = (typeof Prec)[keyof typeof Prec];

export interface Piece {
  /** the text without the leading minus sign */
  readonly body: string;
  /** the text starts with a minus sign (not part of `body`) */
  readonly sign: boolean;
  readonly prec: Prec;
  /** ends in a function argument without parentheses (cos θ): a factor after it needs them */
  readonly openRight?: boolean;
  /**
   * text only: written with a slash at the top level (a/b, √3/2): a factor after it would be read as
   * part of the denominator (`b/(a² + b²)i`), so a product puts it in parentheses, `(b/(a² + b²))·i`
   */
  readonly slashed?: boolean;
  /** LaTeX only: a symbol like x' or q_1 that needs braces before a superscript, {x'}^{*} */
  readonly braceBeforeScript?: boolean;
}

export function piece(body: string, prec: Prec, extra: Partial<Piece> = {}): Piece {
  return { body, sign: false, prec, ...extra };
}
