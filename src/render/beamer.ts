/**
 * Derivations for Beamer slides: an `align*` block to paste into a frame (the calculator's Copy
 * LaTeX), whole frames, one per stage of the derivation, or a complete document. In frames every
 * row of working is revealed on its own overlay with `\onslide<n->` in each of its cells (Beamer
 * cannot `\pause` inside an align*), its explanation under it. Long rows are broken before a `+`
 * or `−` with aligned continuation lines, and a stage too tall for one slide goes on over the next
 * frame. Marks are never exported as \htmlClass (that is KaTeX-only). Needs amsmath.
 */
import type { Bilingual } from '../i18n/lang';
import type { Derivation } from '../symbolic';
import type { DerivationCells, DerivationLatexOptions } from './latex';
import { derivationCells } from './latex';
import { latexText } from './latex-text';
import { breakLine } from './line-break';
import { SMALLER_SIZES, texExtent, texWidth } from './tex-measure';

export type Aspect = '169' | '43';

export interface BeamerOptions extends DerivationLatexOptions {
  /** 'align': one align* block; 'frames': \begin{frame} … \end{frame} per stage, row by row */
  readonly layout?: 'align' | 'frames';
  /** the slides' aspect ratio; without it, lines fit both a 4:3 and a 16:9 slide */
  readonly aspect?: Aspect;
}

/**
 * Room for the math on a Beamer slide at the default 11pt: the text width (paper width less the
 * two 1 cm margins) in em, kept short by SAFETY for the estimate's error, and the height in pt
 * below a one-line frame title (pdflatex overfills a frame at about 182pt on 16:9 and 200pt on
 * 4:3; these keep 10pt of that for the estimate's error).
 */
interface Slide {
  readonly width: number;
  readonly height: number;
  /** the frame title's line in pt (the paper width less 0.3 cm on each side) */
  readonly titleWidth: number;
}

const FONT_PT = 11;
/** the share of the text width the math may take: room for the estimate's error */
const SAFETY = 0.95;
const SLIDES: Readonly<Record<Aspect, Slide>> = {
  // 160 mm × 90 mm
  '169': { width: (SAFETY * (453.54 - 56.69)) / FONT_PT, height: 172, titleWidth: 453.54 - 17 },
  // 128 mm × 96 mm
  '43': { width: (SAFETY * (362.84 - 56.69)) / FONT_PT, height: 188, titleWidth: 362.84 - 17 },
};
const ANY_SLIDE: Slide = { ...SLIDES['43'], height: SLIDES['169'].height };

/** The room below a frame title that may take more than one line (\Large: 14.4pt, 17pt lines). */
function roomBelow(title: string, slide: Slide): number {
  const lines = Math.ceil((title.length * 7.4) / slide.titleWidth);
  return slide.height - (lines - 1) * 17;
}

/** A left side wider than this share of the line goes on a line of its own. */
const LEFT_SHARE = 0.25;

const CONTINUED: Bilingual = { de: 'Forts.', en: 'cont.' };

type LineCells = Extract<DerivationCells, { kind: 'line' }>;

/** One line of the align*: the cell left of the alignment point and the one right of it. */
interface Line {
  readonly left: string;
  readonly right: string;
}

/** The lines of one row: its math broken to fit, and its explanation. */
interface Block {
  readonly lines: readonly Line[];
  readonly explanation: string;
}

/**
 * A sum broken into right cells: the first starts with `lead`, the others with `contLead` and
 * their operator (`{}` makes that a binary operator).
 */
function brokenCells(tex: string, lead: string, contLead: string, first: number, rest: number): string[] {
  const firstRoom = first - texWidth(lead);
  const restRoom = rest - texWidth(contLead);
  const pieces = breakLine(tex, firstRoom, restRoom);
  return pieces.map((p, k) =>
    k === 0 ? lead + shrink(p, firstRoom) : contLead + shrink(`{}${p}`, restRoom),
  );
}

/**
 * A piece that no break makes narrow enough (a wide matrix, a bracket [s, v]) is set in a smaller
 * size: the largest that fits, at the least \scriptsize.
 */
function shrink(piece: string, room: number): string {
  const width = texWidth(piece);
  if (width <= room) return piece;
  const size =
    SMALLER_SIZES.find((z) => width * z.factor <= room) ?? SMALLER_SIZES[SMALLER_SIZES.length - 1]!;
  return `\\text{${size.command}$\\displaystyle ${piece}$}`;
}

const isShort = (tex: string, slide: Slide): boolean => texWidth(tex) <= LEFT_SHARE * slide.width;

/** What the row puts into the column left of the alignment point, if anything. */
function leftCell(row: LineCells, slide: Slide): string | null {
  if (row.op === null) return isShort(row.right, slide) ? row.right : null;
  return row.left !== null && isShort(row.left, slide) ? row.left : null;
}

/**
 * The row's lines, with `leftWidth` em before the alignment point: `left = right`, a long right
 * side continued under its first term; a long left side or a long lone expression starts at the
 * alignment point and the right side follows it, indented.
 */
function rowLines(row: LineCells, leftWidth: number, slide: Slide): Line[] {
  const room = slide.width - leftWidth;
  const inRight = (cells: string[]): Line[] => cells.map((right) => ({ left: '', right }));
  const left = leftCell(row, slide);
  if (row.op === null) {
    if (left !== null) return [{ left, right: '' }];
    return inRight(brokenCells(row.right, '', '\\quad ', room, room));
  }
  const op = `{}${row.op} `;
  if (row.left === null || left !== null) {
    const [first, ...rest] = brokenCells(row.right, op, '\\quad ', room, room);
    return [{ left: left ?? '', right: first! }, ...inRight(rest)];
  }
  return inRight([
    ...brokenCells(row.left, '', '\\quad ', room, room),
    ...brokenCells(row.right, `\\quad ${op}`, '\\qquad ', room, room),
  ]);
}

/**
 * Estimated height in pt: the lines (at least a baseline apart, plus \jot) and the explanation,
 * set in a line `explanationWidth` pt wide.
 */
function blockHeight(block: Block, explanationWidth: number): number {
  const math = block.lines.reduce((h, l) => {
    const em = Math.max(texExtent(l.left).height, texExtent(l.right).height);
    return h + Math.max(13.6, em * FONT_PT + 2) + 3;
  }, 0);
  if (block.explanation === '') return math;
  // \small: 10pt on 12pt lines, about 5.2pt a character; the two display skips around it
  const lines = Math.ceil((block.explanation.length * 5.2) / explanationWidth);
  return math + lines * 12 + 8;
}

/** A frame's rows laid out, with the indent of its explanations and its estimated height in pt. */
interface FrameLayout {
  readonly blocks: readonly Block[];
  readonly indent: number;
  readonly height: number;
}

/**
 * The rows aligned after the widest short left side. align* centres the block of math, so the
 * explanations start where the block does: under the math, not at the slide's edge.
 */
function layOut(rows: readonly LineCells[], slide: Slide): FrameLayout {
  const leftWidth = leftColumnWidth(rows, slide);
  const laidOut = blocks(rows, leftWidth, slide);
  const rightWidth = Math.max(0, ...laidOut.flatMap((b) => b.lines.map((l) => texWidth(l.right))));
  const text = slide.width / SAFETY;
  const indent = (Math.max(0, text - leftWidth - rightWidth) / 2) * FONT_PT;
  const explanationWidth = text * FONT_PT - indent;
  const height = laidOut.reduce((h, b) => h + blockHeight(b, explanationWidth), 0);
  return { blocks: laidOut, indent, height };
}

/** The stage's rows in frames, each with as many rows as fit below its title (at least one). */
function splitByHeight(rows: readonly LineCells[], slide: Slide, room: number): FrameLayout[] {
  const frames: FrameLayout[] = [];
  let start = 0;
  while (start < rows.length) {
    const part = (end: number): LineCells[] => withSubject(rows.slice(start, end), rows.slice(0, start));
    let end = start + 1;
    while (end < rows.length && layOut(part(end + 1), slide).height <= room) end++;
    frames.push(layOut(part(end), slide));
    start = end;
  }
  return frames;
}

/**
 * A frame that goes on with `= …` repeats the left side the chain of equations is about
 * (`q · q' = …`), so that its first line says what it is equal to.
 */
function withSubject(part: readonly LineCells[], before: readonly LineCells[]): LineCells[] {
  const [first, ...rest] = part;
  if (first === undefined || first.left !== null || first.op === null) return [...part];
  const subject = [...before].reverse().find((r) => r.left !== null)?.left ?? null;
  return [{ ...first, left: subject }, ...rest];
}

/** A stage: its heading (none before the first) and its rows. */
interface Stage {
  readonly heading: string | null;
  readonly rows: LineCells[];
}

function stages(cells: readonly DerivationCells[]): Stage[] {
  const out: Stage[] = [];
  for (const c of cells) {
    if (c.kind === 'stage') out.push({ heading: c.heading, rows: [] });
    else if (out.length === 0) out.push({ heading: null, rows: [c] });
    else out[out.length - 1]!.rows.push(c);
  }
  return out.filter((s) => s.rows.length > 0);
}

/** The alignment point: after the widest left side that stays in the left column. */
function leftColumnWidth(rows: readonly LineCells[], slide: Slide): number {
  return Math.max(0, ...rows.map((r) => texWidth(leftCell(r, slide) ?? '')));
}

function blocks(rows: readonly LineCells[], leftWidth: number, slide: Slide): Block[] {
  return rows.map((r) => ({ lines: rowLines(r, leftWidth, slide), explanation: r.explanation }));
}

const onslide = (n: number, tex: string): string => (tex === '' ? '' : `\\onslide<${n}->{${tex}}`);

/** A frame's align*: block n appears on overlay n, its lines and its explanation. */
function frameBody(frame: FrameLayout): string {
  const indent = frame.indent >= 1 ? `\\leftskip=${frame.indent.toFixed(1)}pt` : '';
  const rows = frame.blocks.flatMap((b, i) => {
    const n = i + 1;
    const lines = b.lines.map((l) => `${onslide(n, l.left)} &${onslide(n, l.right)} \\\\`);
    if (b.explanation === '') return lines;
    const explanation = onslide(n, latexText(b.explanation));
    return [...lines, `\\intertext{\\small\\color{black!70}${indent}${explanation}}`];
  });
  // without an explanation after it, the last line must not end in \\ (an empty line would follow)
  const last = rows.length - 1;
  rows[last] = rows[last]!.replace(/ \\\\$/, '');
  // tighter than a display's usual skips: an explanation is a caption, not a paragraph
  const skips = '\\setlength{\\abovedisplayskip}{4pt}\\setlength{\\belowdisplayskip}{4pt}';
  return `${skips}\n\\begin{align*}\n${rows.join('\n')}\n\\end{align*}`;
}

function frames(der: Derivation, opts: Partial<BeamerOptions>): string {
  const lang = opts.lang ?? 'en';
  const slide = opts.aspect === undefined ? ANY_SLIDE : SLIDES[opts.aspect];
  const title = latexText(der.title[lang]);
  return stages(derivationCells(der, { ...opts, marks: 'none' }))
    .flatMap((s) => {
      const stageTitle = s.heading === null ? title : `${title}: ${s.heading}`;
      const continued = `${stageTitle} (${CONTINUED[lang]})`;
      // the longer title of a continuation frame for all, so that the first does not take more
      return splitByHeight(s.rows, slide, roomBelow(continued, slide)).map((frame, i) => {
        const frameTitle = i === 0 ? stageTitle : continued;
        return `\\begin{frame}{${frameTitle}}\n${frameBody(frame)}\n\\end{frame}`;
      });
    })
    .join('\n\n');
}

/** The whole derivation in one align*, stage headings as rows, every line broken to fit a slide. */
function alignBlock(der: Derivation, opts: Partial<BeamerOptions>): string {
  const slide = opts.aspect === undefined ? ANY_SLIDE : SLIDES[opts.aspect];
  const cells = derivationCells(der, { ...opts, marks: 'none' });
  const leftWidth = leftColumnWidth(
    cells.filter((c) => c.kind === 'line'),
    slide,
  );
  const rows = cells.flatMap((c) => {
    if (c.kind === 'stage') return [`& \\text{\\textbf{${c.heading}}}`];
    return rowLines(c, leftWidth, slide).map((l) => `${l.left} &${l.right}`.trimStart());
  });
  return `\\begin{align*}\n${rows.join(' \\\\\n')}\n\\end{align*}`;
}

/**
 * @example derivationToBeamer(der, { lang: 'de', layout: 'frames' }) // '\\begin{frame}{…}\n…'
 */
export function derivationToBeamer(der: Derivation, opts: Partial<BeamerOptions> = {}): string {
  return (opts.layout ?? 'align') === 'align' ? alignBlock(der, opts) : frames(der, opts);
}

/**
 * A complete document around frames: Beamer with the packages they need, Latin Modern in T1 (so a
 * PDF reader finds ä and ß as letters), no navigation symbols (they are no use on a projector).
 */
export function beamerDocument(body: string, aspect: Aspect = '169'): string {
  return [
    `\\documentclass[aspectratio=${aspect}]{beamer}`,
    '\\usepackage[utf8]{inputenc}',
    '\\usepackage[T1]{fontenc}',
    '\\usepackage{lmodern}',
    '\\usepackage{amsmath}',
    '\\setbeamertemplate{navigation symbols}{}',
    '\\begin{document}',
    '',
    body,
    '',
    '\\end{document}',
  ].join('\n');
}
