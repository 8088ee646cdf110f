// German and English texts of the evaluation errors (codes: ./error-codes.ts), in the
// style of the parse messages: what is wrong, lower case, no full stop; then a hint where one helps.
import type { EvalErrorCode } from './error-codes';
import type { Lang } from './lang';

type Params = Readonly<Record<string, string | number>>;
type Text = (p: Params) => string;

interface EvalMessage {
  readonly de: Text;
  readonly en: Text;
  readonly hint?: { readonly de: Text; readonly en: Text };
}

const str = (p: Params, key: string): string => String(p[key] ?? '?');

// accusative: "erwartet einen Vektor, bekommt eine Quaternion"
const KIND_DE: Readonly<Record<string, string>> = {
  scalar: 'einen Skalar',
  quaternion: 'eine Quaternion',
  vector: 'einen Vektor',
  matrix: 'eine Matrix',
};
const KIND_EN: Readonly<Record<string, string>> = {
  scalar: 'a scalar',
  quaternion: 'a quaternion',
  vector: 'a vector',
  matrix: 'a matrix',
};
const kindDe = (p: Params, key: string): string => KIND_DE[str(p, key)] ?? str(p, key);
const kindEn = (p: Params, key: string): string => KIND_EN[str(p, key)] ?? str(p, key);

function notRotationDe(p: Params): string {
  switch (str(p, 'reason')) {
    case 'size':
      return `die Matrix hat ${str(p, 'rows')} Zeilen und ${str(p, 'cols')} Spalten statt 3 × 3`;
    case 'orthonormal':
      return str(p, 'row') === str(p, 'other')
        ? `Zeile ${str(p, 'row')} hat nicht die Länge 1 (ihr Betragsquadrat ist ${str(p, 'value')})`
        : `die Zeilen ${str(p, 'row')} und ${str(p, 'other')} stehen nicht senkrecht (Skalarprodukt ${str(p, 'value')})`;
    default:
      return `det M = ${str(p, 'value')}, nicht 1${p.reflection === 1 ? ' (eine Spiegelung)' : ''}`;
  }
}

function notRotationEn(p: Params): string {
  switch (str(p, 'reason')) {
    case 'size':
      return `the matrix has ${str(p, 'rows')} rows and ${str(p, 'cols')} columns instead of 3 × 3`;
    case 'orthonormal':
      return str(p, 'row') === str(p, 'other')
        ? `row ${str(p, 'row')} does not have length 1 (its squared length is ${str(p, 'value')})`
        : `rows ${str(p, 'row')} and ${str(p, 'other')} are not perpendicular (dot product ${str(p, 'value')})`;
    default:
      return `det M = ${str(p, 'value')}, not 1${p.reflection === 1 ? ' (a reflection)' : ''}`;
  }
}

export const evalMessages: Readonly<Record<EvalErrorCode, EvalMessage>> = {
  'type-mismatch': {
    de: (p) => `${str(p, 'op')} erwartet hier ${kindDe(p, 'expected')}, bekommt aber ${kindDe(p, 'got')}`,
    en: (p) => `${str(p, 'op')} expects ${kindEn(p, 'expected')} here but got ${kindEn(p, 'got')}`,
  },
  'divide-by-quaternion': {
    de: () => 'durch eine Quaternion kann man nicht einfach teilen',
    en: () => 'cannot divide by a quaternion',
    hint: {
      de: () => 'schreibe inv(p)·q oder q·inv(p): das ist nicht dasselbe, da Quaternionen nicht kommutieren',
      en: () => 'write inv(p)·q or q·inv(p): they differ, since quaternions do not commute',
    },
  },
  'inverse-of-zero': {
    de: () => 'die Quaternion 0 hat kein Inverses',
    en: () => 'the quaternion 0 has no inverse',
    hint: { de: () => 'q⁻¹ = q*/‖q‖² braucht ‖q‖ ≠ 0', en: () => 'q⁻¹ = q*/‖q‖² needs ‖q‖ ≠ 0' },
  },
  'zero-quaternion': {
    de: (p) => `${str(p, 'op')} ist für die Quaternion 0 nicht definiert`,
    en: (p) => `${str(p, 'op')} is not defined for the quaternion 0`,
  },
  'zero-axis': {
    de: () => 'der Nullvektor ist keine Drehachse',
    en: () => 'the zero vector is not a rotation axis',
    hint: { de: () => 'zum Beispiel rot((0, 0, 1), 60°)', en: () => 'for example rot((0, 0, 1), 60°)' },
  },
  'power-too-large': {
    de: (p) => `der Exponent ${str(p, 'exponent')} ist zu groß (höchstens ${str(p, 'limit')})`,
    en: (p) => `the exponent ${str(p, 'exponent')} is too large (at most ${str(p, 'limit')})`,
  },
  'expansion-too-large': {
    de: (p) =>
      `diese Potenz ergäbe bis zu ${str(p, 'terms')} Terme mit bis zu ${str(p, 'digits')} Stellen, etwa ${str(p, 'kilobytes')} KB Text (höchstens ${str(p, 'limit')} KB werden ausgerechnet)`,
    en: (p) =>
      `this power would expand to up to ${str(p, 'terms')} terms with up to ${str(p, 'digits')} digits, about ${str(p, 'kilobytes')} KB of text (at most ${str(p, 'limit')} KB are worked out)`,
    hint: {
      de: () => 'einen kleineren Exponenten oder weniger Summanden verwenden',
      en: () => 'use a smaller exponent or fewer summands',
    },
  },
  'value-too-large': {
    de: (p) =>
      `dieses Ergebnis wäre etwa ${str(p, 'kilobytes')} KB Text lang (höchstens ${str(p, 'limit')} KB werden ausgerechnet)`,
    en: (p) =>
      `this result would be about ${str(p, 'kilobytes')} KB of text (at most ${str(p, 'limit')} KB are worked out)`,
    hint: {
      de: () => 'weniger oder kleinere Faktoren, oder weniger ineinander geschachtelte Funktionen',
      en: () => 'use fewer or smaller factors, or nest fewer functions',
    },
  },
  'power-not-integer': {
    de: () => 'der Exponent muss eine ganze Zahl sein',
    en: () => 'the exponent must be a whole number',
    hint: { de: () => 'für Wurzeln: sqrt(x)', en: () => 'for roots: sqrt(x)' },
  },
  'log-undefined': {
    de: () => 'der Logarithmus ist hier nicht definiert (0 oder eine negative reelle Zahl)',
    en: () => 'the logarithm is not defined here (0 or a negative real number)',
  },
  'slerp-opposite': {
    de: () => 'slerp zwischen entgegengesetzten Quaternionen ist nicht eindeutig',
    en: () => 'slerp between opposite quaternions is not unique',
  },
  'not-a-rotation-matrix': {
    de: (p) => `quat erwartet eine Drehmatrix: ${notRotationDe(p)}`,
    en: (p) => `quat expects a rotation matrix: ${notRotationEn(p)}`,
    hint: {
      de: () =>
        'eine Drehmatrix ist 3×3, orthonormal (M·Mᵀ = I) und hat det M = 1, z. B. matrix(q) oder euler(α, β, γ)',
      en: () =>
        'a rotation matrix is 3×3, orthonormal (M·Mᵀ = I) and has det M = 1, e.g. matrix(q) or euler(α, β, γ)',
    },
  },
  'needs-numbers': {
    de: (p) =>
      `${str(p, 'op')} braucht Zahlen: mit Variablen lassen sich Vorzeichen und Fall nicht entscheiden`,
    en: (p) => `${str(p, 'op')} needs numbers: with variables the signs and the case cannot be decided`,
    hint: {
      de: () => 'zum Beispiel angles(rot((0, 0, 1), 30°)) oder quat(euler(30°, 45°, 0))',
      en: () => 'for example angles(rot((0, 0, 1), 30°)) or quat(euler(30°, 45°, 0))',
    },
  },
  'matrix-size': {
    de: (p) => `die Matrizen passen für ${str(p, 'op')} nicht zusammen`,
    en: (p) => `the matrix sizes do not fit for ${str(p, 'op')}`,
  },
  'unknown-variable': {
    de: (p) => `unbekannte Variable ${str(p, 'name')}`,
    en: (p) => `unknown variable ${str(p, 'name')}`,
  },
  'division-by-zero': { de: () => 'Division durch 0', en: () => 'division by 0' },
  'sqrt-of-negative': {
    de: (p) => `die Wurzel aus der negativen Zahl ${str(p, 'value')} ist nicht reell`,
    en: (p) => `the square root of the negative number ${str(p, 'value')} is not real`,
  },
  'tan-undefined': {
    de: (p) => `der Tangens ist bei ${str(p, 'angle')} nicht definiert`,
    en: (p) => `the tangent is not defined at ${str(p, 'angle')}`,
  },
  'too-many-terms': {
    de: (p) => `die Rechnung ergäbe zu viele Terme (mehr als ${str(p, 'limit')})`,
    en: (p) => `the working would produce too many terms (more than ${str(p, 'limit')})`,
    hint: {
      de: () => 'weniger Symbole oder kleinere Potenzen verwenden',
      en: () => 'use fewer symbols or smaller powers',
    },
  },
  'exponent-not-integer': {
    de: () => 'der Exponent muss eine ganze Zahl sein',
    en: () => 'the exponent must be a whole number',
  },
  'number-too-large': {
    de: (p) => `eine Zahl ist zu groß (mehr als ${str(p, 'limit')} Stellen)`,
    en: (p) => `a number is too large (more than ${str(p, 'limit')} digits)`,
  },
  'invalid-number': {
    de: (p) => `„${str(p, 'text')}“ ist keine gültige Zahl`,
    en: (p) => `"${str(p, 'text')}" is not a valid number`,
  },
  'out-of-domain': {
    de: (p) => `${str(p, 'fn')} ist bei ${str(p, 'value')} nicht (reell) definiert`,
    en: (p) => `${str(p, 'fn')} is not defined (over the reals) at ${str(p, 'value')}`,
  },
  'empty-input': {
    de: () => 'die Eingabe ist leer',
    en: () => 'the input is empty',
    hint: { de: () => 'zum Beispiel (1 + j + k)(1 + i)', en: () => 'for example (1 + j + k)(1 + i)' },
  },
  'internal-error': {
    de: (p) => `interner Fehler (${str(p, 'detail')}); bitte melden`,
    en: (p) => `internal error (${str(p, 'detail')}); please report it`,
  },
};

function isEvalCode(code: string): code is EvalErrorCode {
  return Object.prototype.hasOwnProperty.call(evalMessages, code);
}

/** Message and hint of an evaluation error; null when the code is not an evaluation error. */
export function describeEvalError(
  error: { readonly code: string; readonly params: Params },
  lang: Lang,
): { message: string; hint: string | null } | null {
  if (!isEvalCode(error.code)) return null;
  const m = evalMessages[error.code];
  return { message: m[lang](error.params), hint: m.hint ? m.hint[lang](error.params) : null };
}
