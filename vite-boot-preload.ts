// The first paint's downloads, started by the HTML itself. Without this the browser learns of the
// calculator's chunks only once main.js has run (one round trip later), and of KaTeX's fonts only
// once the first formula is laid out, after which the derivation stays invisible (KaTeX's fonts are
// `font-display: block`) and is laid out a second time when they arrive. A small inline script adds
// the `<link rel=modulepreload>`s of the calculator view when the URL opens it (no `?view=`, or
// `view=calc`), and preloads the two fonts every formula uses for the views that typeset math.
import type { Plugin } from 'vite';

/** The 3D views: no formulas, so no KaTeX fonts to fetch ahead. */
const VIEWS_WITHOUT_MATH = ['rotation', 'gimbal', 'interpolation', 'hamilton', 's3'];
/** KaTeX's upright and italic text fonts: in every formula (the size fonts only in some). */
const FIRST_FONTS = /KaTeX_(Main-Regular|Math-Italic)-[\w-]+\.woff2$/;
const CALCULATOR = /\/src\/ui\/calculator\/calculator-view\.ts$/;

export interface ChunkInfo {
  readonly type: 'chunk';
  readonly fileName: string;
  readonly facadeModuleId: string | null;
  readonly imports: readonly string[];
  readonly viteMetadata?: { readonly importedCss: ReadonlySet<string> };
}

/** `entry`'s file and every file it imports statically, depth first, each once; and their CSS. */
export function staticClosure(bundle: Record<string, { type: string }>, entry: ChunkInfo) {
  const scripts: string[] = [];
  const styles = new Set<string>();
  const visit = (name: string) => {
    const chunk = bundle[name] as ChunkInfo | undefined;
    if (!chunk || chunk.type !== 'chunk' || scripts.includes(name)) return;
    scripts.push(name);
    for (const css of chunk.viteMetadata?.importedCss ?? []) styles.add(css);
    for (const child of chunk.imports) visit(child);
  };
  visit(entry.fileName);
  return { scripts, styles: [...styles] };
}

/** The inline script (plain ES5-safe code, run before any module). */
function preloadScript(base: string, modules: string[], styles: string[], fonts: string[]): string {
  const data = JSON.stringify({ base, modules, styles, fonts, noMath: VIEWS_WITHOUT_MATH });
  return `(function (d) {
  var view = new URLSearchParams(location.search).get('view') || 'calc';
  var add = function (rel, href, as) {
    var link = document.createElement('link');
    link.rel = rel;
    link.href = d.base + href;
    if (as) link.as = as;
    if (as === 'font') link.type = 'font/woff2';
    // As the module scripts, stylesheets and fonts are fetched (CORS), or the preload is not reused.
    link.crossOrigin = '';
    document.head.appendChild(link);
  };
  if (view === 'calc') {
    d.modules.forEach(function (m) { add('modulepreload', m); });
    d.styles.forEach(function (s) { add('preload', s, 'style'); });
  }
  if (d.noMath.indexOf(view) < 0) d.fonts.forEach(function (f) { add('preload', f, 'font'); });
})(${data});`;
}

export function bootPreload(): Plugin {
  return {
    name: 'qlab:boot-preload',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, context) {
        const bundle = context.bundle;
        // The deck's page and the single file (one inlined script, inlined fonts) have nothing to add.
        if (!bundle || !/(^|\/)index\.html$/.test(context.path) || context.path.includes('/deck/'))
          return html;
        const chunks = Object.values(bundle) as unknown as ChunkInfo[];
        const calculator = chunks.find((c) => c.type === 'chunk' && CALCULATOR.test(c.facadeModuleId ?? ''));
        const fonts = Object.keys(bundle).filter((name) => FIRST_FONTS.test(name));
        if (!calculator && fonts.length === 0) return html;
        const { scripts, styles } = calculator
          ? staticClosure(bundle, calculator)
          : { scripts: [], styles: [] };
        // main.js and what it imports are in the HTML already.
        const listed = (name: string) => html.includes(`/${name}"`);
        const script = preloadScript(
          './',
          scripts.filter((name) => !listed(name)),
          styles.filter((name) => !listed(name)),
          fonts,
        );
        // Before the stylesheet (an inline script waits for the style sheets above it), after the
        // charset (which must stay in the first 1024 bytes).
        const charset = /<meta charset="utf-8"\s*\/?>/i;
        if (!charset.test(html))
          throw new Error('qlab:boot-preload: index.html has no <meta charset="utf-8">');
        return html.replace(charset, (tag) => `${tag}\n    <script>${script}</script>`);
      },
    },
  };
}
