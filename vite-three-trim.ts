// A build plugin for vite.config.ts: three.js without the renderer features the scenes never use.
import type { Plugin } from 'vite';

/**
 * One exact edit of three's build. `find` must occur exactly once in the file, so that an update of
 * three that changes the code around it fails the build (see {@link trimThree}) instead of leaving a
 * stub next to code that has moved on.
 */
interface Edit {
  readonly find: string;
  readonly replace: string;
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

function countOf(code: string, find: string): number {
  return code.split(find).length - 1;
}

function applyEdit(code: string, { find, replace }: Edit, file: string): string {
  const count = countOf(code, find);
  if (count !== 1) {
    throw new Error(
      `vite-three-trim: expected one \`${find.trim()}\` in ${file}, found ${count}; three.js changed`,
    );
  }
  return code.replace(find, () => replace);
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

/** three's build file `three.module.js` or `three.core.js`, trimmed; any other file unchanged. */
export function trimThree(code: string, file: string): string {
  if (file === 'three.module.js')
    return MODULE_EDITS.reduce((text, edit) => applyEdit(text, edit, file), code);
  if (file === 'three.core.js') return SIDE_EFFECT_CLASSES.reduce(wrapClass, code);
  return code;
}

/** The plugin: {@link trimThree} on three's build files, in the production build only. */
export function threeTrim(): Plugin {
  return {
    name: 'qlab:three-trim',
    apply: 'build',
    transform(code, id) {
      const file = /node_modules\/three\/build\/(three\.(?:module|core)\.js)$/.exec(id.split('?')[0]!)?.[1];
      return file ? { code: trimThree(code, file), map: null } : null;
    },
  };
}
