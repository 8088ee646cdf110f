/**
 * What the rotation view shows, computed with src/math only (three.js merely draws it): the unit
 * quaternion q = [cos(θ/2), sin(θ/2)·n̂] of a turn by θ about n̂ (paper §3.3), the image q·p·q* of
 * the point p (§3.2), and the arc p travels, which lies on a circle about the axis.
 */
import {
  IDENTITY,
  createQuat,
  degToRad,
  dotVec3,
  fromAxisAngle,
  lengthVec3,
  normalizeVec3,
  radToDeg,
  rotateVector,
  scaleVec3,
  slerpTo,
  subVec3,
  toAxisAngle,
} from '../math';
import type { MutableQuat, Quat, Vec3 } from '../math';

export interface RotationModel {
  /** Unit rotation axis n̂. */
  readonly axis: Vec3;
  /** Angle θ in radians. */
  readonly angle: number;
  readonly q: Quat;
  readonly point: Vec3;
  /** q·p·q*. */
  readonly image: Vec3;
  /** Centre of the circle p moves on: the foot of p on the axis, (p·n̂)·n̂. */
  readonly centre: Vec3;
  /** Distance of p from the axis (the circle's radius). */
  readonly radius: number;
}

/** The model of a turn by `angleDeg` degrees about `axis` (must not be zero) applied to `point`. */
export function rotationModel(axis: Vec3, angleDeg: number, point: Vec3): RotationModel {
  const n = normalizeVec3(axis);
  const angle = degToRad(angleDeg);
  const q = fromAxisAngle(n, angle);
  const centre = scaleVec3(n, dotVec3(point, n));
  return {
    axis: n,
    angle,
    q,
    point,
    image: rotateVector(q, point),
    centre,
    radius: lengthVec3(subVec3(point, centre)),
  };
}

/**
 * The orientation at fraction t ∈ [0, 1] of the turn: slerp(1, q, t), the turn by t·θ (the "Play"
 * animation). Slerp takes the shorter of q and −q, so for |θ| > 180° it is computed from the
 * angle directly, which keeps the animation going the long way round as asked.
 */
export function turnAt(model: RotationModel, t: number): Quat {
  return turnAtTo(createQuat(), model, t);
}

/** {@link turnAt} written into `out` (returned): the animation's per-frame form, which allocates nothing. */
export function turnAtTo(out: MutableQuat, model: RotationModel, t: number): MutableQuat {
  if (Math.abs(model.angle) <= Math.PI) return slerpTo(out, IDENTITY, model.q, t);
  // fromAxisAngle(n̂, t·θ) = [cos(tθ/2), sin(tθ/2)·n̂], written in place (n̂ is unit already)
  const half = (t * model.angle) / 2;
  const k = Math.sin(half);
  out.s = Math.cos(half);
  out.x = model.axis.x * k;
  out.y = model.axis.y * k;
  out.z = model.axis.z * k;
  return out;
}

/**
 * `segments + 1` points of the arc from p (t = 0) to its image (t = 1), each p turned by t·θ with
 * {@link turnAt}; with `upTo` < 1 the arc stops at that fraction (the animated part).
 */
export function arcPoints(model: RotationModel, segments = 64, upTo = 1): Vec3[] {
  const points: Vec3[] = [];
  for (let i = 0; i <= segments; i++) {
    points.push(rotateVector(turnAt(model, (i / segments) * upTo), model.point));
  }
  return points;
}

/**
 * The axis and angle (degrees) of the unit quaternion q for the view's fields, with the axis on the
 * side of `previous`: a drag turns q continuously, and the fields should not flip from (n̂, θ) to
 * (−n̂, −θ), the same turn, on the way. The identity (and −1, the turn by 360°) keeps `previous`.
 * The angle lies in [−360°, 360°], and fromAxisAngle(axis, angle) gives back exactly q.
 */
export function axisAngleNear(q: Quat, previous: Vec3): { axis: Vec3; angleDeg: number } {
  const { axis, angle } = toAxisAngle(q);
  const angleDeg = radToDeg(angle);
  if (Math.hypot(q.x, q.y, q.z) < 1e-12) return { axis: previous, angleDeg };
  return dotVec3(axis, previous) < 0
    ? { axis: scaleVec3(axis, -1), angleDeg: -angleDeg }
    : { axis, angleDeg };
}
