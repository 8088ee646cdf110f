// Numbers and vectors as the URL holds them, apart from view-params.ts (the parsers and the views'
// defaults, which need src/math): the calculator writes its link to the rotation view with these
// alone, without loading the 3D views' parameter code for its first paint.
import type { Vec3 } from '../math';

/** A number for the URL: at most `digits` decimals, no trailing zeros, no exponent, no "-0". */
export function formatNumber(value: number, digits = 4): string {
  const rounded = Number(value.toFixed(digits));
  return String(Object.is(rounded, -0) ? 0 : rounded);
}

/** `x,y,z` for the URL. */
export function formatVec3(v: Vec3, digits = 4): string {
  return `${formatNumber(v.x, digits)},${formatNumber(v.y, digits)},${formatNumber(v.z, digits)}`;
}
