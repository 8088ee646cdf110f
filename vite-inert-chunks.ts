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
//
// The chunks the default view's first paint does not run (three.js, the engine worker, the other
// views: two thirds of the script text) are stored packed, gzip and base64 (≈ 35 % of their size),
// unpacked with DecompressionStream when first imported, and written after the app's start (an
// async module script): the first paint's chunks compile while the parser still reads them. Those
// chunks ask V8 to compile all their functions with the script, off the main thread.
// Where it is missing (Firefox 108-112 has import maps but not it), the calculator still works and
// a note says why the rest does not load. Which `?view=` opens which chunk is read from the view
// registry at build time, so a new view cannot be forgotten here.
import { gzipSync } from 'node:zlib';
import { parseAst, type Plugin, type Rolldown } from 'vite';
import { asciiScript, nodes } from './vite-ascii-page';
import { staticClosure } from './vite-boot-preload';

type OutputBundle = Rolldown.OutputBundle;
type OutputChunk = Rolldown.OutputChunk;
type PluginContext = Rolldown.PluginContext;

const SPECIFIER_PREFIX = '@qlab/chunk/';
/** A packed chunk's static import of another packed chunk: the loader writes in its blob: URL. */
const PACKED_PREFIX = '@qlab/packed/';
const CHUNK_TYPE = 'text/x-qlab-chunk';
const QUOTES = ['"', "'", '`'];

/** Shown (once) when a packed chunk is asked for in a browser without DecompressionStream. */
const NO_UNPACKING = {
  de: 'Dieser Browser kann die 3D-Ansichten und Kapitel dieser Datei nicht entpacken (DecompressionStream fehlt). Der Rechner geht; für alles andere einen aktuellen Browser nehmen (Chrome 80, Firefox 113, Safari 16.4 oder neuer).',
  en: 'This browser cannot unpack the 3D views and chapters of this file (no DecompressionStream). The calculator works; for the rest use a current browser (Chrome 80, Firefox 113, Safari 16.4 or newer).',
};

interface LoaderData {
  /** The packed chunks' files (their elements follow the loader's, parsed after it ran). */
  readonly packed: string[];
  /** Per `?view=`: the chunks its first paint imports statically (the entry's too). */
  readonly preload: Record<string, string[]>;
  /** The view of a URL without (or with an unknown) `?view=`. */
  readonly defaultView: string;
  readonly message: typeof NO_UNPACKING;
}

/**
 * Runs before any module script (plain ES5-safe code), after the plain chunks' texts and before the
 * packed ones: plain chunk texts → blob: URLs → an import map. A packed chunk (gzip, base64) gets
 * its blob: URL only when asked for (`__qlabUnpack`, which the chunks' dynamic imports of it call),
 * once the document is parsed, after the packed chunks it imports statically. Then, as
 * vite-boot-preload.ts does for dist/, modulepreload links for the chunks the first view imports
 * statically (a packed one is unpacked ahead): else the browser learns of each level of imports
 * only once the level above is parsed, one trip to the blob store per level.
 */
const loader = (data: LoaderData) => `(function (d) {
  var imports = {};
  var packed = {};
  var unpacked = {};
  var script = function (text) {
    return URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  };
  // The plain chunks come before this script, the packed ones after it (read once parsed).
  var chunks = document.querySelectorAll('script[type="${CHUNK_TYPE}"]:not([data-gzip])');
  var texts = [];
  for (var i = 0; i < chunks.length; i++) texts.push(chunks[i].textContent);
  // One Blob for all (each Blob costs its own round trip); in ASCII a character is a byte.
  var all = new Blob(texts);
  for (var at = 0, k = 0; k < chunks.length; at += texts[k++].length)
    imports['${SPECIFIER_PREFIX}' + chunks[k].getAttribute('data-file')] =
      URL.createObjectURL(all.slice(at, at + texts[k].length, 'text/javascript'));
  for (var p = 0; p < d.packed.length; p++) packed[d.packed[p]] = true;
  var parsed = new Promise(function (done) {
    if (document.readyState !== 'loading') done();
    else document.addEventListener('DOMContentLoaded', function () { done(); });
  });
  var packedText = function (file) {
    return parsed.then(function () {
      return document.querySelector('script[data-gzip][data-file="' + file + '"]').textContent;
    });
  };
  var map = document.createElement('script');
  map.type = 'importmap';
  map.textContent = JSON.stringify({ imports: imports });
  document.currentScript.after(map);
  var told = false;
  var inflate = function (base64) {
    if (typeof DecompressionStream === 'undefined') {
      if (!told && document.body) {
        var note = document.createElement('p');
        note.setAttribute('role', 'alert');
        note.style.cssText = 'margin:0;padding:.75rem 1rem;font:1rem/1.5 system-ui,sans-serif';
        // In both languages, as the page's boot line: the app may not have chosen one yet.
        ['de', 'en'].forEach(function (lang) {
          var line = document.createElement('span');
          line.lang = lang;
          line.textContent = d.message[lang] + ' ';
          note.appendChild(line);
        });
        document.body.prepend(note);
      }
      told = true;
      return Promise.reject(new Error(d.message.en));
    }
    var bytes = Uint8Array.from(atob(base64), function (c) { return c.charCodeAt(0); });
    var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Response(stream).text();
  };
  var unpack = function (file) {
    if (!unpacked[file]) unpacked[file] = packedText(file).then(inflate).then(function (code) {
      var needs = (code.match(/${PACKED_PREFIX.replaceAll('/', '\\/')}[\\w.-]+/g) || []).filter(function (dep, k, all) {
        return all.indexOf(dep) === k;
      });
      return Promise.all(needs.map(function (dep) { return unpack(dep.slice(${PACKED_PREFIX.length})); })).then(function (urls) {
        for (var k = 0; k < needs.length; k++) code = code.split(needs[k]).join(urls[k]);
        return script(code);
      });
    });
    return unpacked[file];
  };
  window.__qlabUnpack = unpack;
  var view = new URLSearchParams(location.search).get('view');
  var own = Object.prototype.hasOwnProperty;
  var ahead = d.preload[view !== null && own.call(d.preload, view) ? view : d.defaultView];
  for (var j = 0; j < ahead.length; j++) {
    if (own.call(packed, ahead[j])) {
      unpack(ahead[j]).catch(function () {}); // the view's import reports it
      continue;
    }
    var link = document.createElement('link');
    link.rel = 'modulepreload';
    link.href = imports['${SPECIFIER_PREFIX}' + ahead[j]];
    document.head.appendChild(link);
  }
})(${JSON.stringify(data)});`;

/**
 * Text inside a `<script>` element: in ASCII, and the HTML parser must not see it end (nor a comment
 * open), which asciiScript sees to; the parser would turn a NUL into U+FFFD.
 */
function scriptText(code: string, file: string): string {
  if (code.includes('\0')) throw new Error(`qlab:inert-chunks: ${file} contains a NUL character`);
  return asciiScript(code, file);
}

/**
 * `./<file>` → the bare specifier of `file`, for every chunk in `files`. With `assetsDir: ''` every
 * chunk lies beside every other, so rolldown writes each import as `"./<file>"` (a dynamic one
 * in backquotes). A packed chunk has no bare specifier: a dynamic import of it asks the loader to
 * unpack it first, a static one (only a packed chunk has one) names it for the loader to fill in.
 */
function rewriteImports(chunk: OutputChunk, files: readonly string[], packed: ReadonlySet<string>): string {
  let code = chunk.code;
  for (const file of files)
    for (const quote of QUOTES) {
      const path = `${quote}./${file}${quote}`;
      if (packed.has(file)) {
        const unpacked = `globalThis.__qlabUnpack(${quote}${file}${quote}).then((url) => import(url))`;
        code = code.replaceAll(`import(${path})`, unpacked);
        code = code.replaceAll(path, `${quote}${PACKED_PREFIX}${file}${quote}`);
      } else code = code.replaceAll(path, `${quote}${SPECIFIER_PREFIX}${file}${quote}`);
    }
  // Any other mention of a chunk's file (a preload list, a single-quoted import) would load nothing.
  for (const file of files) {
    const named = [SPECIFIER_PREFIX, PACKED_PREFIX, ...QUOTES.map((quote) => `__qlabUnpack(${quote}`)];
    const stray = named.reduce((rest, before) => rest.replaceAll(before + file, ''), code).includes(file);
    if (stray) throw new Error(`qlab:inert-chunks: ${chunk.fileName} names ${file} other than by an import`);
  }
  if (!packed.has(chunk.fileName) && code.includes(PACKED_PREFIX))
    throw new Error(`qlab:inert-chunks: ${chunk.fileName} is unpacked but imports a packed chunk`);
  return code;
}

/** The app's style sheet links (vite writes them into the head). */
const STYLE_SHEET = /<link rel="stylesheet"[^>]*>\s*/g;

/** The entry's `<script type="module" src>`, and vite's modulepreload links of its imports. */
function entryScriptTag(html: string, entry: string): RegExp {
  const tag = new RegExp(
    `<script type="module"[^>]*? src="\\./${entry.replaceAll('.', '\\.')}"[^>]*></script>`,
  );
  if (!tag.test(html)) throw new Error(`qlab:inert-chunks: the HTML has no module script for ${entry}`);
  return tag;
}

/**
 * The chunks kept as plain text: what the default view's first paint runs (the entry's and that
 * view's static imports). Every other one is packed, unless packed chunks would import each other
 * in a circle (a blob: URL is fixed once made): then that chunk and its static imports stay plain.
 */
function plainChunks(bundle: OutputBundle, entry: OutputChunk, defaultView: OutputChunk): Set<string> {
  const closure = (chunk: OutputChunk) => staticClosure(bundle, chunk).scripts;
  const plain = new Set([...closure(entry), ...closure(defaultView)]);
  for (const chunk of Object.values(bundle))
    if (chunk.type === 'chunk' && !plain.has(chunk.fileName)) {
      const inCircle = chunk.imports.some((child) => {
        const target = bundle[child];
        return target?.type === 'chunk' && !plain.has(child) && closure(target).includes(chunk.fileName);
      });
      if (inCircle) for (const name of closure(chunk)) plain.add(name);
    }
  return plain;
}

/**
 * V8's explicit compile hint (Chromium 136 on; others ignore the comment): compile every function
 * of the script eagerly, with the script, on a background thread. A first-paint chunk's functions
 * are mostly called before the paint, and else V8 compiles each lazily on the main thread at its
 * first call (≈ 800 functions, ≈ 50 ms of the main thread to the §3.3 derivation). It must stand
 * at the very top of the script.
 */
export const EAGER_COMPILE_HINT = '//# allFunctionsCalledOnLoad\n';

function chunkScript(file: string, code: string, packed: boolean): string {
  const text = scriptText(code, file);
  // The loader cuts the plain chunks out of one Blob by their lengths: a character must be a byte.
  if (!packed && /[^\0-\x7f]/.test(text))
    throw new Error(`qlab:inert-chunks: ${file} is not ASCII once escaped (a template of an unknown tag)`);
  const body = packed ? gzipSync(text, { level: 9 }).toString('base64') : EAGER_COMPILE_HINT + text;
  return `<script type="${CHUNK_TYPE}" data-file="${file}"${packed ? ' data-gzip' : ''}>${body}</script>`;
}

function inlineChunks(html: string, bundle: OutputBundle, views: ViewChunks): string {
  const chunks = Object.values(bundle).filter((file): file is OutputChunk => file.type === 'chunk');
  const entries = chunks.filter((chunk) => chunk.isEntry);
  if (entries.length !== 1) throw new Error(`qlab:inert-chunks: expected one entry, found ${entries.length}`);
  const entry = entries[0]!;
  const shared = staticClosure(bundle, entry).scripts;
  const preload = Object.fromEntries(
    Object.entries(views.chunks).map(([view, chunk]) => [
      view,
      [...new Set([...shared, ...staticClosure(bundle, chunk).scripts])],
    ]),
  );
  const plain = plainChunks(bundle, entry, views.chunks[views.defaultView]!);
  const packed = new Set(chunks.map((chunk) => chunk.fileName).filter((file) => !plain.has(file)));
  const files = chunks.map((chunk) => chunk.fileName);
  const texts = (pack: boolean) =>
    chunks
      .filter((chunk) => packed.has(chunk.fileName) === pack)
      .map((chunk) => chunkScript(chunk.fileName, rewriteImports(chunk, files, packed), pack));
  // async: the app starts once its chunks are compiled, while the packed chunks are still parsed.
  const start = `<script type="module" async>import ${JSON.stringify(SPECIFIER_PREFIX + entry.fileName)};</script>`;
  const styleSheets = html.match(STYLE_SHEET) ?? [];
  const withoutEntry = html
    .replace(entryScriptTag(html, entry.fileName), '')
    .replace(/<link rel="modulepreload"[^>]*>\s*/g, '')
    .replace(STYLE_SHEET, '');
  const loaderText = asciiScript(
    loader({ preload, packed: [...packed], defaultView: views.defaultView, message: NO_UNPACKING }),
    'the loader',
  );
  // At the end of the body, after its markup (the boot note, styled by its own small sheet). The
  // loader as early as it can be, right after the texts it reads: the first paint's chunks then
  // compile while the parser reads on, through the style sheet (≈ 200 KB with its fonts, which
  // viteSingleFile inlines where the link is, before the app's start) and the packed chunks.
  const tail = [
    ...texts(false),
    `<script>${loaderText}</script>`,
    ...styleSheets,
    start,
    ...texts(true),
    '',
  ].join('\n');
  const result = withoutEntry.replace(/<\/body>/, () => `${tail}</body>`);
  const leftover = files.find((file) => result.includes(`./${file}`));
  if (leftover) throw new Error(`qlab:inert-chunks: the HTML still loads ${leftover} from a file`);
  return result;
}

export interface InertChunkOptions {
  /** The module that imports each view's module by `view: () => import(…)` (view-registry.ts). */
  readonly viewRegistry: RegExp;
  /** Every `?view=` (url-state.ts): each must have its module in the registry. */
  readonly views: readonly string[];
  /** The view of a URL without `?view=`. */
  readonly defaultView: string;
}

interface ViewChunks {
  readonly chunks: Record<string, OutputChunk>;
  readonly defaultView: string;
}

/**
 * `?view=` → the chunk of its module, read from the build: the view registry's properties whose
 * value imports a module (directly, or through a constant that does), each resolved as the
 * registry's import and found in the chunk that holds it.
 */
async function viewChunks(
  context: PluginContext,
  bundle: OutputBundle,
  options: InertChunkOptions,
): Promise<ViewChunks> {
  const chunks = Object.values(bundle).filter((file): file is OutputChunk => file.type === 'chunk');
  const registry = chunks.flatMap((chunk) => chunk.moduleIds).find((id) => options.viewRegistry.test(id));
  const code = registry ? context.getModuleInfo(registry)?.code : null;
  if (!registry || !code) throw new Error('qlab:inert-chunks: the build has no view registry');
  const found: Record<string, OutputChunk> = {};
  for (const [view, specifier] of Object.entries(viewImports(code))) {
    const id = (await context.resolve(specifier, registry))?.id;
    const chunk = chunks.find((c) => id !== undefined && c.moduleIds.includes(id));
    if (!chunk) throw new Error(`qlab:inert-chunks: view ${view}: no chunk holds ${specifier}`);
    found[view] = chunk;
  }
  const missing = [...options.views, options.defaultView].filter((view) => !found[view]);
  if (missing.length > 0)
    throw new Error(`qlab:inert-chunks: the view registry imports no module for ${missing.join(', ')}`);
  return { chunks: found, defaultView: options.defaultView };
}

/** The registry's `name: () => import('…')` (or `name: constant`, the constant such a function). */
function viewImports(code: string): Record<string, string> {
  const ast = parseAst(code);
  const imported = (node: unknown): string | null => {
    const found = [...nodes(node)].filter((n) => n.type === 'ImportExpression');
    const source = found.length === 1 ? (found[0]!.source as { value?: unknown }) : null;
    return typeof source?.value === 'string' ? source.value : null;
  };
  const constants = new Map<string, string>();
  for (const node of nodes(ast))
    if (node.type === 'VariableDeclarator' && (node.id as { type: string }).type === 'Identifier') {
      const specifier = imported(node.init);
      if (specifier) constants.set((node.id as { name: string }).name, specifier);
    }
  const views: Record<string, string> = {};
  for (const node of nodes(ast)) {
    if (node.type !== 'Property') continue;
    const key = node.key as { type: string; name?: string; value?: unknown };
    const name = key.type === 'Identifier' ? key.name : typeof key.value === 'string' ? key.value : null;
    const value = node.value as { type: string; name?: string };
    const specifier = value.type === 'Identifier' ? constants.get(value.name!) : imported(value);
    if (name && specifier) views[name] = specifier;
  }
  return views;
}

/**
 * Put before `viteSingleFile` (which then inlines the style sheet and finds no script left). The
 * build must split chunks (singlefile's own config would bundle them into one) and emit them all
 * in the HTML's folder (`assetsDir: ''`).
 */
export function inertChunks(options: InertChunkOptions): Plugin {
  return {
    name: 'qlab:inert-chunks',
    apply: 'build',
    enforce: 'post',
    generateBundle: {
      order: 'post',
      async handler(_options, bundle) {
        const pages = Object.values(bundle).filter((file) => file.fileName.endsWith('.html'));
        if (pages.length !== 1)
          throw new Error(`qlab:inert-chunks: expected one page, found ${pages.length}`);
        const page = pages[0]!;
        if (page.type !== 'asset') return;
        page.source = inlineChunks(String(page.source), bundle, await viewChunks(this, bundle, options));
        for (const file of Object.values(bundle)) if (file.type === 'chunk') delete bundle[file.fileName];
      },
    },
  };
}
