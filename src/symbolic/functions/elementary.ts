// The real functions of one scalar: √, cos, sin, tan and arccos, exact where the algebra knows the
// value (cos 30° = √3/2) and kept as atoms otherwise. One file for the five because each is only
// its algebra function lifted to values; cos, sin and tan may carry a power before the argument.
import type { Scalar } from '../../algebra';
import { arccos as arccosOf, cos as cosOf, sin as sinOf, sqrt as sqrtOf, tan as tanOf } from '../../algebra';
import { scalarValue } from '../evaluate/value';
import { defineFunction, type FunctionDefinition } from './define';

function scalarFunction(
  name: string,
  f: (x: Scalar) => Scalar,
  syntax: { aliases?: readonly string[]; powerBeforeArgument?: boolean } = {},
): FunctionDefinition {
  return defineFunction({ name, ...syntax, args: ['scalar'], evaluate: ([x]) => scalarValue(f(x)) });
}

export const sqrt = scalarFunction('sqrt', sqrtOf, { aliases: ['root', 'sqr'] });
export const cos = scalarFunction('cos', cosOf, { powerBeforeArgument: true });
export const sin = scalarFunction('sin', sinOf, { powerBeforeArgument: true });
export const tan = scalarFunction('tan', tanOf, { powerBeforeArgument: true });
/** arccos(x) in [0, π]: the angle of the polar form θ = arccos(s/‖q‖), printed by the engine */
export const arccos = scalarFunction('arccos', arccosOf);
