/**
 * Derivations for Beamer slides (issue 5): an `align*` block to paste into a frame, or whole frames,
 * one per stage of the derivation, whose rows appear one after another with `\pause`. Marks are never
 * exported as \htmlClass (that is KaTeX-only). Needs amsmath, which Beamer loads.
 */
import type { Derivation } from '../symbolic/derive/derivation';
import type { DerivationLatexOptions } from './latex';
import { derivationRows } from './latex';
import { latexText } from './latex-text';

export interface BeamerOptions extends DerivationLatexOptions {
  /** 'align': one align* block; 'frames': \begin{frame} … \end{frame} per stage with \pause per row */
  readonly layout?: 'align' | 'frames';
}

function alignBlock(rows: readonly string[], pause: boolean): string {
  const separator = pause ? ' \\\\\n\\pause\n' : ' \\\\\n';
  return `\\begin{align*}\n${rows.join(separator)}\n\\end{align*}`;
}

/** Splits the rows at the stage headings (rows that begin with `& \text{\textbf{`). */
function stages(rows: readonly string[]): { heading: string | null; rows: string[] }[] {
  const out: { heading: string | null; rows: string[] }[] = [];
  for (const row of rows) {
    const heading = /^& \\text\{\\textbf\{(.*)\}\}$/.exec(row);
    if (heading) out.push({ heading: heading[1]!, rows: [] });
    else if (out.length === 0) out.push({ heading: null, rows: [row] });
    else out[out.length - 1]!.rows.push(row);
  }
  return out.filter((s) => s.rows.length > 0);
}

/**
 * @example derivationToBeamer(der, { lang: 'de', layout: 'frames' }) // '\\begin{frame}{…}\n\\begin{align*}…'
 */
export function derivationToBeamer(der: Derivation, opts: Partial<BeamerOptions> = {}): string {
  const lang = opts.lang ?? 'en';
  const rows = derivationRows(der, { ...opts, marks: 'none' });
  if ((opts.layout ?? 'align') === 'align') return alignBlock(rows, false);
  const title = latexText(der.title[lang]);
  return stages(rows)
    .map((s) => {
      const frameTitle = s.heading === null ? title : `${title}: ${s.heading}`;
      return `\\begin{frame}{${frameTitle}}\n${alignBlock(s.rows, true)}\n\\end{frame}`;
    })
    .join('\n\n');
}
