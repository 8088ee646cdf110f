import { describe, expect, it } from 'vitest';
import type { AlgebraErrorCode } from '../../src/algebra';
import { AlgebraError } from '../../src/algebra';
import { describeError } from '../../src/i18n/errors';
import { LANGS } from '../../src/i18n/lang';
import { fromAlgebraError } from '../../src/symbolic/evaluate/eval-error';

// Every code the exact algebra can throw; `satisfies` fails to compile when a code is missing here.
const ALGEBRA_CODES = [
  'division-by-zero',
  'sqrt-of-negative',
  'tan-undefined',
  'too-many-terms',
  'exponent-too-large',
  'exponent-not-integer',
  'number-too-large',
  'invalid-number',
  'out-of-domain',
] as const satisfies readonly AlgebraErrorCode[];
type Missing = Exclude<AlgebraErrorCode, (typeof ALGEBRA_CODES)[number]>;
const complete: Missing extends never ? true : false = true;

describe('the error messages', () => {
  it('word every error of the algebra in German and English, as the engine reports it', () => {
    expect(complete).toBe(true);
    const params = { limit: 5, value: '-4', angle: '90°', exponent: 99, text: 'x', fn: 'ln' };
    for (const code of ALGEBRA_CODES) {
      const reported = fromAlgebraError(new AlgebraError(code, params), { start: 0, end: 1 });
      expect(reported).not.toBeNull();
      const [de, en] = LANGS.map((lang) => describeError(reported!.error, lang).message);
      expect(de, code).not.toMatch(/^Fehler: /);
      expect(en, code).not.toMatch(/^error: /);
      expect(de).not.toBe(en);
      expect(`${de}${en}`, code).not.toContain('?');
    }
  });
});
