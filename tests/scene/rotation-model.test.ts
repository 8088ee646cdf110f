import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cross, dotVec3, lengthVec3, normalizeVec3, quat, subVec3, vec3 } from '../../src/math';
import type { Vec3 } from '../../src/math';
import { arcPoints, axisAngleNear, rotationModel, turnAt, turnAtTo } from '../../src/scene/rotation-model';

const close = (a: number, b: number, eps = 1e-9) => Math.abs(a - b) <= eps * Math.max(1, Math.abs(a));
const expectVecClose = (a: Vec3, b: Vec3, eps = 1e-9) =>
  expect(
    close(a.x, b.x, eps) && close(a.y, b.y, eps) && close(a.z, b.z, eps),
    `${JSON.stringify(a)} ≉ ${JSON.stringify(b)}`,
  ).toBe(true);

describe('rotation model', () => {
  it("reproduces the paper's §3.3 example: P(0, 2, 6) 60° clockwise about z gives (√3, 1, 6)", () => {
    const m = rotationModel(vec3(0, 0, -1), 60, vec3(0, 2, 6));
    // by hand: q = [cos 30°, sin 30°·(0, 0, −1)] = [√3/2, (0, 0, −1/2)]
    expect(close(m.q.s, Math.sqrt(3) / 2)).toBe(true);
    expect(close(m.q.z, -0.5)).toBe(true);
    // by hand: (0, 2) turned by −60° in the xy plane is (2·sin 60°, 2·cos 60°) = (√3, 1); z stays 6
    expectVecClose(m.image, vec3(Math.sqrt(3), 1, 6));
    expectVecClose(m.centre, vec3(0, 0, 6));
    expect(close(m.radius, 2)).toBe(true);
  });

  it('the arc runs from p to its image on the circle about the axis, in equal steps', () => {
    const m = rotationModel(vec3(0, 0, -1), 60, vec3(0, 2, 6));
    const arc = arcPoints(m, 12);
    expect(arc).toHaveLength(13);
    expectVecClose(arc[0]!, m.point);
    expectVecClose(arc[12]!, vec3(Math.sqrt(3), 1, 6));
    // each step is a chord of 5° on a circle of radius 2: 2·2·sin(2.5°)
    for (let i = 1; i < arc.length; i++) {
      expect(close(lengthVec3(subVec3(arc[i]!, arc[i - 1]!)), 4 * Math.sin((2.5 * Math.PI) / 180))).toBe(
        true,
      );
      expect(close(arc[i]!.z, 6)).toBe(true);
    }
  });

  it('every arc point keeps its distance from the axis and its height along it (property)', () => {
    const v = fc.tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
    );
    fc.assert(
      fc.property(
        v,
        v,
        fc.double({ min: -720, max: 720, noNaN: true }),
        ([ax, ay, az], [px, py, pz], angle) => {
          fc.pre(Math.hypot(ax, ay, az) > 1e-3);
          const m = rotationModel(vec3(ax, ay, az), angle, vec3(px, py, pz));
          const n = normalizeVec3(vec3(ax, ay, az));
          const p = vec3(px, py, pz);
          // distance from the line through 0 along n̂ is |p × n̂|; height is p·n̂
          const radius = lengthVec3(cross(p, n));
          const height = dotVec3(p, n);
          for (const a of arcPoints(m, 8)) {
            expect(Math.abs(lengthVec3(cross(a, n)) - radius)).toBeLessThan(1e-9 * (1 + radius));
            expect(Math.abs(dotVec3(a, n) - height)).toBeLessThan(1e-9 * (1 + Math.abs(height) + radius));
          }
        },
      ),
    );
  });

  it('turns beyond 180° go the long way: half of 270° about z is 135°', () => {
    const m = rotationModel(vec3(0, 0, 1), 270, vec3(1, 0, 0));
    const half = arcPoints(m, 2)[1]!;
    expectVecClose(half, vec3(Math.cos((135 * Math.PI) / 180), Math.sin((135 * Math.PI) / 180), 0));
    // and turnAt(1) is still the full turn q (up to sign)
    const q = turnAt(m, 1);
    expect(Math.abs(Math.abs(q.s) - Math.abs(m.q.s))).toBeLessThan(1e-12);
  });

  it('turnAtTo writes the turn by t·θ, [cos(tθ/2), sin(tθ/2)·n̂], into its out, for any angle', () => {
    const out = quat(7, -3, 5, 11); // stale contents must not leak into the result
    fc.assert(
      fc.property(
        fc
          .tuple(
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: -1, max: 1, noNaN: true }),
          )
          .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1),
        fc.double({ min: -360, max: 360, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        ([x, y, z], angleDeg, t) => {
          const m = rotationModel(vec3(x, y, z), angleDeg, vec3(1, 2, 3));
          const half = (t * angleDeg * Math.PI) / 360;
          const len = Math.hypot(x, y, z);
          const k = Math.sin(half) / len;
          const written = turnAtTo(out, m, t);
          expect(written).toBe(out);
          const expected = [Math.cos(half), x * k, y * k, z * k];
          const got = [out.s, out.x, out.y, out.z];
          got.forEach((c, i) => expect(Math.abs(c - expected[i]!)).toBeLessThan(1e-9));
          // and the immutable turnAt is the same quaternion
          const q = turnAt(m, t);
          expect([q.s, q.x, q.y, q.z]).toEqual(got);
        },
      ),
    );
  });
});

describe('axisAngleNear (the fields after a drag)', () => {
  const unitQuat = fc
    .tuple(
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
    )
    .filter(([s, x, y, z]) => Math.hypot(s, x, y, z) > 0.1 && Math.hypot(x, y, z) > 1e-6)
    .map(([s, x, y, z]) => {
      const n = Math.hypot(s, x, y, z);
      return quat(s / n, x / n, y / n, z / n);
    });
  const direction = fc
    .tuple(
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
    )
    .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
    .map(([x, y, z]) => normalizeVec3(vec3(x, y, z)));

  it('gives back exactly q (not −q), with the axis on the side of the previous one', () => {
    fc.assert(
      fc.property(unitQuat, direction, (q, previous) => {
        const { axis, angleDeg } = axisAngleNear(q, previous);
        expect(dotVec3(axis, previous)).toBeGreaterThanOrEqual(0);
        expect(Math.abs(angleDeg)).toBeLessThanOrEqual(360);
        // by hand: [cos(θ/2), sin(θ/2)·n̂]
        const half = (angleDeg * Math.PI) / 360;
        expect(close(Math.cos(half), q.s, 1e-9)).toBe(true);
        expectVecClose(
          vec3(Math.sin(half) * axis.x, Math.sin(half) * axis.y, Math.sin(half) * axis.z),
          vec3(q.x, q.y, q.z),
        );
      }),
    );
  });

  it('keeps the previous axis for the identity and for −1 (0° and 360°)', () => {
    const previous = normalizeVec3(vec3(1, 2, 2));
    expect(axisAngleNear(quat(1, 0, 0, 0), previous)).toEqual({ axis: previous, angleDeg: 0 });
    expect(axisAngleNear(quat(-1, 0, 0, 0), previous)).toEqual({ axis: previous, angleDeg: 360 });
  });

  it('−60° about −z stays −60° about −z (no flip to 60° about +z)', () => {
    const m = rotationModel(vec3(0, 0, -1), -60, vec3(0, 2, 6));
    const { axis, angleDeg } = axisAngleNear(m.q, vec3(0, 0, -1));
    expectVecClose(axis, vec3(0, 0, -1));
    expect(close(angleDeg, -60)).toBe(true);
  });
});
