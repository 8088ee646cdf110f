/**
 * The command-line calculator as a function of its arguments and streams, so tests run it in-process.
 * Every expression is evaluated even when an earlier one fails; the exit status says what happened:
 * 0 all fine, 1 some expression had an error, 2 wrong usage.
 */
import type { Lang } from '../i18n/lang';
import { calculate } from '../symbolic';
import type { Calculation } from '../symbolic';
import type { Derivation } from '../symbolic';
import { valueToDisplay } from '../symbolic';
import type { RenderOptions } from '../render/options';
import { derivationToText, displayToText } from '../render/text';
import { beamerDocument, derivationToBeamer } from '../render/beamer';
import { derivationToJson, valueToJson } from '../render/json';
import type { CliArgs, Source } from './args';
import { parseArgs } from './args';
import { helpText, usageMessage } from './messages';
import { formatError } from '../i18n/errors';
import { paperCheck } from '../paper/paper-check';
import { runCheck } from './check';

export interface Output {
  write(text: string): unknown;
}

/** Standard input as text: a string (tests) or a stream of chunks (process.stdin). */
export type Input = string | AsyncIterable<string | Uint8Array>;

async function readAll(input: Input): Promise<string> {
  if (typeof input === 'string') return input;
  const decoder = new TextDecoder();
  let text = '';
  for await (const chunk of input)
    text += typeof chunk === 'string' ? chunk : decoder.decode(chunk, { stream: true });
  return text + decoder.decode();
}

async function expressions(sources: readonly Source[], stdin: Input): Promise<string[]> {
  const out: string[] = [];
  let stdinText: string | null = null;
  for (const s of sources) {
    if (s.kind === 'expression') out.push(s.text);
    else {
      // '-' twice reads the input once: there is only one standard input
      if (stdinText === null) {
        stdinText = await readAll(stdin);
        out.push(
          ...stdinText
            .split(/\r?\n/)
            .map((line) => line.trim())
            .filter((line) => line !== ''),
        );
      }
    }
  }
  return out;
}

/** The input with a caret line under the characters the error points at. */
function pointAt(input: string, start: number, end: number): string {
  const line = input.replace(/[\r\n\t]/g, ' ');
  const from = Math.max(0, Math.min(start, line.length));
  const width = Math.max(1, Math.min(end, line.length) - from);
  return `  ${line}\n  ${' '.repeat([...line.slice(0, from)].length)}${'^'.repeat(width)}`;
}

function renderOptions(args: CliArgs, lang: Lang): Partial<RenderOptions> {
  return { lang, notation: args.notation, numbers: args.decimal ? 'decimal' : 'exact', marks: 'none' };
}

function textReport(c: Extract<Calculation, { ok: true }>, args: CliArgs, lang: Lang): string {
  const opts = renderOptions(args, lang);
  const display = valueToDisplay(c.value);
  const exact = displayToText(display, opts);
  const json = valueToJson(c.value);
  const approx = displayToText(display, { ...opts, numbers: 'decimal' });
  const result = lang === 'de' ? 'Ergebnis' : 'Result';
  const approxLine = json.numeric !== null && approx !== exact ? ` ≈ ${approx}` : '';
  const label = lang === 'de' ? 'Hinweis' : 'Note';
  const warnings = c.warnings.map((w) => `\n${label}: ${w[lang]}`).join('');
  return `${derivationToText(c.derivation, opts)}\n\n${result}: ${exact}${approxLine}${warnings}`;
}

/** The derivation as LaTeX, after a comment that names the input. */
function latexFor(input: string, der: Derivation, args: CliArgs, lang: Lang): string {
  const tex = derivationToBeamer(der, {
    ...renderOptions(args, lang),
    layout: args.beamer ? 'frames' : 'align',
    // frames for a document of our own are for its slides; others fit any slide
    ...(args.aspect !== null ? { aspect: args.aspect } : args.standalone ? { aspect: '169' as const } : {}),
  });
  // a newline in the input would end the comment
  return `% ${input.replace(/[\r\n]+/g, ' ')}\n${tex}`;
}

/** The language asked for, even when the rest of the command line is wrong. */
function requestedLang(argv: readonly string[]): Lang {
  const i = argv.indexOf('--lang');
  const value = i >= 0 ? argv[i + 1] : argv.find((a) => a.startsWith('--lang='))?.slice('--lang='.length);
  return value === 'de' ? 'de' : 'en';
}

export async function main(
  argv: readonly string[],
  stdin: Input,
  stdout: Output,
  stderr: Output = stdout,
): Promise<number> {
  const parsed = parseArgs(argv);
  if (!parsed.ok) {
    const lang = requestedLang(argv);
    stderr.write(`${usageMessage(parsed.error, lang)}\n`);
    return 2;
  }
  const args = parsed.args;
  const lang: Lang = args.lang ?? 'en';
  if (args.help) {
    stdout.write(`${helpText(args.lang)}\n`);
    return 0;
  }
  if (args.check) return runCheck(await readAll(stdin), stdout, args.format === 'json', lang);
  if (args.paperCheck) {
    const claims = paperCheck();
    if (args.format === 'json') stdout.write(`${JSON.stringify(claims)}\n`);
    else
      for (const c of claims)
        stdout.write(
          `§${c.section} ${c.ok ? '✓' : '✗'} ${c.claim[lang]}\n    ${lang === 'de' ? 'gedruckt' : 'printed'}: ${c.printed}\n    ${lang === 'de' ? 'berechnet' : 'computed'}: ${c.computed}\n    ${c.note[lang]}\n`,
        );
    if (args.sources.length === 0) return 0;
  }
  let status = 0;
  const inputs = await expressions(args.sources, stdin);
  // a standalone document is written as a whole, so that it is complete or not there at all
  const latex: string[] = [];
  inputs.forEach((input, index) => {
    const c = calculate(input);
    if (!c.ok) status = 1;
    if (args.format === 'json') {
      const line = c.ok
        ? {
            input,
            result: valueToJson(c.value, lang),
            steps: derivationToJson(c.derivation, lang).steps,
            warnings: c.warnings,
          }
        : { input, error: { message: formatError(c.error, lang), start: c.error.start, end: c.error.end } };
      stdout.write(`${JSON.stringify(line)}\n`);
      return;
    }
    if (!c.ok) {
      const label = lang === 'de' ? 'Fehler' : 'error';
      stderr.write(
        `${label}: ${formatError(c.error, lang)}\n${pointAt(input, c.error.start, c.error.end)}\n`,
      );
      return;
    }
    const separator = index > 0 ? '\n' : '';
    if (args.format !== 'latex') stdout.write(`${separator}${textReport(c, args, lang)}\n`);
    else if (args.standalone) latex.push(latexFor(input, c.derivation, args, lang));
    else stdout.write(`${separator}${latexFor(input, c.derivation, args, lang)}\n`);
  });
  if (args.standalone) stdout.write(`${beamerDocument(latex.join('\n\n'), args.aspect ?? '169')}\n`);
  return status;
}
