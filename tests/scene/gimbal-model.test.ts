import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { IDENTITY, fromAxisAngle, rotateVector, vec3 } from '../../src/math';
import type { Quat, Vec3 } from '../../src/math';
import { gimbalModel, turnQuaternion } from '../../src/scene/gimbal-model';

const rad = (d: number) => (d * Math.PI) / 180;
type M3 = number[][];
// The paper's elementary matrices (§3.4), written out here independently of src/math.
const Rx = (a: number): M3 => [
  [1, 0, 0],
  [0, Math.cos(a), -Math.sin(a)],
  [0, Math.sin(a), Math.cos(a)],
];
const Ry = (a: number): M3 => [
  [Math.cos(a), 0, Math.sin(a)],
  [0, 1, 0],
  [-Math.sin(a), 0, Math.cos(a)],
];
const Rz = (a: number): M3 => [
  [Math.cos(a), -Math.sin(a), 0],
  [Math.sin(a), Math.cos(a), 0],
  [0, 0, 1],
];
const mm = (a: M3, b: M3): M3 =>
  a.map((row) => [0, 1, 2].map((c) => row[0]! * b[0]![c]! + row[1]! * b[1]![c]! + row[2]! * b[2]![c]!));
const mv = (m: M3, v: Vec3): Vec3 => {
  const [x, y, z] = m.map((r) => r[0]! * v.x + r[1]! * v.y + r[2]! * v.z) as [number, number, number];
  return vec3(x, y, z);
};
const near = (a: Vec3, b: Vec3, eps = 1e-9) =>
  Math.abs(a.x - b.x) < eps && Math.abs(a.y - b.y) < eps && Math.abs(a.z - b.z) < eps;
const sameTurn = (p: Quat, q: Quat) =>
  [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)].every((v) => near(rotateVector(p, v), rotateVector(q, v)));
const deg = fc.double({ min: -180, max: 180, noNaN: true });

describe('gimbal model', () => {
  it('the innermost ring carries M = Rx(γ)·Ry(β)·Rz(α), the rings Rx(γ) and Rx(γ)·Ry(β)', () => {
    fc.assert(
      fc.property(deg, fc.double({ min: -90, max: 90, noNaN: true }), deg, (a, b, g) => {
        const m = gimbalModel(a, b, g);
        const M = mm(mm(Rx(rad(g)), Ry(rad(b))), Rz(rad(a)));
        const middle = mm(Rx(rad(g)), Ry(rad(b)));
        for (const v of [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)]) {
          expect(near(rotateVector(m.inner, v), mv(M, v))).toBe(true);
          expect(near(rotateVector(m.middle, v), mv(middle, v))).toBe(true);
          expect(near(rotateVector(m.outer, v), mv(Rx(rad(g)), v))).toBe(true);
        }
      }),
    );
  });

  it('the α and γ axes meet at |sin β|, so they align exactly at β = ±90°', () => {
    fc.assert(
      fc.property(deg, fc.double({ min: -90, max: 90, noNaN: true }), deg, (a, b, g) => {
        expect(Math.abs(gimbalModel(a, b, g).alignment - Math.abs(Math.sin(rad(b))))).toBeLessThan(1e-12);
      }),
    );
    const locked = gimbalModel(25, 90, -40);
    expect(locked.state).toBe('locked');
    expect(near(locked.axisAlpha, vec3(1, 0, 0))).toBe(true);
    expect(near(locked.axisGamma, vec3(1, 0, 0))).toBe(true);
    expect(gimbalModel(10, -90, 70).state).toBe('locked');
    expect(gimbalModel(0, 80, 0).state).toBe('near-lock');
    expect(gimbalModel(0, 89, 0).state).toBe('near-lock');
    expect(gimbalModel(0, 20, 0).state).toBe('free');
  });

  it('in the lock, α and γ do the same thing: at β = 90° only α + γ matters, at β = −90° only γ − α', () => {
    const base = gimbalModel(30, 90, 20).inner;
    expect(sameTurn(gimbalModel(30 + 25, 90, 20 - 25).inner, base)).toBe(true);
    expect(sameTurn(gimbalModel(30 + 25, -90, 20 + 25).inner, gimbalModel(30, -90, 20).inner)).toBe(true);
    // away from the lock the same trade changes the orientation
    expect(sameTurn(gimbalModel(30 + 25, 60, 20 - 25).inner, gimbalModel(30, 60, 20).inner)).toBe(false);
  });

  it('a quaternion turns about world or object axes in any orientation', () => {
    const q = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2); // object x axis now points along world y
    const world = turnQuaternion(q, vec3(1, 0, 0), 90, 'world'); // world x turn takes y to z
    expect(near(rotateVector(world, vec3(1, 0, 0)), vec3(0, 0, 1))).toBe(true);
    const object = turnQuaternion(q, vec3(1, 0, 0), 90, 'object'); // about its own x: x stays
    expect(near(rotateVector(object, vec3(1, 0, 0)), vec3(0, 1, 0))).toBe(true);
    // at gimbal lock the quaternion still turns about the world z axis, which no slider reaches
    const lockedQ = gimbalModel(0, 90, 0).inner;
    const turned = turnQuaternion(lockedQ, vec3(0, 0, 1), 10, 'world');
    expect(sameTurn(turned, lockedQ)).toBe(false);
    expect(Math.abs(Math.hypot(turned.s, turned.x, turned.y, turned.z) - 1)).toBeLessThan(1e-15);
    expect(sameTurn(turnQuaternion(IDENTITY, vec3(0, 1, 0), 360, 'world'), IDENTITY)).toBe(true);
  });
});
