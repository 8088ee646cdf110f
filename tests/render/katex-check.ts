// Renders LaTeX with the app's own KaTeX settings (strict: every warning but \htmlClass is an error),
// so a test fails on any output KaTeX would not typeset.
import katex from 'katex';
import { katexOptions } from '../../src/render/katex-settings';

export function katexAccepts(latex: string, displayMode = true): string {
  return katex.renderToString(latex, katexOptions(displayMode));
}
