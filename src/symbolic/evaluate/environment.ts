// What names mean while an input is evaluated: the assignments made so far (q = …) and the functions
// of the language. The functions are defined above this layer (../functions) and handed in by the
// engine, so evaluation never imports the layer whose derivations call it.
import type { CallNode, Expr } from '../parse/ast';
import type { Value } from './value';

/** What a name stands for: its value and the expression that defined it (for derivations). */
export interface Binding {
  readonly value: Value;
  readonly expr: Expr;
}

/** How a function of the language turns its evaluated arguments into a value. */
export interface FunctionImplementation {
  /** Throws EvalFailure at the offending argument when an argument has the wrong kind. */
  apply(args: readonly Value[], call: CallNode): Value;
}

/** The read-only view every evaluation and derivation gets. */
export interface Environment {
  get(name: string): Binding | undefined;
  has(name: string): boolean;
  readonly functions: ReadonlyMap<string, FunctionImplementation>;
}

/** The environment the engine fills statement by statement. */
export class Bindings implements Environment {
  private readonly map = new Map<string, Binding>();

  constructor(readonly functions: ReadonlyMap<string, FunctionImplementation>) {}

  get(name: string): Binding | undefined {
    return this.map.get(name);
  }

  has(name: string): boolean {
    return this.map.has(name);
  }

  set(name: string, binding: Binding): void {
    this.map.set(name, binding);
  }

  /** A copy that later assignments do not share. */
  clone(): Bindings {
    const copy = new Bindings(this.functions);
    for (const [name, binding] of this.map) copy.set(name, binding);
    return copy;
  }

  /** name → value of every assignment, in the order they were made */
  values(): ReadonlyMap<string, Value> {
    return new Map([...this.map].map(([name, b]) => [name, b.value]));
  }
}
