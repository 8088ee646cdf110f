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
import { createQuat, normSq } from './quat';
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
}

const AXIS_INDEX: Readonly<Record<AxisName, number>> = { X: 0, Y: 1, Z: 2 };

function specOf(sequence: EulerSequence): SequenceSpec {
  const i = AXIS_INDEX[sequence[0] as AxisName];
  const j = AXIS_INDEX[sequence[1] as AxisName];
  const third = AXIS_INDEX[sequence[2] as AxisName];
  const k = 3 - i - j;
  return { i, j, third, k, proper: third === i, sigma: (j - i + 3) % 3 === 1 ? 1 : -1 };
}

const SPECS = Object.fromEntries(EULER_SEQUENCES.map((s) => [s, specOf(s)])) as Record<
  EulerSequence,
  SequenceSpec
>;

/** q ← c + s·e_axis, the elementary rotation about a basis axis (the first factor of a product). */
function setAxis(q: MutableQuat, axis: number, c: number, s: number): void {
  q.s = c;
  q.x = axis === 0 ? s : 0;
  q.y = axis === 1 ? s : 0;
  q.z = axis === 2 ? s : 0;
}

/** q ← q·(c + s·e_axis), the Hamilton product with an elementary rotation about a basis axis. */
function mulByAxis(q: MutableQuat, axis: number, c: number, s: number): void {
  const w = q.s,
    x = q.x,
    y = q.y,
    z = q.z;
  // [w, v]·[c, s·e] = [w·c − s·(v·e), c·v + w·s·e + s·(v × e)]
  if (axis === 0) {
    q.s = w * c - s * x;
    q.x = x * c + w * s;
    q.y = y * c + z * s;
    q.z = z * c - y * s;
  } else if (axis === 1) {
    q.s = w * c - s * y;
    q.x = x * c - z * s;
    q.y = y * c + w * s;
    q.z = z * c + x * s;
  } else {
    q.s = w * c - s * z;
    q.x = x * c + y * s;
    q.y = y * c - x * s;
    q.z = z * c + w * s;
  }
}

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

/** {@link fromEuler} written into `out` (returned): the three products are done in `out` itself. */
export function fromEulerTo(out: MutableQuat, e: EulerAngles): MutableQuat {
  const { i, j, third } = SPECS[e.sequence];
  const a1 = e.angles[0],
    a2 = e.angles[1],
    a3 = e.angles[2];
  if (e.convention === 'intrinsic') {
    setAxis(out, i, Math.cos(a1 / 2), Math.sin(a1 / 2));
    mulByAxis(out, j, Math.cos(a2 / 2), Math.sin(a2 / 2));
    mulByAxis(out, third, Math.cos(a3 / 2), Math.sin(a3 / 2));
  } else {
    setAxis(out, third, Math.cos(a3 / 2), Math.sin(a3 / 2));
    mulByAxis(out, j, Math.cos(a2 / 2), Math.sin(a2 / 2));
    mulByAxis(out, i, Math.cos(a1 / 2), Math.sin(a1 / 2));
  }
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

/** Wraps an angle in (−2π, 2π] into (−π, π]. */
function wrap(angle: number): number {
  if (angle > Math.PI) return angle - 2 * Math.PI;
  if (angle <= -Math.PI) return angle + 2 * Math.PI;
  return angle;
}

/**
 * θ₂ ∈ [0, π] from ab2 = a² + b² and cd2 = c² + d² (see {@link extrinsicAngles}): cos θ₂ =
 * (ab2 − cd2)/(ab2 + cd2). Away from gimbal lock (|cos θ₂| ≤ 0.9, where acos magnifies the rounding
 * of its argument at most 2.3 times: θ₂ within 4 ulp of the atan2 form) one acos; near it, where
 * acos would lose digits, 2·atan2(√cd2, √ab2), accurate to rounding at θ₂ = 0 and π too. The acos
 * saves an atan2 and two square roots in nine of ten random rotations (toEuler ≈ 11% faster).
 */
function middleAngle(ab2: number, cd2: number, sum2: number): number {
  const cos = (ab2 - cd2) / sum2;
  return Math.abs(cos) <= 0.9 ? Math.acos(cos) : 2 * Math.atan2(Math.sqrt(cd2), Math.sqrt(ab2));
}

/** Output buffer [A₁, A₂, A₃] of {@link extrinsicAngles}, so that only the final result is allocated. */
const angleScratch = new Float64Array(3);

/**
 * Extrinsic angles (A₁, A₂, A₃), R = R_k(A₃)·R_j(A₂)·R_i(A₁), of the rotation of q for the sequence
 * with axes i, j, third, written to `angleScratch`; returns whether q is in gimbal lock.
 *
 * Direct quaternion method of Bernardes and Viollet ("Quaternion to Euler angles conversion: a direct,
 * general and computationally efficient method", PLoS ONE 17(11), 2022; also used by SciPy): a
 * Tait–Bryan sequence is first turned into a proper one by a 45°-rotation of the components
 * (a, b, c, d) = (s − v_j, v_i + ε·v_k, v_j + s, ε·v_k − v_i), proper: (s, v_i, v_j, ε·v_k), with
 * ε = ε_ijk. Then θ₂ = 2·atan2(√(c² + d²), √(a² + b²)) ∈ [0, π] (computed by {@link middleAngle})
 * and the half sum and half difference
 * of the outer angles are atan2(b, a) and atan2(d, c). Near gimbal lock one of those pairs is tiny
 * and its angle ill-conditioned, but it enters the rotation only with that tiny weight, so the
 * rotation rebuilt from the angles stays accurate to rounding (a matrix-based extraction loses
 * accuracy like 1e-16/|cos β| there).
 * In gimbal lock (|sin θ₂| ≤ tolerance) only the sum (θ₂ ≈ 0) or the difference (θ₂ ≈ π) of the
 * outer angles is known; one outer angle is set to 0 (A₁ when `zeroFirst`, else A₃) and the other
 * carries the whole known combination.
 */
function extrinsicAngles(q: Quat, spec: SequenceSpec, zeroFirst: boolean, tolerance: number): boolean {
  if (normSq(q) === 0) throw new Error('the zero quaternion is not a rotation');
  const { i, j, k, sigma, proper } = spec;
  // q and −q are the same rotation: use the one whose first non-zero component is positive, so both
  // give bit-identical angles.
  const flip =
    q.s < 0 || (q.s === 0 && (q.x < 0 || (q.x === 0 && (q.y < 0 || (q.y === 0 && q.z < 0))))) ? -1 : 1;
  const w = flip * q.s,
    vi = flip * component(q, i),
    vj = flip * component(q, j),
    vk = flip * sigma * component(q, k);
  const a = proper ? w : w - vj;
  const b = proper ? vi : vi + vk;
  const c = proper ? vj : vj + w;
  const d = proper ? vk : vk - vi;
  // |(a, b)|² and |(c, d)|²: fine for components between about 1e-150 and 1e150, where the squares
  // neither underflow nor overflow; rotations are far inside that.
  const ab2 = a * a + b * b,
    cd2 = c * c + d * d,
    sum2 = ab2 + cd2;
  const theta2 = middleAngle(ab2, cd2, sum2);
  const halfSum = Math.atan2(b, a);
  const halfDiff = Math.atan2(d, c);
  // sin θ₂ = 2·√(ab2·cd2)/sum2 is |cos β| (Tait–Bryan) or |sin β| (proper); compared squared, as
  // ratios in [0, 1] (a product of the squares themselves underflows for tiny quaternions)
  const singular = 4 * (ab2 / sum2) * (cd2 / sum2) <= tolerance * tolerance;
  // φ₁, φ₃: outer angles of the proper sequence; for Tait–Bryan A₃ = ε·φ₃ and A₂ = θ₂ − π/2.
  let phi1: number, phi3: number;
  if (!singular) {
    phi1 = halfSum - halfDiff;
    phi3 = halfSum + halfDiff;
  } else if (theta2 < Math.PI / 2) {
    // θ₂ ≈ 0: φ₁ + φ₃ = 2·halfSum
    phi1 = zeroFirst ? 0 : 2 * halfSum;
    phi3 = zeroFirst ? 2 * halfSum : 0;
  } else {
    // θ₂ ≈ π: φ₃ − φ₁ = 2·halfDiff
    phi1 = zeroFirst ? 0 : -2 * halfDiff;
    phi3 = zeroFirst ? 2 * halfDiff : 0;
  }
  // `+ 0` turns −0 into 0, so a zeroed angle is exactly 0.
  angleScratch[0] = wrap(phi1) + 0;
  angleScratch[1] = proper ? theta2 : theta2 - Math.PI / 2;
  angleScratch[2] = wrap(proper ? phi3 : sigma * phi3) + 0;
  return singular;
}

/** Each sequence with its axes in reverse order ('XYZ' → 'ZYX'); a sequence reversed is again a sequence. */
const REVERSED = Object.fromEntries(
  EULER_SEQUENCES.map((s) => [s, `${s[2]}${s[1]}${s[0]}` as EulerSequence]),
) as Record<EulerSequence, EulerSequence>;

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
  out.singular = extrinsicAngles(q, SPECS[intrinsic ? REVERSED[sequence] : sequence], intrinsic, tolerance);
  out.sequence = sequence;
  out.convention = convention;
  const angles = out.angles;
  angles[0] = angleScratch[intrinsic ? 2 : 0]!;
  angles[1] = angleScratch[1]!;
  angles[2] = angleScratch[intrinsic ? 0 : 2]!;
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
