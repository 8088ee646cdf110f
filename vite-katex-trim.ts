// A build plugin for vite.config.ts: KaTeX without what Quaternion Lab's LaTeX can never reach. The
// app typesets only LaTeX of its own making (src/render, src/algebra's printers, the chapter texts of
// src/i18n, src/ui), never LaTeX a person types; so the commands, environments, fonts and SVG paths
// below are a closed set. Everything else goes: its command is then an "undefined control sequence"
// that names this file, as a missing environment, font or path does. tests/build/katex-trim.test.ts
// renders the app's LaTeX with both builds (byte-identical) and fails when src/ starts using a
// command this list lacks.
import { GREEK_NAMES } from './src/algebra/print/latex.ts';
import { parseAst, type Plugin } from 'vite';
import { packKatexMetrics } from './vite-katex-metrics.ts';
import { countOf, replaceExactly } from './vite-exact-edit.ts';

/**
 * The commands (functions and macros) that stay: those of our LaTeX and those KaTeX's definitions of
 * them reach (`\ne` → `\not`, `\mathrlap`, `\html@mathml`, `\@char`; `\,` → `\tmspace`,
 * `\TextOrMath`, `\kern`, `\mskip`; `\quad` → `\hskip`; `\operatorname` → `\@ifstar`,
 * `\operatorname@`).
 */
export const KEPT_COMMANDS: readonly string[] = [
  // structure
  '\\begin',
  '\\end',
  '\\\\',
  '\\left',
  '\\right',
  '\\bigl',
  '\\bigr',
  '\\Bigl',
  '\\Bigr',
  '\\relax',
  '$',
  // fractions, roots, accents
  '\\frac',
  '\\tfrac',
  '\\sqrt',
  '\\hat',
  '\\overline',
  // operators: the trig atoms of src/algebra (TrigFunction), LATEX_OPERATORS of src/render/latex.ts
  '\\cos',
  '\\sin',
  '\\tan',
  '\\arccos',
  '\\exp',
  '\\ln',
  '\\log',
  '\\det',
  '\\sum',
  '\\prod',
  '\\operatorname',
  '\\operatorname@',
  '\\@ifstar',
  '\\@ifnextchar',
  // relations
  '\\ne',
  '\\neq',
  '\\not',
  '\\mathrel',
  '\\mathrlap',
  '\\html@mathml',
  '\\@char',
  '\\char',
  // fonts, text, styles
  '\\mathrm',
  '\\mathbf',
  '\\mathbb',
  '\\text',
  '\\textbf',
  '\\textmd',
  '\\displaystyle',
  // spaces
  '\\,',
  '\\;',
  '\\quad',
  '\\qquad',
  '\\tmspace',
  '\\TextOrMath',
  '\\kern',
  '\\mskip',
  '\\hskip',
  // marks (the one trusted command, src/render/katex-settings.ts)
  '\\htmlClass',
];

/** The environments of our LaTeX: derivations (`aligned`) and vectors, matrices (`pmatrix`). */
export const KEPT_ENVIRONMENTS: readonly string[] = ['aligned', 'pmatrix'];

/**
 * The fonts our LaTeX sets: Main (regular; bold for `\mathbf`, `\textbf`), Math-Italic (letters),
 * AMS (`\mathbb`), Size1–4 (big operators and growing delimiters).
 */
export const KEPT_FONTS: readonly string[] = [
  'Main-Regular',
  'Main-Bold',
  'Math-Italic',
  'AMS-Regular',
  'Size1-Regular',
  'Size2-Regular',
  'Size3-Regular',
  'Size4-Regular',
];

/** The Greek letters src/algebra/print/latex.ts writes (one list: a letter added there is kept here). */
const GREEK = GREEK_NAMES.map((name) => `\\${name}`);

/**
 * The math-mode symbol commands that stay: Greek letters, the operators and relations of
 * src/render (latex.ts, latex-text.ts' MATH table) and the chapter texts, the norm bars, and what
 * KaTeX reaches from them (`\ne` → `\@not`, `\nobreak`; `'` → `\prime`). Raw characters up to
 * U+00FF stay too; text mode stays whole (accents, quotes and dashes for German prose).
 */
export const KEPT_MATH_SYMBOLS: readonly string[] = [
  ...GREEK,
  '\\cdot',
  '\\times',
  '\\div',
  '\\pm',
  '\\circ',
  '\\perp',
  '\\infty',
  '\\surd',
  '\\prime',
  '\\approx',
  '\\le',
  '\\leq',
  '\\geq',
  '\\in',
  '\\@not',
  '\\nobreak',
  '\\to',
  '\\gets',
  '\\Rightarrow',
  '\\mapsto',
  '\\Vert',
  '\\|',
  '\\lVert',
  '\\rVert',
  '\\hat',
  '\\sum',
  '\\prod',
];

const TRIM_NOTE = '(KaTeX is trimmed to the LaTeX Quaternion Lab writes: vite-katex-trim.ts)';

const KATEX_SITE = { trim: 'vite-katex-trim', file: 'katex.mjs', library: 'KaTeX' };

/** One exact edit: `find` must occur `count` times, or KaTeX changed and the build fails. */
const replaceInKatex = (code: string, find: string, replace: string, count = 1) =>
  replaceExactly(code, find, replace, KATEX_SITE, count);

/** A line without a trailing `// comment` (one with no quote in it). */
const withoutComment = (line: string) => line.replace(/\s*\/\/[^"'`]*$/, '').trimEnd();

/** A top-level statement of katex.mjs: its first and last line (inclusive). */
interface Statement {
  readonly first: number;
  readonly last: number;
  readonly text: string;
}

/**
 * The top-level statements whose first line starts with `head` (`defineFunction({`): each ends at the
 * last line ending in `;` before the next line that starts a statement at column 0.
 */
function statements(lines: readonly string[], head: string): Statement[] {
  const found: Statement[] = [];
  lines.forEach((line, first) => {
    if (!line.startsWith(head)) return;
    let next = first + 1;
    while (next < lines.length && !/^[^\s})\]]/.test(lines[next]!)) next++;
    let last = next - 1;
    while (last > first && !withoutComment(lines[last]!).endsWith(';')) last--;
    const text = lines.slice(first, last + 1).join('\n');
    if (!withoutComment(lines[last]!).endsWith(');')) {
      throw new Error(`vite-katex-trim: \`${line.trim()}\` does not end in \`);\`; KaTeX changed`);
    }
    found.push({ first, last, text });
  });
  return found;
}

/** Blank lines in place of a statement, so that KaTeX's source map still holds line by line. */
function blank(lines: string[], { first, last }: Statement): void {
  for (let i = first; i <= last; i++) lines[i] = '';
}

/** `names: [ … ]` of a definition (or `names: someArray`, looked up in the module), and `type`. */
function definitionNames(text: string, code: string): { type: string; names: string[] } {
  const type = /^\s*type: "([^"]+)"/m.exec(text)?.[1];
  const list = /^\s*names: (\[[\s\S]*?\]|\w+),?$/m.exec(text)?.[1];
  if (type === undefined || list === undefined) {
    throw new Error(
      `vite-katex-trim: a definition without \`type\` or \`names\` (${text.slice(0, 60)}); KaTeX changed`,
    );
  }
  const literal = list.startsWith('[')
    ? list
    : new RegExp(`^var ${list} = (\\[[^\\]]*\\]);$`, 'm').exec(code)?.[1];
  if (literal === undefined) throw new Error(`vite-katex-trim: no \`var ${list} = [ … ];\`; KaTeX changed`);
  const names = new Function(`return ${literal};`)() as string[];
  return { type, names };
}

/**
 * A definition none of whose names stays, as `defineFunctionBuilders({ type, htmlBuilder,
 * mathmlBuilder })` (KaTeX's own form for builders without a command): with no name, its handler
 * can never run, and what it alone calls (`\begin{CD}`'s parser, say) goes with it. As many lines as
 * before, so that the lines after it keep their place in KaTeX's source map.
 */
function buildersOnly(text: string): string {
  const statement = parseAst(text).body[0];
  const call = statement?.type === 'ExpressionStatement' ? statement.expression : undefined;
  const object = call?.type === 'CallExpression' ? call.arguments[0] : undefined;
  if (object?.type !== 'ObjectExpression') {
    throw new Error(`vite-katex-trim: \`${text.slice(0, 40)}\` is not a call with an object; KaTeX changed`);
  }
  const kept = object.properties.filter(
    (p) =>
      p.type === 'Property' &&
      p.key.type === 'Identifier' &&
      ['type', 'htmlBuilder', 'mathmlBuilder'].includes(p.key.name),
  );
  const body = kept.map((p) => text.slice(p.start, p.end)).join(', ');
  const builders = `defineFunctionBuilders({ ${body} });`;
  return builders + '\n'.repeat(countOf(text, '\n') - countOf(builders, '\n'));
}

/**
 * `defineFunction({ … })` or `defineEnvironment({ … })` statements: one with kept names stays with
 * those names only (`\cos` of the `\arcsin` … `\tanh` list); one without goes, unless another of its
 * `type` stays (then it keeps its HTML and MathML builders, which may be the ones registered for that
 * type, as {@link buildersOnly}).
 */
function trimDefinitions(
  code: string,
  head: string,
  kept: ReadonlySet<string>,
  least: number,
): { code: string; names: string[] } {
  if (countOf(code, '\nfunction defineFunctionBuilders(') !== 1) {
    throw new Error('vite-katex-trim: no `function defineFunctionBuilders(` in katex.mjs; KaTeX changed');
  }
  const lines = code.split('\n');
  const defs = statements(lines, head).map((s) => ({ ...s, ...definitionNames(s.text, code) }));
  if (defs.length < least) {
    throw new Error(`vite-katex-trim: only ${defs.length} \`${head}\` statements; KaTeX changed`);
  }
  const keptNames = (d: (typeof defs)[number]) => d.names.filter((name) => kept.has(name));
  const keptTypes = new Set(defs.filter((d) => keptNames(d).length > 0).map((d) => d.type));
  for (const def of defs) {
    const names = keptNames(def);
    if (names.length === def.names.length) continue;
    if (!keptTypes.has(def.type)) {
      blank(lines, def);
      continue;
    }
    const narrowed =
      names.length === 0
        ? buildersOnly(def.text)
        : def.text.replace(
            /^(\s*names: )(\[[\s\S]*?\]|\w+)(,?)$/m,
            (_, head: string, list: string, comma: string) =>
              `${head}${JSON.stringify(names)}${comma}${'\n'.repeat(countOf(list, '\n'))}`,
          );
    lines.splice(def.first, def.last - def.first + 1, ...narrowed.split('\n'));
  }
  return { code: lines.join('\n'), names: defs.flatMap((d) => d.names) };
}

/** Every `defineMacro("\\name", …);` at top level whose name is not kept, blanked. */
function trimMacros(code: string, kept: ReadonlySet<string>): { code: string; names: string[] } {
  const lines = code.split('\n');
  const macros = statements(lines, 'defineMacro(');
  if (macros.length < 300) throw new Error(`vite-katex-trim: only ${macros.length} macros; KaTeX changed`);
  const names: string[] = [];
  for (const macro of macros) {
    const name = JSON.parse(/^defineMacro\(("(?:[^"\\]|\\.)*")/.exec(macro.text)?.[1] ?? '""') as string;
    names.push(name);
    if (!kept.has(name)) blank(lines, macro);
  }
  return { code: lines.join('\n'), names };
}

/** `defineSymbol(mode, font, group, "replace", "name"[, true]);` with its parts, or null. */
const SYMBOL =
  /^defineSymbol\((math|text), (main|ams), (\w+), ("(?:[^"\\]|\\.)*"|null), ("(?:[^"\\]|\\.)*"|'(?:[^'\\]|\\.)*')(, true)?\);(?: \/\/.*)?$/;

/**
 * The math-mode `defineSymbol(…)` lines of KaTeX's symbol table whose command is not kept (a raw
 * character up to U+00FF always is), blanked; text-mode lines and the loops that define letters and
 * digits stay.
 */
function trimSymbols(code: string, kept: ReadonlySet<string>): string {
  const mathNames = new Set<string>();
  const lines = code.split('\n').map((line) => {
    const symbol = SYMBOL.exec(line);
    if (!symbol || symbol[1] === 'text') return line;
    const [name, replace] = [symbol[5], symbol[4]].map((literal) => new Function(`return ${literal};`)()) as [
      string,
      string | null,
    ];
    mathNames.add(name);
    // the characters typed as they are: the name, or the replacement that the line also accepts
    const typed = symbol[6] && replace !== null ? [name, replace] : [name];
    const raw = typed.some((t) => !t.startsWith('\\') && [...t].every((c) => c.codePointAt(0)! <= 0xff));
    return raw || kept.has(name) ? line : '';
  });
  if (mathNames.size < 400) {
    throw new Error(`vite-katex-trim: only ${mathNames.size} math \`defineSymbol(…)\` lines; KaTeX changed`);
  }
  const missing = [...kept].filter((name) => !mathNames.has(name));
  if (missing.length > 0) {
    throw new Error(
      `vite-katex-trim: KaTeX has no math symbol ${missing.join(', ')} any more; KaTeX changed`,
    );
  }
  return lines.join('\n');
}

/**
 * KaTeX's table of accented letters (`"ä": "a\u0308"`, decomposed into accent and base) down to
 * Latin-1, the accented letters of German and of the text latexText lets through (src/render).
 */
function trimAccentedLetters(code: string): string {
  const head = '\nvar unicodeSymbols = {\n';
  if (countOf(code, head) !== 1) {
    throw new Error('vite-katex-trim: expected one `var unicodeSymbols = {`; KaTeX changed');
  }
  const start = code.indexOf(head) + head.length;
  const end = code.indexOf('\n};\n', start);
  const entries = code.slice(start, end).split('\n');
  const trimmed = entries.map((line) => {
    const key = /^ {2}"(.)": "[^"]+",?$/u.exec(line)?.[1];
    if (key === undefined)
      throw new Error(`vite-katex-trim: unexpected unicodeSymbols line \`${line}\`; KaTeX changed`);
    return key.codePointAt(0)! <= 0xff ? line : '';
  });
  if (trimmed.filter((line) => line !== '').length < 50) {
    throw new Error('vite-katex-trim: fewer than 50 Latin-1 letters in unicodeSymbols; KaTeX changed');
  }
  return code.slice(0, start) + trimmed.join('\n') + code.slice(end);
}

/**
 * The SVG paths of stretchy arrows, braces, wide accents and `\vec` (`var path = { … };`): none of
 * our LaTeX draws one (`\sqrt` and growing delimiters build their paths in code). A PathNode that
 * asks for one after all throws.
 */
function trimPaths(code: string): string {
  const head = '\nvar path = {\n';
  if (countOf(code, head) !== 1)
    throw new Error('vite-katex-trim: expected one `var path = {`; KaTeX changed');
  const start = code.indexOf(head) + head.length - 2;
  const end = code.indexOf('\n};\n', start) + 2;
  const stub = `{}; function trimmedPath(name) { throw new Error("KaTeX: the SVG path " + name + " is trimmed ${TRIM_NOTE}"); }`;
  const withStub =
    code.slice(0, start) + stub + '\n'.repeat(countOf(code.slice(start, end), '\n')) + code.slice(end);
  return replaceInKatex(withStub, 'path[this.pathName]', 'trimmedPath(this.pathName)', 2);
}

/**
 * No command that stays draws a stretchy accent or brace (`\widehat`, `\overbrace`: an SVG drawn
 * to the width of what it covers): `\hat` never stretches, and no kept command makes a brace. Where
 * the accent and the sub- and superscript builders would draw one, a stub throws; the SVG and
 * MathML builders, their tables and the brace builders go with the calls. Runs after
 * {@link trimDefinitions}, which leaves one call of each.
 */
function trimStretchy(code: string): string {
  const stub = `function trimmedStretchy() { throw new Error("KaTeX: stretchy accents and braces are trimmed ${TRIM_NOTE}"); }`;
  const edits: [string, string][] = [
    ['var wideAccentLabels = new Set(["widehat", "widecheck", "widetilde", "utilde"]);', stub],
    ['accentBody = stretchySvg(group, options);', 'accentBody = trimmedStretchy();'],
    ['group.isStretchy ? stretchyMathML(group.label) :', 'group.isStretchy ? trimmedStretchy() :'],
    [
      'return isSup === base.isOver ? htmlBuilder$3 : null;',
      'return isSup === base.isOver ? trimmedStretchy() : null;',
    ],
  ];
  return edits.reduce((text, [find, replace]) => replaceInKatex(text, find, replace), code);
}

/** A help-text property of KaTeX's settings schema, on one line of its own. */
const SETTINGS_HELP =
  /^ {4}(?:description|cli|cliDescription|cliDefault|cliProcessor): (?:"(?:[^"\\]|\\.)*"(?: \+ "(?:[^"\\]|\\.)*")*|false|\[\]|parseFloat|parseInt|[^\n{]*=>[^\n{]*),?$/;

/**
 * SETTINGS_SCHEMA without the help texts and flags of KaTeX's command-line tool (`description`,
 * `cli…`): the settings read only `type`, `default` and `processor`.
 */
function trimSettingsHelp(code: string): string {
  const head = '\nvar SETTINGS_SCHEMA = {\n';
  if (countOf(code, head) !== 1) {
    throw new Error('vite-katex-trim: expected one `var SETTINGS_SCHEMA = {`; KaTeX changed');
  }
  const start = code.indexOf(head) + head.length;
  const end = code.indexOf('\n};\n', start);
  const lines = code.slice(start, end).split('\n');
  const trimmed = lines.map((line) => (SETTINGS_HELP.test(line) ? '' : line));
  const dropped = trimmed.filter((line, i) => line !== lines[i]).length;
  if (dropped < 30) {
    throw new Error(`vite-katex-trim: only ${dropped} help texts in SETTINGS_SCHEMA; KaTeX changed`);
  }
  return code.slice(0, start) + trimmed.join('\n') + code.slice(end);
}

/** The error messages of a command, environment or font that is not there say why. */
function trimMessages(code: string): string {
  const edits: [string, string, number][] = [
    ['"Undefined control sequence: " + name)', `"Undefined control sequence: " + name + " ${TRIM_NOTE}")`, 1],
    ['"Undefined control sequence: " + text,', `"Undefined control sequence: " + text + " ${TRIM_NOTE}",`, 1],
    ['"No such environment: " + envName,', `"No such environment: " + envName + " ${TRIM_NOTE}",`, 1],
    [
      '"Font metrics not found for font: " + font + "."',
      `"Font metrics not found for font: " + font + ". ${TRIM_NOTE}"`,
      1,
    ],
  ];
  return edits.reduce((text, [find, replace, count]) => replaceInKatex(text, find, replace, count), code);
}

/**
 * Whether a character's metrics stay, given the trimmed katex.mjs: KaTeX looks a metric up only for
 * a character of the LaTeX it is given or one its own code names (a symbol, a delimiter's pieces,
 * an accent, the `M` it measures unknown letters by). Ours writes Latin and Greek (below U+0400:
 * the letters, the text latexText lets through); anything beyond stays when the code that is left
 * names it, as itself or as a `\uXXXX` escape.
 */
export function metricsKept(trimmed: string): (charCode: number) => boolean {
  const named = new Set<number>();
  for (const [, hex] of trimmed.matchAll(/\\u([0-9a-fA-F]{4})/g)) named.add(parseInt(hex!, 16));
  for (const char of trimmed) named.add(char.codePointAt(0)!);
  return (charCode) => charCode < 0x400 || named.has(charCode);
}

/** katex.mjs trimmed (and its font metrics packed, vite-katex-metrics.ts); lines stay where they were. */
export function trimKatex(code: string): string {
  const functions = trimDefinitions(code, 'defineFunction({', new Set(KEPT_COMMANDS), 60);
  const environments = trimDefinitions(functions.code, 'defineEnvironment({', new Set(KEPT_ENVIRONMENTS), 10);
  const macros = trimMacros(environments.code, new Set(KEPT_COMMANDS));
  const defined = new Set([...functions.names, ...environments.names, ...macros.names]);
  const unknown = [...KEPT_COMMANDS, ...KEPT_ENVIRONMENTS].filter((name) => !defined.has(name));
  if (unknown.length > 0) {
    throw new Error(`vite-katex-trim: KaTeX defines no ${unknown.join(', ')} any more; KaTeX changed`);
  }
  const symbols = trimAccentedLetters(trimSymbols(macros.code, new Set(KEPT_MATH_SYMBOLS)));
  const trimmed = trimMessages(trimSettingsHelp(trimPaths(trimStretchy(symbols))));
  return packKatexMetrics(trimmed, KEPT_FONTS, metricsKept(trimmed));
}

/** The plugin: {@link trimKatex} on KaTeX's ES module, in the production build only. */
export function katexTrim(): Plugin {
  return {
    name: 'qlab:katex-trim',
    apply: 'build',
    transform(code, id) {
      if (!/node_modules\/katex\/dist\/katex\.mjs$/.test(id.split('?')[0]!)) return null;
      return { code: trimKatex(code), map: null };
    },
  };
}
