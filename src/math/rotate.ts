/**
 * Rotating vectors with quaternions (paper §3.2): p' = q·p·q⁻¹ with p = [0, v] a pure quaternion.
 */
import type { Quat } from './quat';
import { createVec3 } from './vec3';
import type { MutableVec3, Vec3 } from './vec3';

// Hot paths of the 60 fps scene: results are plain objects of the one shape `vec3`/`quat` build.

/**
 * Rotates v by q as the paper defines it, p' = q·p·q⁻¹ with p = [0, v] (§3.2): two Hamilton
 * products, q⁻¹ = q* / |q|², so any non-zero q works (q and k·q give the same turn).
 * The two products are written out on local numbers instead of calling `mul`, so the only
 * allocation is the result.
 * @throws Error for the zero quaternion (no inverse).
 * @example rotateVector(fromAxisAngle(vec3(0, 0, -1), degToRad(60)), vec3(0, 2, 6)) // (√3, 1, 6), §3.3
 */
export function rotateVector(q: Quat, v: Vec3): Vec3 {
  const n2 = q.s * q.s + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 === 0) throw new Error('inverse of the zero quaternion is undefined');
  // t = q·p = [s, u]·[0, v] = [−u·v, s·v + u × v]
  const ts = -(q.x * v.x + q.y * v.y + q.z * v.z);
  const tx = q.s * v.x + q.y * v.z - q.z * v.y;
  const ty = q.s * v.y + q.z * v.x - q.x * v.z;
  const tz = q.s * v.z + q.x * v.y - q.y * v.x;
  // t·q* = [ts, tv]·[s, −u] = [ts·s + tv·u, −ts·u + s·tv − tv × u]; its scalar part is 0.
  const ix = -ts * q.x + q.s * tx - (ty * q.z - tz * q.y);
  const iy = -ts * q.y + q.s * ty - (tz * q.x - tx * q.z);
  const iz = -ts * q.z + q.s * tz - (tx * q.y - ty * q.x);
  const k = 1 / n2; // q⁻¹ = q* / |q|²
  return { x: ix * k, y: iy * k, z: iz * k };
}

/**
 * Rotates v by a UNIT quaternion q = [s, u] with the expanded form of q·p·q*:
 * v' = v + 2s·(u × v) + 2·u × (u × v), i.e. with t = 2·(u × v): v' = v + s·t + u × t
 * (15 multiplications instead of 28; e.g. Eberly, "Rotation Representations and Performance
 * Issues", and three.js `Vector3.applyQuaternion`). Equal to {@link rotateVector} for |q| = 1.
 */
export function rotateVectorFast(q: Quat, v: Vec3): Vec3 {
  return rotateVectorFastTo(createVec3(), q, v);
}

/** {@link rotateVectorFast} written into `out` (returned); `out` may be `v`, which is read first. */
export function rotateVectorFastTo(out: MutableVec3, q: Quat, v: Vec3): MutableVec3 {
  const s = q.s,
    x = q.x,
    y = q.y,
    z = q.z,
    vx = v.x,
    vy = v.y,
    vz = v.z;
  const tx = 2 * (y * vz - z * vy);
  const ty = 2 * (z * vx - x * vz);
  const tz = 2 * (x * vy - y * vx);
  out.x = vx + s * tx + (y * tz - z * ty);
  out.y = vy + s * ty + (z * tx - x * tz);
  out.z = vz + s * tz + (x * ty - y * tx);
  return out;
}

/**
 * The shortest rotation that turns unit vector a into unit vector b: q = normalize([1 + a·b, a × b])
 * (the half-way-vector construction, as three.js `setFromUnitVectors`). Computed with h = a + b as
 * [|h|²/2, a × h], which is the same for unit vectors (1 + a·b = |a + b|²/2, a × b = a × (a + b)) but
 * free of cancellation when a and b are nearly opposite. For opposite vectors (h = 0) every axis ⟂ a
 * works; this picks a deterministic one, ⟂ to a and to the coordinate axis a is least aligned
 * with, and returns the 180° turn [0, n̂].
 * @example fromUnitVectors(vec3(1, 0, 0), vec3(0, 1, 0)) // [√2/2, (0, 0, √2/2)], 90° about z
 */
export function fromUnitVectors(a: Vec3, b: Vec3): Quat {
  const hx = a.x + b.x,
    hy = a.y + b.y,
    hz = a.z + b.z;
  const h2 = hx * hx + hy * hy + hz * hz;
  let s: number, x: number, y: number, z: number;
  if (h2 < 1e-30) {
    // a and b opposite (to rounding): a × b is zero and gives no axis.
    s = 0;
    if (Math.abs(a.x) > Math.abs(a.z)) {
      x = -a.y;
      y = a.x;
      z = 0;
    } else {
      x = 0;
      y = -a.z;
      z = a.y;
    }
  } else {
    s = h2 / 2;
    x = a.y * hz - a.z * hy;
    y = a.z * hx - a.x * hz;
    z = a.x * hy - a.y * hx;
  }
  const k = 1 / Math.sqrt(s * s + x * x + y * y + z * z);
  return { s: s * k, x: x * k, y: y * k, z: z * k };
}
