// vite-three-trim.ts on the installed three.js: every edit still applies, the trimmed build still
// loads and compiles the shaders the scenes use, and the scenes use nothing the trim removes.
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { KEPT_SHADERS, trimThree } from '../../vite-three-trim';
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
  });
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
      // Identical GLSL to the untrimmed build's: the same pictures.
      expect(resolveIncludes(vertexShader, ShaderChunk)).toBe(resolveIncludes(vertexShader, before));
      expect(resolveIncludes(fragmentShader, ShaderChunk)).toBe(resolveIncludes(fragmentShader, before));
    }
    // WebGLProgram's own prefix names these two.
    expect(ShaderChunk.tonemapping_pars_fragment).toBe(before.tonemapping_pars_fragment);
    expect(ShaderChunk.colorspace_pars_fragment).toBe(before.colorspace_pars_fragment);
    expect(ShaderChunk.meshlambert_frag).toBeUndefined();
    expect(Object.keys(ShaderChunk).length).toBeLessThan(Object.keys(before).length);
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

  it('no shadows, XR, environment or background textures, morph targets or custom shaders', () => {
    const trimmed =
      /shadowMap|castShadow|receiveShadow|\.xr\b|\.environment\b|\.background\b|envMap|morphAttributes|ShaderMaterial|onBeforeCompile/;
    for (const { name, text } of sources)
      expect(`${name}: ${trimmed.exec(text)?.[0] ?? ''}`).toBe(`${name}: `);
  });
});
