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
