// Generated input of the quaternion language, shared by the engine's fuzzer and the browser's
// (tests/browser/fuzz.test.ts): well-formed expressions from a small grammar, and strings over the
// language's alphabet (mostly malformed).
import fc from 'fast-check';

export const { expr } = fc.letrec<{ expr: string; atom: string }>((tie) => ({
  atom: fc.oneof(
    fc.constantFrom(
      '0',
      '1',
      '2',
      '0,5',
      '3/4',
      'i',
      'j',
      'k',
      'a',
      'b',
      'θ',
      'pi',
      '30°',
      '45°',
      '√3',
      '(0, 0, 1)',
      '[1, (0, 1, 1)]',
    ),
    fc.integer({ min: -9, max: 99 }).map(String),
  ),
  expr: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    tie('atom'),
    fc
      .tuple(tie('expr'), fc.constantFrom(' + ', ' - ', ' * ', ' · ', ' / ', ''), tie('expr'))
      .map(([a, op, b]) => `(${a})${op}(${b})`),
    tie('expr').map((a) => `(${a})*`),
    fc.tuple(tie('expr'), fc.integer({ min: -3, max: 4 })).map(([a, n]) => `(${a})^${n}`),
    fc
      .tuple(
        fc.constantFrom(
          'conj',
          'inv',
          'norm',
          'normalize',
          'sqrt',
          'cos',
          'sin',
          'tan',
          'exp',
          'log',
          'matrix',
          'polar',
          'axis',
          'angle',
        ),
        tie('expr'),
      )
      .map(([f, a]) => `${f}(${a})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `rot(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `dot(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `cross(${a}, ${b})`),
    fc.tuple(tie('expr'), tie('expr'), tie('expr')).map(([a, b, c]) => `slerp(${a}, ${b}, ${c})`),
    fc.tuple(tie('expr'), tie('expr'), tie('expr')).map(([a, b, c]) => `euler(${a}, ${b}, ${c})`),
    fc.tuple(tie('expr'), tie('expr')).map(([a, b]) => `q = ${a}; p = ${b}; q*p*conj(q)`),
    tie('expr').map((a) => `|${a}|`),
  ),
}));

/** Strings over the language's alphabet, up to 40 symbols. */
export const languageString = fc
  .array(
    fc.constantFrom(
      ...'0123456789 ,.+-*/^()[]|ijkabqpθπ°√·=;'.split(''),
      'cos',
      'rot',
      'conj',
      'inv',
      'slerp',
    ),
    {
      maxLength: 40,
    },
  )
  .map((a) => a.join(''));
