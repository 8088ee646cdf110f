// The single file in ASCII alone. Chromium decodes an HTML page that has a single non-ASCII byte
// near its top (a "ü" in the description) into two-byte text, which costs about three times what
// the decoding of an ASCII page costs (traced from file://, 1.6 MB: ≈ 53 ms against ≈ 17 ms of the
// main thread), and every chunk's text then stays two-byte through textContent and the Blob. The
// same characters written as escapes mean the same to the browser: \uXXXX in scripts, \XXXXXX in
// style sheets, &#xXXXX; in the markup.
import { parseAst, type Plugin } from 'vite';

const NON_ASCII = /[\u0080-\uffff]/;

interface Node {
  type: string;
  start: number;
  end: number;
  [key: string]: unknown;
}

/** Every node of `root`, depth first. */
export function* nodes(root: unknown): Generator<Node> {
  if (Array.isArray(root)) for (const item of root) yield* nodes(item);
  else if (root && typeof root === 'object') {
    if (typeof (root as Node).type === 'string') yield root as Node;
    for (const value of Object.values(root)) if (value && typeof value === 'object') yield* nodes(value);
  }
}

const isStringRaw = (node: Node | undefined) =>
  node?.type === 'MemberExpression' &&
  (node.object as Node).type === 'Identifier' &&
  (node.object as { name: string }).name === 'String' &&
  (node.property as { name?: string }).name === 'raw';

/**
 * The templates whose raw text a tag reads (a `\u2713` there is six characters, not one): each
 * quasi's range, and whether its tag is String.raw (directly, or a name declared once, as
 * `d = String.raw`; the minifier writes it so), which concatenates raw text and substitutions alike.
 */
function taggedQuasis(code: string): { start: number; end: number; raw: boolean }[] {
  const all = [...nodes(parseAst(code))];
  const declared = new Map<string, number>();
  const rawAliases = new Set<string>();
  for (const node of all) {
    const names: unknown[] = [];
    if (node.type === 'VariableDeclarator') names.push(node.id);
    if (/Function/.test(node.type)) names.push(node.id, ...(node.params as unknown[]));
    if (node.type === 'CatchClause') names.push(node.param);
    if (/^Class/.test(node.type)) names.push(node.id);
    for (const id of names) {
      const name =
        (id as { type?: string; name?: string } | null)?.type === 'Identifier'
          ? (id as { name: string }).name
          : null;
      if (name) declared.set(name, (declared.get(name) ?? 0) + 1);
    }
    if (node.type === 'VariableDeclarator' && isStringRaw(node.init as Node))
      rawAliases.add((node.id as { name: string }).name);
  }
  return all
    .filter((node) => node.type === 'TaggedTemplateExpression')
    .flatMap((node) => {
      const tag = node.tag as Node & { name?: string };
      const raw =
        isStringRaw(tag) ||
        (tag.type === 'Identifier' && rawAliases.has(tag.name!) && declared.get(tag.name!) === 1);
      return ((node.quasi as { quasis: Node[] }).quasis ?? []).map(({ start, end }) => ({ start, end, raw }));
    });
}

/** `text` as a JavaScript string's escapes: \uXXXX per UTF-16 unit (also valid in regexes). */
const jsEscapes = (text: string) =>
  [...text]
    .flatMap((char) => (char.length === 2 ? [char[0]!, char[1]!] : [char]))
    .map((unit) =>
      unit.charCodeAt(0) < 0x80 ? unit : `\\u${unit.charCodeAt(0).toString(16).padStart(4, '0')}`,
    )
    .join('');

/** A run of non-ASCII characters, with the backslash that escapes its first one, if any. */
const RUN = /(?<!\\)((?:\\\\)*)(\\?)([\u0080-\uffff]+)/g;

/**
 * `code` with every non-ASCII character escaped, same meaning. In a String.raw template a run
 * becomes a substitution, `${"\u221a"}`; in a template of another tag it stays as it is (then the
 * page is not ASCII, which the offline test reports).
 */
export function asciiScript(code: string, file: string): string {
  if (!NON_ASCII.test(code)) return code;
  // by position: a tagged template inside another's `${…}` comes after the outer one in the AST
  const quasis = taggedQuasis(code).sort((a, b) => a.start - b.start);
  let out = '';
  let last = 0;
  for (const quasi of quasis) {
    out += escapeRuns(code.slice(last, quasi.start), (run) => jsEscapes(run));
    const text = code.slice(quasi.start, quasi.end);
    out += quasi.raw ? escapeRuns(text, (run) => `\${"${jsEscapes(run)}"}`) : text;
    last = quasi.end;
  }
  out += escapeRuns(code.slice(last), (run) => jsEscapes(run));
  try {
    parseAst(out);
  } catch (error) {
    throw new Error(`qlab:ascii-page: ${file} does not parse once escaped`, { cause: error });
  }
  return out;
}

/** `text` with each non-ASCII run (with its escaping backslash) replaced by `escape(run)`. */
function escapeRuns(text: string, escape: (run: string) => string): string {
  if (!NON_ASCII.test(text)) return text;
  // An escaped character (`\√` is `√` in a string or regex) is escaped as one: `\u221a`.
  return text.replace(RUN, (_match, evenBackslashes: string, backslash: string, run: string) => {
    const escaped = escape(run);
    if (!backslash) return evenBackslashes + escaped;
    // In a raw template the backslash is text: it goes into the substitution too.
    return escaped.startsWith('${"')
      ? `${evenBackslashes}\${"\\\\${escaped.slice(3)}`
      : evenBackslashes + escaped;
  });
}

const codePoints = (text: string, escape: (point: number) => string) =>
  text.replace(/[\u{80}-\u{10ffff}]/gu, (char) => escape(char.codePointAt(0)!));

/**
 * The page's markup and style sheets in ASCII (its scripts are, by asciiScript): a character
 * reference in markup and attributes, a CSS escape (ended by a space, which it consumes) in
 * `<style>`. A script left non-ASCII (a template of an unknown tag) is kept as it is.
 */
export function asciiMarkup(html: string): string {
  return html
    .split(/(<script\b[^>]*>[\s\S]*?<\/script>|<style\b[^>]*>[\s\S]*?<\/style>)/i)
    .map((part) => {
      if (/^<script/i.test(part)) return part;
      if (/^<style/i.test(part)) return codePoints(part, (point) => `\\${point.toString(16)} `);
      return codePoints(part, (point) => `&#x${point.toString(16)};`);
    })
    .join('');
}

/** Put after `viteSingleFile`: the page, its style sheet inlined, in ASCII. */
export function asciiPage(): Plugin {
  return {
    name: 'qlab:ascii-page',
    apply: 'build',
    enforce: 'post',
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        for (const file of Object.values(bundle))
          if (file.type === 'asset' && file.fileName.endsWith('.html'))
            file.source = asciiMarkup(String(file.source));
      },
    },
  };
}
