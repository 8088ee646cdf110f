// For vite-three-trim.ts: what every shader program of the scenes leaves out (ASSUMED), and three's
// GLSL without the preprocessor branches that this makes dead.

/**
 * What the build assumes of every program: macros that are never defined, and macros (three's
 * `NUM_…` placeholders, replaced by numbers before compiling) whose value is known. Any other
 * identifier may be either way.
 */
export interface Assumed {
  readonly undefinedMacros: ReadonlySet<string>;
  readonly values: ReadonlyMap<string, number>;
}

/** A value of a `#if` expression: a number, or `undefined` when it depends on the program. */
type Value = number | undefined;

const TOKEN = /\s*(\|\||&&|==|!=|<=|>=|[<>!()+\-*]|\d+(?:\.\d*)?|[A-Za-z_]\w*)/y;

function tokens(expression: string): string[] {
  const list: string[] = [];
  TOKEN.lastIndex = 0;
  while (TOKEN.lastIndex < expression.length) {
    const at = TOKEN.lastIndex;
    const match = TOKEN.exec(expression);
    if (!match) {
      if (expression.slice(at).trim() === '') break;
      throw new SyntaxError(`unexpected \`${expression.slice(at)}\``);
    }
    list.push(match[1]!);
  }
  return list;
}

const BINARY: Record<string, (a: number, b: number) => number> = {
  '==': (a, b) => +(a === b),
  '!=': (a, b) => +(a !== b),
  '<': (a, b) => +(a < b),
  '>': (a, b) => +(a > b),
  '<=': (a, b) => +(a <= b),
  '>=': (a, b) => +(a >= b),
  '+': (a, b) => a + b,
  '-': (a, b) => a - b,
  '*': (a, b) => a * b,
};

/** Operators by precedence level, loosest first (after `||` and `&&`, which short-circuit). */
const LEVELS = [['==', '!='], ['<', '>', '<=', '>='], ['+', '-'], ['*']];

/**
 * The value of a `#if` expression under `assumed` (C preprocessor rules, three-valued): `undefined`
 * when it depends on what the program defines. Throws on syntax it does not know.
 */
export function evaluate(expression: string, assumed: Assumed): Value {
  const list = tokens(expression);
  let at = 0;
  const peek = () => list[at];
  const take = (expected?: string) => {
    const token = list[at++];
    if (token === undefined || (expected !== undefined && token !== expected))
      throw new SyntaxError(`expected ${expected ?? 'more'} in \`${expression}\``);
    return token;
  };
  const logical = (op: '||' | '&&', operand: () => Value): Value => {
    let value = operand();
    while (peek() === op) {
      take();
      const next = operand();
      const decides = op === '||' ? (v: Value) => v !== undefined && v !== 0 : (v: Value) => v === 0;
      if (decides(value) || decides(next)) value = op === '||' ? 1 : 0;
      else if (value !== undefined && next !== undefined)
        value = +(op === '||' ? value || next : value && next);
      else value = undefined;
    }
    return value;
  };
  const level = (index: number): Value => {
    if (index === LEVELS.length) return unary();
    let value = level(index + 1);
    while (LEVELS[index]!.includes(peek() ?? '')) {
      const op = take();
      const next = level(index + 1);
      value = value !== undefined && next !== undefined ? BINARY[op]!(value, next) : undefined;
    }
    return value;
  };
  const unary = (): Value => {
    const token = take();
    if (token === '!' || token === '-') {
      const value = unary();
      return value === undefined ? undefined : token === '!' ? +!value : -value;
    }
    if (token === '(') {
      const value = or();
      take(')');
      return value;
    }
    if (token === 'defined') {
      const parenthesised = peek() === '(';
      if (parenthesised) take();
      const name = take();
      if (parenthesised) take(')');
      return assumed.undefinedMacros.has(name) ? 0 : undefined;
    }
    if (/^\d/.test(token)) return Number(token);
    if (/^[A-Za-z_]/.test(token)) return assumed.values.get(token);
    throw new SyntaxError(`unexpected \`${token}\` in \`${expression}\``);
  };
  const or = (): Value => logical('||', () => logical('&&', () => level(0)));
  const value = or();
  if (at !== list.length) throw new SyntaxError(`unexpected \`${list[at]}\` in \`${expression}\``);
  return value;
}

type Node = string | Group;
/** One `#if` … `#endif`: its branches (`#if`/`#ifdef`/`#ifndef`, `#elif`s, `#else`) and closing line. */
interface Group {
  readonly branches: { readonly line: string; readonly condition: string; readonly body: Node[] }[];
  readonly end: string;
}

const DIRECTIVE = /^(\s*)#\s*(if|ifdef|ifndef|elif|else|endif)\b(.*)$/;

const withoutComment = (text: string) => text.replace(/\/\/.*$|\/\*.*?\*\//g, '').trim();

/** The lines of `glsl` as a tree of conditional groups. */
function parse(lines: readonly string[]): Node[] {
  let at = 0;
  const block = (): Node[] => {
    const nodes: Node[] = [];
    while (at < lines.length) {
      const line = lines[at]!;
      const directive = DIRECTIVE.exec(line);
      if (!directive) {
        nodes.push(line);
        at++;
        continue;
      }
      const [, , kind, rest] = directive;
      if (kind === 'elif' || kind === 'else' || kind === 'endif') return nodes;
      nodes.push(group(kind!, withoutComment(rest!), line));
    }
    return nodes;
  };
  const group = (kind: string, rest: string, line: string): Group => {
    const branches: Group['branches'][number][] = [];
    const name = rest.split(/\s|\/\//)[0]!;
    let condition = kind === 'if' ? rest : kind === 'ifdef' ? `defined( ${name} )` : `! defined( ${name} )`;
    let head = line;
    for (;;) {
      at++;
      branches.push({ line: head, condition, body: block() });
      const next = lines[at];
      const directive = next === undefined ? null : DIRECTIVE.exec(next);
      if (!directive) throw new SyntaxError(`unterminated \`${line.trim()}\``);
      const [, , kind2, rest2] = directive;
      if (kind2 === 'endif') {
        at++;
        return { branches, end: next! };
      }
      head = next!;
      condition = kind2 === 'else' ? '1' : withoutComment(rest2!);
    }
  };
  const nodes = block();
  if (at !== lines.length) throw new SyntaxError(`unmatched \`${lines[at]!.trim()}\``);
  return nodes;
}

/** The text of `nodes` with every branch that `assumed` decides resolved. */
function emit(nodes: readonly Node[], assumed: Assumed, out: string[]): void {
  for (const node of nodes) {
    if (typeof node === 'string') {
      out.push(node);
      continue;
    }
    const kept: { line: string; body: Node[]; always: boolean; first: boolean }[] = [];
    for (const [index, { line, condition, body }] of node.branches.entries()) {
      const value = evaluate(condition, assumed);
      if (value === 0) continue;
      kept.push({ line, body, always: value !== undefined, first: index === 0 });
      if (value !== undefined) break;
    }
    if (kept.length === 0) continue;
    if (kept[0]!.always) {
      emit(kept[0]!.body, assumed, out);
      continue;
    }
    kept.forEach(({ line, body, always, first }, index) => {
      const indent = DIRECTIVE.exec(line)![1]!;
      if (index === 0) out.push(first ? line : line.replace(/#\s*elif\b/, '#if'));
      else out.push(always ? `${indent}#else` : line);
      emit(body, assumed, out);
    });
    out.push(node.end);
  }
}

/**
 * `glsl` without the preprocessor branches that are dead under `assumed`, and without the
 * directives of branches that are always taken: the same program after preprocessing, shorter.
 * Throws if the text defines or undefines a macro that `assumed` claims to know.
 */
export function specialise(glsl: string, assumed: Assumed): string {
  for (const [, name] of glsl.matchAll(/^\s*#\s*(?:define|undef)\s+(\w+)/gm)) {
    if (assumed.undefinedMacros.has(name!) || assumed.values.has(name!))
      throw new Error(`vite-three-trim: the GLSL defines ${name}, which the trim assumes is never defined`);
  }
  const out: string[] = [];
  emit(parse(glsl.split('\n')), assumed, out);
  return out.join('\n');
}

/**
 * Program parameters (WebGLPrograms' `getParameters`) that no program of the scenes turns on, and
 * the GLSL macros WebGLProgram defines for them. Their shader code goes (see {@link specialise}),
 * and a program that asks for one throws (`trimmedProgram`): fog, clipping, skinning, morph targets,
 * batching, instance colours, vertex colours and tangents, every texture but the sprites' `map`
 * (environment, light, AO, bump, normal, displacement, emissive, roughness, metalness, alpha,
 * specular, …), alpha test and hash, MeshPhysicalMaterial's layers, shadows, light probes, flat
 * shading, double and back sides, tone mapping, dithering, premultiplied alpha, logarithmic depth.
 */
export const ABSENT_PARAMETERS: Readonly<Record<string, readonly string[]>> = {
  extensionClipCullDistance: ['USE_CLIP_DISTANCE'],
  batching: ['USE_BATCHING'],
  batchingColor: ['USE_BATCHING_COLOR'],
  instancingColor: ['USE_INSTANCING_COLOR'],
  instancingMorph: ['USE_INSTANCING_MORPH'],
  fog: ['USE_FOG'],
  fogExp2: ['FOG_EXP2'],
  alphaToCoverage: ['ALPHA_TO_COVERAGE'],
  matcap: ['USE_MATCAP'],
  envMap: [
    'USE_ENVMAP',
    'ENVMAP_TYPE_CUBE',
    'ENVMAP_MODE_REFLECTION',
    'ENVMAP_MODE_REFRACTION',
    'ENVMAP_BLENDING_NONE',
    'ENVMAP_BLENDING_MULTIPLY',
    'ENVMAP_BLENDING_MIX',
    'ENVMAP_BLENDING_ADD',
  ],
  envMapPMREM: ['ENVMAP_TYPE_PMREM', 'ENVMAP_MAX_LOD', 'ENVMAP_SIZE'],
  lightMap: ['USE_LIGHTMAP'],
  aoMap: ['USE_AOMAP'],
  bumpMap: ['USE_BUMPMAP'],
  normalMap: ['USE_NORMALMAP'],
  normalMapObjectSpace: ['USE_NORMALMAP_OBJECTSPACE'],
  normalMapTangentSpace: ['USE_NORMALMAP_TANGENTSPACE'],
  packedNormalMap: ['USE_PACKED_NORMALMAP'],
  displacementMap: ['USE_DISPLACEMENTMAP'],
  emissiveMap: ['USE_EMISSIVEMAP'],
  anisotropy: ['USE_ANISOTROPY'],
  anisotropyMap: ['USE_ANISOTROPYMAP'],
  clearcoat: ['USE_CLEARCOAT'],
  clearcoatMap: ['USE_CLEARCOATMAP'],
  clearcoatRoughnessMap: ['USE_CLEARCOAT_ROUGHNESSMAP'],
  clearcoatNormalMap: ['USE_CLEARCOAT_NORMALMAP'],
  diffuseRoughness: ['USE_DIFFUSE_ROUGHNESS'],
  diffuseRoughnessMap: ['USE_DIFFUSE_ROUGHNESSMAP'],
  dispersion: ['USE_DISPERSION'],
  retroreflection: ['USE_RETROREFLECTION'],
  iridescence: ['USE_IRIDESCENCE'],
  iridescenceMap: ['USE_IRIDESCENCEMAP'],
  iridescenceThicknessMap: ['USE_IRIDESCENCE_THICKNESSMAP'],
  specularMap: ['USE_SPECULARMAP'],
  specularColorMap: ['USE_SPECULAR_COLORMAP'],
  specularIntensityMap: ['USE_SPECULAR_INTENSITYMAP'],
  roughnessMap: ['USE_ROUGHNESSMAP'],
  metalnessMap: ['USE_METALNESSMAP'],
  alphaMap: ['USE_ALPHAMAP'],
  alphaTest: ['USE_ALPHATEST'],
  alphaHash: ['USE_ALPHAHASH'],
  sheen: ['USE_SHEEN'],
  sheenColorMap: ['USE_SHEEN_COLORMAP'],
  sheenRoughnessMap: ['USE_SHEEN_ROUGHNESSMAP'],
  transmission: ['USE_TRANSMISSION'],
  transmissionMap: ['USE_TRANSMISSIONMAP'],
  thicknessMap: ['USE_THICKNESSMAP'],
  vertexTangents: ['USE_TANGENT'],
  vertexColors: ['USE_COLOR'],
  vertexAlphas: ['USE_COLOR_ALPHA'],
  vertexUv1s: ['USE_UV1'],
  vertexUv2s: ['USE_UV2'],
  vertexUv3s: ['USE_UV3'],
  pointsUvs: ['USE_POINTS_UV'],
  gradientMap: ['USE_GRADIENTMAP'],
  flatShading: ['FLAT_SHADED'],
  skinning: ['USE_SKINNING'],
  morphTargets: ['USE_MORPHTARGETS', 'MORPHTARGETS_TEXTURE_STRIDE', 'MORPHTARGETS_COUNT'],
  morphNormals: ['USE_MORPHNORMALS'],
  morphColors: ['USE_MORPHCOLORS'],
  doubleSided: ['DOUBLE_SIDED'],
  flipSided: ['FLIP_SIDED'],
  shadowMapEnabled: ['USE_SHADOWMAP', 'SHADOWMAP_TYPE_PCF', 'SHADOWMAP_TYPE_VSM', 'SHADOWMAP_TYPE_BASIC'],
  premultipliedAlpha: ['PREMULTIPLIED_ALPHA'],
  numLightProbes: ['USE_LIGHT_PROBES'],
  decodeVideoTexture: ['DECODE_VIDEO_TEXTURE'],
  decodeVideoTextureEmissive: ['DECODE_VIDEO_TEXTURE_EMISSIVE'],
  logarithmicDepthBuffer: ['USE_LOGARITHMIC_DEPTH_BUFFER'],
  reversedDepthBuffer: ['USE_REVERSED_DEPTH_BUFFER'],
  toneMapping: ['TONE_MAPPING'],
  dithering: ['DITHERING'],
  useDepthPacking: ['DEPTH_PACKING'],
};

/**
 * Light, shadow and clipping-plane counts of every program of the scenes (one hemisphere light and
 * one directional light, no shadows, no clipping planes): the parameter and the `NUM_…` placeholder
 * that replaceLightNums / replaceClippingPlaneNums turn into it. Only the zeros are assumed.
 */
export const ZERO_COUNTS: Readonly<Record<string, readonly string[]>> = {
  numSunLights: ['NUM_SUN_LIGHTS'],
  numPointLights: ['NUM_POINT_LIGHTS'],
  numSpotLights: ['NUM_SPOT_LIGHTS'],
  numSpotLightMaps: ['NUM_SPOT_LIGHT_MAPS', 'NUM_SPOT_LIGHT_COORDS'],
  numRectAreaLights: ['NUM_RECT_AREA_LIGHTS'],
  numSunLightShadows: ['NUM_SUN_LIGHT_SHADOWS'],
  numDirLightShadows: ['NUM_DIR_LIGHT_SHADOWS'],
  numPointLightShadows: ['NUM_POINT_LIGHT_SHADOWS'],
  numSpotLightShadows: ['NUM_SPOT_LIGHT_SHADOWS', 'NUM_SPOT_LIGHT_COORDS'],
  numSpotLightShadowsWithMaps: ['NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS'],
  numLightProbeGrids: ['NUM_LIGHT_PROBE_GRIDS'],
  numClippingPlanes: ['NUM_CLIPPING_PLANES', 'UNION_CLIPPING_PLANES'],
  numClipIntersection: ['UNION_CLIPPING_PLANES'],
};

/** Material defines that only MeshPhysicalMaterial (not kept) sets. */
export const ABSENT_DEFINES = ['PHYSICAL'] as const;

export const ASSUMED: Assumed = {
  undefinedMacros: new Set([...Object.values(ABSENT_PARAMETERS).flat(), ...ABSENT_DEFINES]),
  values: new Map(Object.values(ZERO_COUNTS).flatMap((names) => names.map((name) => [name, 0] as const))),
};

/** A character of a word (a name, a number, `x.y`): the space between two of them stays. */
const WORD = /[\w.]/;
/** An operator character: the space between two stays too, lest `a - -b` turn into `a--b`. */
const OPERATOR = /[-+*/%<>=!&|^~?:]/;

/** `line` without its `//` comment and with no space the GLSL tokens around it do not need. */
function compactLine(line: string): string {
  const text = line.replace(/\/\/.*$/, '').trim();
  return text.replace(/\s+/g, (space, at: number) => {
    const before = text[at - 1]!;
    const after = text[at + space.length]!;
    const joins = (kind: RegExp) => kind.test(before) && kind.test(after);
    return joins(WORD) || joins(OPERATOR) ? ' ' : '';
  });
}

/**
 * `glsl` with the white space and comments the compiler skips taken out: every line that is not a
 * preprocessor directive {@link compactLine}d, blank lines dropped. Directives (`#define f( a ) …`,
 * `#include <…>`, `#pragma unroll_loop_start`, which three's WebGLProgram matches as text) keep
 * their line as it is, bar the indent. Throws on a block comment or a line continued with `\`,
 * which a line at a time would misread.
 */
export function compact(glsl: string): string {
  if (/\/\*|\\$/m.test(glsl))
    throw new Error('vite-three-glsl: a block comment or a continued line in three’s GLSL; three.js changed');
  return glsl
    .split('\n')
    .map((line) => (line.trim().startsWith('#') ? line.trim() : compactLine(line)))
    .filter((line) => line !== '')
    .join('\n');
}
