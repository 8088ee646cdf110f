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
 * the first paint), so it keeps only the faces the trimmed KaTeX has metrics for (`KEPT_FONTS` in
 * vite-katex-trim.ts: a formula in any other face would not typeset). A face is named by its file,
 * `KaTeX_Main-Italic.woff2` → `Main-Italic`. The offline test checks that no typeset formula asks
 * for a dropped face.
 */
export function katexOnlyFaces(kept: readonly string[]): Plugin {
  const face = /@font-face\s*\{[^}]*url\([^)]*KaTeX_([\w-]+)\.woff2\)[^}]*\}/g;
  return {
    name: 'qlab:katex-only-faces',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      const found = new Set<string>();
      const out = code.replace(
        face,
        (rule, name: string) => (found.add(name), kept.includes(name) ? rule : ''),
      );
      const missing = kept.filter((name) => !found.has(name));
      if (missing.length > 0)
        throw new Error(`qlab:katex-only-faces: no @font-face for ${missing.join(', ')}; KaTeX changed`);
      return out;
    },
  };
}
