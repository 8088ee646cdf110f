// A build plugin for vite.config.ts: three.js without the renderer features the scenes never use.
import type { Plugin } from 'vite';
import {
  ABSENT_DEFINES,
  ABSENT_PARAMETERS,
  ASSUMED,
  compact,
  specialise,
  ZERO_COUNTS,
} from './vite-three-glsl.ts';
import { countOf, replaceExactly } from './vite-exact-edit.ts';

/**
 * One exact edit of three's build. `find` must occur exactly once in the file, so that an update of
 * three that changes the code around it fails the build (see {@link trimThree}) instead of leaving a
 * stub next to code that has moved on.
 */
interface Edit {
  readonly find: string;
  readonly replace: string;
  /** How often `find` occurs (1 unless told). */
  readonly count?: number;
}

/** The message of every stub that is reached after all: names the feature and this file. */
const TRIMMED = (feature: string) =>
  `new Error( 'three.js: ${feature} is trimmed from this build (vite-three-trim.ts); remove its stub there to use it' )`;

/**
 * Stubs for WebGLRenderer's optional subsystems, each built where the renderer would build the real
 * one. What the scenes do (src/scene: no XR session, `shadowMap.enabled` never set, no environment
 * or background textures, no morph targets) reaches only the members the stubs keep with the
 * defaults the real ones start with; anything else throws at once rather than drawing a different
 * picture.
 */
const STUBS = `
function trimmedXR() {
	const xr = new EventDispatcher();
	xr.enabled = false;
	xr.isPresenting = false;
	xr.cameraAutoUpdate = true;
	xr.setAnimationLoop = function () {};
	xr.getEnvironmentBlendMode = function () {};
	xr.hasDepthSensing = function () { return false; };
	xr.dispose = function () {};
	xr.setSession = function () { return Promise.reject( ${TRIMMED('WebXR')} ); };
	return xr;
}
function trimmedShadowMap( type ) {
	return { enabled: false, autoUpdate: true, needsUpdate: false, type, render() { if ( this.enabled ) throw ${TRIMMED('shadowMap')}; } };
}
function trimmedEnvironments() {
	return { get( texture ) { if ( texture === null || texture === undefined ) return null; throw ${TRIMMED('an environment or background texture')}; }, dispose() {} };
}
function trimmedShader( id ) {
	throw ${TRIMMED("the shader ' + id + '")};
}
function trimmedUniformsGroups() {
	return { update() { throw ${TRIMMED('uniforms groups')}; }, bind() { throw ${TRIMMED('uniforms groups')}; }, dispose() {} };
}
function trimmedMorphtargets() {
	return { update() { throw ${TRIMMED('morph targets')}; } };
}
`;

const MODULE_EDITS: readonly Edit[] = [
  {
    find: 'environments = new WebGLEnvironments( _this );',
    replace: 'environments = trimmedEnvironments();',
  },
  {
    find: 'morphtargets = new WebGLMorphtargets( _gl, capabilities, textures );',
    replace: 'morphtargets = trimmedMorphtargets();',
  },
  {
    find: 'shadowMap = new WebGLShadowMap( _this, objects, capabilities );',
    replace: 'shadowMap = trimmedShadowMap( PCFShadowMap );',
  },
  { find: 'const xr = new WebXRManager( _this, _gl );', replace: 'const xr = trimmedXR();' },
  {
    find: 'uniformsGroups = new WebGLUniformsGroups( _gl, info, capabilities, state );',
    replace: 'uniformsGroups = trimmedUniformsGroups();',
  },
  // Only a renderer made with `outputBufferType` other than UnsignedByteType (post-processing) has one.
  {
    find: 'output = new WebGLOutput( _outputBufferType, canvas.width, canvas.height, antialias, depth, stencil );',
    replace: `throw ${TRIMMED('outputBufferType')};`,
  },
  // A shadow sampler (sampler2DShadow) belongs to the stubbed shadow maps.
  {
    find: '\t\temptyTexture2D = initShadowTexture( emptyShadowTexture );',
    replace: `\t\tthrow ${TRIMMED('shadow samplers')};`,
    count: 2,
  },
  // WebGLPrograms looks a material's shader up by its type (getParameters, getUniforms).
  {
    find: 'const shader = ShaderLib[ shaderID ];',
    replace: 'const shader = ShaderLib[ shaderID ] || trimmedShader( shaderID );',
    count: 2,
  },
  // The stubs go before the renderer's class, where EventDispatcher and PCFShadowMap are imported.
  // (On one line: the edits add no lines, so three's own source map still holds line by line.)
  {
    find: '\nclass WebGLRenderer {\n',
    replace: `\n${STUBS.trim().replace(/\n\t*/g, ' ')} class WebGLRenderer {\n`,
  },
];

/**
 * Classes of three.core.js followed by top-level assignments to their prototype or statics
 * (`KeyframeTrack.prototype.ValueTypeName = ''`): a bundler must keep such a statement, and with it
 * the class, even when nothing imports the class. Wrapped into a pure IIFE (class plus assignments,
 * unchanged), the class is dropped when unused and behaves the same when used.
 */
const SIDE_EFFECT_CLASSES = [
  'KeyframeTrack',
  'BooleanKeyframeTrack',
  'ColorKeyframeTrack',
  'NumberKeyframeTrack',
  'QuaternionKeyframeTrack',
  'StringKeyframeTrack',
  'VectorKeyframeTrack',
  'PropertyBinding',
] as const;

function applyEdit(code: string, { find, replace, count = 1 }: Edit, file: string): string {
  return replaceExactly(code, find, replace, { trim: 'vite-three-trim', file, library: 'three.js' }, count);
}

/**
 * A line of the region after a class that may go inside its wrapper: comment, blank, indented,
 * closing a bracket, an assignment to the class, or a helper function's head (checked to be used
 * only there, see {@link wrapClass}).
 */
function belongsToClass(line: string, name: string): boolean {
  return /^(\s|\/\*\*|\*|\/\/|[\]}]|function \w+\(|$)/.test(line) || line.startsWith(`${name}.`);
}

const wordCount = (text: string, word: string) => text.match(new RegExp(`\\b${word}\\b`, 'g'))?.length ?? 0;

/**
 * `class Name … }` and the `Name.…` statements after it → `const Name = /*@__PURE__*\/ (() => { … return Name; })();`.
 * The region ends at the last line starting with `Name.` before the next top-level declaration;
 * every line in between must be a comment, blank, indented or closing a bracket, or the build fails.
 */
function wrapClass(code: string, name: string): string {
  const head = `\nclass ${name} `;
  if (countOf(code, head) !== 1)
    throw new Error(`vite-three-trim: expected one \`class ${name}\` in three.core.js`);
  const start = code.indexOf(head) + 1;
  const classEnd = code.indexOf('\n}\n', start) + 3;
  const lines = code.slice(classEnd).split('\n');
  let last = -1;
  for (let i = 0; i < lines.length && belongsToClass(lines[i]!, name); i++) {
    if (lines[i]!.startsWith(`${name}.`)) last = i;
  }
  if (last < 0)
    throw new Error(`vite-three-trim: no \`${name}.…\` assignment after its class; three.js changed`);
  // The last assignment may span lines (an array or object literal): it ends at the first `;` line end.
  let end = last;
  while (!lines[end]!.trimEnd().endsWith(';')) end++;
  const region = code.slice(start, classEnd) + lines.slice(0, end + 1).join('\n');
  for (const [, helper] of region.matchAll(/^function (\w+)\(/gm)) {
    if (wordCount(code, helper!) !== wordCount(region, helper!)) {
      throw new Error(`vite-three-trim: ${helper} next to class ${name} is used elsewhere; three.js changed`);
    }
  }
  const wrapped = `const ${name} = /*@__PURE__*/ ( () => { ${region} return ${name}; } )();`;
  return code.slice(0, start) + wrapped + code.slice(start + region.length);
}

/**
 * The ShaderLib entries that the scenes' materials compile (MeshBasicMaterial: basic,
 * MeshStandardMaterial: physical, whose uniforms start from standard's; SpriteMaterial: sprite).
 * The others (lambert, phong, toon, matcap, normal, points, dashed, depth, distance, shadow, and
 * the background, cube and equirect shaders of texture backgrounds and environment maps) go, and
 * with them every GLSL chunk that no kept shader includes.
 */
export const KEPT_SHADERS = ['basic', 'standard', 'sprite'] as const;

/** The UV channel parameters of the absent texture slots (`aoMapUv`: set only with an `aoMap`). */
const ABSENT_UV_CHANNELS = Object.keys(ABSENT_PARAMETERS)
  .filter((name) => name.endsWith('Map'))
  .map((name) => `${name}Uv`);

/**
 * Run by WebGLProgram before it builds a program: throws if the program needs any of the shader
 * code {@link ASSUMED} removed (one line: see MODULE_EDITS).
 */
const PROGRAM_CHECK = `function trimmedProgram( parameters ) {
	for ( const name of ${JSON.stringify([...Object.keys(ABSENT_PARAMETERS), ...ABSENT_UV_CHANNELS])} ) if ( parameters[ name ] ) throw ${TRIMMED("the shader feature ' + name + '")};
	for ( const name of ${JSON.stringify(Object.keys(ZERO_COUNTS))} ) if ( parameters[ name ] !== 0 ) throw ${TRIMMED("the shader feature ' + name + '")};
	for ( const name in parameters.defines ) if ( ${JSON.stringify(ABSENT_DEFINES)}.includes( name ) || ${JSON.stringify(Object.values(ABSENT_PARAMETERS).flat())}.includes( name ) ) throw ${TRIMMED("the shader define ' + name + '")};
}`;

/** Where WebGLProgram checks {@link PROGRAM_CHECK}, and the tone-mapping operators it no longer needs. */
const PROGRAM_EDITS: readonly Edit[] = [
  {
    find: '\nfunction WebGLProgram( renderer, cacheKey, parameters, bindingStates ) {\n',
    replace: `\n${PROGRAM_CHECK.replace(/\n\t*/g, ' ')} function WebGLProgram( renderer, cacheKey, parameters, bindingStates ) { trimmedProgram( parameters );\n`,
  },
  // Only with tone mapping (TONE_MAPPING, checked above) does a program include the operators.
  {
    find: "( parameters.toneMapping !== NoToneMapping ) ? ShaderChunk[ 'tonemapping_pars_fragment' ] : '',",
    replace: "'',",
  },
];

/**
 * WebGLProgram's prefix lines for the features {@link PROGRAM_CHECK} rules out, as empty lines:
 * `parameters.fog ? '#define USE_FOG' : '',` is `''` whenever the check passed, and the prefix
 * arrays drop empty strings (`.filter( filterEmptyLine )`), so the shaders' text stays the same.
 */
function dropAbsentDefines(code: string, file: string): string {
  const head = '\nfunction WebGLProgram( ';
  const start = code.indexOf(head);
  const end = code.indexOf('\n}\n', start);
  if (
    start < 0 ||
    countOf(code, head) !== 1 ||
    countOf(code.slice(start, end), '.filter( filterEmptyLine )') !== 4
  )
    throw new Error(
      `vite-three-trim: WebGLProgram's prefix arrays are not as expected in ${file}; three.js changed`,
    );
  const absent = new Set([...Object.keys(ABSENT_PARAMETERS), ...ABSENT_UV_CHANNELS]);
  const zero = new Set(Object.keys(ZERO_COUNTS));
  // `parameters.x ? … : '',` (possibly after `parameters.useFog && `) or `parameters.numX > 0 ? … : '',`
  const line = /^\t+(?:parameters\.useFog && )?parameters\.(\w+)( > 0)? \? [^:\n]+ : '',$/gm;
  let dropped = 0;
  const body = code.slice(start, end).replace(line, (text, name: string, positive?: string) => {
    if (!(positive ? zero : absent).has(name)) return text;
    dropped++;
    return '';
  });
  if (dropped < 50)
    throw new Error(
      `vite-three-trim: only ${dropped} prefix lines of absent features in ${file}; three.js changed`,
    );
  return code.slice(0, start) + body + code.slice(end);
}

/**
 * The DFG lookup table of physically based shading (512 half floats, written as hex numbers) as
 * base64 of its low bytes then its high bytes, decoded once at load: the same Uint16Array in a
 * third less gzip. The build checks that the decoder gives back every value.
 */
function packDfgTable(code: string, file: string): string {
  const head = '\nconst DATA = new Uint16Array( [\n';
  const start = code.indexOf(head);
  const end = code.indexOf('\n] );\n', start);
  if (countOf(code, head) !== 1 || end < 0)
    throw new Error(
      `vite-three-trim: expected one \`const DATA = new Uint16Array( [\` in ${file}; three.js changed`,
    );
  const literal = code.slice(start + head.length, end);
  const values = literal
    .split(',')
    .map((v) => v.trim())
    .filter((v) => v !== '');
  if (values.length !== 512 || values.some((v) => !/^0x[0-9a-f]{1,4}$/.test(v)))
    throw new Error(`vite-three-trim: the DFG table is not 512 hex numbers in ${file}; three.js changed`);
  const numbers = values.map(Number);
  const planes = Buffer.from([...numbers.map((v) => v & 255), ...numbers.map((v) => v >> 8)]);
  const decoder = `/*@__PURE__*/ ( ( b ) => { const d = new Uint16Array( ${numbers.length} ); for ( let i = 0; i < d.length; i ++ ) d[ i ] = b.charCodeAt( i ) | b.charCodeAt( d.length + i ) << 8; return d; } )( atob( '${planes.toString('base64')}' ) )`;
  const decoded = new Function(`return ${decoder};`)() as Uint16Array;
  if (decoded.length !== numbers.length || numbers.some((v, i) => decoded[i] !== v))
    throw new Error('vite-three-trim: the packed DFG table does not decode to three’s');
  // One line for the table's lines, so that the lines after it keep their place.
  const replaced = `\nconst DATA = ${decoder};${'\n'.repeat(countOf(literal, '\n') + 2)}`;
  return code.slice(0, start) + replaced + code.slice(end + '\n] );'.length);
}

/** The text of an object literal `const Name = {` … `\n};` (three's formatting), with its bounds. */
function objectLiteral(code: string, name: string): { start: number; end: number; body: string } {
  const head = `\nconst ${name} = {\n`;
  if (countOf(code, head) !== 1)
    throw new Error(`vite-three-trim: expected one \`const ${name} = {\` in three.module.js`);
  const start = code.indexOf(head) + head.length;
  const end = code.indexOf('\n};\n', start);
  return { start, end, body: code.slice(start, end) };
}

/** One entry of ShaderLib: `\tname: {` … `\t}` at one tab, with its comma. */
const ENTRY = /^\t(\w+): \{\n[\s\S]*?^\t\},?$/gm;

/** ShaderLib without the entries a kept material never compiles. */
function trimShaderLib(code: string): string {
  const { start, end, body } = objectLiteral(code, 'ShaderLib');
  // Entries are `\tname: {` … `\t}` at one tab, separated by `,` and blank lines.
  const entries = [...body.matchAll(ENTRY)];
  const names = entries.map((m) => m[1]!);
  for (const kept of KEPT_SHADERS) {
    if (!names.includes(kept))
      throw new Error(`vite-three-trim: ShaderLib has no ${kept} entry; three.js changed`);
  }
  if (names.length < 10 || body.replace(ENTRY, '').trim() !== '') {
    throw new Error('vite-three-trim: ShaderLib is not a list of `name: { … }` entries; three.js changed');
  }
  // A dropped entry leaves its line breaks, so that three's source map still holds line by line.
  const trimmed = body.replace(ENTRY, (entry: string, name: string) =>
    (KEPT_SHADERS as readonly string[]).includes(name) ? entry : '\n'.repeat(countOf(entry, '\n')),
  );
  return code.slice(0, start) + trimmed + code.slice(end);
}

/** The GLSL of every `const|var name = "…";` in three's build, by variable name. */
function glslStrings(code: string): Map<string, string> {
  const strings = new Map<string, string>();
  for (const [, name, literal] of code.matchAll(/^(?:const|var) ([\w$]+) = ("(?:[^"\\\n]|\\.)*");$/gm)) {
    strings.set(name!, JSON.parse(literal!) as string);
  }
  return strings;
}

/**
 * ShaderChunk without the chunks nothing reaches, and each kept chunk's GLSL {@link specialise}d to
 * {@link ASSUMED} and {@link compact}ed: reached are the chunks the code outside the ShaderChunk
 * table names (`ShaderChunk.x`, `ShaderChunk[ 'x' ]`: the kept ShaderLib entries, WebGLProgram's
 * prefix), and every chunk a reached chunk `#include`s in a branch that stays, as WebGLProgram
 * resolves them.
 */
function trimShaderChunk(code: string): string {
  const { start, end, body } = objectLiteral(code, 'ShaderChunk');
  const chunkVariable = new Map<string, string>();
  for (const line of body.split('\n').filter((l) => l.trim() !== '')) {
    const entry = /^\t(\w+): ([\w$]+),?$/.exec(line);
    if (!entry) throw new Error(`vite-three-trim: unexpected ShaderChunk line \`${line}\`; three.js changed`);
    chunkVariable.set(entry[1]!, entry[2]!);
  }
  const glsl = glslStrings(code);
  const outside = code.slice(0, start) + code.slice(end);
  const pending = [...outside.matchAll(/ShaderChunk(?:\.(\w+)|\[ '(\w+)' \])/g)].map((m) => (m[1] ?? m[2])!);
  const reached = new Map<string, string>();
  for (let chunk = pending.pop(); chunk !== undefined; chunk = pending.pop()) {
    if (reached.has(chunk)) continue;
    const text = glsl.get(chunkVariable.get(chunk) ?? '');
    if (text === undefined)
      throw new Error(`vite-three-trim: no GLSL found for ShaderChunk.${chunk}; three.js changed`);
    const specialised = compact(specialise(text, ASSUMED));
    reached.set(chunk, specialised);
    for (const [, include] of specialised.matchAll(/^[ \t]*#include +<([\w\d./]+)>/gm))
      pending.push(include!);
  }
  const trimmed = body.replace(/^\t(\w+): ([\w$]+),?$/gm, (line: string, chunk: string) =>
    reached.has(chunk) ? line.replace(/,?$/, ',') : '',
  );
  const strings = new Map([...reached].map(([chunk, text]) => [chunkVariable.get(chunk)!, text]));
  // Each string is one line `const|var name = "…";`: rewritten in place, the line count stays.
  const rewritten = new Set<string>();
  const rewrite = (text: string) =>
    text.replace(
      /^((?:const|var) ([\w$]+) = )("(?:[^"\\\n]|\\.)*");$/gm,
      (line, head: string, name: string) => {
        if (!strings.has(name)) return line;
        rewritten.add(name);
        return `${head}${JSON.stringify(strings.get(name))};`;
      },
    );
  const out = rewrite(code.slice(0, start)) + trimmed + rewrite(code.slice(end));
  // A chunk left as it was would still #include chunks dropped above: fail here, not in a shader.
  const missed = [...strings.keys()].filter((name) => !rewritten.has(name));
  if (missed.length > 0)
    throw new Error(`vite-three-trim: GLSL of ${missed.join(', ')} not rewritten; three.js changed`);
  return out;
}

/**
 * Replaces the body of the method or function starting on `lines[start]` by `throw`, up to the
 * first line that is `close`; blank lines stand in for the rest, so that three's source map still
 * holds line by line.
 */
function stubAt(lines: string[], start: number, close: string, feature: string): void {
  const end = lines.indexOf(close, start);
  if (!lines[start]!.endsWith('{') || end < 0) {
    throw new Error(
      `vite-three-trim: \`${lines[start]!.trim()}\` has no body ending in \`${close}\`; three.js changed`,
    );
  }
  const stub = `${lines[start]} throw ${TRIMMED(feature)}; ${close.trim()}`;
  lines.splice(start, end - start + 1, stub, ...Array<string>(end - start).fill(''));
}

/** {@link stubAt} on the one line that starts with `head`. */
function stubBody(code: string, head: string, close: string, feature: string, file: string): string {
  const lines = code.split('\n');
  const at = lines.flatMap((line, i) => (line.startsWith(head) ? [i] : []));
  if (at.length !== 1) {
    throw new Error(
      `vite-three-trim: expected 1× \`${head.trim()}\` in ${file}, found ${at.length}; three.js changed`,
    );
  }
  stubAt(lines, at[0]!, close, feature);
  return lines.join('\n');
}

/**
 * Functions of three.module.js that only render targets, cube, 3D or array textures, transmissive
 * materials or the materials no scene uses reach: the scenes draw straight to the canvas (no
 * RenderTarget; the ones three makes itself belong to the stubbed shadow maps, environment maps and
 * output buffer), with 2D textures only (the labels, the DFG table) and the materials of
 * KEPT_SHADERS. `[first line's start, closing line, what]`.
 */
const MODULE_FUNCTIONS: readonly (readonly [string, string, string])[] = [
  ['\tfunction uploadCubeTexture(', '\t}', 'cube textures'],
  ['\tfunction setupFrameBufferTexture(', '\t}', 'render targets'],
  ['\tfunction setupRenderBufferStorage(', '\t}', 'render targets'],
  ['\tfunction setupDepthTexture(', '\t}', 'render targets'],
  ['\tfunction setupDepthRenderbuffer(', '\t}', 'render targets'],
  ['\tfunction setupRenderTarget(', '\t}', 'render targets'],
  ['\tfunction updateMultisampleRenderTarget(', '\t}', 'render targets'],
  ['\t\tfunction renderTransmissionPass(', '\t\t}', 'transmission'],
  // WebGLMaterials' uniforms of materials and fog that no program of the scenes has (see KEPT_SHADERS,
  // ABSENT_PARAMETERS: WebGLProgram throws for them before their uniforms are set).
  ['\tfunction refreshFogUniforms(', '\t}', 'fog'],
  ['\tfunction refreshUniformsLine(', '\t}', 'LineBasicMaterial'],
  ['\tfunction refreshUniformsDash(', '\t}', 'LineDashedMaterial'],
  ['\tfunction refreshUniformsPoints(', '\t}', 'PointsMaterial'],
  ['\tfunction refreshUniformsPhong(', '\t}', 'MeshPhongMaterial'],
  ['\tfunction refreshUniformsToon(', '\t}', 'MeshToonMaterial'],
  ['\tfunction refreshUniformsPhysical(', '\t}', 'MeshPhysicalMaterial'],
  ['\tfunction refreshUniformsMatcap(', '\t}', 'MeshMatcapMaterial'],
  ['\tfunction refreshUniformsDistance(', '\t}', 'MeshDistanceMaterial'],
  // Samplers other than sampler2D: the kept GLSL (map, dfgLUT) declares none.
  ['\tfunction setTextureCube(', '\t}', 'cube textures'],
  ['\tfunction setTexture3D(', '\t}', '3D textures'],
  ['\tfunction setTexture2DArray(', '\t}', 'array textures'],
  ['function setValueT3D1(', '}', '3D textures'],
  ['function setValueT6(', '}', 'cube textures'],
  ['function setValueT2DArray1(', '}', 'array textures'],
  ['function setValueT1Array(', '}', 'arrays of textures'],
  ['function setValueT3DArray(', '}', '3D textures'],
  ['function setValueT6Array(', '}', 'cube textures'],
  ['function setValueT2DArrayArray(', '}', 'array textures'],
  ['\tfunction deallocateRenderTarget(', '\t}', 'render targets'],
];

/**
 * A run of lines inside a function of three.module.js that the scenes never reach: from the first
 * line `from` after the one line `anchor` up to (without) the next line `to`, which must contain
 * exactly the `expected` lines matching `heads` (the branches three has today), or the build fails.
 */
interface Region {
  readonly anchor: string;
  readonly from: string;
  readonly to: string;
  readonly heads: RegExp;
  readonly expected: readonly string[];
  /** The one line in the region's place (blank lines keep the rest, for three's source map). */
  readonly replace: string;
}

/** The light types of WebGLLights' `setup` or `setupView` (`anchor`) that the scenes never add. */
function lightRegions(anchor: string): Region[] {
  const heads = /^\t\t\t(?:\} else )?if \( light\.(\w+) \) \{$/;
  const setup = anchor.includes('setup(');
  return [
    {
      anchor,
      from: setup ? '\t\t\t} else if ( light.isLightProbe ) {' : '\t\t\tif ( light.isSunLight ) {',
      to: '\t\t\t} else if ( light.isDirectionalLight ) {',
      heads,
      expected: setup ? ['isLightProbe', 'isSunLight'] : ['isSunLight'],
      replace: `\t\t\t${setup ? '} else ' : ''}if ( light.isLightProbe || light.isSunLight ) { throw ${TRIMMED('LightProbe and SunLight')};`,
    },
    {
      anchor,
      from: '\t\t\t} else if ( light.isSpotLight ) {',
      to: '\t\t\t} else if ( light.isHemisphereLight ) {',
      heads,
      expected: ['isSpotLight', 'isRectAreaLight', 'isPointLight'],
      replace: `\t\t\t} else if ( light.isSpotLight || light.isRectAreaLight || light.isPointLight ) { throw ${TRIMMED('SpotLight, RectAreaLight and PointLight')};`,
    },
  ];
}

const TEXTURE_BRANCH = /^\t\t\t(?:\} else )?if \( texture\.(\w+) \) \{$/;

const GET_INTERNAL_FORMAT =
  '\tfunction getInternalFormat( internalFormatName, glFormat, glType, normalized, colorSpace, forceLinearTransfer = false ) {';
const FORMAT_BRANCH = /^\t\tif \( glFormat === _gl\.(\w+) \) \{$/;

const REGIONS: readonly Region[] = [
  // uploadTexture gets the labels' CanvasTexture (its last branch, images) and the DataTexture of
  // MeshStandardMaterial's DFG table; none of the depth, compressed, array, 3D, … textures.
  {
    anchor: '\tfunction uploadTexture( textureProperties, texture, slot ) {',
    from: '\t\t\tif ( texture.isDepthTexture ) {',
    to: '\t\t\t} else if ( texture.isDataTexture ) {',
    heads: TEXTURE_BRANCH,
    expected: ['isDepthTexture'],
    replace: `\t\t\tif ( texture.isDepthTexture ) { throw ${TRIMMED('depth textures')};`,
  },
  {
    anchor: '\tfunction uploadTexture( textureProperties, texture, slot ) {',
    from: '\t\t\t} else if ( texture.isCompressedTexture ) {',
    to: '\t\t\t} else {',
    heads: TEXTURE_BRANCH,
    expected: [
      'isCompressedTexture',
      'isDataArrayTexture',
      'isData3DTexture',
      'isFramebufferTexture',
      'isHTMLTexture',
    ],
    replace: `\t\t\t} else if ( texture.isCompressedTexture || texture.isDataArrayTexture || texture.isData3DTexture || texture.isFramebufferTexture || texture.isHTMLTexture ) { throw ${TRIMMED('compressed, array, 3D, framebuffer and HTML textures')};`,
  },
  // The GL constants of compressed formats: only uploadTexture's compressed branch (above) asks.
  {
    anchor: 'function WebGLUtils( gl, extensions ) {',
    from: '\t\t// S3TC',
    to: '\t\tif ( p === UnsignedInt248Type ) return gl.UNSIGNED_INT_24_8;',
    heads: /^\t\t\/\/ ?(\w*)$/,
    expected: ['S3TC', 'PVRTC', 'ETC', 'ASTC', 'BPTC', 'RGTC', ''],
    replace: '',
  },
  // WebGLLights: the scenes light with one HemisphereLight and one DirectionalLight (scene-kit's
  // addLights); other lights throw where WebGLLights would take them in (ZERO_COUNTS: no program
  // has code for them). AmbientLight stays: it adds to a uniform every program has.
  ...lightRegions('\tfunction setup( lights ) {'),
  ...lightRegions('\tfunction setupView( lights, camera ) {'),
  {
    anchor: '\tfunction setup( lights ) {',
    from: '\t\tif ( rectAreaLength > 0 ) {',
    to: '\t\tstate.ambient[ 0 ] = r;',
    heads: /^\t+state\.(rectAreaLTC\d) = /,
    expected: ['rectAreaLTC1', 'rectAreaLTC2', 'rectAreaLTC1', 'rectAreaLTC2'],
    replace: '',
  },
  // The GL formats of textures: the scenes upload RGBA (the labels) and RG (the DFG table) only.
  {
    anchor: GET_INTERNAL_FORMAT,
    from: '\t\tif ( glFormat === _gl.RED ) {',
    to: '\t\tif ( glFormat === _gl.RG ) {',
    heads: FORMAT_BRANCH,
    expected: ['RED', 'RED_INTEGER'],
    replace: `\t\tif ( glFormat === _gl.RED || glFormat === _gl.RED_INTEGER ) throw ${TRIMMED('red and integer textures')};`,
  },
  {
    anchor: GET_INTERNAL_FORMAT,
    from: '\t\tif ( glFormat === _gl.RG_INTEGER ) {',
    to: '\t\tif ( glFormat === _gl.RGBA ) {',
    heads: FORMAT_BRANCH,
    expected: ['RG_INTEGER', 'RGB_INTEGER', 'RGBA_INTEGER', 'RGB'],
    replace: `\t\tif ( glFormat === _gl.RG_INTEGER || glFormat === _gl.RGB_INTEGER || glFormat === _gl.RGBA_INTEGER || glFormat === _gl.RGB ) throw ${TRIMMED('integer and RGB textures')};`,
  },
  // Background textures: getBackground hands them to the environments stub, which throws.
  {
    anchor: '\tfunction addToRenderList( renderList, scene ) {',
    from: '\t\tif ( background && background.isCubeTexture ) {',
    to: '\t}',
    heads: /^\t\t(?:\} else )?if \( background && background\.(\w+) \) \{$/,
    expected: ['isCubeTexture', 'isTexture'],
    replace: `\t\tif ( background && background.isTexture ) throw ${TRIMMED('a background texture')};`,
  },
];

function stubRegion(code: string, region: Region, file: string): string {
  const lines = code.split('\n');
  const anchors = lines.flatMap((line, i) => (line === region.anchor ? [i] : []));
  const start = lines.indexOf(region.from, anchors[0]);
  const end = lines.indexOf(region.to, start);
  const heads = lines.slice(start, end).flatMap((line) => region.heads.exec(line)?.[1] ?? []);
  if (anchors.length !== 1 || start < 0 || end < 0 || heads.join() !== region.expected.join()) {
    throw new Error(
      `vite-three-trim: \`${region.from.trim()}\` after \`${region.anchor.trim()}\` in ${file} has the branches ${heads.join(', ')}, not ${region.expected.join(', ')}; three.js changed`,
    );
  }
  lines.splice(start, end - start, region.replace, ...Array<string>(end - start - 1).fill(''));
  return lines.join('\n');
}

/**
 * WebGLRenderer methods the scenes never call (they render to the canvas and read it there): shader
 * pre-compilation, reading render targets back, copies between textures. Each throws if called.
 */
const RENDERER_METHODS = [
  'compile',
  'compileAsync',
  'readRenderTargetPixels',
  'readRenderTargetPixelsAsync',
  'copyFramebufferToTexture',
  'copyTextureToTexture',
] as const;

/**
 * Value types whose `toJSON` stays: `JSON.stringify` of a quaternion or a colour is ordinary use.
 * Every other class's `toJSON` and `fromJSON` (scene graph, materials, geometries, curves, textures,
 * lights, cameras, animation: three's JSON scene format, which the app never reads or writes) throws.
 */
const KEPT_JSON = new Set(['Quaternion', 'Color', 'Box3', 'Sphere', 'Plane']);

/** three.core.js with the serialisation methods of every class but {@link KEPT_JSON} stubbed. */
function stubSerialisation(code: string): string {
  const lines = code.split('\n');
  let owner = '';
  let stubbed = 0;
  lines.forEach((line, i) => {
    owner = /^class (\w+)/.exec(line)?.[1] ?? owner;
    if (!/^\t(?:static )?(?:toJSON|fromJSON)\(/.test(line) || KEPT_JSON.has(owner)) return;
    stubAt(lines, i, '\t}', `${owner} (de)serialisation`);
    stubbed++;
  });
  // 84 in three r187; far fewer means the class layout changed and the loop above no longer sees it.
  if (stubbed < 80)
    throw new Error(`vite-three-trim: only ${stubbed} toJSON/fromJSON methods found; three.js changed`);
  return lines.join('\n');
}

/**
 * three.core.js edits. A DirectionalLight's shadow (its own orthographic camera, frustum and
 * matrices) only matters with `castShadow`, which no scene sets (the shadow maps are stubbed):
 * the light keeps what the renderer reads of a light that casts none.
 */
const CORE_EDITS: readonly Edit[] = [
  {
    find: '\t\tthis.shadow = new DirectionalLightShadow();\n',
    replace: '\t\tthis.shadow = { map: null, dispose() {} };\n',
  },
];

/**
 * The copies of scene objects, materials, geometries, textures and curves: `clone()` of a mesh, a
 * material or a geometry, which the app never calls (it builds every object new, and three clones
 * only uniform values, vectors and boxes). Each stubbed method throws; value types keep theirs.
 */
const STUBBED_COPIES: Readonly<Record<string, readonly ('copy' | 'clone')[]>> = {
  Object3D: ['copy'],
  Mesh: ['copy'],
  Sprite: ['copy'],
  InstancedMesh: ['copy'],
  Scene: ['copy'],
  Light: ['copy'],
  HemisphereLight: ['copy'],
  DirectionalLight: ['copy'],
  Camera: ['copy'],
  PerspectiveCamera: ['copy'],
  OrthographicCamera: ['copy'],
  LightShadow: ['copy'],
  Material: ['copy'],
  MeshBasicMaterial: ['copy'],
  MeshStandardMaterial: ['copy'],
  SpriteMaterial: ['copy'],
  BufferGeometry: ['copy'],
  BoxGeometry: ['copy'],
  CylinderGeometry: ['copy'],
  PolyhedronGeometry: ['copy'],
  SphereGeometry: ['copy'],
  TorusGeometry: ['copy'],
  TubeGeometry: ['copy'],
  Texture: ['copy'],
  InterleavedBuffer: ['copy', 'clone'],
  InterleavedBufferAttribute: ['clone'],
  Curve: ['copy'],
  CatmullRomCurve3: ['copy'],
  QuadraticBezierCurve3: ['copy'],
  FrustumArray: ['copy'],
};

/** three.core.js with {@link STUBBED_COPIES} stubbed; each must be found once, or three changed. */
function stubCopies(code: string, file: string): string {
  const lines = code.split('\n');
  let owner = '';
  const stubbed: string[] = [];
  lines.forEach((line, i) => {
    owner = /^class (\w+)/.exec(line)?.[1] ?? owner;
    const method = /^\t(copy|clone)\(/.exec(line)?.[1] as 'copy' | 'clone' | undefined;
    if (!method || !STUBBED_COPIES[owner]?.includes(method)) return;
    stubAt(lines, i, '\t}', `${owner}.${method}`);
    stubbed.push(`${owner}.${method}`);
  });
  const expected = Object.entries(STUBBED_COPIES).flatMap(([name, methods]) =>
    methods.map((m) => `${name}.${m}`),
  );
  const missing = expected.filter((name) => !stubbed.includes(name));
  if (missing.length > 0 || stubbed.length !== expected.length)
    throw new Error(
      `vite-three-trim: ${missing.join(', ') || 'a method found twice'} not as expected in ${file}; three.js changed`,
    );
  return lines.join('\n');
}

/**
 * Colours as CSS strings (`color.set( 'aliceblue' )`, `'#f80'`, `'rgb(…)'`, `Color.NAMES`): the
 * scenes give every colour as a number, so parsing a string throws and the 148 names go.
 */
function stubColourNames(code: string, file: string): string {
  const names = stubBody(
    code,
    '\tsetColorName( style, colorSpace = SRGBColorSpace ) {',
    '\t}',
    'Color by name',
    file,
  );
  const stubbed = stubBody(
    names,
    '\tsetStyle( style, colorSpace = SRGBColorSpace ) {',
    '\t}',
    'Color from a CSS string',
    file,
  );
  return applyEdit(
    stubbed,
    {
      find: '\nColor.NAMES = _colorKeywords;\n',
      replace: `\nObject.defineProperty( Color, 'NAMES', { get() { throw ${TRIMMED('Color.NAMES')}; } } );\n`,
    },
    file,
  );
}

/**
 * OrbitControls without its keyboard and its panning: src/scene/scene-kit.ts turns keys and zoom
 * into camera moves of its own (it never calls `listenToKeyEvents`, the only way to the key
 * handler) and sets `enablePan = false`, which every call of a pan handler checks first.
 */
const ORBIT_STUBS: readonly (readonly [string, string])[] = [
  ['\t_handleKeyDown( event ) {', 'OrbitControls’ keys'],
  ['\t_pan( deltaX, deltaY ) {', 'OrbitControls’ panning'],
  ['\t_handleMouseDownPan( event ) {', 'OrbitControls’ panning'],
  ['\t_handleMouseMovePan( event ) {', 'OrbitControls’ panning'],
  ['\t_handleTouchStartPan( event ) {', 'OrbitControls’ panning'],
  ['\t_handleTouchMovePan( event ) {', 'OrbitControls’ panning'],
];

/** OrbitControls.js with {@link ORBIT_STUBS} stubbed. */
export function trimOrbitControls(code: string): string {
  return ORBIT_STUBS.reduce(
    (text, [head, feature]) => stubBody(text, head, '\t}', feature, 'OrbitControls.js'),
    code,
  );
}

/** three's build file `three.module.js` or `three.core.js`, trimmed; any other file unchanged. */
export function trimThree(code: string, file: string): string {
  if (file === 'three.module.js') {
    const edited = MODULE_EDITS.reduce((text, edit) => applyEdit(text, edit, file), code);
    const methods = RENDERER_METHODS.reduce(
      (text, name) => stubBody(text, `\t\tthis.${name} = `, '\t\t};', `WebGLRenderer.${name}`, file),
      edited,
    );
    const functions = MODULE_FUNCTIONS.reduce(
      (text, [head, close, feature]) => stubBody(text, head, close, feature, file),
      methods,
    );
    const stubbed = REGIONS.reduce((text, region) => stubRegion(text, region, file), functions);
    return trimShaderChunk(
      trimShaderLib(
        PROGRAM_EDITS.reduce(
          (text, edit) => applyEdit(text, edit, file),
          dropAbsentDefines(packDfgTable(stubbed, file), file),
        ),
      ),
    );
  }
  if (file === 'three.core.js') {
    const edited = CORE_EDITS.reduce((text, edit) => applyEdit(text, edit, file), code);
    const wrapped = stubCopies(stubSerialisation(SIDE_EFFECT_CLASSES.reduce(wrapClass, edited)), file);
    return stubColourNames(wrapped, file);
  }
  return code;
}

/** The plugin: {@link trimThree} on three's build files, in the production build only. */
export function threeTrim(): Plugin {
  return {
    name: 'qlab:three-trim',
    apply: 'build',
    transform(code, id) {
      const path = id.split('?')[0]!;
      if (path.endsWith('/node_modules/three/examples/jsm/controls/OrbitControls.js'))
        return { code: trimOrbitControls(code), map: null };
      const file = /node_modules\/three\/build\/(three\.(?:module|core)\.js)$/.exec(path)?.[1];
      return file ? { code: trimThree(code, file), map: null } : null;
    },
  };
}
