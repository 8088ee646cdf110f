// The shape of a function of the language (as KaTeX's defineFunction): one definition per function
// says how it is written (name, aliases, arity), what its arguments must be, how it is evaluated
// and, where it has one, how it is derived step by step. ./index.ts lists them all; the lexer and
// parser read their syntax, the evaluator their `apply`, the chooser their derivations.
import type { Scalar } from '../../algebra';
import type { CallNode, Span } from '../parse/ast';
import type { FunctionSyntax } from '../parse/grammar';
import type { FunctionImplementation } from '../evaluate/environment';
import type { Quat4, Vec3 } from '../evaluate/quaternion-exact';
import type { Value } from '../evaluate/value';
import { requireQuat, requireScalar, requireVector } from '../evaluate/value-ops';
import type { DerivationRule } from '../derive/rule';

/** What an argument must be; 'value' takes any value and leaves the check to the function. */
export type ArgumentKind = 'scalar' | 'vector' | 'quaternion' | 'value';

interface ArgumentTypes {
  scalar: Scalar;
  vector: Vec3;
  quaternion: Quat4;
  value: Value;
}

/** The evaluated arguments, each converted to the type its kind promises. */
export type Arguments<K extends readonly ArgumentKind[]> = { readonly [I in keyof K]: ArgumentTypes[K[I]] };

export interface FunctionSpec<K extends readonly ArgumentKind[]> extends Omit<FunctionSyntax, 'arity'> {
  readonly args: K;
  /** `call` gives the spans for errors: call.args[n] for the n-th argument, call for the whole */
  readonly evaluate: (args: Arguments<K>, call: CallNode) => Value;
  readonly derivation?: DerivationRule;
}

export interface FunctionDefinition extends FunctionSyntax, FunctionImplementation {
  readonly args: readonly ArgumentKind[];
  readonly derivation?: DerivationRule;
}

function convert(kind: ArgumentKind, v: Value, span: Span, name: string): ArgumentTypes[ArgumentKind] {
  switch (kind) {
    case 'scalar':
      return requireScalar(v, span, name);
    case 'vector':
      return requireVector(v, span, name);
    case 'quaternion':
      return requireQuat(v, span, name);
    case 'value':
      return v;
  }
}

/**
 * @example defineFunction({ name: 'conj', args: ['value'], evaluate: ([q], call) => conjValue(q, call.args[0]!) })
 */
export function defineFunction<const K extends readonly ArgumentKind[]>(
  spec: FunctionSpec<K>,
): FunctionDefinition {
  const { evaluate, ...syntax } = spec;
  return {
    ...syntax,
    arity: spec.args.length,
    apply(values, call) {
      // converted in order, so the first argument of the wrong kind is the one reported
      const args = spec.args.map((kind, n) => convert(kind, values[n]!, call.args[n] ?? call, spec.name));
      return evaluate(args as Arguments<K>, call);
    },
  };
}

/** The span of argument n (for errors), the call itself if it has no such argument. */
export function argSpan(call: CallNode, n: number): Span {
  return call.args[n] ?? call;
}
