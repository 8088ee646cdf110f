// cross(a, b): the cross product a × b of two 3-vectors.
import { vCross } from '../evaluate/quaternion-exact';
import { vectorValue } from '../evaluate/value';
import { defineFunction } from './define';

export const cross = defineFunction({
  name: 'cross',
  args: ['vector', 'vector'],
  evaluate: ([a, b]) => vectorValue(...vCross(a, b)),
});
