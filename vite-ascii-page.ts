// The single file in ASCII alone. Chromium decodes an HTML page that has a single non-ASCII byte
// near its top (a "ü" in the description) into two-byte text, which costs about three times what
// the decoding of an ASCII page costs (traced from file://, 1.6 MB: ≈ 53 ms against ≈ 17 ms of the
// main thread), and every chunk's text then stays two-byte through textContent and the Blob. The
// same characters written as escapes mean the same to the browser: \uXXXX in scripts, \XXXXXX in
// style sheets, &#xXXXX; in the markup.
import { parseAst, type Plugin } from 'vite';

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

/** The names `pattern` binds or assigns: `a`, `{ a, b: [c] }`, `[a = 1, ...b]`. */
function patternNames(pattern: unknown): string[] {
  const node = pattern as (Node & Record<string, unknown>) | null;
  switch (node?.type) {
    case 'Identifier':
      return [node.name as string];
    case 'ObjectPattern':
      return (node.properties as Node[]).flatMap((p) =>
        patternNames(p.type === 'RestElement' ? p.argument : p.value),
      );
    case 'ArrayPattern':
      return (node.elements as unknown[]).flatMap(patternNames);
    case 'AssignmentPattern':
      return patternNames(node.left);
    case 'RestElement':
      return patternNames(node.argument);
    default:
      return []; // a member expression, or nothing
  }
}

/** Every name `node` declares, imports or assigns to (so a name written once is a constant). */
function writtenNames(node: Node): string[] {
  if (node.type === 'VariableDeclarator') return patternNames(node.id);
  if (/Function/.test(node.type)) return [node.id, ...(node.params as unknown[])].flatMap(patternNames);
  if (node.type === 'CatchClause') return patternNames(node.param);
  if (/^Class/.test(node.type)) return patternNames(node.id);
  if (/^Import\w*Specifier$/.test(node.type)) return patternNames(node.local);
  if (node.type === 'AssignmentExpression') return patternNames(node.left);
  if (node.type === 'UpdateExpression') return patternNames(node.argument);
  if (/^For(In|Of)Statement$/.test(node.type)) return patternNames(node.left);
  return [];
}

const isStringRaw = (node: Node | undefined) =>
  node?.type === 'MemberExpression' &&
  (node.object as Node).type === 'Identifier' &&
  (node.object as { name: string }).name === 'String' &&
  (node.property as { name?: string }).name === 'raw';

/**
 * Where a literal's text is, and how it may be escaped: in a string, a regex or an untagged
 * template an escape means the character (`\u221a` is `√`); a tag reads a template's raw text,
 * where `\u221a` stays six characters. String.raw concatenates raw text and substitutions alike, so
 * there a character becomes a substitution; another tag's template cannot be changed at all.
 */
type LiteralKind = 'escapable' | 'raw' | 'tagged';

interface Span {
  start: number;
  end: number;
  kind: LiteralKind | 'code';
}

/**
 * The literals of `code` in order: strings, regexes and templates' text parts. String.raw counts
 * directly, or as a name written once, `d = String.raw` (the minifier writes it so), unless
 * `String` is a name of the code's own.
 */
function literalSpans(code: string): Span[] {
  const all = [...nodes(parseAst(code))];
  const written = new Map<string, number>();
  for (const name of all.flatMap(writtenNames)) written.set(name, (written.get(name) ?? 0) + 1);
  const rawAliases = new Set(
    all
      .filter((node) => node.type === 'VariableDeclarator' && isStringRaw(node.init as Node))
      .flatMap((node) => patternNames(node.id))
      .filter((name) => written.get(name) === 1),
  );
  const isRawTag = (tag: Node & { name?: string }) =>
    !written.has('String') && (isStringRaw(tag) || (tag.type === 'Identifier' && rawAliases.has(tag.name!)));
  const tagged = new Map<unknown, LiteralKind>();
  for (const node of all)
    if (node.type === 'TaggedTemplateExpression')
      tagged.set(node.quasi, isRawTag(node.tag as Node) ? 'raw' : 'tagged');
  const spans: Span[] = [];
  for (const node of all) {
    if (node.type === 'Literal' && (typeof node.value === 'string' || node.regex))
      spans.push({ start: node.start, end: node.end, kind: 'escapable' });
    if (node.type === 'TemplateLiteral') {
      const kind = tagged.get(node) ?? 'escapable';
      for (const { start, end } of node.quasis as Node[]) spans.push({ start, end, kind });
    }
  }
  // by position: a literal inside a template's `${…}` comes after the template in the AST
  return spans.sort((a, b) => a.start - b.start);
}

/**
 * `text` as a JavaScript string's escapes: \uXXXX per UTF-16 unit (also valid in regexes), and a
 * `<` as \x3C (where it would open `</script` or `<!--`).
 */
const jsEscapes = (text: string) =>
  [...text]
    .flatMap((char) => (char.length === 2 ? [char[0]!, char[1]!] : [char]))
    .map((unit) =>
      unit === '<'
        ? '\\x3C'
        : unit.charCodeAt(0) < 0x80
          ? unit
          : `\\u${unit.charCodeAt(0).toString(16).padStart(4, '0')}`,
    )
    .join('');

/**
 * Outside a literal (code or a comment): a line separator as a newline (it ends a `//` comment
 * and counts for semicolon insertion: an escape would do neither), other white space as a space,
 * anything else (only in identifiers or comments) as an identifier's escape, \u{…}.
 */
const codeEscapes = (text: string) =>
  [...text]
    .map((char) =>
      /[\u2028\u2029]/.test(char)
        ? '\n'
        : /\s/.test(char)
          ? ' '
          : char === '<'
            ? '\\x3C'
            : `\\u{${char.codePointAt(0)!.toString(16)}}`,
    )
    .join('');

/**
 * A run of non-ASCII characters, or a `<` that opens `</script` or `<!--` (the HTML parser would end
 * the script there, or read on past its end), with the backslash that escapes its first one, if any.
 */
const RUN = /(?<!\\)((?:\\\\)*)(\\?)([\u0080-\uffff]+|<(?=\/script|!--))/gi;

/** A RUN as the place it stands in (a literal of `kind`, or code) allows it to be escaped. */
function escapeRun(
  match: string,
  even: string,
  backslash: string,
  run: string,
  kind: Span['kind'],
  file: string,
) {
  if (kind === 'code') return even + backslash + codeEscapes(run);
  if (kind === 'tagged') {
    if (run !== '<') return match; // the page is then not ASCII, which the offline test reports
    throw new Error(`qlab:ascii-page: ${file} has </script or <!-- in a template of an unknown tag`);
  }
  // A backslash before a line separator continues the line: both stand for nothing.
  const cooked = backslash ? run.replace(/^[\u2028\u2029]/, '') : run;
  // An escaped character (`\√` is `√` in a string or regex) is escaped as one: `\u221a`.
  if (kind === 'escapable') return even + jsEscapes(cooked);
  // In a raw template the backslash is text: it goes into the substitution too.
  return `${even}\${"${backslash ? '\\\\' : ''}${jsEscapes(run)}"}`;
}

/**
 * `code` in ASCII and safe inside a `<script>` element, same meaning: every non-ASCII character,
 * and each `<` of a `</script` or `<!--`, escaped as the literal it stands in allows (see
 * LiteralKind; outside a literal, codeEscapes). A template of another tag than String.raw keeps its
 * non-ASCII characters (then the page is not ASCII, which the offline test reports); a `</script`
 * there fails the build.
 */
export function asciiScript(code: string, file: string): string {
  if (!/[\u0080-\uffff]|<(\/script|!--)/i.test(code)) return code;
  const spans = literalSpans(code);
  let next = 0; // the first span that does not end before the match (matches come in order)
  const out = code.replace(RUN, (match, even: string, backslash: string, run: string, from: number) => {
    const at = from + even.length + backslash.length;
    while (next < spans.length && spans[next]!.end <= at) next++;
    const span = spans[next];
    const kind = span && span.start <= at ? span.kind : 'code';
    return escapeRun(match, even, backslash, run, kind, file);
  });
  try {
    parseAst(out);
  } catch (error) {
    // e.g. `a <!--b` in code (in a comment the escape is harmless)
    throw new Error(`qlab:ascii-page: ${file} does not parse once escaped`, { cause: error });
  }
  return out;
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
