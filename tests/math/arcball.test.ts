// Shoemake's arcball: every drag is a unit quaternion, dragging back undoes it, the turn depends on
// the end points only, and a drag along a great circle by φ turns about that circle's normal by 2φ.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY,
  arcballPoint,
  arcballRotation,
  conj,
  cross,
  frameTurnToWorld,
  mul,
  quat,
  rotateVector,
  vec3,
} from '../../src/math';
import { arbUnitQuat, arbUnitVec3, expectClose, expectQuatClose, expectVec3Close } from './helpers';

/** A pointer position in ball radii, inside and well outside the ball. */
const arbScreen = () =>
  fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }));
const arbBallPoint = () => arbScreen().map(([x, y]) => arcballPoint(x, y));

describe('arcballPoint', () => {
  it('lies on the unit sphere, in front of it or on its rim', () => {
    fc.assert(
      fc.property(arbScreen(), ([x, y]) => {
        const p = arcballPoint(x, y);
        expectClose(Math.hypot(p.x, p.y, p.z), 1, 1e-12);
        expect(p.z).toBeGreaterThanOrEqual(0);
      }),
    );
  });

  it('keeps the pointer position inside the outline; the centre is the front pole', () => {
    expectVec3Close(arcballPoint(0, 0), vec3(0, 0, 1));
    expectVec3Close(arcballPoint(0.6, 0), vec3(0.6, 0, 0.8), 1e-15);
    // outside: (3, 4) is 5 radii out, its rim point is (0.6, 0.8, 0)
    expectVec3Close(arcballPoint(3, 4), vec3(0.6, 0.8, 0), 1e-15);
  });
});

describe('arcballRotation', () => {
  it('is a unit quaternion for any two ball points', () => {
    fc.assert(
      fc.property(arbBallPoint(), arbBallPoint(), (p0, p1) => {
        const q = arcballRotation(p0, p1);
        expectClose(Math.hypot(q.s, q.x, q.y, q.z), 1, 1e-12);
      }),
    );
  });

  it('dragging back to the start returns to the start', () => {
    fc.assert(
      fc.property(arbBallPoint(), arbBallPoint(), (p0, p1) => {
        expectQuatClose(arcballRotation(p0, p0), IDENTITY, 1e-12);
        expectQuatClose(mul(arcballRotation(p1, p0), arcballRotation(p0, p1)), IDENTITY, 1e-12);
      }),
    );
  });

  it('depends on the end points only: p0→p1 then p1→p2 is p0→p2', () => {
    fc.assert(
      fc.property(arbBallPoint(), arbBallPoint(), arbBallPoint(), (p0, p1, p2) => {
        const composed = mul(arcballRotation(p1, p2), arcballRotation(p0, p1));
        expectQuatClose(composed, arcballRotation(p0, p2), 1e-12);
      }),
    );
  });

  it('a drag by φ along a great circle turns about its normal by 2φ', () => {
    const arbCircle = fc
      .tuple(arbUnitVec3(), arbUnitVec3())
      .filter(([a, b]) => Math.hypot(cross(a, b).x, cross(a, b).y, cross(a, b).z) > 0.1);
    fc.assert(
      fc.property(arbCircle, fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true }), ([a, b], phi) => {
        // n: the circle's unit normal, u and w = n×u an orthonormal pair in its plane
        const c = cross(a, b);
        const len = Math.hypot(c.x, c.y, c.z);
        const n = vec3(c.x / len, c.y / len, c.z / len);
        const u = a;
        const w = cross(n, u);
        const along = (angle: number) =>
          vec3(
            Math.cos(angle) * u.x + Math.sin(angle) * w.x,
            Math.cos(angle) * u.y + Math.sin(angle) * w.y,
            Math.cos(angle) * u.z + Math.sin(angle) * w.z,
          );
        const q = arcballRotation(u, along(phi));
        // the turn by 2φ about n written out: [cos φ, sin φ·n]
        expectQuatClose(
          q,
          quat(Math.cos(phi), Math.sin(phi) * n.x, Math.sin(phi) * n.y, Math.sin(phi) * n.z),
          1e-12,
        );
        // and it carries the start point 2φ along the circle
        expectVec3Close(rotateVector(q, u), along(2 * phi), 1e-9);
      }),
    );
  });
});

describe('frameTurnToWorld', () => {
  it('is the turn conjugated by the frame’s orientation: c·q·c*', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), (c, q) => {
        const frame = {
          right: rotateVector(c, vec3(1, 0, 0)),
          up: rotateVector(c, vec3(0, 1, 0)),
          back: rotateVector(c, vec3(0, 0, 1)),
        };
        expectQuatClose(frameTurnToWorld(q, frame), mul(mul(c, q), conj(c)), 1e-9);
      }),
    );
  });
});
