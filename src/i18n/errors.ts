// One formatter for every error the engine returns: parse errors (messages-parse.ts) and
// evaluation errors (messages-eval.ts) share the shape { code, start, end, params }.
import type { Lang } from './lang';
import type { ParseError, ParseErrorCode } from './error-codes';
import { describeParseError, parseMessages } from './messages-parse';
import { describeEvalError } from './messages-eval';

export interface EngineErrorLike {
  readonly code: string;
  readonly start: number;
  readonly end: number;
  readonly params: Readonly<Record<string, string | number>>;
}

function isParseCode(code: string): code is ParseErrorCode {
  return Object.prototype.hasOwnProperty.call(parseMessages, code);
}

/** Message and hint in one language. */
export function describeError(error: EngineErrorLike, lang: Lang): { message: string; hint: string | null } {
  if (isParseCode(error.code)) return describeParseError(error as ParseError, lang);
  return (
    describeEvalError(error, lang) ?? {
      message: lang === 'de' ? `Fehler: ${error.code}` : `error: ${error.code}`,
      hint: null,
    }
  );
}

/**
 * One line for a person: the message, then the hint: after ". " when the hint is a sentence of its
 * own (capitalised, as the parse hints are), else after "; " (the evaluation hints start in lower case).
 * @example formatError(calc.error, 'de') // "durch eine Quaternion kann man nicht einfach teilen; schreibe inv(p)·q …"
 */
export function formatError(error: EngineErrorLike, lang: Lang): string {
  const { message, hint } = describeError(error, lang);
  if (hint === null) return message;
  return /^\p{Lu}/u.test(hint) ? `${message}. ${hint}` : `${message}; ${hint}`;
}
