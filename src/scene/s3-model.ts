/**
 * What the S³ view shows, computed with src/math only (three.js merely draws it): the unit
 * quaternions, a 3-sphere in 4D, put into 3D by stereographic projection from −1, as in Ben Eater and
 * Grant Sanderson's explorable "Visualizing quaternions":
 *
 *   w + xi + yj + zk ↦ (x, y, z)/(1 + w).
 *
 * 1 goes to the origin, the pure unit quaternions (the half turns) to the unit sphere, −1 to
 * infinity. A turn by θ ∈ [0°, 360°] about n̂ lands at tan(θ/4)·n̂. The projection maps great
 * circles to circles or lines (it is conformal and maps spheres to spheres), and −q to the
 * inversion of q's image in the unit sphere, −p/|p|² (see `stereographic`).
 *
 * Far points cannot be drawn: everything is cut (curves) or clamped (points) at {@link VIEW_RADIUS}.
 */
import {
  addVec3,
  createQuat,
  createVec3,
  cross,
  dotVec3,
  exactEquals,
  fromAxisAngle,
  lengthVec3,
  mul,
  negate,
  nlerp,
  nlerpTo,
  quat,
  scaleVec3,
  slerp,
  slerpTo,
  subVec3,
  vec3,
} from '../math';
import type { MutableVec3, Quat, Vec3 } from '../math';

/** Curves and ticks farther from the origin than this are left out (they run off the picture). */
export const VIEW_RADIUS = 6;

/**
 * Points farther out than this (−q for a small turn q, a or b near −1) are drawn on this sphere, in
 * their own direction, and the view says so: at the default camera it is still in the picture.
 */
export const POINT_RADIUS = 2.5;

/** Tick marks on the interpolation paths at t = 0, 1/TICKS, …, 1. */
export const TICKS = 10;

/**
 * The stereographic image of a UNIT quaternion, written into `out`; false (and `out` untouched) for
 * −1, whose image is at infinity. For w < 0, (x, y, z)/(1 + w) is computed as (x, y, z)·(1 − w)/|v|²
 * (equal on the unit sphere, since 1 − w² = |v|²), which avoids the cancellation in 1 + w near −1.
 */
export function stereographicTo(out: MutableVec3, q: Quat): boolean {
  let k: number;
  if (q.s >= 0) k = 1 / (1 + q.s);
  else {
    const v2 = q.x * q.x + q.y * q.y + q.z * q.z;
    if (v2 === 0) return false;
    k = (1 - q.s) / v2;
  }
  out.x = q.x * k;
  out.y = q.y * k;
  out.z = q.z * k;
  return true;
}

/** The stereographic image of a unit quaternion (see {@link stereographicTo}), null for −1. */
export function stereographic(q: Quat): Vec3 | null {
  const out = createVec3();
  return stereographicTo(out, q) ? vec3(out.x, out.y, out.z) : null;
}

/** The unit quaternion whose image is p: [(1 − |p|²), 2p]/(1 + |p|²) (the inverse projection). */
export function unproject(p: Vec3): Quat {
  const p2 = p.x * p.x + p.y * p.y + p.z * p.z;
  const k = 2 / (1 + p2);
  return quat((1 - p2) / (1 + p2), p.x * k, p.y * k, p.z * k);
}

/** Images farther out than this are taken for −1's, at infinity: 1 + w < 2e-12 there. */
export const AT_INFINITY = 1e6;

/** A projected point as drawn: clamped to {@link POINT_RADIUS}, with its true distance. */
export interface DrawnPoint {
  /** Where it is drawn; null when the point is at infinity (the image of −1). */
  readonly at: Vec3 | null;
  /** Distance of the true image from the origin (Infinity for −1). */
  readonly distance: number;
  /** True when it lies beyond the view radius (or at infinity) and `at` is on the boundary. */
  readonly clamped: boolean;
}

/** The image of unit q, clamped to the view radius. */
export function drawnPoint(q: Quat, radius = POINT_RADIUS): DrawnPoint {
  const p = stereographic(q);
  const distance = p ? lengthVec3(p) : Infinity;
  // Beyond this the point is −1 up to rounding (a turn by 360° has sin 180° ≈ 1.2e-16, not 0).
  if (!p || distance > AT_INFINITY) return { at: null, distance: Infinity, clamped: true };
  if (distance <= radius) return { at: p, distance, clamped: false };
  return { at: scaleVec3(p, radius / distance), distance, clamped: true };
}

/**
 * `samples + 1` points of the great circle through unit p in the direction of unit u ⟂ p:
 * cos φ·p + sin φ·u for φ from 0 to 2π.
 */
export function greatCircle(p: Quat, u: Quat, samples = 720): Quat[] {
  const out: Quat[] = [];
  for (let i = 0; i <= samples; i++) {
    const phi = (2 * Math.PI * i) / samples;
    const c = Math.cos(phi),
      s = Math.sin(phi);
    out.push(quat(c * p.s + s * u.s, c * p.x + s * u.x, c * p.y + s * u.y, c * p.z + s * u.z));
  }
  return out;
}

/**
 * The images of a curve of unit quaternions as runs of consecutive points within `radius`: a curve
 * that leaves the view (towards −1) is cut there and goes on as a new run when it comes back.
 */
export function projectCurve(curve: readonly Quat[], radius = VIEW_RADIUS): Vec3[][] {
  const runs: Vec3[][] = [];
  let run: Vec3[] = [];
  for (const q of curve) {
    const p = stereographic(q);
    if (p && lengthVec3(p) <= radius) run.push(p);
    else {
      if (run.length > 1) runs.push(run);
      run = [];
    }
  }
  if (run.length > 1) runs.push(run);
  return runs;
}

export type BodyAxis = 'x' | 'y' | 'z';

/** A great circle through q and −q: the orientations q·exp(φ·e) turned about the body axis e. */
export interface BodyCircle {
  readonly axis: BodyAxis;
  readonly runs: readonly Vec3[][];
}

const BODY_UNITS: readonly [BodyAxis, Quat][] = [
  ['x', quat(0, 1, 0, 0)],
  ['y', quat(0, 0, 1, 0)],
  ['z', quat(0, 0, 0, 1)],
];

/**
 * The three great circles through q (and −q) that turning about the aeroplane's own x, y, z axes
 * runs along: q·(cos φ + sin φ·e) = cos φ·q + sin φ·(q·e), where q·e is a unit quaternion
 * perpendicular to q (its dot product with q is the real part of q̄·q·e = e, which is 0).
 */
export function bodyCircles(q: Quat, samples = 720): BodyCircle[] {
  return BODY_UNITS.map(([axis, e]) => ({ axis, runs: projectCurve(greatCircle(q, mul(q, e), samples)) }));
}

/** The interpolation from a to b drawn on the projected sphere, with slerp's and nlerp's ticks. */
export interface S3Path {
  readonly a: Quat;
  readonly b: Quat;
  readonly aPoint: DrawnPoint;
  readonly bPoint: DrawnPoint;
  /** The end both methods reach: b, or −b when a·b < 0 (the shorter way to the same rotation). */
  readonly end: Quat;
  readonly flipped: boolean;
  readonly minusBPoint: DrawnPoint;
  /** The great arc from a to `end` (slerp at fine steps). */
  readonly runs: readonly Vec3[][];
  /** The images of slerp(a, b, k/TICKS) and nlerp(a, b, k/TICKS), k = 0 … TICKS; null out of view. */
  readonly slerpTicks: readonly (Vec3 | null)[];
  readonly nlerpTicks: readonly (Vec3 | null)[];
  /**
   * At each tick, the unit vector across the path in the plane of its circle (pointing away from
   * the circle's centre): slerp's ticks are drawn on one side of the path and nlerp's on the other,
   * like the two scales of a ruler, so that ticks a few degrees apart can be told apart.
   */
  readonly slerpSides: readonly (Vec3 | null)[];
  readonly nlerpSides: readonly (Vec3 | null)[];
}

/** The unit vector along v, or null for a (nearly) zero v. */
function unit(v: Vec3): Vec3 | null {
  const length = lengthVec3(v);
  return length > 1e-12 ? scaleVec3(v, 1 / length) : null;
}

/**
 * The directions across a circle (or line) through the points p0, p1, p2: radially outward from its
 * centre, or, when the three are collinear (the circle through −1 projects to a line), one fixed
 * perpendicular of that line.
 */
export function acrossCircle(p0: Vec3, p1: Vec3, p2: Vec3): (p: Vec3) => Vec3 | null {
  const ab = subVec3(p1, p0),
    ac = subVec3(p2, p0);
  const normal = cross(ab, ac);
  const n2 = dotVec3(normal, normal);
  const scale = Math.max(dotVec3(ab, ab), dotVec3(ac, ac));
  if (n2 <= 1e-12 * scale * scale) {
    const along = unit(lengthVec3(ac) > lengthVec3(ab) ? ac : ab);
    if (!along) return () => null;
    const helper = Math.abs(along.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
    const side = unit(cross(along, helper));
    return () => side;
  }
  // circumcentre: p0 + (|ac|²·(n × ab) + |ab|²·(ac × n))/(2|n|²)
  const t1 = scaleVec3(cross(normal, ab), dotVec3(ac, ac) / (2 * n2));
  const t2 = scaleVec3(cross(ac, normal), dotVec3(ab, ab) / (2 * n2));
  const centre = addVec3(p0, addVec3(t1, t2));
  return (p) => unit(subVec3(p, centre));
}

/** The path between unit quaternions a and b, with {@link TICKS} + 1 ticks per method. */
export function interpolationPath(a: Quat, b: Quat, samples = 240): S3Path {
  const flipped = a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z < 0;
  const arc: Quat[] = [];
  for (let i = 0; i <= samples; i++) arc.push(slerp(a, b, i / samples));
  const inView = (p: Vec3 | null) => (p && lengthVec3(p) <= VIEW_RADIUS ? p : null);
  const ticks = (f: (a: Quat, b: Quat, t: number) => Quat) =>
    Array.from({ length: TICKS + 1 }, (_, k) => inView(stereographic(f(a, b, k / TICKS))));
  const slerpTicks = ticks(slerp);
  const nlerpTicks = ticks(nlerp);
  const [p0, p1, p2] = [0, 0.5, 1].map((t) => stereographic(slerp(a, b, t)));
  const across = p0 && p1 && p2 ? acrossCircle(p0, p1, p2) : () => null;
  const sides = (points: readonly (Vec3 | null)[]) => points.map((p) => (p ? across(p) : null));
  return {
    a,
    b,
    aPoint: drawnPoint(a),
    bPoint: drawnPoint(b),
    end: flipped ? negate(b) : b,
    flipped,
    minusBPoint: drawnPoint(negate(b)),
    runs: projectCurve(arc),
    slerpTicks,
    nlerpTicks,
    slerpSides: sides(slerpTicks),
    nlerpSides: sides(nlerpTicks),
  };
}

/** Everything the S³ scene draws for the turn by `angle` (radians) about unit `axis` and the path a → b. */
export interface S3Model {
  /** Unit rotation axis n̂: the great circle through ±1 and ±q projects to the line along it. */
  readonly axis: Vec3;
  readonly q: Quat;
  readonly minusQ: Quat;
  readonly qPoint: DrawnPoint;
  readonly minusQPoint: DrawnPoint;
  readonly bodyCircles: readonly BodyCircle[];
  /** The same object as the previous model's (given to {@link s3Model}) while a and b are the same. */
  readonly path: S3Path;
}

/**
 * The path of `previous` when it runs from a to b: a change of q alone (the usual field change)
 * keeps the path, and its 241 slerps are computed again only when a or b changed. The caller holds
 * the previous model, so each view keeps its own (two views on one page do not evict each other's).
 */
function pathOf(a: Quat, b: Quat, previous: S3Model | undefined): S3Path {
  const path = previous?.path;
  return path && exactEquals(path.a, a) && exactEquals(path.b, b) ? path : interpolationPath(a, b);
}

/** The model of the turn by `angle` about `axis` and the path a → b; `previous` lends its path when a and b are its. */
export function s3Model(axis: Vec3, angle: number, a: Quat, b: Quat, previous?: S3Model): S3Model {
  const q = fromAxisAngle(axis, angle);
  const minusQ = negate(q);
  let circles: BodyCircle[] | null = null;
  return {
    axis: scaleVec3(axis, 1 / lengthVec3(axis)),
    q,
    minusQ,
    qPoint: drawnPoint(q),
    minusQPoint: drawnPoint(minusQ),
    // 3 × 720 samples, only for the scene: computed when it draws them, not when a field changes
    get bodyCircles() {
      return (circles ??= bodyCircles(q));
    },
    path: pathOf(a, b, previous),
  };
}

/** Scratch quaternion for {@link movingPointsTo}. */
const moving = createQuat();

/**
 * Where slerp and nlerp are at t (the "Play" animation, every frame): their images written into
 * `slerpAt` and `nlerpAt`; false for one that is out of view (then it is not drawn).
 */
export function movingPointsTo(
  slerpAt: MutableVec3,
  nlerpAt: MutableVec3,
  a: Quat,
  b: Quat,
  t: number,
): { slerp: boolean; nlerp: boolean } {
  const inView = (out: MutableVec3) =>
    stereographicTo(out, moving) && out.x * out.x + out.y * out.y + out.z * out.z <= VIEW_RADIUS ** 2;
  slerpTo(moving, a, b, t);
  const s = inView(slerpAt);
  nlerpTo(moving, a, b, t);
  return { slerp: s, nlerp: inView(nlerpAt) };
}
