/**
 * How wide and how tall the LaTeX math our renderers write will be when pdflatex typesets it in a
 * display (align*), estimated in em of the math font, without running TeX. The glyph widths are
 * those of Beamer's default sans-serif math (Latin Modern Sans, 11pt), rounded up a little; the
 * spacing is TeX's (a binary + is its glyph plus two medium spaces, = two thick spaces). The
 * estimate only has to be good enough to choose line breaks and frame breaks: the Beamer test
 * compiles the output and measures the PDF.
 */

export interface Extent {
  /** width in em */
  readonly width: number;
  /** height plus depth in em */
  readonly height: number;
}

/** Display style (align* cells), text style (matrix cells) or a script, with its size. */
interface Style {
  readonly scale: number;
  readonly display: boolean;
}

const DISPLAY: Style = { scale: 1, display: true };
const inText = (s: Style): Style => ({ scale: s.scale, display: false });
const inScript = (s: Style): Style => ({ scale: Math.max(0.5, s.scale * 0.7), display: false });

const NARROW = new Set('ijlt');
/** Text sizes of Beamer at 11pt, relative to the normal size (10.95pt). */
export const SMALLER_SIZES: readonly { readonly command: string; readonly factor: number }[] = [
  { command: '\\small', factor: 10 / 10.95 },
  { command: '\\footnotesize', factor: 9 / 10.95 },
  { command: '\\scriptsize', factor: 8 / 10.95 },
];
/** Math set smaller with `\text{\small$\displaystyle …$}` (what shrink() in beamer.ts writes). */
const SHRUNK = /^\\(small|footnotesize|scriptsize)\$\\displaystyle (.*)\$$/s;
const WIDE = new Set('mwMW');
/** One line of math: the height of a letter with ascender and descender. */
const LINE = 1;

const COMMAND_WIDTH: Readonly<Record<string, number>> = {
  cdot: 0.72,
  times: 1.22,
  pm: 1.22,
  neq: 1.34,
  approx: 1.34,
  circ: 0.5,
  lVert: 0.5,
  rVert: 0.5,
  Vert: 0.5,
  quad: 1,
  qquad: 2,
  ',': 0.17,
  ':': 0.22,
  ';': 0.28,
  '!': -0.17,
  ' ': 0.33,
  infty: 1,
  prime: 0.3,
};

/** Functions with their own upright name and a thin space after it. */
const OPERATORS = new Set(['cos', 'sin', 'tan', 'exp', 'log', 'ln', 'det']);

function charWidth(c: string, binary: boolean): number {
  if (/[0-9]/.test(c)) return 0.5;
  if (/[A-Z]/.test(c)) return WIDE.has(c) ? 0.9 : 0.72;
  if (/[a-z]/.test(c)) return NARROW.has(c) ? 0.35 : WIDE.has(c) ? 0.8 : 0.52;
  if (c === '+' || c === '-') return binary ? 1.22 : 0.78;
  if (c === '=' || c === '<' || c === '>') return binary ? 1.34 : 0.78;
  if ('()[]'.includes(c)) return 0.39;
  if (c === ',') return 0.45;
  if (c === "'") return 0.3;
  if (c === '.' || c === '|') return 0.28;
  if (c === ' ' || c === '&') return 0;
  return 0.5;
}

class Measurer {
  private pos = 0;
  constructor(private readonly tex: string) {}

  /** Items until the end, a closing brace, `\right`, `\end`, `&` or `\\` (not consumed). */
  list(style: Style): Extent {
    let width = 0;
    let height = 0;
    while (this.pos < this.tex.length && !this.atStop()) {
      const e = this.item(style);
      width += e.width;
      height = Math.max(height, e.height);
    }
    return { width, height };
  }

  private atStop(): boolean {
    const rest = this.tex.slice(this.pos);
    return /^(\}|&|\\\\|\\right(?![A-Za-z])|\\end(?![A-Za-z]))/.test(rest);
  }

  private item(style: Style): Extent {
    const c = this.tex[this.pos]!;
    if (c === '{') return this.group(style);
    if (c === '\\') return this.command(style);
    this.pos++;
    if (c === '^' || c === '_') {
      const script = this.argument(inScript(style));
      return { width: script.width + 0.05 * style.scale, height: LINE * style.scale + script.height * 0.5 };
    }
    if (c === ' ') return { width: 0, height: 0 };
    // our renderers write a binary operator with spaces around it and a sign without; scripts
    // have no spaces around operators
    const binary = style.scale === 1 && this.tex[this.pos] === ' ';
    return { width: charWidth(c, binary) * style.scale, height: LINE * style.scale };
  }

  private group(style: Style): Extent {
    this.pos++; // {
    const e = this.list(style);
    if (this.tex[this.pos] === '}') this.pos++;
    return e;
  }

  /** A command's argument: a group, a command or one character. */
  private argument(style: Style): Extent {
    while (this.tex[this.pos] === ' ') this.pos++;
    return this.item(style);
  }

  private rawArgument(): string {
    while (this.tex[this.pos] === ' ') this.pos++;
    if (this.tex[this.pos] !== '{') return this.tex[this.pos++] ?? '';
    let depth = 0;
    const start = this.pos;
    do {
      const ch = this.tex[this.pos++];
      if (ch === '{') depth++;
      else if (ch === '}') depth--;
    } while (depth > 0 && this.pos < this.tex.length);
    return this.tex.slice(start + 1, this.pos - 1);
  }

  private commandName(): string {
    this.pos++; // backslash
    const m = /^[A-Za-z]+/.exec(this.tex.slice(this.pos));
    const name = m ? m[0] : (this.tex[this.pos] ?? '');
    this.pos += name.length;
    return name;
  }

  private command(style: Style): Extent {
    const name = this.commandName();
    const s = style.scale;
    switch (name) {
      case 'frac': {
        const part = style.display ? inText(style) : inScript(style);
        const num = this.argument(part);
        const den = this.argument(part);
        return {
          width: Math.max(num.width, den.width) + 0.24 * s,
          height: num.height + den.height + 0.4 * s,
        };
      }
      case 'sqrt': {
        const arg = this.argument(style);
        return { width: arg.width + 0.85 * s, height: arg.height + 0.25 * s };
      }
      case 'left':
        return this.delimited(style);
      case 'begin':
        return this.environment(style);
      case 'text': {
        const text = this.rawArgument();
        const shrunk = SHRUNK.exec(text);
        if (shrunk === null) return { width: text.length * 0.5 * s, height: LINE * s };
        const factor = SMALLER_SIZES.find((z) => z.command === `\\${shrunk[1]}`)!.factor;
        const e = texExtent(shrunk[2]!);
        return { width: e.width * factor * s, height: e.height * factor * s };
      }
      case 'textbf':
      case 'mathrm':
        return { width: this.rawArgument().length * 0.5 * s, height: LINE * s };
      case 'operatorname':
        return { width: (this.rawArgument().length * 0.5 + 0.17) * s, height: LINE * s };
      default:
        if (OPERATORS.has(name)) return { width: (name.length * 0.5 + 0.17) * s, height: LINE * s };
        return { width: (COMMAND_WIDTH[name] ?? 0.6) * s, height: LINE * s };
    }
  }

  /** `\left( … \right)`: the content and two delimiters that grow with it. */
  private delimited(style: Style): Extent {
    this.delimiter();
    const inner = this.list(style);
    if (this.tex.startsWith('\\right', this.pos)) {
      this.pos += '\\right'.length;
      this.delimiter();
    }
    const delimiter = (inner.height > 1.5 ? 0.6 : 0.45) * style.scale;
    return { width: inner.width + 2 * delimiter, height: inner.height + 0.2 * style.scale };
  }

  private delimiter(): void {
    while (this.tex[this.pos] === ' ') this.pos++;
    if (this.tex[this.pos] === '\\') this.commandName();
    else this.pos++;
  }

  /** A matrix: columns as wide as their widest cell, rows as tall as their tallest one. */
  private environment(style: Style): Extent {
    const name = this.rawArgument();
    const cell = inText(style);
    const columns: number[] = [];
    let height = 0;
    let rowHeight = 0;
    let column = 0;
    for (;;) {
      const e = this.list(cell);
      columns[column] = Math.max(columns[column] ?? 0, e.width);
      rowHeight = Math.max(rowHeight, e.height);
      const rest = this.tex.slice(this.pos);
      if (rest.startsWith('&')) {
        this.pos++;
        column++;
        continue;
      }
      height += Math.max(1.2 * style.scale, rowHeight + 0.2 * style.scale);
      rowHeight = 0;
      column = 0;
      if (rest.startsWith('\\\\')) {
        this.pos += 2;
        continue;
      }
      if (rest.startsWith('\\end')) {
        this.pos += '\\end'.length;
        this.rawArgument();
      } else if (this.pos < this.tex.length) this.pos++; // a stray closing brace
      break;
    }
    const gaps = Math.max(0, columns.length - 1) * 0.9 * style.scale;
    const parens = name === 'pmatrix' ? 1.65 * style.scale : 0;
    const width = columns.reduce((a, b) => a + b, 0) + gaps + parens;
    return { width, height: height + 0.2 * style.scale };
  }
}

/**
 * @example texExtent('\\frac{1}{2} k') // { width: 1.26, height: 2.4 } (roughly)
 */
export function texExtent(tex: string): Extent {
  const m = new Measurer(tex);
  return m.list(DISPLAY);
}

export const texWidth = (tex: string): number => texExtent(tex).width;
