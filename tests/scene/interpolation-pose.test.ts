// A keyframe from a dragged pose: the angles must make the dragged rotation (checked against the
// paper's matrix M = Rx(γ)·Ry(β)·Rz(α), multiplied out here, not through the engine), stay near the
// previous angles, and keep γ at gimbal lock.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisAngle, mul, rotateVector, vec3 } from '../../src/math';
import type { Quat, Vec3 } from '../../src/math';
import { keyframeFromPose, nearestTurn, poseFollower } from '../../src/scene/interpolation-pose';
import { KEY_ANGLE_LIMIT, type EulerDegrees } from '../../src/scene/view-params';
import { arbUnitQuat } from '../math/helpers';

const rad = (deg: number) => (deg * Math.PI) / 180;

/** M·v with M = Rx(γ)·Ry(β)·Rz(α) (paper §3.4), each elementary rotation written out. */
function paperM(k: EulerDegrees, v: Vec3): Vec3 {
  const [ca, sa] = [Math.cos(rad(k.alpha)), Math.sin(rad(k.alpha))];
  const [cb, sb] = [Math.cos(rad(k.beta)), Math.sin(rad(k.beta))];
  const [cg, sg] = [Math.cos(rad(k.gamma)), Math.sin(rad(k.gamma))];
  const z = vec3(ca * v.x - sa * v.y, sa * v.x + ca * v.y, v.z); // Rz(α)
  const y = vec3(cb * z.x + sb * z.z, z.y, -sb * z.x + cb * z.z); // Ry(β)
  return vec3(y.x, cg * y.y - sg * y.z, sg * y.y + cg * y.z); // Rx(γ)
}

/** Largest distance between the images of the basis vectors under q and under the angles. */
function poseError(q: Quat, k: EulerDegrees): number {
  return Math.max(
    ...[vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)].map((e) => {
      const a = rotateVector(q, e);
      const b = paperM(k, e);
      return Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
    }),
  );
}

/** Rounding each angle to 0.01° moves the pose by at most 3 · 0.005° (≈ 2.6e-4 rad). */
const ROUNDING = 3e-4;

const arbAngle = (limit = KEY_ANGLE_LIMIT) =>
  fc.double({ min: -limit, max: limit, noNaN: true }).map((v) => Math.round(v * 100) / 100 + 0); // + 0: no −0
const arbKey = fc.record({ alpha: arbAngle(), beta: arbAngle(), gamma: arbAngle() });
const twoDecimals = (v: number) => Math.abs(v * 100 - Math.round(v * 100)) < 1e-6;

describe('keyframeFromPose', () => {
  it('gives angles of the dragged rotation, within ±720°, to 0.01°', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbKey, (q, near) => {
        const { key: k } = keyframeFromPose(q, near);
        expect(poseError(q, k)).toBeLessThan(ROUNDING);
        for (const v of [k.alpha, k.beta, k.gamma]) {
          expect(Math.abs(v)).toBeLessThanOrEqual(KEY_ANGLE_LIMIT);
          expect(twoDecimals(v)).toBe(true);
        }
      }),
    );
  });

  it('gives back the previous angles for the pose they make (a press without a move changes nothing)', () => {
    // away from the lock (β within 1° of ±90° + 180°·n the angles are ill-conditioned)
    const awayFromLock = arbKey.filter((k) => Math.abs(Math.cos(rad(k.beta))) > Math.sin(rad(1)));
    fc.assert(
      fc.property(awayFromLock, (near) => {
        const q = mul(
          fromAxisAngle(vec3(1, 0, 0), rad(near.gamma)),
          mul(fromAxisAngle(vec3(0, 1, 0), rad(near.beta)), fromAxisAngle(vec3(0, 0, 1), rad(near.alpha))),
        );
        const { key, locked } = keyframeFromPose(q, near);
        expect(key).toEqual(near);
        expect(locked).toBe(false);
      }),
    );
  });

  it('at gimbal lock keeps γ, puts the rest into α, and the fields still make the same pose', () => {
    const arbLock = fc.record({
      alpha: arbAngle(180),
      beta: fc.constantFrom(90, -90),
      gamma: arbAngle(180),
    });
    fc.assert(
      fc.property(arbLock, arbKey, (pose, near) => {
        const q = mul(
          fromAxisAngle(vec3(1, 0, 0), rad(pose.gamma)),
          mul(fromAxisAngle(vec3(0, 1, 0), rad(pose.beta)), fromAxisAngle(vec3(0, 0, 1), rad(pose.alpha))),
        );
        const { key: k, locked } = keyframeFromPose(q, near);
        expect(locked).toBe(true);
        expect(Math.abs(Math.cos(rad(k.beta)))).toBeLessThan(1e-9);
        expect(k.gamma).toBe(near.gamma);
        expect(poseError(q, k)).toBeLessThan(ROUNDING);
      }),
    );
  });

  it('at gimbal lock gives back a keyframe typed with β = 90°', () => {
    const near = { alpha: 30, beta: 90, gamma: 50 };
    const q = mul(
      fromAxisAngle(vec3(1, 0, 0), rad(50)),
      mul(fromAxisAngle(vec3(0, 1, 0), rad(90)), fromAxisAngle(vec3(0, 0, 1), rad(30))),
    );
    expect(keyframeFromPose(q, near)).toEqual({ key: near, locked: true });
    // the same pose from γ = 0: α takes α + γ (β = 90°: M = Ry(90°)·Rz(α + γ))
    expect(keyframeFromPose(q, { alpha: 0, beta: 90, gamma: 0 })).toEqual({
      key: { alpha: 80, beta: 90, gamma: 0 },
      locked: true,
    });
  });

  it('follows the other branch (β beyond 90°) when the previous angles are on it', () => {
    const near = { alpha: 10, beta: 120, gamma: -20 };
    const q = mul(
      fromAxisAngle(vec3(1, 0, 0), rad(-20)),
      mul(fromAxisAngle(vec3(0, 1, 0), rad(120)), fromAxisAngle(vec3(0, 0, 1), rad(10))),
    );
    const { key: k } = keyframeFromPose(q, near);
    expect([k.alpha, k.beta, k.gamma]).toEqual([10, 120, -20]);
    // from angles near the engine's own (β ∈ [−90°, 90°]) the other branch: α and γ half a turn away
    const { key: other } = keyframeFromPose(q, { alpha: -150, beta: 50, gamma: 150 });
    expect([other.alpha, other.beta, other.gamma]).toEqual([-170, 60, 160]);
  });
});

describe('nearestTurn', () => {
  it('shifts by whole turns towards the previous angle, never beyond ±720°', () => {
    expect(nearestTurn(-179, 179)).toBe(181);
    expect(nearestTurn(170, 719)).toBe(530); // 890 would be nearer, but beyond the limit
    expect(nearestTurn(-170, -719)).toBe(-530);
    expect(nearestTurn(45, 0)).toBe(45);
  });
});

describe('poseFollower', () => {
  const qOf = (k: EulerDegrees) =>
    mul(
      fromAxisAngle(vec3(1, 0, 0), rad(k.gamma)),
      mul(fromAxisAngle(vec3(0, 1, 0), rad(k.beta)), fromAxisAngle(vec3(0, 0, 1), rad(k.alpha))),
    );
  /** A follower over one keyframe, as the view wires it. */
  const follow = (start: EulerDegrees) => {
    let key: EulerDegrees | null = start;
    let ends = 0;
    const follower = poseFollower(
      () => key,
      (next) => void (key = next),
      () => void ends++,
    );
    return { follower, key: () => key!, ends: () => ends };
  };

  it('at gimbal lock, a drag away and back gives the typed angles back, not another split', () => {
    const start = { alpha: 30, beta: 90, gamma: 50 };
    const f = follow(start);
    f.follower.turn(qOf({ alpha: 10, beta: 60, gamma: 80 })); // away from the lock
    expect(f.key()).toEqual({ alpha: 10, beta: 60, gamma: 80 });
    f.follower.turn(qOf(start)); // and back: α + γ = 80 with γ kept would give (0, 90, 80)
    expect(f.key()).toEqual(start);
    f.follower.end();
    expect(f.ends()).toBe(1);
  });

  it('each move keeps to the previous move’s angles; after the end the next drag starts afresh', () => {
    const f = follow({ alpha: 170, beta: 0, gamma: 0 });
    f.follower.turn(qOf({ alpha: 185, beta: 0, gamma: 0 }));
    expect(f.key().alpha).toBe(185); // not −175
    f.follower.turn(qOf({ alpha: 200, beta: 0, gamma: 0 }));
    expect(f.key().alpha).toBe(200);
    f.follower.end();
    // a new drag's start is 200°: turning to it again changes nothing
    f.follower.turn(qOf({ alpha: 200, beta: 0, gamma: 0 }));
    expect(f.key()).toEqual({ alpha: 200, beta: 0, gamma: 0 });
  });

  it('does nothing while no keyframe is posed', () => {
    let set = 0;
    const follower = poseFollower(
      () => null,
      () => void set++,
      () => {},
    );
    follower.turn(qOf({ alpha: 1, beta: 2, gamma: 3 }));
    expect(set).toBe(0);
  });
});
