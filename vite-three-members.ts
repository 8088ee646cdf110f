// A build plugin for vite.config.ts: three.js without the methods nothing in the build calls, and
// without the branches for the types (skinned meshes, render targets, …) the build never has.
//
// Tree-shaking drops whole classes and functions, never a method: `Vector3` comes with its forty
// members when a scene calls five. Here, after the chunk is bundled and before it is minified, a
// member of three's code goes when its name is read nowhere: not as `.name` or a string anywhere
// in the chunk, and not as a word anywhere in the build's other modules. The minifier then drops
// the module functions only such members used.
import type { Plugin } from 'vite';

/** An ESTree node as the bundler's parser gives it (only what this file reads). */
interface Node {
  readonly type: string;
  readonly start: number;
  readonly end: number;
  readonly [key: string]: unknown;
}

/**
 * A member that could go: a class method or accessor, `this.name = function … / name / f.bind(this)`
 * as a statement, or a function property of an object that a function returns (`return { setup, … }`).
 */
export interface Member {
  readonly name: string;
  /** the text removed with it */
  readonly start: number;
  readonly end: number;
  /** the code that runs only through this member (its references die with it) */
  readonly body: Node;
  /** the member's own node (the method, the statement, the property), its key included */
  readonly node: Node;
}

/**
 * Names that the platform calls without the program naming them (JSON.stringify, await,
 * addEventListener with an object, iteration, property descriptors): never removed.
 */
const CALLED_BY_THE_PLATFORM = new Set([
  'constructor',
  'toJSON',
  'toString',
  'valueOf',
  'then',
  'handleEvent',
  'next',
  'get',
  'set',
  'value',
]);

/**
 * The only calls in three's kept code through a computed name (`x[k](…)`, `x[k].call(…)`): a call
 * like that could reach any member, so each must be known not to reach the removed ones. Here it is
 * EventDispatcher calling a listener (a function the program passed in, not a member).
 */
export const KNOWN_COMPUTED_CALLS: readonly string[] = ['array[i].call(this, event)'];

function children(node: Node): Node[] {
  const found: Node[] = [];
  for (const key in node) {
    if (key === 'type' || key === 'start' || key === 'end') continue;
    const value = node[key];
    for (const child of Array.isArray(value) ? value : [value]) {
      if (child !== null && typeof child === 'object' && typeof (child as Node).type === 'string')
        found.push(child as Node);
    }
  }
  return found;
}

/** Visits every node under `root` in order; `enter` returning false skips a node's children. */
function walk(root: Node, enter: (node: Node) => boolean | void): void {
  const stack = [root];
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (enter(node) === false) continue;
    stack.push(...children(node).reverse());
  }
}

const identifierName = (node: unknown): string | undefined => {
  const n = node as Node | null;
  return n?.type === 'Identifier' ? (n['name'] as string) : undefined;
};

/** A name read by this node: `.name`, `'name'`, `{ name: … }`, `{ name } = …`, a class field. */
function nameRead(node: Node): string | undefined {
  switch (node.type) {
    case 'MemberExpression':
      return node['computed'] ? undefined : identifierName(node['property']);
    case 'Literal':
      return typeof node['value'] === 'string' ? node['value'] : undefined;
    case 'Property':
    case 'PropertyDefinition':
      return node['computed'] ? undefined : identifierName(node['key']);
    default:
      return undefined;
  }
}

const isFunction = (node: Node) =>
  node.type === 'FunctionExpression' || node.type === 'ArrowFunctionExpression';

/** Whether the node is `f.bind(this)`. */
function boundThis(node: Node): boolean {
  if (node.type !== 'CallExpression') return false;
  const callee = node['callee'] as Node;
  const args = node['arguments'] as Node[];
  return (
    callee.type === 'MemberExpression' &&
    identifierName(callee['property']) === 'bind' &&
    args.length === 1 &&
    args[0]!.type === 'ThisExpression'
  );
}

/** The functions declared directly in a function's body (not shadowed by one of its parameters). */
function localFunctions(fn: Node): Set<string> {
  const body = fn['body'] as Node;
  const names = new Set<string>();
  if (body.type !== 'BlockStatement') return names;
  for (const statement of body['body'] as Node[]) {
    const name = statement.type === 'FunctionDeclaration' ? identifierName(statement['id']) : undefined;
    if (name) names.add(name);
  }
  for (const param of fn['params'] as Node[]) {
    const name = identifierName(param) ?? identifierName(param['left']);
    if (name) names.delete(name);
  }
  return names;
}

const isAnyFunction = (node: Node) => isFunction(node) || node.type === 'FunctionDeclaration';

/**
 * A value whose removal runs nothing and drops no data: a function, a function bound to `this`,
 * or the name of a function declared in the enclosing function (`this.setup = setup`).
 */
const isRemovableValue = (node: Node, functions: ReadonlySet<string>) =>
  isFunction(node) ||
  boundThis(node) ||
  (node.type === 'Identifier' && functions.has(node['name'] as string));

/** The members {@link Member} describes, under `root`. */
export function membersOf(root: Node, code: string): Member[] {
  const members: Member[] = [];
  const visit = (node: Node, functions: ReadonlySet<string>): void => {
    if (node.type === 'ClassBody') {
      for (const m of node['body'] as Node[]) {
        const name = identifierName(m['key']);
        if (m.type === 'MethodDefinition' && !m['computed'] && m['kind'] !== 'constructor' && name)
          members.push({ name, start: m.start, end: m.end, body: m['value'] as Node, node: m });
      }
    } else if (node.type === 'ExpressionStatement') {
      const e = node['expression'] as Node;
      const left = e['left'] as Node | undefined;
      const name = left && !left['computed'] ? identifierName(left['property']) : undefined;
      if (
        e.type === 'AssignmentExpression' &&
        e['operator'] === '=' &&
        left?.type === 'MemberExpression' &&
        (left['object'] as Node).type === 'ThisExpression' &&
        name &&
        isRemovableValue(e['right'] as Node, functions)
      )
        members.push({ name, start: node.start, end: node.end, body: e['right'] as Node, node });
    } else if (
      node.type === 'ReturnStatement' &&
      (node['argument'] as Node | null)?.type === 'ObjectExpression'
    ) {
      for (const p of (node['argument'] as Node)['properties'] as Node[]) {
        const name = identifierName(p['key']);
        const value = p['value'] as Node;
        if (p.type === 'Property' && !p['computed'] && name && isRemovableValue(value, functions)) {
          // with its comma, so that the object literal stays well-formed
          const end = code[p.end] === ',' ? p.end + 1 : p.end;
          members.push({ name, start: p.start, end, body: value, node: p });
        }
      }
    }
    const inner = isAnyFunction(node) ? localFunctions(node) : functions;
    for (const child of children(node)) visit(child, inner);
  };
  visit(root, new Set());
  return members;
}

/** The names read under `root`, not descending into the `skip` nodes (the members). */
function readsUnder(root: Node, skip: ReadonlySet<Node>): Set<string> {
  const names = new Set<string>();
  walk(root, (node) => {
    if (node !== root && skip.has(node)) return false;
    const name = nameRead(node);
    if (name !== undefined) names.add(name);
  });
  return names;
}

/** Calls through a computed name (`x[k](…)`, `x[k].call/apply/bind(…)`) under `root`, as source text. */
export function computedCalls(root: Node, code: string): string[] {
  const calls: string[] = [];
  const computed = (n: Node) =>
    n.type === 'MemberExpression' && n['computed'] && (n['property'] as Node).type !== 'Literal';
  walk(root, (node) => {
    if (node.type !== 'CallExpression') return;
    const callee = node['callee'] as Node;
    const through =
      computed(callee) ||
      (callee.type === 'MemberExpression' &&
        ['call', 'apply', 'bind'].includes(identifierName(callee['property']) ?? '') &&
        computed(callee['object'] as Node));
    if (through) calls.push(code.slice(node.start, node.end));
  });
  return calls;
}

/**
 * The members that nothing reads, by marking: a name is live when code outside every member reads
 * it, when it is a word of the build's other modules (`elsewhere`), when the platform calls it, or
 * when a live member's body reads it; a member whose name is not live is dead. (Marking, not
 * counting: two members that only call each other are dead together.)
 */
export function deadMembers(
  program: Node,
  candidates: readonly Member[],
  elsewhere: ReadonlySet<string>,
): Member[] {
  const nodes = new Set(candidates.map((m) => m.node));
  const byName = new Map<string, Member[]>();
  for (const m of candidates) byName.set(m.name, [...(byName.get(m.name) ?? []), m]);
  const live = new Set<string>();
  const pending = [...readsUnder(program, nodes)];
  for (const m of candidates)
    if (elsewhere.has(m.name) || CALLED_BY_THE_PLATFORM.has(m.name)) pending.push(m.name);
  for (let name = pending.pop(); name !== undefined; name = pending.pop()) {
    if (live.has(name)) continue;
    live.add(name);
    for (const m of byName.get(name) ?? []) pending.push(...readsUnder(m.body, nodes));
  }
  return candidates.filter((m) => !live.has(m.name));
}

/**
 * `code` with `members` blanked out: every character but line breaks becomes a space, so that all
 * the code that stays keeps its line and column and the chunk's source map stays true.
 */
export function blank(code: string, members: readonly Member[]): string {
  const ranges = [...members].sort((a, b) => a.start - b.start);
  let out = '';
  let at = 0;
  for (const { start, end } of ranges) {
    if (start < at) continue; // inside a range already blanked
    out += code.slice(at, start) + code.slice(start, end).replace(/[^\n]/g, ' ');
    at = end;
  }
  return out + code.slice(at);
}

/** A module's first line in a chunk as the bundler renders it before minifying: `// path`. */
const MODULE_START = /^\/\/ (\S+\.[cm]?[jt]s)$/gm;

const isThree = (path: string) => /(^|\/)node_modules\/three\//.test(path);

/** The spans of the chunk's code that come from three's modules. */
export function threeSpans(code: string): { start: number; end: number }[] {
  const starts = [...code.matchAll(MODULE_START)].map((m) => ({ at: m.index, path: m[1]! }));
  return starts
    .map((s, i) => ({ ...s, end: starts[i + 1]?.at ?? code.length }))
    .filter((s) => isThree(s.path))
    .map((s) => ({ start: s.at, end: s.end }));
}

/** Every word (identifier-like) of `texts`. */
export function wordsOf(texts: Iterable<string>): Set<string> {
  const words = new Set<string>();
  for (const text of texts) for (const [word] of text.matchAll(/[A-Za-z_$][\w$]*/g)) words.add(word);
  return words;
}

/**
 * The chunk without three's members that nothing reads. Fails when three's code calls through a
 * computed name that {@link KNOWN_COMPUTED_CALLS} does not list: such a call could reach a member
 * that this analysis, reading names only, takes for unused.
 */
export function dropUnusedMembers(code: string, program: Node, elsewhere: ReadonlySet<string>): string {
  const spans = threeSpans(code);
  if (spans.length === 0)
    throw new Error(
      'vite-three-members: no three.js module found in its chunk; the bundler’s output changed',
    );
  const inThree = (n: { start: number; end: number }) =>
    spans.some((s) => n.start >= s.start && n.end <= s.end);
  const threeNodes = (program['body'] as Node[]).filter(inThree);
  for (const call of threeNodes.flatMap((n) => computedCalls(n, code))) {
    if (!KNOWN_COMPUTED_CALLS.includes(call))
      throw new Error(
        `vite-three-members: three.js calls \`${call}\` through a computed name; check it reaches no removed member, then list it in KNOWN_COMPUTED_CALLS`,
      );
  }
  const candidates = threeNodes.flatMap((n) => membersOf(n, code));
  return blank(code, deadMembers(program, candidates, elsewhere));
}

/**
 * three's type flags (`this.isSkinnedMesh = true`, `this.prototype.isMatrix2 = true`) as its
 * modules declare them, before tree-shaking: three's own names, which no platform object has.
 */
export function typeFlagsOf(threeSource: string): Set<string> {
  return new Set(
    [...threeSource.matchAll(/\bthis(?:\.prototype)?\.(is[A-Z]\w*) = true\b/g)].map((m) => m[1]!),
  );
}

/** Flags that stay in every build with a scene: a pass that took one of them for absent is wrong. */
const PRESENT_FLAGS = ['isMesh', 'isMaterial', 'isBufferGeometry', 'isTexture', 'isCamera'];

/**
 * Reads of three's type flags that nothing in the build sets, as `void 0`: when tree-shaking
 * dropped SkinnedMesh, no object has `isSkinnedMesh`, and `if ( object.isSkinnedMesh )` is dead.
 * A flag counts as set when the chunk assigns it, names it as a key or a string, or when it is a
 * word of another module; a read stays when its object is not a plain name or property path (a call
 * might have effects). Spaces pad the `void 0`, so every column stays for the source map.
 */
export function voidAbsentFlags(
  code: string,
  program: Node,
  flags: ReadonlySet<string>,
  elsewhere: ReadonlySet<string>,
): string {
  if (flags.size < 50)
    throw new Error(
      `vite-three-members: only ${flags.size} type flags (this.isX = true) in three.js; three.js changed`,
    );
  const spans = threeSpans(code);
  const inThree = (n: Node) => spans.some((s) => n.start >= s.start && n.end <= s.end);
  const set = new Set<string>(elsewhere);
  const reads: { node: Node; name: string }[] = [];
  const path = (n: Node): boolean =>
    n.type === 'Identifier' ||
    n.type === 'ThisExpression' ||
    (n.type === 'MemberExpression' && !n['computed'] && path(n['object'] as Node));
  const visit = (node: Node, parent: Node | null): void => {
    const name = nameRead(node);
    if (node.type === 'MemberExpression' && name !== undefined) {
      const p = parent?.type;
      const written =
        (p === 'AssignmentExpression' && parent!['left'] === node) ||
        p === 'UpdateExpression' ||
        (p === 'UnaryExpression' && parent!['operator'] === 'delete') ||
        (p === 'CallExpression' && parent!['callee'] === node);
      if (written || !path(node['object'] as Node)) set.add(name);
      else reads.push({ node, name });
    } else if (name !== undefined || node.type === 'MethodDefinition') {
      set.add(name ?? identifierName(node['key']) ?? '');
    }
    for (const child of children(node)) visit(child, node);
  };
  visit(program, null);
  const absent = new Set([...flags].filter((flag) => !set.has(flag)));
  const wrong = PRESENT_FLAGS.filter((flag) => absent.has(flag) || !flags.has(flag));
  if (wrong.length > 0)
    throw new Error(
      `vite-three-members: took ${wrong.join(', ')} for an absent flag; three.js or the bundle changed`,
    );
  let out = code;
  const edits = reads.filter((r) => absent.has(r.name) && inThree(r.node) && r.node.end - r.node.start >= 6);
  for (const { node } of edits.sort((a, b) => b.node.start - a.node.start)) {
    out = out.slice(0, node.start) + 'void 0'.padEnd(node.end - node.start, ' ') + out.slice(node.end);
  }
  return out;
}

/** The plugin: {@link dropUnusedMembers} on the chunk that holds three.js, in the production build. */
export function threeMembers(): Plugin {
  return {
    name: 'qlab:three-members',
    apply: 'build',
    renderChunk(code, chunk) {
      if (!chunk.moduleIds.some(isThree)) return null;
      // Every other module of the build, as words: our code reaches three's objects from other
      // chunks too (a view calling `mesh.position.set`), and a word there keeps a member.
      const others = [...this.getModuleIds()]
        .filter((id) => !chunk.moduleIds.includes(id))
        .map((id) => this.getModuleInfo(id)?.code ?? '');
      const elsewhere = wordsOf(others);
      const trimmed = dropUnusedMembers(code, this.parse(code) as unknown as Node, elsewhere);
      const threeSource = chunk.moduleIds.filter(isThree).map((id) => this.getModuleInfo(id)?.code ?? '');
      const flags = typeFlagsOf(threeSource.join('\n'));
      return {
        code: voidAbsentFlags(trimmed, this.parse(trimmed) as unknown as Node, flags, elsewhere),
        map: null,
      };
    },
  };
}
