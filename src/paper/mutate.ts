// Breaking a claim's transcription on purpose, for the mutation test: the check can be run with a
// mutation applied to every printed value after it is evaluated (never to the engine's value). A
// check that still calls a right claim right after its printed value was changed would not be
// looking at the transcription at all.
import { ONE, add, isZero, neg } from '../algebra';
import type { Scalar } from '../algebra';
import type { Value } from '../symbolic';
import { calculate, valueComponents } from '../symbolic';

export type Mutation = (value: Value) => Value;

export interface CheckOptions {
  /** applied to each printed value (not to the engine's); absent: the check as it is */
  readonly mutatePrinted?: Mutation | undefined;
}

/** The same value with the component at `index` (contract order: s, x, y, z; row by row) changed. */
function mapComponent(value: Value, index: number, f: (c: Scalar) => Scalar): Value {
  const at = (c: Scalar, n: number): Scalar => (n === index ? f(c) : c);
  switch (value.kind) {
    case 'scalar':
      return { kind: 'scalar', value: at(value.value, 0) };
    case 'quaternion':
      return {
        kind: 'quaternion',
        s: at(value.s, 0),
        x: at(value.x, 1),
        y: at(value.y, 2),
        z: at(value.z, 3),
      };
    case 'vector': {
      const [x, y, z] = value.items;
      return { kind: 'vector', items: [at(x, 0), at(y, 1), at(z, 2)] };
    }
    case 'matrix': {
      const width = value.rows[0]?.length ?? 0;
      return { kind: 'matrix', rows: value.rows.map((row, r) => row.map((c, k) => at(c, r * width + k))) };
    }
  }
}

/** Add 1 to the first component: the scalar part, a vector's x, a matrix's entry (1, 1). */
export const addOne: Mutation = (value) => mapComponent(value, 0, (c) => add(c, ONE));

/** Flip the sign of the first component that is not 0 (a value that is all 0 gets 1 added). */
export const flipSign: Mutation = (value) => {
  const index = valueComponents(value).findIndex((c) => !isZero(c));
  return index < 0 ? addOne(value) : mapComponent(value, index, neg);
};

/** The value of a printed transcription, with the mutation applied (null when it does not evaluate). */
export function printedValueOf(input: string, options: CheckOptions): Value | null {
  const c = calculate(input);
  if (!c.ok) return null;
  return options.mutatePrinted === undefined ? c.value : options.mutatePrinted(c.value);
}
