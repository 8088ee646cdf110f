// vite-katex-trim.ts on the installed KaTeX: the trimmed module typesets the app's LaTeX (the corpus
// of katex-corpus.ts) byte for byte as the original does, knows every command src/ writes, says so
// when asked for what it dropped, and fails the build when KaTeX's source moves.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import ts from 'typescript';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { katexOptions } from '../../src/render/katex-settings';
import { KEPT_COMMANDS, metricsKept, trimKatex } from '../../vite-katex-trim';
import { katexCorpus } from './katex-corpus';
import { importFile, importTransformed, type TransformedModule } from './transformed-module';

const katexPath = join(createRequire(import.meta.url).resolve('katex'), '../katex.mjs');
const original = readFileSync(katexPath, 'utf8');
const srcDir = join(import.meta.dirname, '../../src');

type Katex = typeof import('katex');

/**
 * Files whose LaTeX never reaches KaTeX: it goes to pdflatex (Beamer slides and their line
 * breaking) or is the command line's help text.
 */
const NOT_FOR_KATEX = ['render/beamer.ts', 'render/tex-measure.ts', 'cli/'];

/**
 * Commands src/ builds from names rather than writes out: `\\${fn}` for the algebra's trig atoms
 * (TrigFunction in src/algebra/scalar/types.ts) and LATEX_OPERATORS of src/render/latex.ts.
 */
const BUILT_COMMANDS = ['cos', 'sin', 'tan', 'arccos', 'exp', 'ln', 'log', 'det'].map((f) => `\\${f}`);

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return name.endsWith('.ts') ? [path] : [];
  });
}

/** The text of every string and template literal of a file (raw for String.raw templates). */
function literals(file: string): string[] {
  const source = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.ES2022, true);
  const found: string[] = [];
  const visit = (node: ts.Node): void => {
    if (ts.isStringLiteral(node)) found.push(node.text);
    if (ts.isNoSubstitutionTemplateLiteral(node) || ts.isTemplateLiteralToken(node)) {
      const tagged = ts.isTaggedTemplateExpression(node.parent) || ts.isTemplateExpression(node.parent);
      const template = ts.isTemplateExpression(node.parent) ? node.parent.parent : node.parent;
      const raw = tagged && ts.isTaggedTemplateExpression(template);
      found.push(raw ? (node.rawText ?? node.text) : node.text);
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return found;
}

/** `\name`, `\,`, `\{` and `\begin{env}` in the LaTeX literals of src/ (outside NOT_FOR_KATEX). */
function commandsInSource(): { commands: Set<string>; environments: Set<string> } {
  const commands = new Set<string>(BUILT_COMMANDS);
  const environments = new Set<string>();
  for (const file of sourceFiles(srcDir)) {
    const name = file.slice(srcDir.length + 1);
    if (NOT_FOR_KATEX.some((skipped) => name.startsWith(skipped))) continue;
    for (const text of literals(file)) {
      for (const [command] of text.matchAll(/\\(?:[A-Za-z@]+|[^A-Za-z\s])/g)) commands.add(command);
      for (const [, env] of text.matchAll(/\\begin\{([A-Za-z*]+)\}/g)) environments.add(env!);
    }
  }
  return { commands, environments };
}

/** KaTeX's errors for what it does not know (the trimmed module adds where it went). */
const UNKNOWN = /Undefined control sequence|No such environment|trimmed|Font metrics not found/;

function knows(katex: Katex, latex: string): boolean {
  try {
    katex.renderToString(latex, katexOptions(false));
    return true;
  } catch (error) {
    return !UNKNOWN.test(String(error));
  }
}

describe('vite-katex-trim on the installed KaTeX', () => {
  let transformed: TransformedModule<{ default: Katex }>;
  let trimmed: Katex;
  let untrimmed: Katex;

  beforeAll(async () => {
    transformed = await importTransformed<{ default: Katex }>(
      'katex-trim',
      { 'katex.mjs': trimKatex(original) },
      'katex.mjs',
    );
    trimmed = transformed.module.default;
    untrimmed = (await importFile<{ default: Katex }>(katexPath)).default;
  });
  afterAll(() => transformed.remove());

  it('typesets the app’s LaTeX byte for byte as the untrimmed KaTeX', () => {
    const corpus = katexCorpus();
    expect(corpus.length).toBeGreaterThan(1500);
    let differing = 0;
    let failing = 0;
    const typeset = (katex: Katex, latex: string, displayMode: boolean): string => {
      try {
        return katex.renderToString(latex, katexOptions(displayMode));
      } catch (error) {
        return `error: ${String(error)}`;
      }
    };
    for (const { latex, displayMode } of corpus) {
      const expected = typeset(untrimmed, latex, displayMode);
      const actual = typeset(trimmed, latex, displayMode);
      if (expected.startsWith('error: ')) failing++;
      if (actual !== expected) {
        differing++;
        if (differing <= 3) expect(`${latex}\n${actual}`).toBe(`${latex}\n${expected}`);
      }
    }
    expect(differing).toBe(0);
    // the app's LaTeX renders (tests/ui and tests/render check that one by one)
    expect(failing).toBe(0);
  }, 120_000);

  it('knows every command and environment the LaTeX literals of src/ use', () => {
    const { commands, environments } = commandsInSource();
    // the scan sees the app's LaTeX: its staples are there, the Beamer preamble is not
    for (const staple of ['\\frac', '\\htmlClass', '\\tfrac', '\\,', '\\mathbb', '\\textbackslash']) {
      expect(commands).toContain(staple);
    }
    expect(commands).not.toContain('\\usepackage');
    expect([...environments].sort()).toEqual(['aligned', 'pmatrix']);
    const unknown = [...commands].filter(
      (command) => !knows(trimmed, command) && !knows(trimmed, `\\text{${command}}`),
    );
    expect(unknown).toEqual([]);
    for (const env of environments) expect(knows(trimmed, `\\begin{${env}} x \\end{${env}}`)).toBe(true);
  }, 60_000);

  it('names the trim when asked for what it dropped', () => {
    const fails = (latex: string) => () => trimmed.renderToString(latex, katexOptions(true));
    const note = /vite-katex-trim\.ts/;
    expect(fails(String.raw`\xrightarrow{f}`)).toThrow(
      /Undefined control sequence: \\xrightarrow.*vite-katex-trim/,
    );
    expect(fails(String.raw`\begin{CD} A @>>> B \end{CD}`)).toThrow(/No such environment: CD/);
    expect(fails(String.raw`\mathcal{A}`)).toThrow(/Undefined control sequence: \\mathcal/);
    expect(fails(String.raw`\widehat{abc}`)).toThrow(/Undefined control sequence: \\widehat/);
    expect(fails(String.raw`\aleph`)).toThrow(/Undefined control sequence: \\aleph/);
    expect(fails(String.raw`\bigcup_i A`)).toThrow(/Undefined control sequence: \\bigcup/);
    for (const latex of [
      String.raw`\xrightarrow{f}`,
      String.raw`\mathcal{A}`,
      String.raw`\widehat{abc}`,
      String.raw`\aleph`,
      String.raw`\bigcup_i A`,
    ]) {
      expect(fails(latex)).toThrow(note);
      expect(() => untrimmed.renderToString(latex, katexOptions(true))).not.toThrow();
    }
  });

  it('keeps KaTeX’s lines where they were and is much smaller', () => {
    const code = trimKatex(original);
    expect(code.split('\n').length).toBe(original.split('\n').length);
    expect(code.length).toBeLessThan(original.length * 0.8);
    const dropped = String.raw`names: ["CD"]|names: ["\\includegraphics"]|names: ["\\href"]|defineMacro("\\TeX"`;
    for (const gone of dropped.split('|')) {
      expect(original).toContain(gone);
      expect(code).not.toContain(gone);
    }
    // a definition with no kept name keeps only its builders: its handler (here CD's parser) goes
    expect(original).toContain('return parseCD(context.parser);');
    expect(code).not.toContain('return parseCD(context.parser);');
    expect(code).not.toMatch(/^\s*names: \[\],?$/m);
    expect(code).toMatch(/^defineFunctionBuilders\(\{ type: "array", htmlBuilder: htmlBuilder\$\d+/m);
    // no kept command draws a stretchy SVG path; should one ever, it says the path is trimmed
    expect(code).not.toContain('widehat1:');
    expect(code.match(/trimmedPath\(this\.pathName\)/g)).toHaveLength(2);
    expect(code).not.toContain('path[this.pathName]');
    // nor a stretchy accent or brace: their builders' calls throw, and the bundler drops the builders
    expect(code.match(/trimmedStretchy\(\)/g)).toHaveLength(4);
    expect(code).not.toContain('accentBody = stretchySvg(');
    expect(code).toContain('Size4-Regular|');
    // no kept command sets a dropped font; should one ever, the message says why it has no metrics
    expect(code).toMatch(/"Font metrics not found for font: " \+ font \+ "\. \(KaTeX is trimmed/);
    expect(code).not.toContain('Fraktur-Regular|');
  });

  it('keeps the metrics of Latin and Greek and of the characters KaTeX’s code still names', () => {
    const keep = metricsKept(trimKatex(original));
    // letters, umlauts, Greek; the surd of \sqrt, the minus sign, the norm bars, ⟨ ⟩ of \left
    for (const char of 'aZäß§θΩ√−‖⟨⟩∑⋅') expect(keep(char.codePointAt(0)!), char).toBe(true);
    // the symbols of trimmed commands (\oplus, \forall, \hbar, \aleph)
    for (const char of '⊕∀ℏℵ') expect(keep(char.codePointAt(0)!), char).toBe(false);
    // the packed table: 20 187 characters with every metric of the kept fonts, 12 862 without
    const packed = /unpackFontMetrics\("([^"]*)"\)/.exec(trimKatex(original))![1]!;
    expect(packed.length).toBeLessThan(13_500);
  });

  it('keeps the settings’ types, defaults and processors, not the help of KaTeX’s command line', () => {
    const schema = (
      transformed.module as unknown as { SETTINGS_SCHEMA: Record<string, Record<string, unknown>> }
    ).SETTINGS_SCHEMA;
    expect(schema.maxExpand).toMatchObject({ type: 'number', default: 1000 });
    expect(schema.maxExpand).not.toHaveProperty('description');
    expect(schema.displayMode).toEqual({ type: 'boolean' });
    expect(typeof schema.maxSize!.processor).toBe('function');
  });

  it('fails loudly when KaTeX’s source changed', () => {
    const sqrt = original.replace('names: ["\\\\sqrt"]', 'names: ["\\\\root"]');
    expect(sqrt).not.toBe(original);
    expect(() => trimKatex(sqrt)).toThrow(/KaTeX defines no \\sqrt any more; KaTeX changed/);
    const noPaths = original.replace('\nvar path = {\n', '\nvar svgPaths = {\n');
    expect(() => trimKatex(noPaths)).toThrow(/expected one `var path = \{`; KaTeX changed/);
    const message = original.replace(
      '"No such environment: " + envName,',
      '"Unknown environment " + envName,',
    );
    expect(() => trimKatex(message)).toThrow(/`"No such environment: " \+ envName,`.*KaTeX changed/);
    const macros = original.replace(/^defineMacro\(/gm, 'defineMacro2(');
    expect(() => trimKatex(macros)).toThrow(/only 0 macros; KaTeX changed/);
    const symbol = original.replace(String.raw`"\u22c5", "\\cdot"`, String.raw`"\u22c5", "\\centerdot"`);
    expect(() => trimKatex(symbol)).toThrow(/no math symbol \\cdot any more; KaTeX changed/);
    const accents = original.replace('var unicodeSymbols = {\n', 'var unicodeSymbols = {\n  ä: "a",\n');
    expect(() => trimKatex(accents)).toThrow(/unexpected unicodeSymbols line ` {2}ä: "a",`; KaTeX changed/);
    const help = original.replace(/^ {4}description: /gm, '    summary: ');
    expect(() => trimKatex(help)).toThrow(/only \d+ help texts in SETTINGS_SCHEMA; KaTeX changed/);
    const noBuilders = original.replace('\nfunction defineFunctionBuilders(', '\nfunction defineBuilders(');
    expect(() => trimKatex(noBuilders)).toThrow(/no `function defineFunctionBuilders\(`.*KaTeX changed/);
    expect(KEPT_COMMANDS).toContain('\\htmlClass');
  });
});
