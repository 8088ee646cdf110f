/**
 * How much LaTeX the page typesets in one line. KaTeX takes about a second per 10 KB on a slow
 * machine and builds a DOM node per symbol, so a line beyond this is shown collapsed instead of
 * typeset (the longest line of the paper's examples has about 1.3 KB).
 */
export const MAX_TYPESET_LATEX = 16_000;

export function exceedsTypesetLimit(latex: string): boolean {
  return latex.length > MAX_TYPESET_LATEX;
}

/**
 * The terms of the longest sum in `latex`: the + and − signs at the outermost brace and bracket
 * level that follow an operand (a sign right after `=`, `(` or another sign is a unary sign), plus
 * one. An approximation for the collapsed line's caption, not a parse.
 * @example countTerms('a + b - c') === 3; countTerms('x = 2a + \\frac{1}{2+b}') === 2
 */
export function countTerms(latex: string): number {
  let depth = 0;
  let terms = 1;
  let most = 1;
  let afterOperand = false;
  for (let i = 0; i < latex.length; i++) {
    const c = latex[i]!;
    if (c === '{' || c === '(' || c === '[') depth++;
    else if (c === '}' || c === ')' || c === ']') depth = Math.max(0, depth - 1);
    if (depth === 0 && (c === '+' || c === '-') && afterOperand) terms++;
    if (depth === 0 && (c === '=' || c === ',' || c === ';')) {
      most = Math.max(most, terms);
      terms = 1;
    }
    if (c !== ' ')
      afterOperand = !(c === '+' || c === '-' || c === '=' || c === '(' || c === '{' || c === ',');
  }
  return Math.max(most, terms);
}
