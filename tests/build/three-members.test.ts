// vite-three-members.ts: a member of three's code goes only when no code reads its name, and the
// code that stays keeps its place (the chunk's source map stays true). The real chunk is checked
// picture by picture in tests/browser/three-trim-pixels.test.ts.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { parseAst } from 'vite';
import { describe, expect, it } from 'vitest';
import { dropUnusedMembers, typeFlagsOf, voidAbsentFlags, wordsOf } from '../../vite-three-members';

/** A chunk as the bundler renders it before minifying: a three.js module, then one of ours. */
const CHUNK = `// ../node_modules/three/build/three.core.js
class Vec {
	constructor(x) { this.x = x; }
	set(x) { this.x = x; return this; }
	length() { return helper(this); }
	unusedA() { return this.unusedB(); }
	unusedB() { return this.unusedA(); }
	named() { return 2; }
	get lengthSq() { return this.x * this.x; }
	toJSON() { return { x: this.x }; }
}
function helper(v) { return Math.abs(v.x); }
function Renderer(data) {
	this.data = data;
	this.used = function () { return 'used'; };
	this.unused = function () { return 'nobody'; };
	this.bound = onKey.bind(this);
	this.fromElsewhere = () => 'elsewhere';
	function onKey() { return this; }
}
function makeState() {
	function setup() { return 'setup'; }
	function gone() { return 'never'; }
	return { setup, gone, later: function () { return this.unusedA; } };
}

// src/scene/app.ts
class Ours {
	neverCalled() { return 0; }
}
const v = new Vec(0).set(-3);
const f = new Renderer();
const s = makeState().setup();
const result = [v.length(), f.used(), s, JSON.stringify(v), new Vec(1)['named'](), typeof Ours];
`;

const drop = (code: string, elsewhere: readonly string[] = []) =>
  dropUnusedMembers(code, parseAst(code) as never, wordsOf(elsewhere));

/** Runs a chunk (plain script here) and returns its `result`. */
const run = (code: string): unknown => new Function(`${code}\nreturn result;`)();

describe('vite-three-members', () => {
  const trimmed = drop(CHUNK, ['const n = thing.fromElsewhere;']);

  it('drops the members nothing reads, those only dead members read, and cycles of them', () => {
    for (const gone of [
      'unusedA()',
      'unusedB()',
      'this.unused =',
      'this.bound =',
      'gone,',
      'later:',
      'get lengthSq',
    ])
      expect(trimmed, gone).not.toContain(gone);
  });

  it('keeps what is read: by `.name`, a string, a word of another module, or the platform', () => {
    for (const kept of [
      'set(x)',
      'length()',
      'named()',
      'this.data = data',
      'this.used =',
      'this.fromElsewhere =',
      'setup,',
      'toJSON()',
    ])
      expect(trimmed, kept).toContain(kept);
  });

  it('never touches our own code', () => expect(trimmed).toContain('neverCalled()'));

  it('computes the same as before, with every line and column in its place', () => {
    expect(run(trimmed)).toEqual(run(CHUNK));
    expect(run(trimmed)).toEqual([3, 'used', 'setup', '{"x":-3}', 2, 'function']);
    const lines = (code: string) => code.split('\n');
    expect(lines(trimmed).length).toBe(lines(CHUNK).length);
    lines(CHUNK).forEach((line, i) => {
      const kept = lines(trimmed)[i]!;
      expect(kept.length).toBe(line.length);
      [...kept].forEach((char, k) => expect(char === ' ' || char === line[k]).toBe(true));
    });
  });

  it('fails the build when three calls a member through a computed name it does not know', () => {
    const dynamic = CHUNK.replace('return { x: this.x };', "return this['un' + 'usedA']();");
    expect(() => drop(dynamic)).toThrow(/calls `this\['un' \+ 'usedA'\]\(\)` through a computed name/);
    // in our own code such a call is no concern of three's members
    expect(() => drop(`${CHUNK}\nconst k = 'x'; v[k]();`)).not.toThrow();
  });

  it('fails the build when it finds no three.js module in the chunk', () => {
    expect(() => drop(CHUNK.replace('// ../node_modules/three/build/three.core.js\n', ''))).toThrow(
      /no three\.js module found/,
    );
  });
});

describe('vite-three-members: type flags nothing sets', () => {
  const build = dirname(createRequire(import.meta.url).resolve('three'));
  const flags = typeFlagsOf(
    ['three.core.js', 'three.module.js'].map((f) => readFileSync(join(build, f), 'utf8')).join('\n'),
  );
  const chunk = `// ../node_modules/three/build/three.module.js
class Mesh { constructor() { this.isMesh = true; this.isMaterial = true; this.isBufferGeometry = true; this.isTexture = true; this.isCamera = true; } }
function render(object, list) {
	const skinned = object.isSkinnedMesh ? 'skinned' : 'plain';
	const strict = object.isSkinnedMesh === undefined;
	const mesh = object.isMesh ? 'mesh' : 'other';
	const points = object.isPoints ? 'points' : 'none';
	const called = list.at(0).isBone;
	return [skinned, strict, mesh, points, called];
}
// src/scene/app.ts
const result = render(new Mesh(), [{ isBone: 1 }]);
`;
  const voided = voidAbsentFlags(
    chunk,
    parseAst(chunk) as never,
    flags,
    wordsOf(['if (x.isPoints) draw();']),
  );

  it('reads three’s own flag list: this.isX = true', () => {
    for (const flag of ['isSkinnedMesh', 'isMesh', 'isPoints', 'isBone'])
      expect(flags.has(flag), flag).toBe(true);
    expect(flags.has('isConnected')).toBe(false);
  });

  it('reads a flag that nothing sets as undefined, and leaves the rest', () => {
    expect(voided).not.toContain('object.isSkinnedMesh');
    expect(voided).toContain('object.isMesh ?');
    expect(voided).toContain('object.isPoints ?'); // a word of another module
    expect(voided).toContain('list.at(0).isBone'); // behind a call
    expect(voided.length).toBe(chunk.length);
    const run = (code: string) => new Function(`${code}\nreturn result;`)() as unknown;
    expect(run(voided)).toEqual(run(chunk));
    expect(run(voided)).toEqual(['plain', true, 'mesh', 'none', 1]);
  });

  it('fails when it would take a flag of the kept classes for absent', () => {
    const unset = chunk.replace('this.isCamera = true; ', '');
    expect(() => voidAbsentFlags(unset, parseAst(unset) as never, flags, new Set())).toThrow(
      /took isCamera for an absent flag/,
    );
    expect(() => voidAbsentFlags(chunk, parseAst(chunk) as never, new Set(['isMesh']), new Set())).toThrow(
      /only 1 type flags/,
    );
  });
});
