// slerp(a, b, t): spherical linear interpolation between the rotations a and b, on the shorter arc;
// slerplong(a, b, t): on the great arc from a to b as given (the long way round when a·b < 0).
import { slerpParts, type SlerpArc } from '../evaluate/slerp-formula';
import { fromQuat } from '../evaluate/value-ops';
import { deriveSlerp } from '../derive/slerp';
import { callOf, derivationRule } from '../derive/rule';
import { defineFunction, type FunctionDefinition } from './define';

const TITLES: Record<SlerpArc, { de: string; en: string }> = {
  short: { de: 'Slerp auf dem kürzeren Bogen', en: 'Slerp on the shorter arc' },
  long: { de: 'Slerp auf dem Großkreisbogen wie gegeben', en: 'Slerp on the great arc as given' },
};

function slerpFunction(name: string, arc: SlerpArc, aliases: readonly string[]): FunctionDefinition {
  return defineFunction({
    name,
    aliases,
    args: ['quaternion', 'quaternion', 'scalar'],
    evaluate: ([a, b, t], call) => fromQuat(slerpParts(a, b, t, call, arc).result),
    derivation: derivationRule(TITLES[arc], callOf(name), (call, ctx) => deriveSlerp(call, ctx, arc)),
  });
}

export const slerp = slerpFunction('slerp', 'short', ['lerp']);
export const slerplong = slerpFunction('slerplong', 'long', []);
