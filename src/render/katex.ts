/**
 * The one KaTeX wrapper of the browser app. Renders into an element with our safe settings
 * (katex-settings.ts); on an error it shows the LaTeX source as text (textContent, never an error
 * message as HTML: KaTeX's ParseError carries raw input). Never import this from the CLI: it
 * imports the stylesheet.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { katexOptions } from './katex-settings';

export interface RenderMathOptions {
  readonly displayMode?: boolean;
}

export type RenderMathResult = { readonly ok: true } | { readonly ok: false; readonly message: string };

/**
 * @example renderMath(document.querySelector('#out')!, '\\frac{\\sqrt{3}}{2}', { displayMode: true })
 */
export function renderMath(
  element: HTMLElement,
  latex: string,
  opts: RenderMathOptions = {},
): RenderMathResult {
  try {
    katex.render(latex, element, katexOptions(opts.displayMode ?? false));
    element.classList.remove('qlab-math-error');
    return { ok: true };
  } catch (error) {
    element.textContent = latex;
    element.classList.add('qlab-math-error');
    return { ok: false, message: error instanceof Error ? error.message : String(error) };
  }
}
