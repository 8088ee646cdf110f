// Four labelled number inputs w, x, y, z for a quaternion w + xi + yj + zk (the S³ view's a and b),
// in the style of controls.ts' vec3Field. Text goes in through h(), never innerHTML.
import { quat, type Quat } from '../../math';
import { h } from '../dom';

export interface QuatField {
  readonly element: HTMLFieldSetElement;
  set(q: Quat): void;
}

const COMPONENTS = ['w', 'x', 'y', 'z'] as const;

/** A fieldset of w, x, y, z; `onChange` gets the quaternion as typed, or null when a box is not a number. */
export function quatField(
  legend: string,
  value: Quat,
  onChange: (q: Quat | null) => void,
  testId: string,
): QuatField {
  const round = (c: number) => String(Math.round(c * 1e4) / 1e4);
  const components = (q: Quat) => [q.s, q.x, q.y, q.z];
  const inputs = COMPONENTS.map((name, k) =>
    h('input', {
      type: 'number',
      step: 'any',
      value: round(components(value)[k]!),
      'aria-label': `${legend}: ${name}`,
      'data-testid': `${testId}-${name}`,
    }),
  );
  const read = () => {
    const [w, x, y, z] = inputs.map((i) => i.valueAsNumber) as [number, number, number, number];
    onChange([w, x, y, z].every(Number.isFinite) ? quat(w, x, y, z) : null);
  };
  inputs.forEach((i) => i.addEventListener('input', read));
  const element = h(
    'fieldset',
    { class: 'field quat-field' },
    h('legend', {}, legend),
    ...inputs.map((input, k) => h('label', {}, h('span', { class: 'coord' }, COMPONENTS[k]), input)),
  );
  return {
    element,
    set(q) {
      components(q).forEach((c, k) => (inputs[k]!.value = round(c)));
    },
  };
}
