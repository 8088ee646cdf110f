// A value as a display tree, the form in which every derivation step shows a computed value.
import type { Scalar } from '../../algebra';
import type { Value } from '../evaluate/value';
import type { Display } from './display';

/** The value as a Display: an `exact` per component, a `quaternion`, `vector` or `matrix` node. */
export function valueToDisplay(value: Value): Display {
  const exact = (s: Scalar): Display => ({ type: 'exact', value: s });
  switch (value.kind) {
    case 'scalar':
      return exact(value.value);
    case 'quaternion':
      return {
        type: 'quaternion',
        s: exact(value.s),
        x: exact(value.x),
        y: exact(value.y),
        z: exact(value.z),
      };
    case 'vector':
      return { type: 'vector', items: value.items.map(exact) };
    case 'matrix':
      return { type: 'matrix', rows: value.rows.map((row) => row.map(exact)) };
  }
}
