/**
 * Euler angles for all 12 axis sequences, intrinsic and extrinsic, both directions.
 *
 * Conventions (the ones of Diebel 2006, "Representing Attitude", and of three.js for intrinsic):
 * - A sequence names the axes in the order the angles are listed: 'XYZ' with angles [a₁, a₂, a₃]
 *   means a₁ about X, a₂ about Y, a₃ about Z. Six Tait–Bryan sequences use three different axes
 *   (XYZ XZY YXZ YZX ZXY ZYX), six proper Euler sequences repeat the first axis (XYX ... ZYZ).
 * - intrinsic: each turn is about the axis of the already turned body, first a₁, then a₂, then a₃:
 *   R = R₁(a₁)·R₂(a₂)·R₃(a₃) and q = q₁(a₁)·q₂(a₂)·q₃(a₃) (three.js `Euler` orders are intrinsic).
 * - extrinsic: each turn is about a fixed world axis, first a₁, then a₂, then a₃:
 *   R = R₃(a₃)·R₂(a₂)·R₁(a₁). Extrinsic 'XYZ' [a₁, a₂, a₃] is the same rotation as intrinsic 'ZYX'
 *   [a₃, a₂, a₁].
 * - Elementary rotations turn counter-clockwise about the axis (right-hand rule), see `axisRotationMat3`.
 *
 * Angles from a rotation: the middle angle is in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler),
 * the outer two in (−π, π]. At a singularity (gimbal lock, paper §4: middle angle ±π/2 for
 * Tait–Bryan, 0 or π for proper Euler) only the sum or difference of the outer angles is
 * determined; the result then has `singular: true` and its third listed angle is set to 0, so it is
 * deterministic.
 */
import { createQuat } from './quat';
import type { MutableQuat, Quat } from './quat';
import { axisRotationMat3, mulMat3 } from './mat3';
import type { AxisName, Mat3 } from './mat3';

/** The six Tait–Bryan sequences (three different axes). */
export type TaitBryanSequence = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
/** The six proper Euler sequences (first and last axis the same). */
export type ProperEulerSequence = 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
/** Any of the 12 Euler angle sequences. */
export type EulerSequence = TaitBryanSequence | ProperEulerSequence;
/** Intrinsic (body axes, turned along) or extrinsic (fixed world axes). */
export type EulerConvention = 'intrinsic' | 'extrinsic';
/** Three angles in radians, in the order of the sequence's letters. */
export type EulerTriple = readonly [number, number, number];

export const TAIT_BRYAN_SEQUENCES: readonly TaitBryanSequence[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
export const PROPER_EULER_SEQUENCES: readonly ProperEulerSequence[] = [
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
];
export const EULER_SEQUENCES: readonly EulerSequence[] = [...TAIT_BRYAN_SEQUENCES, ...PROPER_EULER_SEQUENCES];

/** A set of Euler angles: which axes, how they are read, and the angles. */
export interface EulerAngles {
  readonly sequence: EulerSequence;
  readonly convention: EulerConvention;
  readonly angles: EulerTriple;
}

/** Euler angles computed from a rotation, with the gimbal-lock flag. */
export interface EulerResult extends EulerAngles {
  /** True at (within the tolerance of) gimbal lock: then angles[2] is 0 by convention. */
  readonly singular: boolean;
}

/**
 * Default tolerance of the singularity test: |cos β| (Tait–Bryan) or |sin β| (proper) at or below this
 * is gimbal lock (β within about 1e-7 rad of the lock).
 */
export const DEFAULT_SINGULARITY_TOLERANCE = 1e-7;

/** Per-sequence axis indices: first i, middle j, the third axis index, the axis not in {i, j}, and ε_ijk. */
interface SequenceSpec {
  readonly i: number;
  readonly j: number;
  readonly third: number;
  readonly k: number;
  readonly proper: boolean;
  /** Levi-Civita sign ε_ijk: +1 when (i, j, k) is cyclic (X→Y→Z), −1 otherwise. */
  readonly sigma: 1 | -1;
  /** ε of the reversed sequence, the order extrinsic angles multiply in: −ε Tait–Bryan, ε proper. */
  readonly reversedSigma: 1 | -1;
  // The differences between proper and Tait–Bryan sequences in toEuler as numbers, not branches
  // (see extrinsicAngles): the 45° turn's weight (0 proper, 1 Tait–Bryan), the middle angle's offset
  // from θ₂ − π/2 (π/2, 0) and the sign of the third angle (1, ε).
  readonly turn: 0 | 1;
  readonly offset: number;
  readonly thirdSign: 1 | -1;
}

const AXIS_INDEX: Readonly<Record<AxisName, number>> = { X: 0, Y: 1, Z: 2 };

function specOf(sequence: EulerSequence): SequenceSpec {
  const i = AXIS_INDEX[sequence[0] as AxisName];
  const j = AXIS_INDEX[sequence[1] as AxisName];
  const third = AXIS_INDEX[sequence[2] as AxisName];
  const k = 3 - i - j;
  const proper = third === i;
  const sigma = (j - i + 3) % 3 === 1 ? 1 : -1;
  return {
    i,
    j,
    third,
    k,
    proper,
    sigma,
    reversedSigma: proper ? sigma : sigma === 1 ? -1 : 1,
    turn: proper ? 0 : 1,
    offset: proper ? Math.PI / 2 : 0,
    thirdSign: proper ? 1 : sigma,
  };
}

const SPECS = Object.fromEntries(EULER_SEQUENCES.map((s) => [s, specOf(s)])) as Record<
  EulerSequence,
  SequenceSpec
>;

/**
 * Unit quaternion of a set of Euler angles: the product of the three elementary rotations
 * q_axis(θ) = [cos(θ/2), sin(θ/2)·e_axis], q = q₁(a₁)·q₂(a₂)·q₃(a₃) for intrinsic and
 * q = q₃(a₃)·q₂(a₂)·q₁(a₁) for extrinsic angles (see the file comment; q₂·q₁ is "first q₁, then q₂",
 * paper §3.4).
 * @example fromEuler({ sequence: 'XYZ', convention: 'intrinsic', angles: [0, 0, Math.PI / 2] }) // 90° about z
 */
export function fromEuler(e: EulerAngles): Quat {
  return fromEulerTo(createQuat(), e);
}

/**
 * {@link fromEuler} written into `out` (returned). The product of the three elementary rotations
 * about axes f, m, l (f, m, l = i, j, third intrinsic; third, j, i extrinsic, with the angles in
 * that order) written out, with cₙ, sₙ = cos, sin of half the n-th angle, o the axis not in {f, m}
 * and ε = ε_fmo: q₁·q₂ = [c₁c₂, s₁c₂·e_f + c₁s₂·e_m + ε·s₁s₂·e_o] =: [w, v], then ·(c₃ + s₃·e_l)
 * with l = f (proper) or o (Tait–Bryan). In the axes (l, a, b) = (f, m, o) resp. (o, f, m), a cyclic
 * shift of (f, m, o) and so of the same ε, that last product is one formula for both kinds:
 *   [w·c₃ − s₃·v_l, (v_l·c₃ + w·s₃)·e_l + (v_a·c₃ + ε·v_b·s₃)·e_a + (v_b·c₃ − ε·v_a·s₃)·e_b].
 * Each product is grouped as the Hamilton products q₁·q₂, then ·q₃, would round it, so the result is
 * theirs bit for bit (zeros aside, whose sign may differ); computed in local numbers and written
 * once. One formula rather than one per kind, and `cos`, `sin` read once, keep the function at 445
 * bytes of V8 bytecode (443 in Chromium 156), under the 460 up to which TurboFan inlines a function
 * into its caller (`--max-inlined-bytecode-size`); it was 521, a real call each time, as three.js's
 * `setFromEuler` is. While it has been called with one sequence only, TurboFan folds
 * `SPECS[e.sequence]` to a constant, and with it the kind, the axes and ε, so the selections below
 * cost nothing then.
 */
export function fromEulerTo(out: MutableQuat, e: EulerAngles): MutableQuat {
  const spec = SPECS[e.sequence];
  const intrinsic = e.convention === 'intrinsic';
  const angles = e.angles;
  const h1 = (intrinsic ? angles[0] : angles[2]) / 2,
    h2 = angles[1] / 2,
    h3 = (intrinsic ? angles[2] : angles[0]) / 2;
  const cos = Math.cos,
    sin = Math.sin;
  const c1 = cos(h1),
    s1 = sin(h1),
    c2 = cos(h2),
    s2 = sin(h2),
    c3 = cos(h3),
    s3 = sin(h3);
  const proper = spec.proper,
    f = intrinsic ? spec.i : spec.third,
    m = spec.j,
    sigma = intrinsic ? spec.sigma : spec.reversedSigma;
  const w = c1 * c2,
    vf = s1 * c2,
    vm = c1 * s2,
    vo = sigma * (s1 * s2);
  const vl = proper ? vf : vo,
    va = proper ? vm : vf,
    vb = proper ? vo : vm;
  const l = proper ? f : 3 - f - m,
    a = proper ? m : f;
  const ql = vl * c3 + w * s3,
    qa = va * c3 + sigma * (vb * s3),
    qb = vb * c3 - sigma * (va * s3);
  out.s = w * c3 - s3 * vl;
  out.x = l === 0 ? ql : a === 0 ? qa : qb;
  out.y = l === 1 ? ql : a === 1 ? qa : qb;
  out.z = l === 2 ? ql : a === 2 ? qa : qb;
  return out;
}

/**
 * Rotation matrix of a set of Euler angles as the product of the elementary matrices
 * (R₁(a₁)·R₂(a₂)·R₃(a₃) intrinsic, R₃(a₃)·R₂(a₂)·R₁(a₁) extrinsic), computed without quaternions.
 */
export function eulerToMat3(e: EulerAngles): Mat3 {
  const a1 = e.angles[0],
    a2 = e.angles[1],
    a3 = e.angles[2];
  const r1 = axisRotationMat3(e.sequence[0] as AxisName, a1);
  const r2 = axisRotationMat3(e.sequence[1] as AxisName, a2);
  const r3 = axisRotationMat3(e.sequence[2] as AxisName, a3);
  return e.convention === 'intrinsic' ? mulMat3(mulMat3(r1, r2), r3) : mulMat3(mulMat3(r3, r2), r1);
}

/** Component x (0), y (1) or z (2) of the vector part of q. */
function component(q: Quat, axis: number): number {
  return axis === 0 ? q.x : axis === 1 ? q.y : q.z;
}

/**
 * μ = θ₂ − π/2 ∈ [−π/2, π/2] (θ₂ ∈ [0, π] as in {@link extrinsicAngles}; μ is the Tait–Bryan middle
 * angle β) from r = cd2/sum2 = sin²(θ₂/2): sin μ = −cos θ₂ = 2r − 1. Away from gimbal lock
 * (|sin μ| ≤ 0.9, where asin magnifies the rounding of its argument at most 2.3 times: μ within
 * 4 ulp of the atan2 form) one asin; near it, where asin would lose digits,
 * 2·atan2(√cd2, √ab2) − π/2, accurate to rounding at the lock too. The asin saves an atan2 and two
 * square roots in nine of ten random rotations, and is cheaper than acos in V8 (and than atan2).
 */
function middleAngle(ab2: number, cd2: number, r: number): number {
  const sin = 2 * r - 1;
  return Math.abs(sin) <= 0.9 ? Math.asin(sin) : 2 * Math.atan2(Math.sqrt(cd2), Math.sqrt(ab2)) - Math.PI / 2;
}

/**
 * 2·atan2(b, a) in (−π, π], the same for (a, b) and (−a, −b) (so for q and −q): the pair is first
 * turned into the half plane a > 0 (or a = 0, b > 0), where atan2 is in (−π/2, π/2].
 */
function doubledAngle(a: number, b: number): number {
  return a < 0 || (a === 0 && b < 0) ? 2 * Math.atan2(-b, -a) : 2 * Math.atan2(b, a);
}

/**
 * Extrinsic angles (A₁, A₂, A₃), R = R_k(A₃)·R_j(A₂)·R_i(A₁), of the rotation of q for the sequence
 * with axes i, j, third, written to `angles` (in reverse order, A₃ first, when `reversed`); returns
 * whether q is in gimbal lock.
 *
 * Direct quaternion method of Bernardes and Viollet ("Quaternion to Euler angles conversion: a direct,
 * general and computationally efficient method", PLoS ONE 17(11), 2022; also used by SciPy): a
 * Tait–Bryan sequence is first turned into a proper one by a 45°-rotation of the components
 * (a, b, c, d) = (s − v_j, v_i + ε·v_k, v_j + s, ε·v_k − v_i), proper: (s, v_i, v_j, ε·v_k), with
 * ε = ε_ijk. Then θ₂ = 2·atan2(√(c² + d²), √(a² + b²)) ∈ [0, π] ({@link middleAngle} gives θ₂ − π/2),
 * and the outer angles of the proper sequence are φ₁ = atan2(b, a) − atan2(d, c) and
 * φ₃ = atan2(b, a) + atan2(d, c). Those are computed as the arguments of the complex products
 * (a + ib)·(c ∓ id): φ₁ = atan2(bc − ad, ac + bd), φ₃ = atan2(bc + ad, ac − bd). That is the same
 * number of atan2 calls, but the results are already in (−π, π] (no wrapping) and unchanged when q
 * is replaced by −q (all four of a, b, c, d change sign, the products do not), so no sign
 * normalization of q is needed; each angle is within 4 ulp of π of the difference form
 * (tests/math/fast-formulas.test.ts).
 * Near gimbal lock one of the pairs is tiny and its angle ill-conditioned, but it enters the
 * rotation only with that tiny weight, so the rotation rebuilt from the angles stays accurate to
 * rounding (a matrix-based extraction loses accuracy like 1e-16/|cos β| there).
 * In gimbal lock (|sin θ₂| ≤ tolerance) only the sum (θ₂ ≈ 0) or the difference (θ₂ ≈ π) of the
 * outer angles is known: 2·atan2(b, a) resp. 2·atan2(d, c); the outer angle written to angles[2]
 * is set to 0 and the other carries that whole combination.
 */
function extrinsicAngles(
  q: Quat,
  spec: SequenceSpec,
  reversed: boolean,
  tolerance: number,
  angles: [number, number, number],
): boolean {
  const w = q.s,
    vi = component(q, spec.i),
    vj = component(q, spec.j),
    vk = spec.sigma * component(q, spec.k),
    turn = spec.turn;
  // proper (turn 0): (w, vi, vj, vk) as they are (adding 0·x changes at most the sign of a zero)
  const a = w - turn * vj,
    b = vi + turn * vk,
    c = vj + turn * w,
    d = vk - turn * vi;
  // |(a, b)|² and |(c, d)|²: fine for components between about 1e-150 and 1e150, where the squares
  // (and the products below) neither underflow nor overflow; rotations are far inside that.
  const ab2 = a * a + b * b,
    cd2 = c * c + d * d,
    sum2 = ab2 + cd2;
  // (a, b, c, d) is q turned and scaled by √2, so it is zero exactly when q is
  if (sum2 === 0) throw new Error('the zero quaternion is not a rotation');
  const inverse = 1 / sum2;
  const r = cd2 * inverse; // sin²(θ₂/2)
  const mu = middleAngle(ab2, cd2, r); // θ₂ − π/2
  angles[1] = mu + spec.offset;
  // sin²θ₂ = 4·sin²(θ₂/2)·cos²(θ₂/2) is cos²β (Tait–Bryan) or sin²β (proper); as ratios in
  // [0, 1], since a product of the squares themselves underflows for tiny quaternions (and not
  // with 1 − r for cos², which is 0 within 1e-16 of θ₂ = π)
  if (4 * (ab2 * inverse) * r <= tolerance * tolerance) {
    lockedAngles(a, b, c, d, mu < 0, spec, reversed, angles);
    return true;
  }
  // φ₁ and φ₃ (for Tait–Bryan A₃ = ε·φ₃); `+ 0` turns −0 into 0, so an exactly zero angle is 0
  // and atan2(−0, x < 0) does not give −π. (The rare gimbal lock in its own function keeps this
  // one small enough for V8 to inline.)
  angles[reversed ? 2 : 0] = Math.atan2(b * c - a * d + 0, a * c + b * d);
  angles[reversed ? 0 : 2] = Math.atan2(spec.thirdSign * (b * c + a * d) + 0, a * c - b * d);
  return false;
}

/**
 * The outer angles A₁, A₃ in gimbal lock (see {@link extrinsicAngles}): only their sum (θ₂ ≈ 0:
 * φ₁ + φ₃ = 2·atan2(b, a)) or difference (θ₂ ≈ π: φ₃ − φ₁ = 2·atan2(d, c)) is known. The one that
 * goes to angles[2] (A₁ when `reversed`, else A₃) is set to 0, angles[0] carries the combination.
 */
function lockedAngles(
  a: number,
  b: number,
  c: number,
  d: number,
  nearZero: boolean,
  spec: SequenceSpec,
  reversed: boolean,
  angles: [number, number, number],
): void {
  const known = nearZero ? doubledAngle(a, b) : doubledAngle(c, d);
  // angles[0] is A₃ = ε·φ₃ (Tait–Bryan) when reversed, else A₁ = φ₁ (= −known at θ₂ ≈ π)
  const factor = reversed ? spec.thirdSign : nearZero ? 1 : -1;
  angles[0] = wrap(factor * known) + 0;
  angles[2] = 0;
}

/** −π (only that, from negating an angle in (−π, π]) becomes π. */
function wrap(angle: number): number {
  return angle === -Math.PI ? Math.PI : angle;
}

/**
 * For each sequence the spec of its reverse ('XYZ' → that of 'ZYX'; a sequence reversed is again a
 * sequence): intrinsic angles are extrinsic ones of the reversed sequence. One lookup per call.
 */
const REVERSED_SPECS = Object.fromEntries(
  EULER_SEQUENCES.map((s) => [s, SPECS[`${s[2]}${s[1]}${s[0]}` as EulerSequence]]),
) as Record<EulerSequence, SequenceSpec>;

/**
 * Euler angles of the rotation of q for any sequence and convention (see the file comment for the
 * ranges), by the direct quaternion method of Bernardes and Viollet 2022. Intrinsic angles of a
 * sequence are the extrinsic angles of the reversed sequence in reverse order. At gimbal lock
 * (|cos β| resp. |sin β| ≤ tolerance) the result has `singular: true` and angles[2] = 0.
 * Scale-invariant: q need not be unit.
 * @throws Error for the zero quaternion.
 * @example toEuler(fromAxisAngle(vec3(0, 0, 1), 0.5), 'XYZ') // angles [0, 0, 0.5], singular false
 */
export function toEuler(
  q: Quat,
  sequence: EulerSequence,
  convention: EulerConvention = 'intrinsic',
  tolerance: number = DEFAULT_SINGULARITY_TOLERANCE,
): EulerResult {
  return toEulerTo(createEulerResult(), q, sequence, convention, tolerance);
}

/** An {@link EulerResult} the `toEulerTo` twin writes into. */
export interface MutableEulerResult {
  sequence: EulerSequence;
  convention: EulerConvention;
  angles: [number, number, number];
  singular: boolean;
}

/** A new MutableEulerResult (all angles 0, intrinsic 'XYZ'). */
export function createEulerResult(): MutableEulerResult {
  return { sequence: 'XYZ', convention: 'intrinsic', angles: [0, 0, 0], singular: false };
}

/** {@link toEuler} written into `out` (returned, its `angles` array reused). */
export function toEulerTo(
  out: MutableEulerResult,
  q: Quat,
  sequence: EulerSequence,
  convention: EulerConvention = 'intrinsic',
  tolerance: number = DEFAULT_SINGULARITY_TOLERANCE,
): MutableEulerResult {
  const intrinsic = convention === 'intrinsic';
  const spec = (intrinsic ? REVERSED_SPECS : SPECS)[sequence];
  out.singular = extrinsicAngles(q, spec, intrinsic, tolerance, out.angles);
  out.sequence = sequence;
  out.convention = convention;
  return out;
}

/**
 * The paper's Euler angles (§3.4): M = Rx(γ)·Ry(β)·Rz(α), "first about z, then about y, last about x".
 * As a product acting on column vectors, Rz(α) acts first, about the fixed z axis, then Ry(β) about
 * the fixed y axis, then Rx(γ) about the fixed x axis: the extrinsic sequence 'ZYX' with angles
 * [α, β, γ], which is the same rotation as the intrinsic sequence 'XYZ' with angles [γ, β, α]
 * (three.js `new Euler(γ, β, α, 'XYZ')`). The matrix the paper prints for M is right.
 * Gimbal lock at β = ±90° (paper §4); there γ is reported as 0.
 */
export function paperEuler(alpha: number, beta: number, gamma: number): EulerAngles {
  return { sequence: 'ZYX', convention: 'extrinsic', angles: [alpha, beta, gamma] };
}

/** The paper's angles (§3.4): α about z (applied first), β about y, γ about x (applied last). */
export interface PaperEulerResult {
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
  readonly singular: boolean;
}

/** Unit quaternion of the paper's M = Rx(γ)·Ry(β)·Rz(α): qx(γ)·qy(β)·qz(α). See {@link paperEuler}. */
export function fromPaperEuler(alpha: number, beta: number, gamma: number): Quat {
  return fromEuler(paperEuler(alpha, beta, gamma));
}

/**
 * The paper's angles α, β, γ of the rotation of q: β ∈ [−π/2, π/2], α and γ ∈ (−π, π] (γ = 0 in gimbal
 * lock). See {@link paperEuler}.
 */
export function toPaperEuler(q: Quat, tolerance: number = DEFAULT_SINGULARITY_TOLERANCE): PaperEulerResult {
  const { angles, singular } = toEuler(q, 'ZYX', 'extrinsic', tolerance);
  return { alpha: angles[0], beta: angles[1], gamma: angles[2], singular };
}
