// rot(axis, θ): the unit quaternion [cos(θ/2), sin(θ/2)·n̂] of the rotation by θ about the axis
// (paper §3.3). Its working is shown where it is used: in a rotation q·p·q* or a composition.
import { fromQuat } from '../evaluate/value-ops';
import { rotationQuaternion } from '../evaluate/rotation-formulas';
import { argSpan, defineFunction } from './define';

export const rot = defineFunction({
  name: 'rot',
  aliases: ['rotate', 'rotation'],
  arityHints: { 4: 'rot-axis' },
  args: ['vector', 'scalar'],
  evaluate: ([axis, angle], call) => fromQuat(rotationQuaternion(axis, angle, argSpan(call, 0))),
});
