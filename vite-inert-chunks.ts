// The single file (vite.offline.config.ts) keeps the normal build's code splitting: every chunk is
// written into the HTML as inert text (`<script type="text/x-qlab-chunk">`, which the browser
// neither parses nor runs), and a small classic script maps each chunk's name to a blob: URL of its
// text through an import map, before the first module script. The browser then parses a chunk only
// when an import asks for it: the calculator's first derivation no longer waits for three.js, the
// 3D views and the exporters to be parsed and run, as it did with all of them bundled into one script.
//
// A blob: URL is no base for a relative import, so the chunks import each other by bare specifiers
// (`@qlab/chunk/<file>`), which only the import map resolves. blob:, not data: URLs (a static import
// map of them would need no script): Chromium decodes a data: module on the main thread and
// compiles it there, a blob: module it streams to a background compile. Measured from file:// (trace
// thread time of the page's main thread to the §3.3 derivation, a heavily loaded 2-core machine):
// one bundled script ≈ 500 ms, blob: chunks ≈ 475 ms, data: chunks ≈ 550 ms.
import { parseAst, type Plugin, type Rolldown } from 'vite';
import { staticClosure } from './vite-boot-preload';

type OutputBundle = Rolldown.OutputBundle;
type OutputChunk = Rolldown.OutputChunk;

const SPECIFIER_PREFIX = '@qlab/chunk/';
const CHUNK_TYPE = 'text/x-qlab-chunk';

/** A view's module, src/ui/<folder>/<name>-view.ts: its imports are fetched ahead when the URL opens it. */
const VIEW_MODULE = /\/src\/ui\/[\w/-]+\/([\w-]+)-view\.ts$/;

/**
 * Runs before any module script (plain ES5-safe code): chunk texts → blob: URLs → an import map.
 * Then, as vite-boot-preload.ts does for dist/, modulepreload links for the chunks the first view
 * imports statically: else the browser learns of each level of imports only once the level above
 * is parsed, one trip to the blob store per level.
 */
const loader = (preload: Record<string, string[]>) => `(function (preload) {
  var imports = {};
  var chunks = document.querySelectorAll('script[type="${CHUNK_TYPE}"]');
  for (var i = 0; i < chunks.length; i++) {
    var blob = new Blob([chunks[i].textContent], { type: 'text/javascript' });
    imports['${SPECIFIER_PREFIX}' + chunks[i].getAttribute('data-file')] = URL.createObjectURL(blob);
  }
  var map = document.createElement('script');
  map.type = 'importmap';
  map.textContent = JSON.stringify({ imports: imports });
  document.currentScript.after(map);
  // ?view= names the module: calc is calculator-view.ts, chapter-2 … chapter-5 chapter-view.ts.
  var view = new URLSearchParams(location.search).get('view') || 'calc';
  var module = view === 'calc' ? 'calculator' : view.indexOf('chapter-') === 0 ? 'chapter' : view;
  var ahead = Object.prototype.hasOwnProperty.call(preload, module) ? preload[module] : preload[''];
  for (var j = 0; j < ahead.length; j++) {
    var link = document.createElement('link');
    link.rel = 'modulepreload';
    link.href = imports['${SPECIFIER_PREFIX}' + ahead[j]];
    document.head.appendChild(link);
  }
})(${JSON.stringify(preload)});`;

/**
 * Text inside a `<script>` element: the HTML parser must not see it end (nor a comment open; both
 * only occur in strings, where \x3C is the same `<`), and would turn a NUL into U+FFFD.
 */
function scriptText(code: string, file: string): string {
  if (code.includes('\0')) throw new Error(`qlab:inert-chunks: ${file} contains a NUL character`);
  const escaped = code.replace(/<(\/script|!--)/gi, '\\x3C$1');
  // Outside a literal (`a<!--b`, or String.raw) the escape is not the same code: it must still parse.
  if (escaped !== code) {
    try {
      parseAst(escaped);
    } catch (error) {
      throw new Error(`qlab:inert-chunks: ${file} has </script or <!-- outside a string`, { cause: error });
    }
  }
  return escaped;
}

/**
 * `./<file>` → the bare specifier of `file`, for every chunk in `files`. With `assetsDir: ''` every
 * chunk lies beside every other, so rolldown writes each import as `"./<file>"` (a dynamic one
 * in backquotes).
 */
function rewriteImports(chunk: OutputChunk, files: readonly string[]): string {
  let code = chunk.code;
  for (const file of files)
    for (const quote of ['"', "'", '`'])
      code = code.replaceAll(`${quote}./${file}${quote}`, `${quote}${SPECIFIER_PREFIX}${file}${quote}`);
  // Any other mention of a chunk's file (a preload list, a single-quoted import) would load nothing.
  for (const file of files) {
    const stray = code.replaceAll(`${SPECIFIER_PREFIX}${file}`, '').includes(file);
    if (stray) throw new Error(`qlab:inert-chunks: ${chunk.fileName} names ${file} other than by an import`);
  }
  return code;
}

/** The entry's `<script type="module" src>`, and vite's modulepreload links of its imports. */
function entryScriptTag(html: string, entry: string): RegExp {
  const tag = new RegExp(
    `<script type="module"[^>]*? src="\\./${entry.replaceAll('.', '\\.')}"[^>]*></script>`,
  );
  if (!tag.test(html)) throw new Error(`qlab:inert-chunks: the HTML has no module script for ${entry}`);
  return tag;
}

function inlineChunks(html: string, bundle: OutputBundle): string {
  const chunks = Object.values(bundle).filter((file): file is OutputChunk => file.type === 'chunk');
  const entries = chunks.filter((chunk) => chunk.isEntry);
  if (entries.length !== 1) throw new Error(`qlab:inert-chunks: expected one entry, found ${entries.length}`);
  const entry = entries[0]!.fileName;
  const shared = staticClosure(bundle, entries[0]!).scripts;
  // '' (any view): the entry's imports; a view's name: those and the view module's.
  const preload: Record<string, string[]> = { '': [...shared] };
  for (const chunk of chunks) {
    const view = VIEW_MODULE.exec(chunk.facadeModuleId ?? '')?.[1];
    if (view) preload[view] = [...new Set([...shared, ...staticClosure(bundle, chunk).scripts])];
  }
  const files = chunks.map((chunk) => chunk.fileName);
  const texts = chunks.map(
    (chunk) =>
      `<script type="${CHUNK_TYPE}" data-file="${chunk.fileName}">${scriptText(rewriteImports(chunk, files), chunk.fileName)}</script>`,
  );
  const start = `<script type="module">import ${JSON.stringify(SPECIFIER_PREFIX + entry)};</script>`;
  const withoutEntry = html
    .replace(entryScriptTag(html, entry), '')
    .replace(/<link rel="modulepreload"[^>]*>\s*/g, '');
  // At the end of the body: the page's markup and styles come first; a module script runs after
  // parsing anyway.
  const tail = `${texts.join('\n')}\n<script>${loader(preload)}</script>\n${start}\n`;
  const result = withoutEntry.replace(/<\/body>/, () => `${tail}</body>`);
  const leftover = files.find((file) => result.includes(`./${file}`));
  if (leftover) throw new Error(`qlab:inert-chunks: the HTML still loads ${leftover} from a file`);
  return result;
}

/**
 * Put before `viteSingleFile` (which then inlines the style sheet and finds no script left). The
 * build must split chunks (singlefile's own config would bundle them into one) and emit them all
 * in the HTML's folder (`assetsDir: ''`).
 */
export function inertChunks(): Plugin {
  return {
    name: 'qlab:inert-chunks',
    apply: 'build',
    enforce: 'post',
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const pages = Object.values(bundle).filter((file) => file.fileName.endsWith('.html'));
        if (pages.length !== 1)
          throw new Error(`qlab:inert-chunks: expected one page, found ${pages.length}`);
        const page = pages[0]!;
        if (page.type !== 'asset') return;
        page.source = inlineChunks(String(page.source), bundle);
        for (const file of Object.values(bundle)) if (file.type === 'chunk') delete bundle[file.fileName];
      },
    },
  };
}
