/**
 * The KaTeX settings of Quaternion Lab, kept apart from the DOM wrapper (katex.ts) so that tests
 * and the CLI can check our LaTeX with exactly the settings the browser uses, without the CSS.
 * Safe by construction (KaTeX's security notes): only \htmlClass is trusted (for marks), sizes and
 * macro expansion are bounded, and every strictness warning except our \htmlClass is an error, so a
 * renderer bug shows up in the tests instead of as red text on a slide.
 */
import type { KatexOptions } from 'katex';

export const TRUSTED_COMMANDS: ReadonlySet<string> = new Set(['\\htmlClass']);

export function katexOptions(displayMode: boolean): KatexOptions {
  return {
    displayMode,
    throwOnError: true,
    output: 'htmlAndMathml',
    trust: (context) => TRUSTED_COMMANDS.has(context.command),
    strict: (errorCode: string) => (errorCode === 'htmlExtension' ? 'ignore' : 'error'),
    maxSize: 10,
    maxExpand: 1000,
  };
}
