/**
 * Breaks a long line of LaTeX math into pieces that fit a width, the way one writes a long sum by
 * hand: before a `+` or `−` of the outermost sum, and only where that is not enough before a `·`
 * or `×` of the outermost product. A break is never inside braces (so never inside \frac, \sqrt or
 * a script), parentheses, a norm, `\left … \right` or an environment such as pmatrix. The pieces joined
 * with one space are the line again; each piece after the first starts with its operator.
 */
import { texWidth } from './tex-measure';

export interface BreakPoints {
  /** indices of the space before a top-level binary `+` or `-` */
  readonly sums: readonly number[];
  /** indices of the space before a top-level `\cdot` or `\times` */
  readonly products: readonly number[];
}

/** Skips a delimiter after \left or \right: one character or one command. */
function afterDelimiter(tex: string, i: number): number {
  let j = i;
  while (tex[j] === ' ') j++;
  if (tex[j] !== '\\') return j + 1;
  const name = /^\\([A-Za-z]+|.)/.exec(tex.slice(j));
  return j + (name ? name[0].length : 1);
}

/** Depth changes of a command: \left, \begin and opening delimiters open, their partners close. */
const COMMAND_DEPTH: Readonly<Record<string, number>> = {
  left: 1,
  right: -1,
  begin: 1,
  end: -1,
  lVert: 1,
  rVert: -1,
  lvert: 1,
  rvert: -1,
  langle: 1,
  rangle: -1,
};

export function breakPoints(tex: string): BreakPoints {
  const sums: number[] = [];
  const products: number[] = [];
  let depth = 0;
  let i = 0;
  const spaced = (start: number, end: number): boolean =>
    start > 1 && tex[start - 1] === ' ' && tex[end] === ' ';
  while (i < tex.length) {
    const c = tex[i]!;
    if (c === '\\') {
      const name = /^\\([A-Za-z]+|.)/.exec(tex.slice(i))![1]!;
      const end = i + 1 + name.length;
      const change = COMMAND_DEPTH[name];
      if (change !== undefined) {
        depth += change;
        i = name === 'left' || name === 'right' ? afterDelimiter(tex, end) : end;
        continue;
      }
      if (depth === 0 && (name === 'cdot' || name === 'times') && spaced(i, end)) products.push(i - 1);
      i = end;
      continue;
    }
    if (c === '{' || c === '(' || c === '[') depth++;
    else if (c === '}' || c === ')' || c === ']') depth--;
    else if (depth === 0 && (c === '+' || c === '-') && spaced(i, i + 1)) sums.push(i - 1);
    i++;
  }
  return { sums, products };
}

/**
 * Cuts at the given points, greedily: each piece runs to the last point at which it still fits.
 * A piece that does not fit even up to the next point is cut there anyway.
 */
function cutGreedily(tex: string, points: readonly number[], first: number, rest: number): string[] {
  const ends = [...points, tex.length];
  const pieces: string[] = [];
  let start = 0;
  let limit = first;
  while (start < tex.length) {
    const candidates = ends.filter((p) => p > start);
    let cut = candidates[0]!;
    for (const p of candidates) {
      if (texWidth(tex.slice(start, p)) > limit) break;
      cut = p;
    }
    pieces.push(tex.slice(start, cut));
    start = cut + 1;
    limit = rest;
  }
  return pieces;
}

/**
 * The line in pieces: the first at most `first` em wide, the others at most `rest` em, where the
 * line's structure allows it.
 * @example breakLine('a + b + c', 3, 3) // ['a + b', '+ c']
 */
export function breakLine(tex: string, first: number, rest: number): string[] {
  if (texWidth(tex) <= first) return [tex];
  const bySums = cutGreedily(tex, breakPoints(tex).sums, first, rest);
  return bySums.flatMap((piece, k) => {
    const limit = k === 0 ? first : rest;
    if (texWidth(piece) <= limit) return [piece];
    return cutGreedily(piece, breakPoints(piece).products, limit, rest);
  });
}
