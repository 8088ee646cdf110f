// The values the engine computes: exact scalars (src/algebra) arranged as a scalar, a quaternion
// [s, (x, y, z)] (the paper's order, §2.1), a 3-vector or a matrix. Plain readonly data.
import type { Scalar } from '../../algebra';

export type Value =
  | { readonly kind: 'scalar'; readonly value: Scalar }
  | {
      readonly kind: 'quaternion';
      readonly s: Scalar;
      readonly x: Scalar;
      readonly y: Scalar;
      readonly z: Scalar;
    }
  | { readonly kind: 'vector'; readonly items: readonly [Scalar, Scalar, Scalar] }
  | { readonly kind: 'matrix'; readonly rows: readonly (readonly Scalar[])[] };

export type QuaternionValue = Extract<Value, { kind: 'quaternion' }>;
export type VectorValue = Extract<Value, { kind: 'vector' }>;
export type MatrixValue = Extract<Value, { kind: 'matrix' }>;
export type ScalarValue = Extract<Value, { kind: 'scalar' }>;

export function scalarValue(value: Scalar): ScalarValue {
  return { kind: 'scalar', value };
}

export function quaternionValue(s: Scalar, x: Scalar, y: Scalar, z: Scalar): QuaternionValue {
  return { kind: 'quaternion', s, x, y, z };
}

export function vectorValue(x: Scalar, y: Scalar, z: Scalar): VectorValue {
  return { kind: 'vector', items: [x, y, z] };
}

export function matrixValue(rows: readonly (readonly Scalar[])[]): MatrixValue {
  return { kind: 'matrix', rows };
}

/** The components in the contract's order: s, x, y, z; a vector's items; a matrix row by row. */
export function valueComponents(value: Value): readonly Scalar[] {
  switch (value.kind) {
    case 'scalar':
      return [value.value];
    case 'quaternion':
      return [value.s, value.x, value.y, value.z];
    case 'vector':
      return value.items;
    case 'matrix':
      return value.rows.flat();
  }
}

/** Plain text of a value for reports (the renderers in src/render do the real typesetting). */
export function valueToText(value: Value, print: (s: Scalar) => string): string {
  switch (value.kind) {
    case 'scalar':
      return print(value.value);
    case 'quaternion':
      return `[${print(value.s)}, (${[value.x, value.y, value.z].map(print).join(', ')})]`;
    case 'vector':
      return `(${value.items.map(print).join(', ')})`;
    case 'matrix':
      return `(${value.rows.map((row) => `(${row.map(print).join(', ')})`).join(', ')})`;
  }
}
