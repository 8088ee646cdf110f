// A build plugin shared by vite.config.ts (and so by the single-file build, which extends it).
import type { Plugin } from 'vite';

/**
 * KaTeX's stylesheet offers every font as woff2, woff and ttf. Every browser that runs the app reads
 * woff2, so the other two are dropped: dist/ then ships 20 font files instead of 60 (≈ 0.8 MB less),
 * and the single file, which inlines the fonts, is not tripled.
 */
export function katexWoff2Only(): Plugin {
  return {
    name: 'qlab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      return code.replace(/,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["'](?:woff|truetype)["']\)/g, '');
    },
  };
}

/**
 * The single file inlines every font it keeps (base64 in the style sheet, all of it read before
 * the first paint), so it keeps only the KaTeX families that the app's formulas use: these five
 * are chosen by commands (\mathcal, \mathfrak, \mathsf, \mathscr, \texttt and their kin) that no
 * formula of the app or of the course text uses; their 10 faces were ≈ 136 KB of the file. The
 * offline test checks that no typeset formula asks for them.
 */
export const KATEX_FAMILIES_UNUSED = ['Caligraphic', 'Fraktur', 'SansSerif', 'Script', 'Typewriter'];

export function katexWithoutFamilies(families: readonly string[]): Plugin {
  const unused = new RegExp(
    `@font-face\\s*\\{[^}]*font-family:\\s*["']?KaTeX_(${families.join('|')})\\b[^}]*\\}`,
    'g',
  );
  return {
    name: 'qlab:katex-without-families',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      const kept = code.replace(unused, '');
      if (kept === code) throw new Error('qlab:katex-without-families: no @font-face rule matched');
      return kept;
    },
  };
}
