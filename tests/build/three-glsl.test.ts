// vite-three-glsl.ts: `#if` expressions in three values, and GLSL without the branches they decide.
import { describe, expect, it } from 'vitest';
import { evaluate, specialise, type Assumed } from '../../vite-three-glsl';

const assumed: Assumed = {
  undefinedMacros: new Set(['USE_FOG', 'USE_SKINNING']),
  values: new Map([['NUM_POINT_LIGHTS', 0]]),
};

describe('evaluate', () => {
  it.each([
    ['defined( USE_FOG )', 0],
    ['defined USE_FOG', 0],
    ['! defined( USE_FOG )', 1],
    ['defined( USE_MAP )', undefined],
    ['defined( USE_MAP ) || defined( USE_FOG )', undefined],
    ['defined( USE_MAP ) && defined( USE_FOG )', 0],
    ['defined( USE_MAP ) || ! defined( USE_FOG )', 1],
    ['( NUM_POINT_LIGHTS > 0 ) && defined( RE_Direct )', 0],
    ['NUM_POINT_LIGHTS > 0 || NUM_DIR_LIGHTS > 0', undefined],
    ['NUM_POINT_LIGHTS + 2 * 3 == 6', 1],
    ['UNROLLED_LOOP_INDEX < NUM_POINT_LIGHTS', undefined],
    ['1 - 1', 0],
  ] as const)('%s → %s', (expression, value) => {
    expect(evaluate(expression, assumed)).toBe(value);
  });

  it('refuses what it cannot read', () => {
    expect(() => evaluate('defined( USE_FOG ', assumed)).toThrow(SyntaxError);
    expect(() => evaluate('A ? B : C', assumed)).toThrow(SyntaxError);
  });
});

describe('specialise', () => {
  it.each([
    ['#ifdef USE_FOG\nfog();\n#endif\nkeep();', 'keep();'],
    ['#ifndef USE_FOG\n\tnoFog();\n#endif', '\tnoFog();'],
    ['#ifdef USE_FOG\nfog();\n#else\nnoFog();\n#endif', 'noFog();'],
    ['#ifdef USE_MAP\nmap();\n#endif', '#ifdef USE_MAP\nmap();\n#endif'],
    [
      '#if defined( USE_FOG )\na();\n#elif defined( USE_MAP )\nb();\n#else\nc();\n#endif',
      '#if defined( USE_MAP )\nb();\n#else\nc();\n#endif',
    ],
    [
      '#ifdef USE_MAP\na();\n#elif ! defined( USE_FOG )\nb();\n#else\nc();\n#endif',
      '#ifdef USE_MAP\na();\n#else\nb();\n#endif',
    ],
    [
      '#ifdef USE_MAP\n\t#ifdef USE_SKINNING\n\tskin();\n\t#endif\nmap();\n#endif',
      '#ifdef USE_MAP\nmap();\n#endif',
    ],
    ['#if NUM_POINT_LIGHTS > 0 // point lights\nloop();\n#endif', ''],
  ])('%j', (glsl, expected) => {
    expect(specialise(glsl, assumed)).toBe(expected);
  });

  it('refuses GLSL that defines a macro it assumes undefined, and unbalanced groups', () => {
    expect(() => specialise('#define USE_FOG', assumed)).toThrow(/defines USE_FOG/);
    expect(() => specialise('#ifdef USE_MAP\nmap();', assumed)).toThrow(/unterminated/);
    expect(() => specialise('map();\n#endif', assumed)).toThrow(/unmatched/);
  });
});
