/**
 * The gimbal of the paper's Euler angles (§3.4, §4): M = Rx(γ)·Ry(β)·Rz(α) acting on column vectors.
 *
 * Nesting: in a gimbal every ring carries the rings inside it, so the innermost ring's orientation is
 * R_outer·R_middle·R_inner. Matching that to M gives outer ring = Rx(γ) (about the fixed x axis),
 * middle ring = Ry(β) (about the outer ring's y axis), inner ring = Rz(α) (about the middle ring's
 * z axis), and the object sits in the inner ring. (The paper's figure names the rings the other way
 * round, inner x and outer z; that gimbal builds Rz·Ry·Rx, the reverse order. Both lock when the
 * middle ring stands at ±90°.)
 *
 * The axis a slider turns about, in world coordinates: γ about x; β about Rx(γ)·y; α about
 * Rx(γ)·Ry(β)·z. The α and γ axes have the dot product sin β (the x component of Ry(β)·z), so at
 * β = ±90° they coincide: two sliders turn the object the same way and one direction of turning is
 * lost (gimbal lock, §4).
 */
import { degToRad, dotVec3, fromAxisAngle, mul, normalize, rotateVector, vec3 } from '../math';
import type { Quat, Vec3 } from '../math';

const X = vec3(1, 0, 0);
const Y = vec3(0, 1, 0);
const Z = vec3(0, 0, 1);

/** |α-axis · γ-axis| at or above this counts as locked: within about 0.06° of β = ±90°. */
export const LOCK_TOLERANCE = 1 - 5e-7;
/** From this alignment (β within about 15° of ±90°) the view warns that the lock is near. */
export const NEAR_LOCK = Math.cos(degToRad(15));

export interface GimbalModel {
  /** World orientation of the outer ring (γ about x), the middle ring, and the inner ring = the object. */
  readonly outer: Quat;
  readonly middle: Quat;
  readonly inner: Quat;
  /** World axis each slider turns about right now. */
  readonly axisAlpha: Vec3;
  readonly axisBeta: Vec3;
  readonly axisGamma: Vec3;
  /** |axisAlpha · axisGamma| ∈ [0, 1]: 1 when α and γ turn about the same line. */
  readonly alignment: number;
  readonly state: 'free' | 'near-lock' | 'locked';
}

/** The gimbal at the paper's angles α, β, γ in degrees. */
export function gimbalModel(alphaDeg: number, betaDeg: number, gammaDeg: number): GimbalModel {
  const outer = fromAxisAngle(X, degToRad(gammaDeg));
  const middle = mul(outer, fromAxisAngle(Y, degToRad(betaDeg)));
  const inner = mul(middle, fromAxisAngle(Z, degToRad(alphaDeg)));
  const axisGamma = X;
  const axisBeta = rotateVector(outer, Y);
  const axisAlpha = rotateVector(middle, Z);
  const alignment = Math.min(1, Math.abs(dotVec3(axisAlpha, axisGamma)));
  const state = alignment >= LOCK_TOLERANCE ? 'locked' : alignment >= NEAR_LOCK ? 'near-lock' : 'free';
  return { outer, middle, inner, axisAlpha, axisBeta, axisGamma, alignment, state };
}

/**
 * Turns q by `angleDeg` about a world axis (q ← r·q: r acts after q) or about the object's own axis
 * (q ← q·r: r acts first, in the object's frame), paper §3.4. Renormalized, so that many small
 * turns do not let rounding drift |q| away from 1.
 */
export function turnQuaternion(q: Quat, axis: Vec3, angleDeg: number, frame: 'world' | 'object'): Quat {
  const r = fromAxisAngle(axis, degToRad(angleDeg));
  return normalize(frame === 'world' ? mul(r, q) : mul(q, r));
}
