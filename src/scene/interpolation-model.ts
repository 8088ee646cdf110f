/**
 * The four ways the interpolation view moves an object through the same keyframes (paper §5.1,
 * "glattere Interpolationen"; Dam, Koch, Lillholm 1998, §6):
 * - euler: the paper's Euler angles (α, β, γ) interpolated linearly, q = fromPaperEuler(α, β, γ),
 * - nlerp: normalized linear interpolation of the quaternions, segment by segment,
 * - slerp: spherical linear interpolation, segment by segment (constant speed on the great arc),
 * - squad: Shoemake's spherical cubic through all keys (smooth at the keys).
 * The first three run piecewise from key to key; all four share the parameter t ∈ [0, 1] with key i
 * at t = i/(n − 1), so at every key all four objects agree.
 */
import {
  createQuat,
  degToRad,
  evaluateSquadSplineTo,
  fromEulerTo,
  fromPaperEuler,
  nlerpTo,
  rotateVector,
  slerpTo,
  squadSpline,
} from '../math';
import type { EulerAngles, MutableQuat, Quat, SquadSpline, Vec3 } from '../math';
import type { EulerDegrees } from './view-params';

export type InterpolationMethod = 'euler' | 'nlerp' | 'slerp' | 'squad';
export const INTERPOLATION_METHODS: readonly InterpolationMethod[] = ['euler', 'nlerp', 'slerp', 'squad'];

/** Keyframes prepared once: as Euler angles (radians), as quaternions, and as a squad spline. */
export interface Keyframes {
  readonly euler: readonly EulerDegrees[];
  readonly quats: readonly Quat[];
  readonly spline: SquadSpline;
}

/** The orientation of one keyframe: q = fromPaperEuler(α, β, γ), the angles in degrees. */
export function keyOrientation(k: EulerDegrees): Quat {
  return fromPaperEuler(degToRad(k.alpha), degToRad(k.beta), degToRad(k.gamma));
}

/** Prepares two or more keyframes given as the paper's Euler angles in degrees. */
export function keyframes(keys: readonly EulerDegrees[]): Keyframes {
  const quats = keys.map(keyOrientation);
  return { euler: keys, quats, spline: squadSpline(quats) };
}

/** Segment index i and local parameter h ∈ [0, 1] of the global t ∈ [0, 1] (clamped). */
export function segmentOf(count: number, t: number): { i: number; h: number } {
  const u = Math.min(Math.max(t, 0), 1) * (count - 1);
  const i = Math.min(Math.floor(u), count - 2);
  return { i, h: u - i };
}

/** Linear interpolation of the paper's Euler angles between key i and i + 1, in degrees. */
export function lerpEuler(a: EulerDegrees, b: EulerDegrees, h: number): EulerDegrees {
  return {
    alpha: a.alpha + (b.alpha - a.alpha) * h,
    beta: a.beta + (b.beta - a.beta) * h,
    gamma: a.gamma + (b.gamma - a.gamma) * h,
  };
}

/** The orientation of `method` at t ∈ [0, 1]. */
export function orientationAt(frames: Keyframes, method: InterpolationMethod, t: number): Quat {
  return orientationAtTo(createQuat(), frames, method, t);
}

/** `paperEuler(α, β, γ)` of the euler method, rewritten each frame: the paper's M is extrinsic ZYX. */
const eulerScratch = { sequence: 'ZYX', convention: 'extrinsic', angles: [0, 0, 0] } satisfies EulerAngles;

/** {@link orientationAt} written into `out` (returned): the animation's per-frame form. */
export function orientationAtTo(
  out: MutableQuat,
  frames: Keyframes,
  method: InterpolationMethod,
  t: number,
): MutableQuat {
  const n = frames.quats.length;
  if (method === 'squad')
    return evaluateSquadSplineTo(out, frames.spline, Math.min(Math.max(t, 0), 1) * (n - 1));
  const { i, h } = segmentOf(n, t);
  if (method === 'euler') {
    const e = lerpEuler(frames.euler[i]!, frames.euler[i + 1]!, h);
    eulerScratch.angles[0] = degToRad(e.alpha);
    eulerScratch.angles[1] = degToRad(e.beta);
    eulerScratch.angles[2] = degToRad(e.gamma);
    return fromEulerTo(out, eulerScratch);
  }
  const a = frames.quats[i]!;
  const b = frames.quats[i + 1]!;
  return method === 'slerp' ? slerpTo(out, a, b, h) : nlerpTo(out, a, b, h);
}

/** `samples + 1` positions of the tip `nose` (a vector in the object's frame) for t = 0 … 1. */
export function tipPath(frames: Keyframes, method: InterpolationMethod, nose: Vec3, samples = 240): Vec3[] {
  const path: Vec3[] = [];
  for (let s = 0; s <= samples; s++)
    path.push(rotateVector(orientationAt(frames, method, s / samples), nose));
  return path;
}
