import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_AXIS,
  degToRad,
  fromAxisAngle,
  fromPolar,
  quat,
  radToDeg,
  toAxisAngle,
  toPolar,
  vec3,
} from '../../src/math';
import { arbNonZeroQuat, arbUnitVec3, expectClose, expectQuatClose, expectVec3Close } from './helpers';

const H = Math.SQRT1_2;
const S3 = Math.sqrt(3);

describe('degrees and radians', () => {
  it.each([
    [180, Math.PI],
    [90, Math.PI / 2],
    [60, Math.PI / 3],
    [30, Math.PI / 6],
    [-45, -Math.PI / 4],
    [0, 0],
  ])('%d° = %f rad', (deg, rad) => {
    expectClose(degToRad(deg), rad, 1e-15);
    expectClose(radToDeg(rad), deg, 1e-13);
  });
});

describe('polar form q = |q|(cos θ + n̂ sin θ) (§3.1, corrected)', () => {
  it('[1, (1, 1, 1)]: |q| = 2, θ = atan2(√3, 1) = 60°, n̂ = (1, 1, 1)/√3', () => {
    const p = toPolar(quat(1, 1, 1, 1));
    expectClose(p.norm, 2, 1e-15);
    expectClose(p.angle, Math.PI / 3, 1e-15);
    expectVec3Close(p.axis, vec3(1 / S3, 1 / S3, 1 / S3), 1e-15);
    expectQuatClose(fromPolar(p.norm, p.angle, p.axis), quat(1, 1, 1, 1), 1e-15);
  });

  it('the paper’s printed form |q|(cos θ + i sin θ + j sin θ + k sin θ) does not give q back', () => {
    // with |q| = 2, θ = 60° it gives 2(1/2 + (i + j + k)·√3/2) = 1 + √3(i + j + k), not 1 + i + j + k
    const printed = quat(
      2 * Math.cos(Math.PI / 3),
      2 * Math.sin(Math.PI / 3),
      2 * Math.sin(Math.PI / 3),
      2 * Math.sin(Math.PI / 3),
    );
    expectQuatClose(printed, quat(1, S3, S3, S3), 1e-15);
  });

  it.each([
    ['pure k·2', quat(0, 0, 0, 2), 2, Math.PI / 2, vec3(0, 0, 1)],
    ['positive real 3', quat(3, 0, 0, 0), 3, 0, DEFAULT_AXIS],
    ['negative real −2', quat(-2, 0, 0, 0), 2, Math.PI, DEFAULT_AXIS],
    ['zero', quat(0, 0, 0, 0), 0, 0, DEFAULT_AXIS],
    ['[−1, (0, −1, 0)]: θ = 135°', quat(-1, 0, -1, 0), Math.SQRT2, (3 * Math.PI) / 4, vec3(0, -1, 0)],
  ] as const)('%s', (_name, q, norm, angle, axis) => {
    const p = toPolar(q);
    expectClose(p.norm, norm, 1e-15);
    expectClose(p.angle, angle, 1e-15);
    expectVec3Close(p.axis, axis, 1e-15);
  });

  it('subnormal vector parts still give a unit axis', () => {
    const p = toPolar(quat(1, 0, 5e-324, 5e-324));
    expectVec3Close(p.axis, vec3(0, H, H), 1e-15);
  });

  it('fromPolar(toPolar(q)) = q, θ ∈ [0, π], |n̂| = 1', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), (q) => {
        const p = toPolar(q);
        expect(p.angle >= 0 && p.angle <= Math.PI).toBe(true);
        expectClose(Math.hypot(p.axis.x, p.axis.y, p.axis.z), 1, 1e-15);
        expectQuatClose(fromPolar(p.norm, p.angle, p.axis), q, 1e-12);
      }),
    );
  });

  it('a zero axis is an error', () => {
    expect(() => fromPolar(1, 1, vec3(0, 0, 0))).toThrow(/zero vector/);
    expect(() => fromAxisAngle(vec3(0, 0, 0), 1)).toThrow(/zero vector/);
  });
});

describe('axis–angle', () => {
  it.each([
    ['90° about z', vec3(0, 0, 1), Math.PI / 2, quat(H, 0, 0, H)],
    ['60° about −z (paper §3.3)', vec3(0, 0, -1), Math.PI / 3, quat(S3 / 2, 0, 0, -0.5)],
    ['180° about x', vec3(1, 0, 0), Math.PI, quat(0, 1, 0, 0)],
    ['360° about y is −1 (same rotation as the identity)', vec3(0, 1, 0), 2 * Math.PI, quat(-1, 0, 0, 0)],
    ['an unnormalized axis (0, 3, 4): 90°', vec3(0, 3, 4), Math.PI / 2, quat(H, 0, 0.6 * H, 0.8 * H)],
  ] as const)('fromAxisAngle: %s', (_name, axis, angle, expected) => {
    expectQuatClose(fromAxisAngle(axis, angle), expected, 1e-15);
  });

  it('toAxisAngle of the identity is angle 0 about the default axis', () => {
    expect(toAxisAngle(quat(1, 0, 0, 0))).toEqual({ axis: DEFAULT_AXIS, angle: 0 });
  });

  it('round trip for angles in (0, 2π); negative angles come back as |θ| about −n̂', () => {
    fc.assert(
      fc.property(
        arbUnitVec3(),
        fc.double({ min: 1e-6, max: 2 * Math.PI - 1e-6, noNaN: true }),
        (n, theta) => {
          const aa = toAxisAngle(fromAxisAngle(n, theta));
          expectClose(aa.angle, theta, 1e-12);
          expectVec3Close(aa.axis, n, 1e-9);
          const neg = toAxisAngle(fromAxisAngle(n, -theta));
          expectClose(neg.angle, theta, 1e-12);
          expectVec3Close(neg.axis, vec3(-n.x, -n.y, -n.z), 1e-9);
        },
      ),
    );
  });

  it('toAxisAngle normalizes q first', () => {
    const aa = toAxisAngle(quat(2 * H, 0, 0, 2 * H));
    expectClose(aa.angle, Math.PI / 2, 1e-15);
    expectVec3Close(aa.axis, vec3(0, 0, 1), 1e-15);
  });
});
