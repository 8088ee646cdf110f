/**
 * Shoemake's arcball (K. Shoemake, "ARCBALL: a user interface for specifying three-dimensional
 * orientation using a mouse", Graphics Interface 1992): the pointer moves on a virtual unit sphere
 * in front of the screen, and the drag from p0 to p1 is the turn q = p1·p0* (p0, p1 as pure unit
 * quaternions) = [p0·p1, p0×p1]. That is a turn about p0×p1 by TWICE the arc from p0 to p1, and
 * it depends only on the two end points: dragging back to the start returns exactly to the start,
 * and composing p0→p1 with p1→p2 is p0→p2 (p1*·p1 = 1), so the result never drifts.
 */
import { quat, type Quat } from './quat';
import { cross, dotVec3, vec3, type Vec3 } from './vec3';

/**
 * The point on the arcball under a pointer at (x, y), measured from the ball's centre in ball
 * radii, x to the right and y up (view coordinates, z towards the viewer). Inside the ball's
 * outline it is the sphere point in front, z = √(1 − x² − y²); outside, the nearest point of the
 * rim (z = 0), so that a drag outside the ball turns about the view direction.
 */
export function arcballPoint(x: number, y: number): Vec3 {
  const r2 = x * x + y * y;
  if (r2 <= 1) return vec3(x, y, Math.sqrt(1 - r2));
  const r = Math.sqrt(r2);
  return vec3(x / r, y / r, 0);
}

/**
 * The arcball turn from p0 to p1 (unit vectors): [p0·p1, p0×p1], itself a unit quaternion because
 * (p0·p1)² + |p0×p1|² = |p0|²·|p1|² = 1.
 */
export function arcballRotation(p0: Vec3, p1: Vec3): Quat {
  const v = cross(p0, p1);
  return quat(dotVec3(p0, p1), v.x, v.y, v.z);
}

/** An orthonormal frame given by its axes in world coordinates (a camera: right, up, back). */
export interface Frame {
  readonly right: Vec3;
  readonly up: Vec3;
  readonly back: Vec3;
}

/**
 * A turn given in a frame's coordinates (e.g. the arcball's, in view coordinates) as the same turn
 * in world coordinates: the angle stays, the axis (x, y, z) becomes x·right + y·up + z·back.
 */
export function frameTurnToWorld(q: Quat, frame: Frame): Quat {
  const { right: r, up: u, back: b } = frame;
  return quat(
    q.s,
    q.x * r.x + q.y * u.x + q.z * b.x,
    q.x * r.y + q.y * u.y + q.z * b.y,
    q.x * r.z + q.y * u.z + q.z * b.z,
  );
}
