/**
 * The command line of `npm run calc`:
 * `[--json | --latex [--beamer] [--standalone] [--aspect 169|43] | --text] [--lang de|en]
 * [--notation sum|bracket] [--decimal] EXPRESSION...`, `-` reads one expression per line from standard input, `--paper-check` prints
 * the paper's claims. An argument that starts with `--` is a flag; `-` and `-h` are special; any
 * other argument is an expression, so `-i` and `-1 + i` need no quoting tricks.
 */
import type { Lang } from '../i18n/lang';
import { isLang } from '../i18n/lang';
import type { Aspect } from '../render/beamer';

export type Format = 'text' | 'json' | 'latex';

/** An expression from the command line, or the marker for "read lines from stdin here". */
export type Source = { readonly kind: 'expression'; readonly text: string } | { readonly kind: 'stdin' };

export interface CliArgs {
  readonly format: Format;
  /** Beamer frames (implied by --standalone) */
  readonly beamer: boolean;
  /** a complete Beamer document around the frames */
  readonly standalone: boolean;
  /** the slides' aspect ratio, if given */
  readonly aspect: Aspect | null;
  readonly lang: Lang | null;
  readonly notation: 'sum' | 'bracket';
  readonly decimal: boolean;
  readonly paperCheck: boolean;
  /** check a working read from standard input: the task, then one line of working per line */
  readonly check: boolean;
  readonly help: boolean;
  readonly sources: readonly Source[];
}

export type UsageError =
  | { readonly code: 'unknown-flag'; readonly flag: string }
  | { readonly code: 'missing-value'; readonly flag: string }
  | { readonly code: 'bad-value'; readonly flag: string; readonly value: string; readonly allowed: string }
  | { readonly code: 'two-formats'; readonly first: string; readonly second: string }
  /** --beamer, --standalone or --aspect without --latex (flag: the one given, --beamer if absent) */
  | { readonly code: 'beamer-needs-latex'; readonly flag?: string }
  | { readonly code: 'nothing-to-do' };

export type ParsedArgs =
  { readonly ok: true; readonly args: CliArgs } | { readonly ok: false; readonly error: UsageError };

const FORMATS: Readonly<Record<string, Format>> = { '--json': 'json', '--latex': 'latex', '--text': 'text' };
const VALUED = new Set(['--lang', '--notation', '--aspect']);
/** Beamer's own names for the aspect ratios, and the ratios as people write them */
const ASPECTS: Readonly<Record<string, Aspect>> = { '169': '169', '43': '43', '16:9': '169', '4:3': '43' };

export function parseArgs(argv: readonly string[]): ParsedArgs {
  let format: Format | null = null;
  let formatFlag = '';
  let beamer = false;
  let standalone = false;
  let aspect: Aspect | null = null;
  let beamerFlag: string | null = null;
  let lang: Lang | null = null;
  let notation: 'sum' | 'bracket' = 'sum';
  let decimal = false;
  let paperCheck = false;
  let check = false;
  let help = false;
  let onlyExpressions = false;
  const sources: Source[] = [];
  const fail = (error: UsageError): ParsedArgs => ({ ok: false, error });

  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (onlyExpressions || !arg.startsWith('-') || (arg !== '-' && !arg.startsWith('--') && arg !== '-h')) {
      sources.push({ kind: 'expression', text: arg });
      continue;
    }
    if (arg === '-') {
      sources.push({ kind: 'stdin' });
      continue;
    }
    if (arg === '--') {
      onlyExpressions = true;
      continue;
    }
    const eq = arg.indexOf('=');
    const flag = eq > 0 ? arg.slice(0, eq) : arg;
    let value: string | undefined;
    if (VALUED.has(flag)) {
      value = eq > 0 ? arg.slice(eq + 1) : argv[++i];
      if (value === undefined) return fail({ code: 'missing-value', flag });
    } else if (eq > 0) {
      return fail({ code: 'unknown-flag', flag: arg });
    }
    const f = FORMATS[flag];
    if (f !== undefined) {
      if (format !== null && format !== f)
        return fail({ code: 'two-formats', first: formatFlag, second: flag });
      format = f;
      formatFlag = flag;
    } else if (flag === '--lang') {
      if (!isLang(value)) return fail({ code: 'bad-value', flag, value: value!, allowed: 'de, en' });
      lang = value;
    } else if (flag === '--notation') {
      if (value !== 'sum' && value !== 'bracket')
        return fail({ code: 'bad-value', flag, value: value!, allowed: 'sum, bracket' });
      notation = value;
    } else if (flag === '--aspect') {
      const a = ASPECTS[value!];
      if (a === undefined) return fail({ code: 'bad-value', flag, value: value!, allowed: '169, 43' });
      aspect = a;
      beamerFlag ??= flag;
    } else if (flag === '--beamer' || flag === '--standalone') {
      beamer = true;
      standalone ||= flag === '--standalone';
      beamerFlag ??= flag;
    } else if (flag === '--decimal') decimal = true;
    else if (flag === '--paper-check') paperCheck = true;
    else if (flag === '--check') check = true;
    else if (flag === '--help' || flag === '-h') help = true;
    else return fail({ code: 'unknown-flag', flag });
  }
  const resolved = format ?? 'text';
  if (beamerFlag !== null && resolved !== 'latex')
    return fail(
      beamerFlag === '--beamer'
        ? { code: 'beamer-needs-latex' }
        : { code: 'beamer-needs-latex', flag: beamerFlag },
    );
  if (!help && !paperCheck && !check && sources.length === 0) return fail({ code: 'nothing-to-do' });
  const args = {
    format: resolved,
    beamer,
    standalone,
    aspect,
    lang,
    notation,
    decimal,
    paperCheck,
    check,
    help,
    sources,
  };
  return { ok: true, args };
}
