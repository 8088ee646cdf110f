/**
 * Interpolation of rotations (paper §5.1: "glattere Interpolationen"): slerp, nlerp and squad
 * after Shoemake 1985 ("Animating rotation with quaternion curves", SIGGRAPH '85) as presented in
 * Dam, Koch, Lillholm 1998 ("Quaternions, Interpolation and Animation", the paper's source [5]).
 * Inputs are unit quaternions; results are unit quaternions (to rounding).
 */
import { add, createQuat, exp, inverse, log, mul, scale } from './quat';
import type { MutableQuat, Quat } from './quat';

/**
 * slerp from a to b' = sign·b (sign = −1: slerp's flip to the shorter arc) with Ω the angle between them:
 * slerp(a, b', t) = [a·sin((1−t)Ω) + b'·sin(tΩ)]/sin Ω.
 * With D = |a − b'|² = 4·sin²(Ω/2) and P = |a + b'|² = 4·cos²(Ω/2) (unit inputs), the double-angle
 * formulas give Ω = atan2(2·√(D·P), P − D) and sin Ω = √(D·P)/2. Both are accurate to the last bit
 * also for nearly equal inputs, where acos(a·b) loses half its digits, because D and P are sums of
 * squares without cancellation. Below Ω = 1e-9 (where sin(tΩ)/sin Ω = t to double precision) the
 * weights are (1 − t, t). Beyond Ω ≈ 2.4 (P < 1/2; only without the flip, the shorter arc has
 * Ω ≤ π/2) the inputs' own rounding (|a| = 1 ± 1e-16) would enter √(D·P) like 1e-16/P, so there
 * the result is normalized instead of divided by sin Ω.
 */
function slerpSigned(out: MutableQuat, a: Quat, b: Quat, t: number, sign: 1 | -1): MutableQuat {
  const as = a.s,
    ax = a.x,
    ay = a.y,
    az = a.z;
  const bs = sign * b.s,
    bx = sign * b.x,
    by = sign * b.y,
    bz = sign * b.z;
  const ds = as - bs,
    dx = ax - bx,
    dy = ay - by,
    dz = az - bz;
  const ps = as + bs,
    px = ax + bx,
    py = ay + by,
    pz = az + bz;
  const d2 = ds * ds + dx * dx + dy * dy + dz * dz;
  const p2 = ps * ps + px * px + py * py + pz * pz;
  const root = Math.sqrt(d2 * p2); // 2·sin Ω
  const omega = angleOf(d2, p2, root);
  // the rare cases in their own function, and no scratch copies here: this one stays under V8's
  // size limit for inlining (460 bytes of bytecode), which three.js's slerp is under too
  if (!(d2 > 1e-18 && p2 > 0.5)) return slerpNormalized(out, a, b, t, sign, omega, d2 <= 1e-18);
  // the usual case, kept free of further branches (they cost more than the arithmetic); every
  // input was read above, so `out` may be `a` or `b`
  const k = 2 / root;
  const wa = Math.sin((1 - t) * omega) * k,
    wb = Math.sin(t * omega) * k;
  out.s = wa * as + wb * bs;
  out.x = wa * ax + wb * bx;
  out.y = wa * ay + wb * by;
  out.z = wa * az + wb * bz;
  return out;
}

/**
 * Ω from D = |a − b'|², P = |a + b'|² and √(D·P) (see {@link slerpSigned}): cos Ω = (P − D)/(P + D).
 * Where |cos Ω| ≤ 0.9 one acos (acos magnifies the rounding of its argument at most 2.3 times
 * there: Ω within 4 ulp of the atan2 form), which is cheaper than atan2 and taken by most random
 * pairs (Ω > 26°); nearer 0 and π, where acos would lose digits, atan2(2·√(D·P), P − D).
 */
function angleOf(d2: number, p2: number, root: number): number {
  const cos = (p2 - d2) / (p2 + d2);
  return Math.abs(cos) <= 0.9 ? Math.acos(cos) : Math.atan2(2 * root, p2 - d2);
}

/**
 * slerp's rare cases from a to b' = sign·b: for Ω < 1e-9 the weights (1 − t, t); for Ω > 2.4 the
 * sin weights and a normalized result instead of the division by sin Ω (see {@link slerpSigned}).
 * Reads every input before it writes `out`, which may be `a` or `b`.
 */
function slerpNormalized(
  out: MutableQuat,
  a: Quat,
  b: Quat,
  t: number,
  sign: 1 | -1,
  omega: number,
  nearlyEqual: boolean,
): MutableQuat {
  const wa = nearlyEqual ? 1 - t : Math.sin((1 - t) * omega),
    wb = nearlyEqual ? t : Math.sin(t * omega);
  const s = wa * a.s + wb * (sign * b.s),
    x = wa * a.x + wb * (sign * b.x),
    y = wa * a.y + wb * (sign * b.y),
    z = wa * a.z + wb * (sign * b.z);
  const k = nearlyEqual ? 1 : 1 / Math.sqrt(s * s + x * x + y * y + z * z);
  out.s = s * k;
  out.x = x * k;
  out.y = y * k;
  out.z = z * k;
  return out;
}

/**
 * Spherical linear interpolation along the shorter arc (Shoemake 1985; Dam et al. 1998, §6.2):
 * slerp(a, b, t) = a·(a⁻¹b)^t = [a·sin((1−t)Ω) + b·sin(tΩ)]/sin Ω with cos Ω = a·b, and b replaced by
 * −b when a·b < 0 (the same rotation, the shorter way). It turns at constant angular speed,
 * hits a at t = 0 and (±)b at t = 1, and is stable for nearly equal inputs. a and b must be unit.
 * @example slerp(IDENTITY, fromAxisAngle(vec3(0, 0, 1), Math.PI / 2), 0.5) // 45° about z
 */
export function slerp(a: Quat, b: Quat, t: number): Quat {
  return slerpTo(createQuat(), a, b, t);
}

/** {@link slerp} written into `out` (returned); `out` may be `a` or `b`. */
export function slerpTo(out: MutableQuat, a: Quat, b: Quat, t: number): MutableQuat {
  return slerpSigned(out, a, b, t, a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -1 : 1);
}

/**
 * Slerp on the great arc from a to b exactly as given, without choosing the shorter of q and −q
 * (used inside squad, whose control points are built for one fixed hemisphere; Dam et al. 1998, §6.2).
 * For antipodal inputs (b = −a) no arc is distinguished and the result is ±a.
 */
export function slerpNoFlip(a: Quat, b: Quat, t: number): Quat {
  return slerpSigned(createQuat(), a, b, t, 1);
}

/**
 * Normalized linear interpolation: normalize((1 − t)·a + t·b'), b' = ±b on the shorter side.
 * Same path as slerp but not at constant speed; cheaper.
 */
export function nlerp(a: Quat, b: Quat, t: number): Quat {
  return nlerpTo(createQuat(), a, b, t);
}

/** {@link nlerp} written into `out` (returned); `out` may be `a` or `b`. */
export function nlerpTo(out: MutableQuat, a: Quat, b: Quat, t: number): MutableQuat {
  const wb = a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -t : t;
  const wa = 1 - t;
  const s = wa * a.s + wb * b.s,
    x = wa * a.x + wb * b.x,
    y = wa * a.y + wb * b.y,
    z = wa * a.z + wb * b.z;
  const n = Math.sqrt(s * s + x * x + y * y + z * z);
  if (n === 0) throw new Error('nlerp of opposite quaternions at t = 1/2 has no direction');
  out.s = s / n;
  out.x = x / n;
  out.y = y / n;
  out.z = z / n;
  return out;
}

/**
 * Shoemake's spherical cubic (Dam et al. 1998, §6.2.2, eq. 6.14):
 * squad(qᵢ, qᵢ₊₁, sᵢ, sᵢ₊₁, h) = slerp(slerp(qᵢ, qᵢ₊₁, h), slerp(sᵢ, sᵢ₊₁, h), 2h(1 − h)), h ∈ [0, 1],
 * with control points sᵢ from {@link squadControlPoint}. Uses slerp without hemisphere flips, so
 * the keys must already lie in one hemisphere (as {@link squadSpline} arranges).
 */
export function squad(qi: Quat, qi1: Quat, si: Quat, si1: Quat, h: number): Quat {
  return squadTo(createQuat(), qi, qi1, si, si1, h);
}

/** {@link squad} written into `out` (returned); the two inner slerps go to module scratch objects. */
export function squadTo(out: MutableQuat, qi: Quat, qi1: Quat, si: Quat, si1: Quat, h: number): MutableQuat {
  const onKeys = slerpSigned(squadScratchA, qi, qi1, h, 1);
  const onControls = slerpSigned(squadScratchB, si, si1, h, 1);
  return slerpSigned(out, onKeys, onControls, 2 * h * (1 - h), 1);
}

const squadScratchA = createQuat();
const squadScratchB = createQuat();

/**
 * Inner control point of squad at key qᵢ (Dam et al. 1998, eq. 6.15):
 * sᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4); it makes the curve C¹ across qᵢ.
 */
export function squadControlPoint(prev: Quat, qi: Quat, next: Quat): Quat {
  const inv = inverse(qi);
  const sum = add(log(mul(inv, next)), log(mul(inv, prev)));
  return mul(qi, exp(scale(sum, -0.25)));
}

/** A squad spline through keyframes: the keys (in one hemisphere) and one control point per key. */
export interface SquadSpline {
  readonly keys: readonly Quat[];
  readonly controls: readonly Quat[];
}

/**
 * Builds a squad spline through unit keyframes q₀ … qₙ₋₁. Each key is first replaced by −qᵢ when
 * that is nearer to its predecessor (same rotation, no detour); inner control points are
 * {@link squadControlPoint}, the end points use sᵢ = qᵢ (the curve starts and ends like slerp).
 * Consecutive keys should be less than 180° apart as rotations; at exactly 180° the direction of
 * the turn between them is undefined.
 * @throws Error for fewer than two keys.
 */
export function squadSpline(keys: readonly Quat[]): SquadSpline {
  if (keys.length < 2) throw new Error('a squad spline needs at least two keyframes');
  const aligned: Quat[] = [];
  for (const key of keys) {
    const prev = aligned[aligned.length - 1];
    aligned.push(
      prev !== undefined && prev.s * key.s + prev.x * key.x + prev.y * key.y + prev.z * key.z < 0
        ? scale(key, -1)
        : key,
    );
  }
  const last = aligned.length - 1;
  const controls = aligned.map((q, i) =>
    i === 0 || i === last ? q : squadControlPoint(aligned[i - 1]!, q, aligned[i + 1]!),
  );
  return { keys: aligned, controls };
}

/**
 * Evaluates a squad spline at u ∈ [0, n − 1]: segment ⌊u⌋ at h = u − ⌊u⌋ (u is clamped to the
 * range, so u = i gives key i exactly).
 */
export function evaluateSquadSpline(spline: SquadSpline, u: number): Quat {
  return evaluateSquadSplineTo(createQuat(), spline, u);
}

/** {@link evaluateSquadSpline} written into `out` (returned). */
export function evaluateSquadSplineTo(out: MutableQuat, spline: SquadSpline, u: number): MutableQuat {
  const last = spline.keys.length - 1;
  const clamped = Math.min(Math.max(u, 0), last);
  const i = Math.min(Math.floor(clamped), last - 1);
  const h = clamped - i;
  return squadTo(out, spline.keys[i]!, spline.keys[i + 1]!, spline.controls[i]!, spline.controls[i + 1]!, h);
}
