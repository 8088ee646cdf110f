// A long line of working (a product of five quaternions has lines of 10 KB of LaTeX, 15,000 nodes)
// costs the browser hundreds of milliseconds to typeset and lay out in one go, and one element is
// laid out in one frame. So such a line is cut into pieces that each are a formula of their own,
// typeset and laid out one after the other: the way one writes a long sum by hand, on several rows.
//
// A cut goes before a binary + or − (the next piece starts with the operator), or at a row break of
// a one-column matrix (a vector of components, the row break written as a comma). It may fall inside groups that can be closed and
// reopened without changing what the line says: a highlight (\htmlClass), \left … \right (closed
// with \right. and reopened with \left.), a one-column matrix. Plain parentheses need no closing in
// LaTeX. Never inside any other braces (a fraction, a script) or environment (a matrix with
// columns): those stay whole.
//
// It lives with the engine because the worker cuts the lines of its answers (written-output.ts),
// so that the page's thread only typesets them; the page cuts what it writes itself.
import { countTerms, exceedsTypesetLimit } from '../../render/output-limits';

/** Longest piece, in characters of LaTeX, where the line allows a cut (about 10 ms of KaTeX). */
export const PIECE_LATEX = 1200;

/**
 * Lines up to this long stay whole (the paper's longest line has 1.3 KB): a keystroke in a small
 * derivation then puts in no more formulas, nor more boxes to lay out, than before.
 */
export const WHOLE_LATEX = 2 * PIECE_LATEX;

/** A group open at a cut: how to close it at the end of a piece and reopen it in the next one. */
interface OpenGroup {
  /** false: a cut inside would change the formula (a fraction's braces, a matrix with columns). */
  readonly splittable: boolean;
  readonly reopen: string;
  readonly close: string;
}

interface Cut {
  /** Where the piece before ends. */
  readonly end: number;
  /** Where the piece after starts. */
  readonly next: number;
  /** The groups open there, outermost first. */
  readonly open: readonly OpenGroup[];
  /** Before an operator: the next piece starts with it (binary, after an empty `{}`). */
  readonly operator: boolean;
  /** A row of a vector ends here: always cut. */
  readonly forced: boolean;
}

const BLOCKING: OpenGroup = { splittable: false, reopen: '', close: '' };
/** A vector written as its rows (see `cuts`): its parentheses are plain, nothing to reopen. */
const ROWS: OpenGroup = { splittable: true, reopen: '', close: '' };

/** The index after the `}` that closes the `{` at `open`. */
function matchingBrace(tex: string, open: number): number {
  let depth = 0;
  for (let i = open; i < tex.length; i++) {
    if (tex[i] === '\\') i++;
    else if (tex[i] === '{') depth++;
    else if (tex[i] === '}' && --depth === 0) return i + 1;
  }
  return tex.length;
}

/** The name of the command at `at` (a backslash): letters, or the one character after it. */
function commandAt(tex: string, at: number): string {
  COMMAND.lastIndex = at + 1;
  return COMMAND.exec(tex)?.[0] ?? '';
}
const COMMAND = /[A-Za-z]+|./y;

/** Skips the delimiter after \left or \right: one character or one command. */
function afterDelimiter(tex: string, i: number): number {
  let j = i;
  while (tex[j] === ' ') j++;
  return tex[j] === '\\' ? j + 1 + commandAt(tex, j).length : j + 1;
}

/** The index of the `\end{pmatrix}` that closes the one whose body starts at `body` (-1: none). */
function matrixEnd(tex: string, body: number): number {
  const env = /\\(begin|end)\{pmatrix\}/g;
  env.lastIndex = body;
  let depth = 1;
  for (let m = env.exec(tex); m; m = env.exec(tex)) {
    depth += m[1] === 'begin' ? 1 : -1;
    if (depth === 0) return m.index;
  }
  return -1;
}

const BEGIN = '\\begin{pmatrix}';
const END = '\\end{pmatrix}';

/** The state of one scan of a line by {@link cuts}. */
interface Scan {
  readonly tex: string;
  readonly most: number;
  readonly found: Cut[];
  /** position → how many characters to replace there, and by what */
  readonly instead: Map<number, { readonly length: number; readonly text: string }>;
  readonly open: OpenGroup[];
}

const splittable = (open: readonly OpenGroup[]) => open.every((group) => group.splittable);

function sameGroups(a: readonly OpenGroup[], b: readonly OpenGroup[]): boolean {
  if (a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) if (a[k] !== b[k]) return false;
  return true;
}

/** Reads the command at `i` (a backslash) into `scan`; returns the index after what it takes. */
function command(scan: Scan, i: number): number {
  const { tex, found, instead, open } = scan;
  const name = commandAt(tex, i);
  let end = i + 1 + name.length;
  if (name === '\\' && open.at(-1) === ROWS) {
    // The rows are pieces now: a comma, not the row break, ends a component.
    instead.set(i, { length: end - i, text: ',' });
    found.push({ end, next: end, open: [...open], operator: false, forced: true });
  } else if (name === 'left') {
    end = afterDelimiter(tex, end);
    open.push({ splittable: true, reopen: '\\left.', close: '\\right.' });
  } else if (name === 'right') {
    end = afterDelimiter(tex, end);
    open.pop();
  } else if (name === 'htmlClass' && tex[end] === '{') {
    const content = matchingBrace(tex, end);
    if (tex[content] === '{') {
      open.push({ splittable: true, reopen: `${tex.slice(i, content)}{`, close: '}' });
      end = content + 1;
    }
  } else if (tex.startsWith(BEGIN, i)) {
    end = i + BEGIN.length;
    const close = matrixEnd(tex, end);
    const body = close < 0 ? '' : tex.slice(end, close);
    const rows = splittable(open) && close - i > scan.most && !body.includes('&') && !body.includes(BEGIN);
    if (rows) instead.set(i, { length: BEGIN.length, text: '(' });
    open.push(rows ? ROWS : BLOCKING);
  } else if (tex.startsWith(END, i) && open.at(-1) === ROWS) {
    instead.set(i, { length: END.length, text: ')' });
    end = i + END.length;
    open.pop();
  } else if (name === 'begin' || name === 'end') {
    end = matchingBrace(tex, end);
    if (name === 'begin') open.push(BLOCKING);
    else open.pop();
  }
  return end;
}

/**
 * Every place where `tex` may be cut, in order, and the text to put instead of some of it: a
 * vector (a one-column pmatrix) longer than a piece is written as its rows in parentheses, each row
 * starting a piece (the trimmed KaTeX has no bare matrix that could be closed and reopened; and
 * the rows, plain math now, wrap in the column).
 */
function cuts(tex: string, most: number) {
  const scan: Scan = { tex, most, found: [], instead: new Map(), open: [] };
  const { found, instead, open } = scan;
  // Only these one-character tokens matter; a regex finds the next one natively, which matters
  // most when this code is cold (a long line is cut once, right after the worker's answer). Cuts
  // in the same groups share one copy of them: a long sum has thousands of cuts.
  const token = /\\|[{}]|(?<= )[+-](?= )/g;
  let groups: readonly OpenGroup[] = [];
  while (token.test(tex)) {
    const i = token.lastIndex - 1;
    const c = tex[i];
    if (c === '\\') token.lastIndex = command(scan, i);
    else if (c === '{') open.push(BLOCKING);
    else if (c === '}') open.pop();
    else if (i > 1 && splittable(open)) {
      if (!sameGroups(groups, open)) groups = [...open];
      found.push({ end: i - 1, next: i - 1, open: groups, operator: true, forced: false });
    }
  }
  /** `tex` from `from` to `to`, with the replacements. */
  const text = (from: number, to: number) => {
    let out = '';
    let at = from;
    for (const [where, { length, text }] of instead) {
      if (where < from || where >= to) continue;
      out += tex.slice(at, where) + text;
      at = where + length;
    }
    return out + tex.slice(at, to);
  };
  return { found, text };
}

/**
 * `tex` cut into pieces of at most `most` characters where it allows, each a formula of its own
 * (its groups closed, the next piece reopening them); `[tex]` when it is short.
 * @example splitLine('(a + b + c)', 6) → ['(a + b', '{} + c)']
 */
export function splitLine(tex: string, most = PIECE_LATEX): string[] {
  if (tex.length <= most) return [tex];
  const { found, text } = cuts(tex, most);
  const pieces: string[] = [];
  let from: Cut | undefined;
  let at = 0;
  for (;;) {
    const start = from?.next ?? 0;
    while (at < found.length && found[at]!.end <= start && !found[at]!.forced) at++;
    // The last cut that keeps the piece within bounds (a row's end at the latest), else the first.
    let pick = at < found.length ? at : -1;
    const within = (k: number) => found[k]!.end - start <= most || tex.length - start <= most;
    while (pick >= 0 && !found[pick]!.forced && pick + 1 < found.length && within(pick + 1)) pick++;
    const cut = pick < 0 || (!found[pick]!.forced && tex.length - start <= most) ? undefined : found[pick];
    at = pick + 1;
    const reopen = from ? from.open.map((group) => group.reopen).join('') + (from.operator ? '{}' : '') : '';
    const close = cut
      ? [...cut.open]
          .reverse()
          .map((group) => group.close)
          .join('')
      : '';
    pieces.push(`${reopen}${text(start, cut?.end ?? tex.length)}${close}`);
    if (!cut) return pieces;
    from = cut;
  }
}

/** The formulas to typeset for `tex`: itself up to WHOLE_LATEX, else its pieces. */
export function piecesOf(tex: string): string[] {
  return tex.length <= WHOLE_LATEX ? [tex] : splitLine(tex);
}

/**
 * What a line of working is typeset as: its formulas (inline, with \displaystyle: KaTeX breaks
 * inline math after a top-level + and =, so the 16 products of a distribution wrap), or for a line
 * beyond the typesetting limit, shown collapsed, the number of terms its caption tells.
 */
export type LineFormulas = readonly string[] | { readonly collapsed: number };

export function lineFormulas(line: string): LineFormulas {
  const latex = `\\displaystyle ${line}`;
  if (exceedsTypesetLimit(latex)) return { collapsed: countTerms(latex) };
  return piecesOf(line).map((piece) => `\\displaystyle ${piece}`);
}

/** The formulas a result (display math) is typeset as: `[latex]` when it is beyond the limit. */
export function resultFormulas(latex: string): string[] {
  return exceedsTypesetLimit(latex) ? [latex] : piecesOf(latex);
}
