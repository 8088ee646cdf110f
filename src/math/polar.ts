/**
 * Polar form and axis–angle form of quaternions (paper §3.1), angles in radians.
 *
 * The paper prints the polar form as |q|·(cos θ + i·sin θ + j·sin θ + k·sin θ), which puts the same
 * sin θ on each of i, j, k and only describes quaternions whose vector part points along (1, 1, 1).
 * The right form is q = |q|·(cos θ + n̂·sin θ) with a unit axis n̂ (Dam, Koch, Lillholm 1998, §4.1),
 * which is what the paper's own simplified form [cos θ, n̂ sin θ] says for unit quaternions.
 */
import { quat } from './quat';
import type { Quat } from './quat';
import { vec3 } from './vec3';
import type { Vec3 } from './vec3';

/** Degrees to radians: θ·π/180. @example degToRad(180) // Math.PI */
export function degToRad(degrees: number): number {
  return (degrees * Math.PI) / 180;
}

/** Radians to degrees: θ·180/π. @example radToDeg(Math.PI / 2) // 90 */
export function radToDeg(radians: number): number {
  return (radians * 180) / Math.PI;
}

/** q = |q|·(cos θ + n̂·sin θ): the norm, the angle θ ∈ [0, π] and the unit axis n̂. */
export interface PolarForm {
  readonly norm: number;
  readonly angle: number;
  readonly axis: Vec3;
}

/** Axis and angle of the rotation q·p·q⁻¹: the turn by `angle` about the unit vector `axis` (right-hand rule). */
export interface AxisAngle {
  readonly axis: Vec3;
  readonly angle: number;
}

/** The axis reported when the vector part is zero and every axis fits (q real): the x axis, so results are deterministic. */
export const DEFAULT_AXIS: Vec3 = vec3(1, 0, 0);

/**
 * Polar form of q: |q|, θ = atan2(|v|, s) ∈ [0, π] and n̂ = v/|v| (Dam et al. 1998, §4.1; the paper's
 * §3.1 with its misprint corrected, see the file comment). For a real q (v = 0) θ is 0 or π and
 * n̂ is {@link DEFAULT_AXIS}; for q = 0 the norm is 0 and θ = 0.
 * @example toPolar(quat(0, 0, 0, 2)) // { norm: 2, angle: π/2, axis: (0, 0, 1) }
 */
export function toPolar(q: Quat): PolarForm {
  // hypot, not √(x² + …): no underflow for tiny components.
  const v = Math.hypot(q.x, q.y, q.z);
  const n = Math.hypot(q.s, v);
  const angle = Math.atan2(v, q.s);
  return { norm: n, angle, axis: v === 0 ? DEFAULT_AXIS : direction(q.x, q.y, q.z) };
}

/** (x, y, z)/|(x, y, z)|, scaled by the largest component first so that subnormal input still gives a unit vector. */
function direction(x: number, y: number, z: number): Vec3 {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  const ux = x / m,
    uy = y / m,
    uz = z / m;
  const len = Math.sqrt(ux * ux + uy * uy + uz * uz);
  return vec3(ux / len, uy / len, uz / len);
}

/**
 * q = r·(cos θ + n̂·sin θ) from the polar form (the axis is normalized first).
 * @throws Error for a zero axis.
 */
export function fromPolar(norm: number, angle: number, axis: Vec3): Quat {
  const len = Math.hypot(axis.x, axis.y, axis.z);
  if (len === 0) throw new Error('the axis of a polar form must not be the zero vector');
  const k = norm * Math.sin(angle);
  return quat(norm * Math.cos(angle), (axis.x / len) * k, (axis.y / len) * k, (axis.z / len) * k);
}

/**
 * Unit quaternion of the rotation by `angle` radians about `axis`: q = [cos(θ/2), n̂·sin(θ/2)]
 * with n̂ = axis/|axis| (paper §3.3: "der Winkel wird halbiert"; Shoemake 1985).
 * @throws Error for a zero axis.
 * @example fromAxisAngle(vec3(0, 0, -1), degToRad(60)) // [cos 30°, (0, 0, −0.5)], the paper's §3.3
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  return fromPolar(1, angle / 2, axis);
}

/**
 * Axis and angle of the rotation of q (normalized first): θ = 2·atan2(|v|, s) ∈ [0, 2π] and
 * n̂ = v/|v|, so `fromAxisAngle(axis, angle)` gives back exactly q (not −q). The identity has
 * angle 0 and axis {@link DEFAULT_AXIS}.
 */
export function toAxisAngle(q: Quat): AxisAngle {
  const v = Math.hypot(q.x, q.y, q.z);
  return { axis: v === 0 ? DEFAULT_AXIS : direction(q.x, q.y, q.z), angle: 2 * Math.atan2(v, q.s) };
}
