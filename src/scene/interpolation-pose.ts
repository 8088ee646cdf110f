/**
 * A keyframe from a pose: the paper's Euler angles (α, β, γ in degrees, M = Rx(γ)·Ry(β)·Rz(α), the
 * editor's fields) of an orientation the student dragged the aeroplane into. The angles come from
 * the engine's `toPaperEuler`, which gives one representative (β ∈ [−90°, 90°], α, γ ∈ (−180°, 180°]);
 * of all the angle triples that make the same rotation, the one nearest to the keyframe's previous
 * angles is kept, so that a small drag changes the fields a little and never flips α from 179° to
 * −179°. That matters beyond looks: the Euler-lerp method interpolates these very numbers.
 *
 * The same rotation has the angles (α + 360°a, β + 360°b, γ + 360°c) and, with the other branch,
 * (α + 180° + 360°a, 180° − β + 360°b, γ + 180° + 360°c) (Rx(γ+π)·Ry(π−β)·Rz(α+π) = Rx(γ)·Ry(β)·Rz(α)).
 * At gimbal lock (β = ±90°, paper §4) only α + γ (β = 90°) or α − γ (β = −90°) is determined: then γ
 * keeps its previous value and α carries the rest.
 */
import { radToDeg, sameRotation, toPaperEuler, type Quat } from '../math';
import { keyOrientation } from './interpolation-model';
import { KEY_ANGLE_LIMIT, type EulerDegrees } from './view-params';

/** Decimals of an angle in a keyframe: what the URL's `keys` keeps (view-params.ts formatKeys). */
export const KEY_DIGITS = 2;

const round = (v: number) => {
  const r = Math.round(v * 10 ** KEY_DIGITS) / 10 ** KEY_DIGITS;
  return Object.is(r, -0) ? 0 : r;
};

/** `angle` shifted by whole turns to lie nearest to `near`, and within ±KEY_ANGLE_LIMIT. */
export function nearestTurn(angle: number, near: number): number {
  let shifted = angle + 360 * Math.round((near - angle) / 360);
  while (shifted > KEY_ANGLE_LIMIT) shifted -= 360;
  while (shifted < -KEY_ANGLE_LIMIT) shifted += 360;
  return shifted;
}

const distance = (a: EulerDegrees, b: EulerDegrees) =>
  (a.alpha - b.alpha) ** 2 + (a.beta - b.beta) ** 2 + (a.gamma - b.gamma) ** 2;

/**
 * The keyframe angles `key` of the rotation `q` (any non-zero quaternion) nearest to `near`, rounded
 * to {@link KEY_DIGITS} decimals. `locked` is true at gimbal lock.
 */
export function keyframeFromPose(q: Quat, near: EulerDegrees): { key: EulerDegrees; locked: boolean } {
  const e = toPaperEuler(q);
  const a = radToDeg(e.alpha);
  const b = radToDeg(e.beta);
  const g = radToDeg(e.gamma);
  if (e.singular) {
    // β = +90°: M = Ry(90°)·Rz(α + γ); β = −90°: M = Ry(−90°)·Rz(α − γ). Here γ = 0, so a is that sum or difference.
    const gamma = near.gamma;
    const alpha = nearestTurn(b > 0 ? a - gamma : a + gamma, near.alpha);
    const beta = nearestTurn(b, near.beta);
    return { key: { alpha: round(alpha), beta: round(beta), gamma: round(gamma) }, locked: true };
  }
  const candidates = [
    { alpha: a, beta: b, gamma: g },
    { alpha: a + 180, beta: 180 - b, gamma: g + 180 },
  ].map((c) => ({
    alpha: nearestTurn(c.alpha, near.alpha),
    beta: nearestTurn(c.beta, near.beta),
    gamma: nearestTurn(c.gamma, near.gamma),
  }));
  const best =
    distance(candidates[0]!, near) <= distance(candidates[1]!, near) ? candidates[0]! : candidates[1]!;
  return {
    key: { alpha: round(best.alpha), beta: round(best.beta), gamma: round(best.gamma) },
    locked: false,
  };
}

/**
 * What the drags of a posed keyframe do to its angles: each new orientation gives the angles nearest
 * to the previous move's (so the fields change smoothly), except that a drag that comes back to
 * where it started gives the keyframe back exactly as it was: the arcball's own promise, kept in the
 * fields too, also at gimbal lock, where the angles would otherwise depend on the way taken.
 * `posed` reads the posed keyframe (null: none), `set` gets its new angles, `ended` each drag's end.
 */
export function poseFollower(
  posed: () => EulerDegrees | null,
  set: (key: EulerDegrees) => void,
  ended: () => void,
): { turn(q: Quat): void; end(): void } {
  let before: { key: EulerDegrees; q: Quat } | null = null;
  return {
    turn(q) {
      const key = posed();
      if (!key) return;
      before ??= { key, q: keyOrientation(key) };
      set(sameRotation(q, before.q, 1e-12) ? before.key : keyframeFromPose(q, key).key);
    },
    end() {
      before = null;
      ended();
    },
  };
}
