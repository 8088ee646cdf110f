/**
 * Words inside LaTeX: explanations and stage headings go into \text{…} (KaTeX) or a Beamer frame
 * (pdflatex/lualatex). Special characters are escaped; the mathematical Unicode characters our
 * explanations use (·, ‖, ⁻¹, θ, …) become small `$…$` pieces, because neither KaTeX's text mode
 * nor pdflatex knows them; letters with accents and typographic quotes stay as they are.
 */
import { latexSymbol, TEXT_ESCAPES } from '../algebra';

const ESCAPES: Readonly<Record<string, string>> = {
  ...TEXT_ESCAPES,
  // quotes KaTeX's text mode lacks, as the TeX ligatures for them
  // \textmd: KaTeX has no bold §, and stage headings are bold
  '§': '\\textmd{\\S}',
  '„': ',,',
  '‚': ',',
  '«': '<<',
  '»': '>>',
};

const MATH: Readonly<Record<string, string>> = {
  '·': '\\cdot',
  '⋅': '\\cdot',
  '×': '\\times',
  '÷': '\\div',
  '‖': '\\Vert',
  '−': '-',
  '±': '\\pm',
  '≠': '\\neq',
  '≈': '\\approx',
  '≤': '\\leq',
  '≥': '\\geq',
  '√': '\\surd',
  '→': '\\to',
  '←': '\\gets',
  '⇒': '\\Rightarrow',
  '↦': '\\mapsto',
  '∈': '\\in',
  '∞': '\\infty',
  '∗': '*',
  '°': '^{\\circ}',
  '′': "'",
  '⊥': '\\perp',
  '∘': '\\circ',
  '∑': '\\sum',
  '∏': '\\prod',
};

const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺ⁿ';
const SUPERSCRIPT_PLAIN = '0123456789-+n';
const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';

/** Characters that KaTeX's text mode and LaTeX's default input encoding both print as they are. */
function isPlainTextChar(c: string): boolean {
  const code = c.codePointAt(0)!;
  if (code >= 0x20 && code < 0x7f) return true;
  // Latin-1 letters (ä, ö, ü, ß, é, …), but not × and ÷, which are math
  if (code >= 0xc0 && code <= 0xff && c !== '×' && c !== '÷') return true;
  return '“”‘’–—…'.includes(c);
}

/** One character as math, or null when we have no safe spelling for it. */
function mathChar(c: string): string | null {
  const mapped = MATH[c];
  if (mapped !== undefined) return mapped;
  const sup = SUPERSCRIPTS.indexOf(c);
  if (sup >= 0) return `^{${SUPERSCRIPT_PLAIN[sup]}}`;
  const sub = SUBSCRIPTS.indexOf(c);
  if (sub >= 0) return `_{${sub}}`;
  if (/^\p{Script=Greek}$/u.test(c)) {
    const tex = latexSymbol(c).tex;
    if (tex.startsWith('\\') && !tex.startsWith('\\text')) return tex;
  }
  return null;
}

/**
 * Plain text for LaTeX's text mode.
 * @example latexText('q·q⁻¹ = 1 für 100%') // 'q$\\cdot$q$^{-1}$ = 1 für 100\\%'
 */
export function latexText(text: string): string {
  let out = '';
  let math = '';
  const flush = (): void => {
    if (math !== '') out += `$${math}$`;
    math = '';
  };
  // a letter with a combining hat (n̂, the unit axis) is one math symbol
  for (const c of text.match(/[A-Za-z]\u0302|[^]/gu) ?? []) {
    const m = c.endsWith('\u0302') ? `\\hat{${c[0]}}` : isPlainTextChar(c) ? null : mathChar(c);
    if (m !== null) {
      // a superscript after a superscript joins it: ⁻¹ → ^{-1}
      const joinsScript =
        (m.startsWith('^{') && /\^\{[^{}]*\}$/.test(math)) ||
        (m.startsWith('_{') && /_\{[^{}]*\}$/.test(math));
      math = joinsScript ? `${math.slice(0, -1)}${m.slice(2)}` : math + m;
      continue;
    }
    flush();
    out += ESCAPES[c] ?? (isPlainTextChar(c) ? c : '?');
  }
  flush();
  return out;
}
