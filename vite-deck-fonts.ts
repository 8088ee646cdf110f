// A build plugin of vite.config.ts for the demo deck's page (src/deck/).
import { dirname, posix } from 'node:path';
import type { Plugin } from 'vite';

/** The family reveal.js's white theme embeds (four faces, as base64 woff inside its stylesheet). */
const FAMILY = 'Source Sans Pro';

/**
 * reveal.js's theme carries its font's four faces as data: URLs, which makes the deck's stylesheet
 * ≈ 630 KB, all of it loaded before the first slide is drawn. Written out as font files next to
 * the stylesheet instead, the stylesheet is small and the browser fetches only the faces a slide
 * uses. The fonts themselves are the same bytes. Only this family's @font-face rules are touched:
 * the single-file build (which inlines KaTeX's fonts on purpose) has none of them. The stylesheet
 * keeps the name hashed from its inlined form; either form is complete, so a stale cache is harmless.
 */
export function deckFontsAsFiles(): Plugin {
  return {
    name: 'qlab:deck-fonts-as-files',
    apply: 'build',
    enforce: 'post',
    generateBundle(_options, bundle) {
      for (const asset of Object.values(bundle)) {
        if (asset.type !== 'asset' || !asset.fileName.endsWith('.css')) continue;
        const css = typeof asset.source === 'string' ? asset.source : new TextDecoder().decode(asset.source);
        if (!css.includes(FAMILY)) continue;
        const cssDir = dirname(asset.fileName);
        asset.source = css.replace(/@font-face\s*\{[^}]*\}/g, (rule) => {
          if (!rule.includes(FAMILY)) return rule;
          return rule.replace(
            /url\((["']?)data:font\/(woff2?);base64,([A-Za-z0-9+/=]+)\1\)/g,
            (_url, _quote, format: string, data: string) => {
              const ref = this.emitFile({
                type: 'asset',
                name: `source-sans-pro.${format}`,
                source: Buffer.from(data, 'base64'),
              });
              return `url(./${posix.relative(cssDir, this.getFileName(ref))})`;
            },
          );
        });
      }
    },
  };
}
