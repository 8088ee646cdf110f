// vite-ascii-page.ts: a script written in ASCII, safe inside a `<script>` element, means what it
// meant. Each case runs the original and the escaped code (as a function body) and compares what
// they return; the expected values are the original's, computed by V8 itself. (A regex's `.source`
// is its text, escapes and all: a regex is compared by what it matches.)
import { describe, expect, it } from 'vitest';
import { asciiScript } from '../../vite-ascii-page';

/** `body` as a script: a function's body, called. */
const script = (body: string) => `(function () {${body}\n})();`;

/** What `code` (a script of one expression) gives. */
const run = (code: string): unknown => new Function(`return ${code}`)();

/** A tag that shows what it was given: the cooked and raw strings and the substitutions. */
const SHOW_TAG = 'const show = (s, ...v) => JSON.stringify([s, s.raw, v]);';

const NON_ASCII = /[^\0-\x7f]/;
const ENDS_SCRIPT = /<\/script|<!--/i;

/** The escaped `body`: ASCII, nothing that ends a script, and the same result. */
function expectSameMeaning(body: string): string {
  const code = script(body);
  const escaped = asciiScript(code, 'case.js');
  expect(escaped).not.toMatch(NON_ASCII);
  expect(escaped).not.toMatch(ENDS_SCRIPT);
  expect(run(escaped)).toEqual(run(code));
  return escaped;
}

describe('asciiScript', () => {
  it('escapes strings, regexes, templates and String.raw alike', () => {
    // (a backslash before a character that needs none: the character itself, or raw, both)
    expectSameMeaning(
      "return ['√2', 'é\\ü', /^[αβ]+$/u.test('βα'), /ü/.test('ü'), `x ${1} ∞ \\√`, '😀'.length];",
    );
    expectSameMeaning('return [String.raw`√\\√ ${2} \\\\∞`, /😀/u.test("😀"), /\\é/.test("é")];');
    // the minifier's alias, declared once
    expectSameMeaning('const d = String.raw; return d`a√b${1}c∞\\é`;');
  });

  it('leaves the template of a name only like the String.raw alias as it is', () => {
    const cases = [
      // a destructured parameter of the same name
      'const r = String.raw; function f({ r }) { return r`√${1}ü`; } return [f({ r: show }), r`∞`];',
      // an array pattern in a block
      'const r = String.raw; { const [r] = [show]; return r`√${1}`; }',
      // an assignment: the name is not a constant
      'let r = String.raw; r = show; return r`√${1}`;',
    ];
    for (const body of cases) {
      const code = script(`${SHOW_TAG} ${body}`);
      const escaped = asciiScript(code, 'case.js');
      expect(run(escaped)).toEqual(run(code));
      expect(escaped).toContain('r`√${1}');
    }
    // An import of the same name (a module: compared by text, not run).
    const imported =
      'import { r } from "./x.js"; export const a = r`√`; export function g() { const r = String.raw; return r`ü`; }';
    const out = asciiScript(imported, 'case.js');
    expect(out).toContain('r`√`');
    expect(out).toContain('r`ü`');
  });

  it('keeps a </script in a template its value, and refuses where it cannot', () => {
    expectSameMeaning(
      'return [String.raw`a</script>b<!--c${1}\\</SCRIPT>`, `x</script>`, "</script>", /<!--/.test("a<!--")];',
    );
    expectSameMeaning('const d = String.raw; return d`</script>`; // a </script> in a comment');
    expect(() => asciiScript(script(`${SHOW_TAG} return show\`</script>\`;`), 'case.js')).toThrow(
      /case\.js has <\/script or <!-- in a template of an unknown tag/,
    );
  });

  it('keeps a line separator a line end outside literals', () => {
    // In a // comment U+2028 ends the comment: the assignment after it runs.
    expect(expectSameMeaning('let a = 1; // note\u2028a = 2;\nreturn a;')).toContain('// note\na = 2');
    // In a block comment it is a line end for semicolon insertion: `return;`.
    expectSameMeaning('return /*\u2028*/ 5;');
    // In a string it is a character; after a backslash, a line continuation (nothing).
    expectSameMeaning('return ["a\u2028b", "a\\\u2029b", `c\\\u2028d`];');
    // White space outside literals, and an identifier.
    expectSameMeaning('const\u00a0ä = 3;\ufeffreturn ä;');
  });

  it('leaves ASCII code without </script as it is', () => {
    const code = 'export const a = "x" < 1 ? `y` : /z/;';
    expect(asciiScript(code, 'case.js')).toBe(code);
  });

  it('fails where an escape is no longer the same code', () => {
    expect(() => asciiScript(script('let a = 1, b = 2; return a </script/.test(b);'), 'case.js')).toThrow(
      /case\.js does not parse once escaped/,
    );
  });
});
