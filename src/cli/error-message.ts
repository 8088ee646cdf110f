/**
 * One line for a person about an engine error, in their language. Parse errors have their texts in
 * src/i18n/messages-parse.ts.
 */
import type { Lang } from '../i18n/lang';
import { formatParseError, parseMessages } from '../i18n/messages-parse';
import type { ParseError } from '../symbolic/errors';
import type { EngineError } from '../symbolic/engine';

function isParseError(error: EngineError): error is ParseError {
  return Object.prototype.hasOwnProperty.call(parseMessages, error.code);
}

export function errorMessage(error: EngineError, lang: Lang): string {
  if (isParseError(error)) return formatParseError(error, lang);
  const params = Object.entries(error.params)
    .map(([k, v]) => `${k}: ${v}`)
    .join(', ');
  return params === '' ? error.code : `${error.code} (${params})`;
}
