/**
 * Floating-point quaternions for the scene: an immutable value type in the paper's order
 * q = [s, (x, y, z)] = s + ix + jy + kz (scalar first, §2.1), and the algebra on it.
 *
 * Values are plain readonly objects; no function mutates its input and none allocates more than
 * its result. (No `Object.freeze`: the `readonly` types are the immutability, freezing would cost
 * time in hot paths.) Per-frame code that cannot afford even that one allocation uses the opt-in
 * twins with the suffix `To` (gl-matrix's convention: `mulTo(out, a, b)`), which write their result
 * into `out` and return it; each immutable function is its twin applied to a fresh object, so every
 * formula exists once.
 *
 * The zero quaternion has no inverse, no logarithm and no direction; the functions that would need
 * one throw an `Error` with a clear message. This module is for programs, not for user input: the
 * calculator engine checks user input exactly before it ever gets here.
 */

/** A quaternion [s, (x, y, z)] = s + ix + jy + kz: scalar part `s`, vector part (x, y, z). */
export interface Quat {
  readonly s: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/**
 * A quaternion the `…To` functions write into. Deliberately a plain object with the same four
 * fields as {@link Quat} rather than a Float64Array: the objects `quat` builds and these share one
 * hidden class in the engine, so every function keeps a single fast (monomorphic) property access
 * whichever kind it is given, and a MutableQuat can be passed wherever a Quat is read (it is one,
 * only not promised to stay unchanged). A typed array would make those accesses polymorphic and
 * split the API into `q.s` and `q[0]`.
 */
export interface MutableQuat {
  s: number;
  x: number;
  y: number;
  z: number;
}

/** A new MutableQuat, the identity [1, (0, 0, 0)] (gl-matrix `quat.create`). */
export function createQuat(): MutableQuat {
  return { s: 1, x: 0, y: 0, z: 0 };
}

/** Default tolerance of the approximate comparisons (relative, see {@link equals}). */
export const DEFAULT_EPSILON = 1e-9;

/**
 * Creates the quaternion [s, (x, y, z)] (scalar first, as in the paper §2.1).
 * @example quat(1, 2, 3, 4) // 1 + 2i + 3j + 4k
 */
export function quat(s: number, x: number, y: number, z: number): Quat {
  return { s, x, y, z };
}

/** The identity rotation 1 = [1, (0, 0, 0)]. */
export const IDENTITY: Quat = quat(1, 0, 0, 0);

/** The zero quaternion [0, (0, 0, 0)]. */
export const ZERO: Quat = quat(0, 0, 0, 0);

/** q + q' = [s + s', v + v'] (paper §2.2). */
export function add(a: Quat, b: Quat): Quat {
  return quat(a.s + b.s, a.x + b.x, a.y + b.y, a.z + b.z);
}

/** q − q' = [s − s', v − v'] (paper §2.2). */
export function sub(a: Quat, b: Quat): Quat {
  return quat(a.s - b.s, a.x - b.x, a.y - b.y, a.z - b.z);
}

/** −q = [−s, −v]. As a rotation, −q is the same turn as q. */
export function negate(q: Quat): Quat {
  return quat(-q.s, -q.x, -q.y, -q.z);
}

/** k·q = [k·s, k·v] for a real number k. */
export function scale(q: Quat, k: number): Quat {
  return quat(k * q.s, k * q.x, k * q.y, k * q.z);
}

/**
 * Hamilton product q·q' = [s·s' − v·v', v × v' + s·v' + s'·v] (paper §2.3; Hamilton 1843).
 * Not commutative: i·j = k but j·i = −k.
 * @example mul(quat(1, 0, 1, 1), quat(1, 1, 0, 0)) // [1, (1, 2, 0)] (the paper prints [1, (1, 1, 0)])
 */
export function mul(a: Quat, b: Quat): Quat {
  return mulTo(createQuat(), a, b);
}

/** {@link mul} written into `out` (returned). `out` may be `a` or `b`: all inputs are read first. */
export function mulTo(out: MutableQuat, a: Quat, b: Quat): MutableQuat {
  const as = a.s,
    ax = a.x,
    ay = a.y,
    az = a.z,
    bs = b.s,
    bx = b.x,
    by = b.y,
    bz = b.z;
  out.s = as * bs - ax * bx - ay * by - az * bz;
  out.x = as * bx + bs * ax + ay * bz - az * by;
  out.y = as * by + bs * ay + az * bx - ax * bz;
  out.z = as * bz + bs * az + ax * by - ay * bx;
  return out;
}

/** Conjugate q* = [s, −v] (paper §2.4). (pq)* = q*·p*. */
export function conj(q: Quat): Quat {
  return quat(q.s, -q.x, -q.y, -q.z);
}

/** Four-dimensional dot product s·s' + x·x' + y·y' + z·z'; for unit quaternions cos of half the angle between them. */
export function dot(a: Quat, b: Quat): number {
  return a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z;
}

/** |q|² = s² + x² + y² + z² = q·q* (paper §2.5). */
export function normSq(q: Quat): number {
  return q.s * q.s + q.x * q.x + q.y * q.y + q.z * q.z;
}

/**
 * |q| = √(s² + x² + y² + z²) (paper §2.5). Plain `Math.sqrt` of the sum (several times faster
 * than `Math.hypot`); it overflows only for components beyond 1e154, far outside any scene.
 */
export function norm(q: Quat): number {
  return Math.sqrt(normSq(q));
}

/**
 * q/|q|, the unit quaternion with the direction of q (a unit quaternion, "Einheitsquaternion", §2.5).
 * @throws Error for the zero quaternion, which has no direction.
 */
export function normalize(q: Quat): Quat {
  const n = norm(q);
  if (n === 0) throw new Error('cannot normalize the zero quaternion');
  return scale(q, 1 / n);
}

/**
 * Inverse q⁻¹ = q* / |q|² (paper §2.6); for a unit quaternion this is q*.
 * @throws Error('inverse of the zero quaternion is undefined') for q = 0.
 */
export function inverse(q: Quat): Quat {
  const n2 = normSq(q);
  if (n2 === 0) throw new Error('inverse of the zero quaternion is undefined');
  const k = 1 / n2;
  return quat(q.s * k, -q.x * k, -q.y * k, -q.z * k);
}

/**
 * Length of the vector part |v| = √(x² + y² + z²), by `Math.hypot` so that tiny components
 * (below 1e-154, whose squares underflow) still give their true length in exp and log.
 */
function vectorLength(q: Quat): number {
  return Math.hypot(q.x, q.y, q.z);
}

/**
 * Exponential exp(q) = e^s·(cos|v| + v̂·sin|v|) (Dam, Koch, Lillholm 1998, §6.2), with
 * sin|v|/|v| → 1 as |v| → 0 evaluated by its Taylor series so that small vectors stay exact.
 * @example exp(quat(0, Math.PI / 2, 0, 0)) // ≈ [0, (1, 0, 0)] = i
 */
export function exp(q: Quat): Quat {
  const a = vectorLength(q);
  const es = Math.exp(q.s);
  // sinc(a) = sin(a)/a; below 1e-4 the series 1 − a²/6 + a⁴/120 is exact to double precision.
  const a2 = a * a;
  const sinc = a < 1e-4 ? 1 - a2 / 6 + (a2 * a2) / 120 : Math.sin(a) / a;
  const k = es * sinc;
  return quat(es * Math.cos(a), k * q.x, k * q.y, k * q.z);
}

/**
 * Natural logarithm log(q) = [ln|q|, v̂·atan2(|v|, s)], the inverse of {@link exp} with the
 * angle atan2(|v|, s) in [0, π] (Dam, Koch, Lillholm 1998, §6.2).
 * A negative real q = [s, 0] (s < 0) has infinitely many logarithms [ln|s|, π·n̂]; this returns
 * the one with n̂ = (1, 0, 0), so the result is deterministic.
 * @throws Error for the zero quaternion (ln 0 is undefined).
 */
export function log(q: Quat): Quat {
  const n = Math.hypot(q.s, q.x, q.y, q.z);
  if (n === 0) throw new Error('logarithm of the zero quaternion is undefined');
  const a = vectorLength(q);
  if (a === 0) return q.s > 0 ? quat(Math.log(n), 0, 0, 0) : quat(Math.log(n), Math.PI, 0, 0);
  const theta = Math.atan2(a, q.s);
  // v̂ = v/|v| computed on v scaled by its largest component, so v̂ stays a unit vector even when
  // the components are subnormal (where hypot and the division would round badly).
  const m = Math.max(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
  const ux = q.x / m,
    uy = q.y / m,
    uz = q.z / m;
  const k = theta / Math.sqrt(ux * ux + uy * uy + uz * uz);
  return quat(Math.log(n), ux * k, uy * k, uz * k);
}

/**
 * Real power q^t = exp(t·log q) (Dam, Koch, Lillholm 1998, §6.2), evaluated by de Moivre's formula:
 * with q = |q|(cos θ + n̂ sin θ), q^t = |q|^t·(cos tθ + n̂ sin tθ). For a unit quaternion this is the
 * rotation scaled to t times its angle. A negative real q uses n̂ = (1, 0, 0), as {@link log} does.
 * 0^t is 0 for t > 0.
 * @throws Error for 0^t with t ≤ 0.
 * @example pow(quat(0, 0, 0, 1), 0.5) // ≈ [√2/2, (0, 0, √2/2)], a square root of k
 */
export function pow(q: Quat, t: number): Quat {
  const n = Math.hypot(q.s, q.x, q.y, q.z);
  if (n === 0) {
    if (t > 0) return ZERO;
    throw new Error('zero quaternion to a power ≤ 0 is undefined');
  }
  const a = vectorLength(q);
  const theta = Math.atan2(a, q.s);
  const r = Math.pow(n, t);
  const sin = r * Math.sin(t * theta);
  if (a === 0) return q.s > 0 ? quat(r, 0, 0, 0) : quat(r * Math.cos(t * theta), sin, 0, 0);
  // n̂ = v/|v|, scaled by the largest component first (subnormal-safe, as in log)
  const m = Math.max(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));
  const ux = q.x / m,
    uy = q.y / m,
    uz = q.z / m;
  const k = sin / Math.sqrt(ux * ux + uy * uy + uz * uz);
  return quat(r * Math.cos(t * theta), ux * k, uy * k, uz * k);
}

/**
 * Approximate equality, component by component: |aᵢ − bᵢ| ≤ eps·max(1, |aᵢ|, |bᵢ|)
 * (absolute near 0, relative for large values; the gl-matrix convention).
 */
export function equals(a: Quat, b: Quat, eps: number = DEFAULT_EPSILON): boolean {
  return close(a.s, b.s, eps) && close(a.x, b.x, eps) && close(a.y, b.y, eps) && close(a.z, b.z, eps);
}

function close(a: number, b: number, eps: number): boolean {
  return Math.abs(a - b) <= eps * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Exact equality of all four components (`===`, so 0 and −0 are equal, NaN is not). */
export function exactEquals(a: Quat, b: Quat): boolean {
  return a.s === b.s && a.x === b.x && a.y === b.y && a.z === b.z;
}

/**
 * Same rotation: q and −q turn every vector the same way (q·p·q⁻¹ = (−q)·p·(−q)⁻¹), so this is
 * {@link equals}(a, b) or equals(a, −b), decided by the sign of a·b. Meant for unit quaternions.
 */
export function sameRotation(a: Quat, b: Quat, eps: number = DEFAULT_EPSILON): boolean {
  const k = dot(a, b) < 0 ? -1 : 1;
  return (
    close(a.s, k * b.s, eps) &&
    close(a.x, k * b.x, eps) &&
    close(a.y, k * b.y, eps) &&
    close(a.z, k * b.z, eps)
  );
}

/**
 * Angle in [0, π] of the rotation that takes rotation a to rotation b, i.e. of a⁻¹·b.
 * For unit quaternions a*·b = [cos(φ/2), n̂ sin(φ/2)], so φ = 2·atan2(|vec(a*b)|, |a·b|): the
 * atan2 form stays accurate for tiny angles, where 2·acos(|a·b|) loses half the digits, and the
 * absolute value makes q and −q the same rotation. Scale-invariant, so a and b need not be unit.
 */
export function angleBetween(a: Quat, b: Quat): number {
  // vector part of a*·b = a.s·b.v − b.s·a.v − a.v × b.v
  const vx = a.s * b.x - b.s * a.x - (a.y * b.z - a.z * b.y);
  const vy = a.s * b.y - b.s * a.y - (a.z * b.x - a.x * b.z);
  const vz = a.s * b.z - b.s * a.z - (a.x * b.y - a.y * b.x);
  return 2 * Math.atan2(Math.sqrt(vx * vx + vy * vy + vz * vz), Math.abs(dot(a, b)));
}
