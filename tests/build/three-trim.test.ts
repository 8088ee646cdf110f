// vite-three-trim.ts on the installed three.js: every edit still applies, the trimmed build still
// loads and compiles the shaders the scenes use, and the scenes use nothing the trim removes.
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compact, ZERO_COUNTS } from '../../vite-three-glsl';
import { KEPT_SHADERS, trimOrbitControls, trimThree } from '../../vite-three-trim';
import { importFile, importTransformed, type TransformedModule } from './transformed-module';

const buildDir = dirname(createRequire(import.meta.url).resolve('three'));
const original = (file: string) => readFileSync(join(buildDir, file), 'utf8');

/** What a ShaderLib entry turns into once WebGLProgram resolved its includes (the same recursion). */
function resolveIncludes(glsl: string, chunks: Record<string, string>): string {
  return glsl.replace(/^[ \t]*#include +<([\w\d./]+)>/gm, (_, name: string) => {
    const chunk = chunks[name];
    if (chunk === undefined) throw new Error(`Can not resolve #include <${name}>`);
    return resolveIncludes(chunk, chunks);
  });
}

type Three = typeof import('three');
const chunksOf = (three: Three) => three.ShaderChunk as unknown as Record<string, string>;

describe('vite-three-trim on the installed three.js', () => {
  let trimmed: TransformedModule<Three>;
  let dir: string;
  let three: Three;
  let untrimmed: Three;

  beforeAll(async () => {
    // The trimmed pair of build files, loaded as a module like the bundle would.
    const files = ['three.core.js', 'three.module.js'];
    trimmed = await importTransformed<Three>(
      'three-trim',
      Object.fromEntries(files.map((file) => [file, trimThree(original(file), file)])),
      'three.module.js',
    );
    ({ dir, module: three } = trimmed);
    untrimmed = await importFile<Three>(join(buildDir, 'three.module.js'));
    // Two 1–2 MB files trimmed and imported: seconds on a shared, loaded machine.
  }, 60_000);
  afterAll(() => trimmed.remove());

  it('fails loudly when a snippet it edits is gone', () => {
    const module = original('three.module.js');
    const moved = module.replace('const xr = new WebXRManager( _this, _gl );', 'const xr = new XR( _this );');
    expect(() => trimThree(moved, 'three.module.js')).toThrow(
      /expected 1× `const xr = new WebXRManager.*three\.js changed/,
    );
    const core = original('three.core.js').replace('\nclass PropertyBinding {', '\nclass Binding {');
    expect(() => trimThree(core, 'three.core.js')).toThrow(/class PropertyBinding/);
    const lib = module.indexOf('\nconst ShaderLib = {');
    const noLib = module.slice(0, lib) + module.slice(lib).replace('\tsprite: {\n', '\tspriteShader: {\n');
    expect(() => trimThree(noLib, 'three.module.js')).toThrow(/ShaderLib has no sprite entry/);
  });

  it('no longer builds the renderer subsystems it stubs', () => {
    const module = readFileSync(join(dir, 'three.module.js'), 'utf8');
    const stubbed = ['WebXRManager', 'WebGLShadowMap', 'WebGLEnvironments', 'WebGLMorphtargets'];
    for (const built of [...stubbed, 'WebGLUniformsGroups', 'WebGLOutput']) {
      expect(original('three.module.js')).toContain(`new ${built}(`);
      expect(module).not.toContain(`new ${built}(`);
    }
  });

  it('keeps the shaders of the scenes’ materials, every include resolvable, and drops the rest', () => {
    const { ShaderLib } = three;
    const ShaderChunk = chunksOf(three);
    const before = chunksOf(untrimmed);
    expect(Object.keys(ShaderLib).sort()).toEqual([...KEPT_SHADERS, 'physical'].sort());
    for (const { vertexShader, fragmentShader } of Object.values(ShaderLib)) {
      resolveIncludes(vertexShader, ShaderChunk);
      resolveIncludes(fragmentShader, ShaderChunk);
    }
    // WebGLProgram's own prefix names this one (kept whole but for white space, vite-three-glsl's
    // compact); the tone-mapping operators only a TONE_MAPPING program.
    expect(ShaderChunk.colorspace_pars_fragment).toBe(compact(before.colorspace_pars_fragment!));
    expect(ShaderChunk.colorspace_pars_fragment!.length).toBeLessThan(
      before.colorspace_pars_fragment!.length,
    );
    expect(ShaderChunk.tonemapping_pars_fragment).toBeUndefined();
    expect(ShaderChunk.meshlambert_frag).toBeUndefined();
    expect(Object.keys(ShaderChunk).length).toBeLessThan(Object.keys(before).length);
  });

  it('keeps the GLSL of what the scenes draw and drops the branches of features they never use', () => {
    const glsl = (lib: Three['ShaderLib'], chunks: Record<string, string>, part: 'vertex' | 'fragment') =>
      resolveIncludes(lib.standard![`${part}Shader`], chunks);
    const fragment = glsl(three.ShaderLib, chunksOf(three), 'fragment');
    const vertex = glsl(three.ShaderLib, chunksOf(three), 'vertex');
    const untrimmedFragment = glsl(untrimmed.ShaderLib, chunksOf(untrimmed), 'fragment');
    // Kept: hemisphere and directional lights, the sprites' map, instancing, transparency.
    for (const kept of ['getHemisphereLightIrradiance', 'directionalLights[i]', '#ifdef USE_MAP', 'OPAQUE'])
      expect(fragment).toContain(kept);
    expect(vertex).toContain('#ifdef USE_INSTANCING');
    // Gone: fog, shadows, point, spot and rect-area lights, clipping, tone mapping, env maps.
    for (const gone of [
      'USE_FOG',
      'getShadow(',
      'pointLights[',
      'spotLights[',
      'rectAreaLights[',
      'clipPlane',
      'TONE_MAPPING',
      'envMap',
    ])
      expect(`${gone}: ${fragment.includes(gone)}`).toBe(`${gone}: false`);
    for (const gone of ['USE_SKINNING', 'USE_MORPHTARGETS', 'USE_BATCHING', 'USE_LOGARITHMIC_DEPTH_BUFFER'])
      expect(`${gone}: ${vertex.includes(gone)}`).toBe(`${gone}: false`);
    expect(fragment.length).toBeLessThan(untrimmedFragment.length * 0.4);
  });

  it('makes WebGLProgram refuse a program that needs GLSL the trim removed', () => {
    const module = readFileSync(join(dir, 'three.module.js'), 'utf8');
    expect(module).toContain(
      'function WebGLProgram( renderer, cacheKey, parameters, bindingStates ) { trimmedProgram( parameters );',
    );
    const source = /function trimmedProgram\( parameters \) \{.*?\} function WebGLProgram/.exec(module)?.[0];
    const check = new Function(
      `${source!.replace(/ function WebGLProgram$/, '')} return trimmedProgram;`,
    )() as (parameters: object) => void;
    const counts = Object.fromEntries(Object.keys(ZERO_COUNTS).map((name) => [name, 0]));
    // A program of the scenes: standard material, instanced, map, one hemisphere and one sun light.
    const ours = {
      ...counts,
      instancing: true,
      map: true,
      numDirLights: 1,
      numHemiLights: 1,
      defines: { STANDARD: '' },
    };
    expect(() => check(ours)).not.toThrow();
    for (const [change, feature] of [
      [{ fog: true }, 'shader feature fog'],
      [{ numPointLights: 1 }, 'shader feature numPointLights'],
      [{ toneMapping: 4 }, 'shader feature toneMapping'],
      [{ numClippingPlanes: 2 }, 'shader feature numClippingPlanes'],
      [{ aoMapUv: 'uv' }, 'shader feature aoMapUv'],
      [{ defines: { STANDARD: '', PHYSICAL: '' } }, 'shader define PHYSICAL'],
    ] as const) {
      expect(() => check({ ...ours, ...change })).toThrow(
        new RegExp(`three\\.js: the ${feature} is trimmed`),
      );
    }
  });

  it('packs the DFG table into base64, checked against three’s numbers', () => {
    const module = readFileSync(join(dir, 'three.module.js'), 'utf8');
    expect(original('three.module.js')).toContain('\t0x30b5, 0x3ad1, 0x314c,');
    expect(module).not.toContain('0x30b5');
    const decoder = /^const DATA = (.*);$/m.exec(module)?.[1];
    const table = new Function(`return ${decoder!};`)() as Uint16Array;
    const literal = /const DATA = new Uint16Array\( \[([^\]]*)\] \);/.exec(original('three.module.js'))?.[1];
    const numbers = literal!
      .split(',')
      .map((v) => v.trim())
      .filter((v) => v !== '')
      .map(Number);
    expect(numbers).toHaveLength(512);
    expect([...table]).toEqual(numbers);
    const changed = original('three.module.js').replace('\t0x30b5, ', '\t12469, ');
    expect(() => trimThree(changed, 'three.module.js')).toThrow(
      /DFG table is not 512 hex numbers.*three\.js changed/,
    );
  });

  it('leaves out the prefix lines of the features the check refuses, and no others', () => {
    const program = (code: string) => {
      const start = code.indexOf('function WebGLProgram( ');
      return code.slice(start, code.indexOf('\n}\n', start));
    };
    const before = program(original('three.module.js'));
    const after = program(readFileSync(join(dir, 'three.module.js'), 'utf8'));
    const defines = (code: string) => code.split('\n').filter((line) => line.includes("? '#define"));
    for (const gone of ["parameters.fog ? '#define USE_FOG'", "parameters.aoMapUv ? '#define AOMAP_UV '"]) {
      expect(before).toContain(gone);
      expect(after).not.toContain(gone);
    }
    for (const kept of [
      "parameters.map ? '#define USE_MAP'",
      "parameters.instancing ? '#define USE_INSTANCING'",
    ])
      expect(after).toContain(kept);
    expect(defines(after).length).toBeLessThan(defines(before).length / 3);
    expect(after.split('\n').length).toBe(before.split('\n').length);
    const moved = original('three.module.js').replace(/\.filter\( filterEmptyLine \)/g, '.filter( Boolean )');
    expect(() => trimThree(moved, 'three.module.js')).toThrow(
      /WebGLProgram's prefix arrays.*three\.js changed/,
    );
  });

  it('stubs OrbitControls’ keys and panning, and fails loudly when they moved', () => {
    const orbit = readFileSync(join(buildDir, '../examples/jsm/controls/OrbitControls.js'), 'utf8');
    const trimmed = trimOrbitControls(orbit);
    expect(trimmed).toMatch(
      /\t_handleKeyDown\( event \) \{ throw new Error\( 'three\.js: OrbitControls’ keys is trimmed/,
    );
    expect(trimmed.match(/OrbitControls’ panning is trimmed/g)).toHaveLength(5);
    expect(trimmed.split('\n').length).toBe(orbit.split('\n').length);
    expect(() =>
      trimOrbitControls(orbit.replace('\t_pan( deltaX, deltaY ) {', '\t_panBy( x, y ) {')),
    ).toThrow(/expected 1× `_pan\( deltaX, deltaY \) \{` in OrbitControls\.js, found 0; three\.js changed/);
  });

  it('gives a DirectionalLight no shadow camera (no scene casts shadows)', () => {
    const light = new three.DirectionalLight(0xffffff, 1);
    expect(light.shadow.map).toBeNull();
    expect(light.shadow).not.toHaveProperty('camera');
    expect(() => light.dispose()).not.toThrow();
    expect(new untrimmed.DirectionalLight(0xffffff, 1).shadow.camera.isOrthographicCamera).toBe(true);
  });

  it('stubs the copies of scene objects, materials and geometries, not of value types', () => {
    expect(() => new three.Mesh().clone()).toThrow(/three\.js: Mesh\.copy is trimmed/);
    expect(() => new three.MeshStandardMaterial().clone()).toThrow(/MeshStandardMaterial\.copy is trimmed/);
    expect(() => new three.BoxGeometry().clone()).toThrow(/BoxGeometry\.copy is trimmed/);
    expect(new untrimmed.Mesh().clone()).toBeInstanceOf(untrimmed.Mesh);
    expect(new three.Vector3(1, 2, 3).clone().toArray()).toEqual([1, 2, 3]);
    expect(new three.Ray().copy(new three.Ray(new three.Vector3(1, 0, 0))).origin.x).toBe(1);
    const core = original('three.core.js').replace(
      '\tcopy( source, recursive = true ) {',
      '\tcopyFrom( source ) {',
    );
    expect(() => trimThree(core, 'three.core.js')).toThrow(
      /Object3D\.copy not as expected.*three\.js changed/,
    );
  });

  it('stubs three’s JSON scene format and unused renderer methods, and keeps value types’ JSON', () => {
    expect(() => new three.Mesh().toJSON()).toThrow(/Object3D \(de\)serialisation is trimmed/);
    expect(() => new three.MeshStandardMaterial().toJSON()).toThrow(
      /Material \(de\)serialisation is trimmed/,
    );
    expect(() => three.TubeGeometry.fromJSON({})).toThrow(/TubeGeometry \(de\)serialisation is trimmed/);
    expect(new untrimmed.Mesh().toJSON()).toHaveProperty('object');
    expect(JSON.stringify({ q: new three.Quaternion(), c: new three.Color(0xff0000) })).toBe(
      '{"q":[0,0,0,1],"c":16711680}',
    );
    const module = readFileSync(join(dir, 'three.module.js'), 'utf8');
    expect(module).toMatch(/this\.copyTextureToTexture = function \([^\n]*\{ throw new Error\(/);
    expect(module).toMatch(
      /\tfunction setupRenderTarget\( renderTarget \) \{ throw new Error\( 'three\.js: render targets/,
    );
    expect(module).toMatch(
      /\tfunction uploadCubeTexture\([^\n]*\{ throw new Error\( 'three\.js: cube textures/,
    );
    // Line for line: three's source map still fits the trimmed files.
    for (const file of ['three.core.js', 'three.module.js']) {
      expect(readFileSync(join(dir, file), 'utf8').split('\n').length).toBe(
        original(file).split('\n').length,
      );
    }
  });

  it('stubs other textures, lights and colours from strings, and keeps what the scenes use', () => {
    for (const css of ['aliceblue', '#ff8000', 'rgb(0, 128, 255)'])
      expect(() => new three.Color(css)).toThrow(/Color from a CSS string is trimmed/);
    expect(() => three.Color.NAMES).toThrow(/Color\.NAMES is trimmed/);
    expect(new three.Color(0xff8000).getHex()).toBe(0xff8000);
    expect(new three.Color(0.5, 0.25, 1).getHexString()).toBe(
      new untrimmed.Color(0.5, 0.25, 1).getHexString(),
    );
    const module = readFileSync(join(dir, 'three.module.js'), 'utf8');
    for (const trimmed of [
      'depth textures',
      'compressed, array, 3D, framebuffer and HTML textures',
      'a background texture',
      'SpotLight, RectAreaLight and PointLight',
      'LightProbe and SunLight',
      'shadow samplers',
      'red and integer textures',
      'integer and RGB textures',
      'MeshPhongMaterial',
    ])
      expect(module).toContain(`'three.js: ${trimmed} is trimmed from this build`);
    expect(module).not.toContain('UniformsLib.LTC_FLOAT_1');
    expect(module).not.toContain('COMPRESSED_RGBA_S3TC_DXT5_EXT');
  });

  it('leaves the classes it wraps working as before', () => {
    const { NumberKeyframeTrack, StringKeyframeTrack, PropertyBinding, InterpolateDiscrete } = three;
    const track = new NumberKeyframeTrack('.x', [0, 1], [0, 2]);
    expect(track.ValueTypeName).toBe('number');
    expect(track.TimeBufferType).toBe(Float32Array);
    expect(track.InterpolantFactoryMethodLinear().evaluate(0.5)[0]).toBe(1);
    expect(new StringKeyframeTrack('.name', [0], ['a']).DefaultInterpolation).toBe(InterpolateDiscrete);
    expect(PropertyBinding.sanitizeNodeName('a b')).toBe('a_b');
    expect(PropertyBinding.Composite.name).toBe('Composite');
    const binding = new PropertyBinding(new three.Object3D(), '.visible') as unknown as {
      Versioning: object;
    };
    expect(binding.Versioning).toEqual({
      None: 0,
      NeedsUpdate: 1,
      MatrixWorldNeedsUpdate: 2,
    });
  });
});

describe('the scenes use only what the trim keeps', () => {
  const sceneDir = join(dirname(new URL(import.meta.url).pathname), '../../src/scene');
  const sources = readdirSync(sceneDir)
    .filter((name) => name.endsWith('.ts'))
    .map((name) => ({ name, text: readFileSync(join(sceneDir, name), 'utf8') }));

  it('materials: basic, standard and sprite only', () => {
    const used = new Set(
      sources.flatMap(({ text }) => [...text.matchAll(/new THREE\.(\w+Material)\b/g)].map((m) => m[1])),
    );
    expect([...used].sort()).toEqual(['MeshBasicMaterial', 'MeshStandardMaterial', 'SpriteMaterial']);
  });

  /** What vite-three-trim.ts removes, and how a scene would start to use it. */
  const TRIMMED_FEATURES: readonly (readonly [string, RegExp])[] = [
    ['shadows', /shadowMap|castShadow|receiveShadow/],
    ['WebXR', /\.xr\b/],
    ['environment and background textures', /\.environment\b|\.background\b|envMap|CubeTexture|PMREM/],
    ['morph targets', /morphAttributes|morphTargetInfluences/],
    ['custom shaders', /ShaderMaterial|onBeforeCompile|\bdefines\b/],
    ['fog', /\.fog\b|\bFog(?:Exp2)?\b/],
    ['clipping planes', /clippingPlanes|localClippingEnabled|clipShadows/],
    ['skinning and batching', /SkinnedMesh|Skeleton|\bBone\b|BatchedMesh/],
    ['instance colours and vertex colours', /setColorAt|instanceColor|vertexColors/],
    ['lights other than hemisphere and directional', /PointLight|SpotLight|RectAreaLight|LightProbe/],
    ['tone mapping', /toneMapping/],
    ['logarithmic or reversed depth', /logarithmicDepthBuffer|reversedDepthBuffer/],
    ['alpha test, hash and coverage', /alphaTest|alphaHash|alphaToCoverage/],
    ['flat shading, double and back sides', /flatShading|DoubleSide|BackSide/],
    ['dithering and premultiplied alpha', /dithering|premultipliedAlpha/],
    [
      'texture slots other than map',
      /\b(?:ao|light|bump|normal|displacement|emissive|roughness|metalness|alpha|specular|gradient)Map\b|matcap/,
    ],
    ['tangents', /computeTangents|\btangent\b/],
    ['OrbitControls’ keys', /listenToKeyEvents/],
    ['colours from CSS strings', /new THREE\.Color\(\s*['"`]|\.setStyle\(|\bcolor:\s*['"`]|\.color\.set\(/],
    [
      'copies of scene objects, materials, geometries and textures',
      /\b\w*(?:mesh|material|geometry|texture|object|scene|camera|light|sprite|group|curve)\w*\.(?:clone|copy)\(/i,
    ],
  ];

  it('OrbitControls: panning off wherever a scene makes one (its pan code is trimmed)', () => {
    for (const { name, text } of sources) {
      const made = text.match(/new OrbitControls\(/g)?.length ?? 0;
      expect(`${name}: ${text.match(/\.enablePan = false;/g)?.length ?? 0}`).toBe(`${name}: ${made}`);
    }
  });

  it.each(TRIMMED_FEATURES)('no scene uses %s (trimmed from the build)', (feature, pattern) => {
    const users = sources.flatMap(({ name, text }) => {
      const found = pattern.exec(text);
      return found
        ? [`src/scene/${name} uses ${feature} (\`${found[0]}\`), which vite-three-trim.ts removes`]
        : [];
    });
    expect(users).toEqual([]);
  });
});
