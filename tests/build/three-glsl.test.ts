// vite-three-glsl.ts: `#if` expressions in three values, GLSL without the branches they decide, and
// GLSL without the white space the compiler skips (tests/browser/three-trim-pixels.test.ts checks
// that the GPU gets the same shaders).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compact, evaluate, specialise, type Assumed } from '../../vite-three-glsl';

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

describe('compact', () => {
  it.each([
    ['\tvec3 transformed = vec3( position );', 'vec3 transformed=vec3(position);'],
    ['float d = a - -b + + c * ( 1.0 / x ); // why', 'float d=a- -b+ +c*(1.0/x);'],
    [
      '\thighp float rand( const in vec2 uv ) {\n\n\t\treturn x.y;\n\t}',
      'highp float rand(const in vec2 uv){\nreturn x.y;\n}',
    ],
    // directives keep their text: `f( a )` defines a function-like macro, `f ( a )` would not
    ['\t#define saturate( a ) clamp( a, 0.0, 1.0 )', '#define saturate( a ) clamp( a, 0.0, 1.0 )'],
    [
      '\t#include <lights_pars_begin>\n\t#if NUM_DIR_LIGHTS > 0',
      '#include <lights_pars_begin>\n#if NUM_DIR_LIGHTS > 0',
    ],
  ])('%j', (glsl, expected) => {
    expect(compact(glsl)).toBe(expected);
  });

  it('leaves three’s unrolled loops for WebGLProgram to find', () => {
    const three = readFileSync(
      join(createRequire(import.meta.url).resolve('three'), '../three.module.js'),
      'utf8',
    );
    const pattern = /^const unrollLoopPattern = (\/.*\/)g;$/m.exec(three)![1]!;
    const loops = new RegExp(pattern.slice(1, -1), 'g');
    const glsl = [...three.matchAll(/^var lights_fragment_begin = "((?:[^"\\]|\\.)*)";$/gm)].map(
      // with the light counts filled in, as WebGLProgram does before it unrolls
      ([, literal]) => (JSON.parse(`"${literal!}"`) as string).replace(/NUM_\w+/g, '2'),
    )[0]!;
    const bodies = (text: string) => [...text.matchAll(loops)].map((m) => [m[1], m[2], compact(m[3]!)]);
    expect(bodies(glsl).length).toBeGreaterThan(2);
    expect(bodies(compact(glsl))).toEqual(bodies(glsl));
  });

  it('refuses what a line at a time would misread', () => {
    expect(() => compact('a /* b */ c')).toThrow(/block comment/);
    expect(() => compact('#define F( a ) \\\n\ta')).toThrow(/continued line/);
  });
});
