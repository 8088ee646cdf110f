import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  TAIT_BRYAN_SEQUENCES,
  fromAxisAngle,
  quat,
  rotateVector,
  slerp,
  DEFAULT_SINGULARITY_TOLERANCE,
  toEuler,
  toMat4,
  vec3,
} from '../../src/math';
import type { FromMatrixResult, Quat } from '../../src/math';
import {
  fromThreeEuler,
  fromThreeMatrix4,
  fromThreeQuaternion,
  fromThreeVector3,
  toThreeEuler,
  toThreeMatrix4,
  toThreeQuaternion,
  toThreeVector3,
} from '../../src/scene/three-adapter';
import {
  arbAngle,
  arbUnitQuat,
  arbVec3,
  expectMatClose,
  expectQuatClose,
  expectSameRotation,
  expectVec3Close,
} from '../math/helpers';

const three = (q: Quat) => new Quaternion(q.x, q.y, q.z, q.s);
/** |a − b| modulo 2π, in [0, π] (π and −π are the same angle). */
const angleDistance = (a: number, b: number) => {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
};
const quatOf = (r: FromMatrixResult) => {
  if (!r.ok) throw new Error(r.reason);
  return r.quat;
};

describe('quaternions and vectors', () => {
  it('maps [s, (x, y, z)] to three’s (x, y, z, w = s) and back', () => {
    const t = toThreeQuaternion(quat(1, 2, 3, 4));
    expect([t.x, t.y, t.z, t.w]).toEqual([2, 3, 4, 1]);
    expect(fromThreeQuaternion(new Quaternion(2, 3, 4, 1))).toEqual(quat(1, 2, 3, 4));
  });

  it('writes into a given target and round-trips', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbVec3(), (q, v) => {
        const target = new Quaternion();
        expect(toThreeQuaternion(q, target)).toBe(target);
        expect(fromThreeQuaternion(target)).toEqual(q);
        const vt = new Vector3();
        expect(toThreeVector3(v, vt)).toBe(vt);
        expect(fromThreeVector3(vt)).toEqual(v);
      }),
    );
  });

  it('rotates vectors like three’s Vector3.applyQuaternion', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbVec3(), (q, v) => {
        const t = new Vector3(v.x, v.y, v.z).applyQuaternion(three(q));
        expectVec3Close(rotateVector(q, v), vec3(t.x, t.y, t.z), 1e-12);
      }),
    );
  });
});

describe('matrices', () => {
  it('toThreeMatrix4 equals three’s makeRotationFromQuaternion', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const ours = toThreeMatrix4(q);
        const theirs = new Matrix4().makeRotationFromQuaternion(three(q));
        expectMatClose(ours.elements, theirs.elements, 1e-14);
        // and three's column-major elements are our row-major Mat4 transposed
        const m = toMat4(q);
        for (let r = 0; r < 4; r++)
          for (let c = 0; c < 4; c++) expect(ours.elements[4 * c + r]).toBe(m[4 * r + c]);
      }),
    );
  });

  it('fromThreeMatrix4 of three’s rotation matrix is the same rotation (and agrees with setFromRotationMatrix)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const m = new Matrix4().makeRotationFromQuaternion(three(q));
        const ours = quatOf(fromThreeMatrix4(m));
        expectSameRotation(ours, q, 1e-12);
        expectSameRotation(ours, fromThreeQuaternion(new Quaternion().setFromRotationMatrix(m)), 1e-12);
      }),
    );
  });

  it('ignores the translation, reports scale and reflections', () => {
    const q = fromAxisAngle(vec3(1, 1, 0), 1);
    const moved = new Matrix4().compose(new Vector3(4, 5, 6), three(q), new Vector3(1, 1, 1));
    expectSameRotation(quatOf(fromThreeMatrix4(moved)), q, 1e-12);
    const scaled = new Matrix4().compose(new Vector3(), three(q), new Vector3(2, 2, 2));
    expect(fromThreeMatrix4(scaled)).toMatchObject({ ok: false, reason: 'not-orthonormal' });
    expect(fromThreeMatrix4(new Matrix4().makeScale(1, 1, -1))).toMatchObject({
      ok: false,
      reason: 'reflection',
      det: -1,
    });
    expect(
      fromThreeMatrix4(new Matrix4().set(1, 1e-8, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 1e-10).ok,
    ).toBe(false);
  });
});

describe.each(TAIT_BRYAN_SEQUENCES)('three.js Euler order %s (intrinsic)', (order) => {
  it('fromThreeEuler equals three’s Quaternion.setFromEuler', () => {
    fc.assert(
      fc.property(arbAngle(), arbAngle(), arbAngle(), (x, y, z) => {
        const e = new Euler(x, y, z, order);
        expectQuatClose(fromThreeEuler(e), fromThreeQuaternion(new Quaternion().setFromEuler(e)), 1e-14);
      }),
    );
  });

  it('toThreeEuler agrees with three’s Euler.setFromQuaternion away from gimbal lock, and is the same rotation always', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const ours = toThreeEuler(q, order);
        expect(ours.order).toBe(order);
        const euler = toEuler(q, order);
        // Within DEFAULT_SINGULARITY_TOLERANCE of gimbal lock the middle angle is snapped to ±90°
        // (deterministic result, flagged singular), which moves the rotation by less than that tolerance.
        const eps = euler.singular ? DEFAULT_SINGULARITY_TOLERANCE : 1e-9;
        expectSameRotation(fromThreeQuaternion(new Quaternion().setFromEuler(ours)), q, eps);
        const middle = euler.angles[1];
        if (Math.abs(Math.cos(middle)) > 1e-3) {
          const theirs = new Euler().setFromQuaternion(three(q), order);
          for (const axis of ['x', 'y', 'z'] as const)
            expect(angleDistance(ours[axis], theirs[axis])).toBeLessThan(1e-9);
        }
      }),
    );
  });

  it('snaps a rotation 1e-9 from gimbal lock to the lock, moving it by less than the tolerance', () => {
    // Found by fast-check: 180° about (1, 0, 1)/√2, perturbed by 1e-9, locks ZYX and XYZ.
    const q = quat(0, 0.7071067816865475, 0, 0.7071067806865474);
    const back = fromThreeQuaternion(new Quaternion().setFromEuler(toThreeEuler(q, order)));
    expectSameRotation(back, q, toEuler(q, order).singular ? DEFAULT_SINGULARITY_TOLERANCE : 1e-12);
  });

  it('round trip Euler → Quat → Euler through the adapters away from gimbal lock', () => {
    fc.assert(
      fc.property(arbAngle(), fc.double({ min: -1.5, max: 1.5, noNaN: true }), arbAngle(), (a1, a2, a3) => {
        const angles: Record<string, number> = { [order[0]!]: a1, [order[1]!]: a2, [order[2]!]: a3 };
        const e = new Euler(angles.X, angles.Y, angles.Z, order);
        const back = toThreeEuler(fromThreeEuler(e), order);
        for (const axis of ['x', 'y', 'z'] as const)
          expect(angleDistance(back[axis], e[axis])).toBeLessThan(1e-9);
      }),
    );
  });
});

describe('slerp', () => {
  it('equals three’s Quaternion.slerpQuaternions (both take the shorter path)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const theirs = new Quaternion().slerpQuaternions(three(a), three(b), t);
        expectQuatClose(slerp(a, b, t), fromThreeQuaternion(theirs), 1e-9);
      }),
    );
  });
});
