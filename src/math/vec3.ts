/**
 * Three-dimensional vectors as plain readonly data, for points and axes of rotations.
 * Function names carry `Vec3` where the quaternion module already uses the plain name (`add`, ...).
 */

/** A vector (x, y, z). */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A vector the `…To` functions write into; a plain object like {@link Vec3} (see `MutableQuat` for why). */
export interface MutableVec3 {
  x: number;
  y: number;
  z: number;
}

/** A new MutableVec3, the zero vector. */
export function createVec3(): MutableVec3 {
  return { x: 0, y: 0, z: 0 };
}

/** Creates the vector (x, y, z). */
export function vec3(x: number, y: number, z: number): Vec3 {
  return { x, y, z };
}

/** a + b. */
export function addVec3(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x + b.x, a.y + b.y, a.z + b.z);
}

/** a − b. */
export function subVec3(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.x - b.x, a.y - b.y, a.z - b.z);
}

/** k·v. */
export function scaleVec3(v: Vec3, k: number): Vec3 {
  return vec3(k * v.x, k * v.y, k * v.z);
}

/** Dot product a·b = ax·bx + ay·by + az·bz. */
export function dotVec3(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/** Cross product a × b = (ay·bz − az·by, az·bx − ax·bz, ax·by − ay·bx) (right-handed). */
export function cross(a: Vec3, b: Vec3): Vec3 {
  return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/** Euclidean length |v| = √(x² + y² + z²). */
export function lengthVec3(v: Vec3): number {
  return Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

/**
 * v/|v|.
 * @throws Error for the zero vector, which has no direction.
 */
export function normalizeVec3(v: Vec3): Vec3 {
  const n = lengthVec3(v);
  if (n === 0) throw new Error('cannot normalize the zero vector');
  return scaleVec3(v, 1 / n);
}

/** Approximate equality per component: |aᵢ − bᵢ| ≤ eps·max(1, |aᵢ|, |bᵢ|), as `equals` for quaternions. */
export function equalsVec3(a: Vec3, b: Vec3, eps = 1e-9): boolean {
  const close = (p: number, q: number) => Math.abs(p - q) <= eps * Math.max(1, Math.abs(p), Math.abs(q));
  return close(a.x, b.x) && close(a.y, b.y) && close(a.z, b.z);
}
