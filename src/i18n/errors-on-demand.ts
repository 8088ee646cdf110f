// The error messages for a page that may never show one: errors.ts and its two tables (about 6 KiB
// of gzip) are loaded the first time a message is asked for, or earlier by `loadErrorMessages` (the
// calculator asks when the student first reaches for the input), not before the first derivation.
// The CLI and the checker, which word errors anyway, import errors.ts itself.
import type { EngineErrorLike } from './errors';
import type { Lang } from './lang';

type Messages = typeof import('./errors');

let messages: Messages | null = null;
let loading: Promise<Messages> | null = null;

/** Starts loading the tables (once; again after a failed load). */
export function loadErrorMessages(): Promise<Messages> {
  loading ??= import('./errors').then(
    (module) => (messages = module),
    (failure: unknown) => {
      loading = null;
      throw failure;
    },
  );
  return loading;
}

/**
 * Hands `show` the error's one-line message (formatError): at once when the tables are in, else
 * once they have arrived. Where they cannot be loaded (the network gone), the code stands in.
 * The caller decides whether the message is still wanted when it comes.
 */
export function withErrorMessage(error: EngineErrorLike, lang: Lang, show: (message: string) => void): void {
  if (messages) {
    show(messages.formatError(error, lang));
    return;
  }
  loadErrorMessages().then(
    (module) => show(module.formatError(error, lang)),
    () => show(`${lang === 'de' ? 'Fehler' : 'error'}: ${error.code}`),
  );
}
