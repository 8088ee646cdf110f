// What the lexer and the parser know of the language's functions. The functions themselves are
// defined one per file in ../functions, which sits above the parser; the engine hands their syntax
// down as a Grammar, so the parser never imports the layer that uses its trees.

/** How a function of the language is written. */
export interface FunctionSyntax {
  readonly name: string;
  /** its exact number of arguments */
  readonly arity: number;
  /** words people type for it; an unknown word that is one of these suggests `name` */
  readonly aliases?: readonly string[];
  /** may be raised to a whole power before its argument: `cos²(30°)`, `sin^2 θ` */
  readonly powerBeforeArgument?: boolean;
  /** a hint id for a call with this many arguments (rot with four: 'rot-axis') */
  readonly arityHints?: Readonly<Record<number, string>>;
}

/** The function syntax of a language, indexed for the lexer. */
export interface Grammar {
  readonly functions: ReadonlyMap<string, FunctionSyntax>;
  /** alias → function name */
  readonly aliases: ReadonlyMap<string, string>;
  /** function names and the other words of the language, longest first (`normalize` before `norm`) */
  readonly words: readonly string[];
}

/** Spelled Greek letters and the character each one stands for. */
export const GREEK_NAMES: Readonly<Record<string, string>> = {
  theta: 'θ',
  alpha: 'α',
  beta: 'β',
  gamma: 'γ',
  phi: 'φ',
  psi: 'ψ',
  omega: 'ω',
};

/** Words that are not functions: the constant, the degree word and the spelled Greek letters. */
const OTHER_WORDS: readonly string[] = ['pi', 'deg', ...Object.keys(GREEK_NAMES)];

/**
 * @example grammarOf([{ name: 'norm', arity: 1, aliases: ['abs'] }]).aliases.get('abs') // 'norm'
 */
export function grammarOf(functions: readonly FunctionSyntax[]): Grammar {
  const byName = new Map(functions.map((f) => [f.name, f]));
  const aliases = new Map(functions.flatMap((f) => (f.aliases ?? []).map((a) => [a, f.name] as const)));
  const words = [...byName.keys(), ...OTHER_WORDS].sort((a, b) => b.length - a.length);
  return { functions: byName, aliases, words };
}
