// German and English texts of the parser's errors (codes: ./error-codes.ts). A message says
// what is wrong in the style of a compiler message (lower case, no full stop); a hint, where one
// helps, says what to type instead. Positions in texts are columns as a student counts them:
// 1-based, in characters, with the line only when the input has several lines. (An error's
// start/end stay 0-based UTF-16 offsets: they are for marking, not for reading.)
import type { Lang } from './lang';
import type { ParseError, ParseErrorCode } from './error-codes';

type Params = Readonly<Record<string, string | number>>;
type Text = (p: Params) => string;

export interface ParseMessage {
  readonly de: Text;
  readonly en: Text;
}

function str(p: Params, key: string): string {
  const value = p[key];
  return value === undefined ? '' : String(value);
}

function num(p: Params, key: string): number {
  const value = p[key];
  return typeof value === 'number' ? value : Number(value ?? 0);
}

/** "5", or "line 2, column 5" when the position is not on the first line. */
function position(p: Params, lang: Lang): string {
  const line = num(p, 'openLine');
  const column = num(p, 'openColumn');
  if (line <= 1) return String(column);
  return lang === 'de' ? `Zeile ${line}, Spalte ${column}` : `line ${line}, column ${column}`;
}

/** How each function is called, for "takes 2 arguments: rot(axis, angle)". */
const USAGE: Readonly<Record<string, { de: string; en: string }>> = {
  rot: { de: 'rot(Achse, Winkel)', en: 'rot(axis, angle)' },
  slerp: { de: 'slerp(a, b, t)', en: 'slerp(a, b, t)' },
  euler: { de: 'euler(α, β, γ)', en: 'euler(α, β, γ)' },
  dot: { de: 'dot(a, b)', en: 'dot(a, b)' },
  cross: { de: 'cross(a, b)', en: 'cross(a, b)' },
};

function usage(name: string, lang: Lang): string {
  if (name === '√') return '√x';
  return USAGE[name]?.[lang] ?? `${name}(q)`;
}

function plural(n: number, one: string, many: string): string {
  return `${n} ${n === 1 ? one : many}`;
}

const BRACKET_NAMES_DE: Readonly<Record<string, string>> = { '(': 'die', '[': 'die', '|': 'den', '‖': 'den' };

export const parseMessages: Readonly<Record<ParseErrorCode, ParseMessage>> = {
  'too-long': {
    de: (p) =>
      `die Eingabe ist zu lang: ${str(p, 'length')} Zeichen, erlaubt sind höchstens ${str(p, 'max')}`,
    en: (p) => `the input is too long: ${str(p, 'length')} characters, at most ${str(p, 'max')} are allowed`,
  },
  'too-deep': {
    de: (p) =>
      `zu tief verschachtelt: höchstens ${str(p, 'max')} Ebenen aus Klammern, Vorzeichen und Potenzen`,
    en: (p) => `nested too deeply: at most ${str(p, 'max')} levels of brackets, signs and powers`,
  },
  'too-many-statements': {
    de: (p) => `zu viele Anweisungen: höchstens ${str(p, 'max')}`,
    en: (p) => `too many statements: at most ${str(p, 'max')}`,
  },
  'number-too-long': {
    de: (p) => `diese Zahl hat ${str(p, 'digits')} Ziffern, erlaubt sind höchstens ${str(p, 'max')}`,
    en: (p) => `this number has ${str(p, 'digits')} digits, at most ${str(p, 'max')} are allowed`,
  },
  'unexpected-char': {
    de: (p) => `das Zeichen '${str(p, 'char')}' (${str(p, 'codePoint')}) gehört nicht zur Sprache`,
    en: (p) => `the character '${str(p, 'char')}' (${str(p, 'codePoint')}) is not part of the language`,
  },
  'bad-number': {
    de: () => 'fehlerhafte Zahl',
    en: () => 'malformed number',
  },
  'exponent-notation': {
    de: (p) => `'${str(p, 'text')}' sieht aus wie wissenschaftliche Schreibweise, die es hier nicht gibt`,
    en: (p) => `'${str(p, 'text')}' looks like scientific notation, which is not supported`,
  },
  'bad-subscript': {
    de: () => "nach '_' müssen die Ziffern eines Index folgen",
    en: () => "'_' must be followed by the digits of an index",
  },
  'unexpected-token': {
    de: (p) => `'${str(p, 'found')}' kann hier nicht stehen`,
    en: (p) => `'${str(p, 'found')}' cannot stand here`,
  },
  'unmatched-bracket': {
    de: (p) => `'${str(p, 'found')}' schließt nichts: es gibt keine passende öffnende Klammer`,
    en: (p) => `'${str(p, 'found')}' closes nothing: there is no matching opening bracket`,
  },
  'unclosed-paren': {
    de: (p) => {
      const found = p.found === undefined ? '' : `, gefunden: '${str(p, 'found')}'`;
      const article = BRACKET_NAMES_DE[str(p, 'bracket')] ?? 'die';
      return `'${str(p, 'close')}' erwartet, um ${article} '${str(p, 'bracket')}' bei ${position(p, 'de')} zu schließen${found}`;
    },
    en: (p) => {
      const found = p.found === undefined ? '' : `, found '${str(p, 'found')}'`;
      return `expected '${str(p, 'close')}' to close the '${str(p, 'bracket')}' at ${position(p, 'en')}${found}`;
    },
  },
  'missing-operand': {
    de: (p) => `nach '${str(p, 'op')}' fehlt ein Operand`,
    en: (p) => `'${str(p, 'op')}' needs an operand after it`,
  },
  'missing-operator': {
    de: (p) => `vor '${str(p, 'found')}' fehlt ein Rechenzeichen`,
    en: (p) => `an operator is missing before '${str(p, 'found')}'`,
  },
  'empty-group': {
    de: (p) => `leere Klammer '${str(p, 'bracket')} ${str(p, 'bracket') === '(' ? ')' : ']'}'`,
    en: (p) => `empty brackets '${str(p, 'bracket')} ${str(p, 'bracket') === '(' ? ')' : ']'}'`,
  },
  'unknown-function': {
    de: (p) => `unbekannte Funktion '${str(p, 'name')}'`,
    en: (p) => `unknown function '${str(p, 'name')}'`,
  },
  'wrong-arity': {
    de: (p) =>
      `${str(p, 'name')} braucht ${plural(num(p, 'expected'), 'Argument', 'Argumente')}, nicht ${str(p, 'got')}: ${usage(str(p, 'name'), 'de')}`,
    en: (p) =>
      `${str(p, 'name')} takes ${plural(num(p, 'expected'), 'argument', 'arguments')}, not ${str(p, 'got')}: ${usage(str(p, 'name'), 'en')}`,
  },
  'function-needs-argument': {
    de: (p) =>
      num(p, 'arity') === 1
        ? `${str(p, 'name')} braucht ein Argument: ${str(p, 'name') === '√' ? '√3, √x oder √(…)' : `${str(p, 'name')}(…) oder ${str(p, 'name')} x`}`
        : `${str(p, 'name')} braucht seine Argumente in Klammern: ${usage(str(p, 'name'), 'de')}`,
    en: (p) =>
      num(p, 'arity') === 1
        ? `${str(p, 'name')} needs an argument: ${str(p, 'name') === '√' ? '√3, √x or √(…)' : `${str(p, 'name')}(…) or ${str(p, 'name')} x`}`
        : `${str(p, 'name')} needs its arguments in parentheses: ${usage(str(p, 'name'), 'en')}`,
  },
  'ambiguous-function-argument': {
    de: (p) => `unklar, wie weit das Argument von ${str(p, 'name')} reicht: '${str(p, 'operand')}'`,
    en: (p) => `unclear how far the argument of ${str(p, 'name')} reaches: '${str(p, 'operand')}'`,
  },
  'function-power': {
    de: (p) => `${str(p, 'name')} kann hier nicht mit dieser Potenz stehen`,
    en: (p) => `${str(p, 'name')} cannot take this power here`,
  },
  'vector-size': {
    de: (p) => `ein Vektor braucht genau 3 Komponenten, gefunden: ${str(p, 'got')}`,
    en: (p) => `a vector needs exactly 3 components, found ${str(p, 'got')}`,
  },
  'bracket-entries': {
    de: (p) =>
      `eckige Klammern enthalten einen Ausdruck, [s, v] oder [s, x, y, z]; gefunden: ${str(p, 'got')} Einträge`,
    en: (p) => `square brackets hold one expression, [s, v] or [s, x, y, z]; found ${str(p, 'got')} entries`,
  },
  'assign-to-unit': {
    de: (p) => `'${str(p, 'name')}' ist eine imaginäre Einheit und kann keinen Wert bekommen`,
    en: (p) => `'${str(p, 'name')}' is an imaginary unit and cannot be assigned`,
  },
  'assign-to-constant': {
    de: (p) => `'${str(p, 'name')}' ist die Konstante π und kann keinen Wert bekommen`,
    en: (p) => `'${str(p, 'name')}' is the constant π and cannot be assigned`,
  },
  'invalid-assignment': {
    de: () => 'nur ein einzelner Name kann einen Wert bekommen (q = …)',
    en: () => 'only a single name can be assigned (q = …)',
  },
  'double-star': {
    de: () => "'**' ist keine Potenz",
    en: () => "'**' is not a power",
  },
  'internal-error': {
    de: (p) => `interner Fehler des Parsers (${str(p, 'detail')}); bitte melden`,
    en: (p) => `internal error of the parser (${str(p, 'detail')}); please report it`,
  },
};

/** Hints selected by an error's `params.hint` (and a few that belong to a code). */
export const parseHints: Readonly<Record<string, ParseMessage>> = {
  cross: {
    de: () => 'Für ein Produkt schreibe * oder ·, für das Kreuzprodukt cross(a, b).',
    en: () => 'For a product write * or ·; for the cross product write cross(a, b).',
  },
  divide: { de: () => 'Für die Division schreibe /.', en: () => 'For division write /.' },
  minus: { de: () => 'Für Minus schreibe - oder −.', en: () => 'For minus write - or −.' },
  degree: {
    de: () => 'Für Grad schreibe ° oder deg: 30° oder 30deg.',
    en: () => 'For degrees write ° or deg: 30° or 30deg.',
  },
  braces: { de: () => 'Klammere mit ( ) oder [ ].', en: () => 'Group with ( ) or [ ].' },
  latex: {
    de: () => 'LaTeX-Befehle werden nicht gelesen: schreibe cos(30°), q*, 1/2, ·.',
    en: () => 'LaTeX commands are not read: write cos(30°), q*, 1/2, ·.',
  },
  omicron: {
    de: () => 'Das griechische Omikron ο sieht aus wie das lateinische o: schreibe o.',
    en: () => 'The Greek omicron ο looks like the Latin o: type o.',
  },
  invisible: {
    de: () => 'Ein unsichtbares Steuerzeichen (etwa aus einem kopierten Text): lösche es.',
    en: () => 'An invisible control character (from copied text, say): delete it.',
  },
  prime: {
    de: () => "Ein Strich ' gehört direkt hinter einen Buchstaben: x'.",
    en: () => "A prime ' goes directly after a letter: x'.",
  },
  subscript: {
    de: () => 'Ein Index steht direkt hinter einem Buchstaben: q_1, q1 oder q₁.',
    en: () => 'An index goes directly after a letter: q_1, q1 or q₁.',
  },
  dot: { de: () => 'Für ein Produkt schreibe * oder ·.', en: () => 'For a product write * or ·.' },
  star: {
    de: () => 'Für Produkt oder Konjugation schreibe *.',
    en: () => 'For a product or the conjugate write *.',
  },
  superscript: {
    de: () => 'Nach ⁻ muss eine hochgestellte Ziffer folgen: q⁻¹.',
    en: () => 'A superscript digit must follow ⁻: q⁻¹.',
  },
  'trailing-point': {
    de: () => 'Nach dem Dezimalpunkt müssen Ziffern folgen: 5.0 oder 5.',
    en: () => 'Digits must follow the decimal point: 5.0 or 5.',
  },
  'two-points': {
    de: () =>
      'Eine Zahl hat nur ein Dezimaltrennzeichen; Einträge trennst du in Klammern mit Komma: (1, 2, 3).',
    en: () =>
      'A number has only one decimal separator; separate entries with commas inside brackets: (1, 2, 3).',
  },
  comma: {
    de: () =>
      'Kommas trennen nur in ( ), [ ] und zwischen Funktionsargumenten; ein Dezimalkomma braucht auf beiden Seiten eine Ziffer: 0,5.',
    en: () =>
      'Commas separate entries only inside ( ), [ ] and between function arguments; a decimal comma needs a digit on each side: 0,5.',
  },
  'one-assignment': {
    de: () => "Eine Anweisung hat höchstens ein '='; trenne Anweisungen mit ';'.",
    en: () => "A statement has at most one '='; separate statements with ';'.",
  },
  'conjugate-space': {
    de: () => 'Für die Konjugierte schreibe * direkt hinter den Operanden, ohne Leerzeichen: q*.',
    en: () => 'For the conjugate write * directly after the operand, without a space: q*.',
  },
  'decimal-comma': {
    de: () =>
      'Ein Komma zwischen Ziffern trennt, wo mehrere Kommas in der Klammer stehen oder eine Funktion mehrere Argumente hat: schreibe die Dezimalzahl als 0.5.',
    en: () =>
      'A comma between digits separates where the bracket holds several commas or the function takes several arguments: write the decimal as 0.5.',
  },
  'rot-axis': {
    de: () => 'Schreibe die Achse als einen Vektor: rot((x, y, z), Winkel).',
    en: () => 'Write the axis as one vector: rot((x, y, z), angle).',
  },
  suggestion: {
    de: (p) => `Meintest du ${str(p, 'suggestion')}?`,
    en: (p) => `Did you mean ${str(p, 'suggestion')}?`,
  },
  product: {
    de: (p) => `Für ein Produkt schreibe ${str(p, 'product')}·(…).`,
    en: (p) => `For a product write ${str(p, 'product')}·(…).`,
  },
  parentheses: {
    de: (p) => `Das Argument einer Funktion steht in Klammern: ${str(p, 'suggestion')}(…).`,
    en: (p) => `A function's argument goes in parentheses: ${str(p, 'suggestion')}(…).`,
  },
  'exponent-notation': {
    de: (p) =>
      `Schreibe ${str(p, 'mantissa')}·10^${str(p, 'exponent')} oder die Zahl aus; für ein Vielfaches des Symbols e${str(p, 'exponent')} schreibe ${str(p, 'mantissa')}·e${str(p, 'exponent')}.`,
    en: (p) =>
      `Write ${str(p, 'mantissa')}·10^${str(p, 'exponent')} or the number in full; for a multiple of the symbol e${str(p, 'exponent')} write ${str(p, 'mantissa')}·e${str(p, 'exponent')}.`,
  },
  'missing-operator': {
    de: () => 'Zwischen zwei Zahlen steht ein Rechenzeichen: 2·3.',
    en: () => 'Put an operator between two numbers: 2·3.',
  },
  'empty-group': {
    de: () => 'Schreibe einen Ausdruck in die Klammer.',
    en: () => 'Write an expression inside the brackets.',
  },
  'ambiguous-function-argument': {
    de: (p) => `Schreibe ${str(p, 'name')}(${str(p, 'operand')}), oder setze · hinter das Argument.`,
    en: (p) => `Write ${str(p, 'name')}(${str(p, 'operand')}), or put · after the argument.`,
  },
  'function-power': {
    de: () =>
      'Nur cos, sin und tan nehmen vor dem Argument eine positive ganze Potenz: cos²(x), cos^2 x; sonst schreibe (cos x)^n.',
    en: () =>
      'Only cos, sin and tan take a positive whole power before their argument: cos²(x), cos^2 x; otherwise write (cos x)^n.',
  },
  'assign-to-unit': {
    de: () => 'Wähle einen anderen Namen, z. B. q oder p.',
    en: () => 'Choose another name, for example q or p.',
  },
  'double-star': {
    de: () => 'Schreibe q^2 für eine Potenz; q** ist die Konjugierte der Konjugierten.',
    en: () => 'Write q^2 for a power; q** is the conjugate of the conjugate.',
  },
  'too-deep': {
    de: () => 'Vereinfache den Ausdruck oder teile ihn mit Zuweisungen auf: a = …; b = …',
    en: () => 'Simplify the expression or split it with assignments: a = …; b = …',
  },
};

/** Hints that always belong to a code, whatever its params say. */
const CODE_HINTS: Partial<Record<ParseErrorCode, string>> = {
  'missing-operator': 'missing-operator',
  'exponent-notation': 'exponent-notation',
  'empty-group': 'empty-group',
  'ambiguous-function-argument': 'ambiguous-function-argument',
  'function-power': 'function-power',
  'assign-to-unit': 'assign-to-unit',
  'double-star': 'double-star',
  'too-deep': 'too-deep',
};

/** The message and the hint (null when none helps) of a parse error, in one language. */
export function describeParseError(error: ParseError, lang: Lang): { message: string; hint: string | null } {
  const message = parseMessages[error.code][lang](error.params);
  const ids: string[] = [];
  // an unknown function first names what was probably meant, then how to write it
  if (
    error.code === 'unknown-function' &&
    error.params.suggestion !== undefined &&
    error.params.hint !== 'parentheses'
  ) {
    ids.push('suggestion');
  }
  const hintId = error.params.hint;
  if (typeof hintId === 'string') ids.push(hintId);
  const codeHint = CODE_HINTS[error.code];
  if (codeHint !== undefined) ids.push(codeHint);
  const hints = ids.flatMap((id) => {
    const hint = parseHints[id];
    return hint ? [hint[lang](error.params)] : [];
  });
  return { message, hint: hints.length > 0 ? hints.join(' ') : null };
}

/**
 * One line for a person: the message, then the hint.
 * @example formatParseError(err, 'en') // "expected ')' to close the '(' at 1"
 */
export function formatParseError(error: ParseError, lang: Lang): string {
  const { message, hint } = describeParseError(error, lang);
  return hint === null ? message : `${message}. ${hint}`;
}
