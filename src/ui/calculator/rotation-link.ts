// From a calculated rotation q·p·q* to the 3D rotation view: axis, angle and point as numbers.
import { toNumber } from '../../algebra';
import { toAxisAngle } from '../../math/polar';
import { vec3, type Vec3 } from '../../math/vec3';
import type { Lang } from '../../i18n/lang';
import type { Calculation } from '../../symbolic';
import type { Value } from '../../symbolic';
import { rotationViewQuery as queryFor } from '../url-state';
import { asRotation } from './orientation-preview';

/** The point p as numbers: a pure quaternion's vector part or a vector; null with free symbols. */
function asPoint(value: Value): Vec3 | null {
  const items =
    value.kind === 'quaternion' ? [value.x, value.y, value.z] : value.kind === 'vector' ? value.items : null;
  if (!items) return null;
  const [x, y, z] = items.map((c) => toNumber(c) ?? Number.NaN);
  return [x, y, z].every((c) => c !== undefined && Number.isFinite(c)) ? vec3(x!, y!, z!) : null;
}

/** The query string that opens the rotation view on this calculation's rotation, or null. */
export function rotationViewQuery(
  calculation: Extract<Calculation, { ok: true }>,
  lang: Lang,
): string | null {
  if (!calculation.rotation) return null;
  const q = asRotation(calculation.rotation.q);
  const point = asPoint(calculation.rotation.p);
  if (!q || !point) return null;
  const { axis, angle } = toAxisAngle(q);
  return queryFor({ axis, angle, point }, lang);
}
