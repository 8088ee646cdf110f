import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  conj,
  degToRad,
  fromAxisAngle,
  fromUnitVectors,
  lengthVec3,
  mul,
  quat,
  rotateVector,
  rotateVectorFast,
  scale,
  vec3,
} from '../../src/math';
import type { Vec3 } from '../../src/math';
import {
  arbComponent,
  arbNonZeroQuat,
  arbUnitQuat,
  arbUnitVec3,
  arbVec3,
  expectClose,
  expectQuatClose,
  expectVec3Close,
} from './helpers';

const SQRT3 = Math.sqrt(3);

describe('§3.3: P(0, 2, 6) turned 60° clockwise (axis (0, 0, −1)) about z', () => {
  // By hand: a clockwise turn by 60° is the counter-clockwise turn by −60°:
  // x' = x·cos(−60°) − y·sin(−60°) = 0 + 2·√3/2 = √3, y' = x·sin(−60°) + y·cos(−60°) = 0 + 2·1/2 = 1, z' = 6.
  const q = fromAxisAngle(vec3(0, 0, -1), degToRad(60));
  const p = vec3(0, 2, 6);

  it('q = [cos 30°, (0, 0, −sin 30°)] = √3/2 − 0.5k (the paper writes the axis without sin 30° once, then −0,5k)', () => {
    expectQuatClose(q, quat(SQRT3 / 2, 0, 0, -0.5), 1e-15);
  });

  it('first Hamilton product q·p = (√3/2 − ½k)(2j + 6k) = 3 + i + √3 j + 3√3 k', () => {
    expectQuatClose(mul(q, quat(0, p.x, p.y, p.z)), quat(3, 1, SQRT3, 3 * SQRT3), 1e-15);
  });

  it('q·p·q* = [0, (√3, 1, 6)], the paper’s (1,73; 1; 6) rounded', () => {
    const full = mul(mul(q, quat(0, p.x, p.y, p.z)), conj(q));
    expectQuatClose(full, quat(0, SQRT3, 1, 6), 1e-15);
    const r = rotateVector(q, p);
    expectVec3Close(r, vec3(SQRT3, 1, 6), 1e-15);
    expectVec3Close(rotateVectorFast(q, p), vec3(SQRT3, 1, 6), 1e-15);
    // the paper's printed result agrees to its two decimals
    expect(Math.abs(r.x - 1.73)).toBeLessThan(0.005);
    expect(Math.abs(r.y - 1)).toBeLessThan(0.005);
    expect(Math.abs(r.z - 6)).toBeLessThan(0.005);
  });

  it('the paper’s checks: z unchanged and |p| = √40 (= √(1,73² + 1² + 6²), the paper omits the squares)', () => {
    const r = rotateVector(q, p);
    expect(r.z).toBeCloseTo(6, 14);
    expectClose(lengthVec3(r), Math.sqrt(40), 1e-15);
    expect(Math.abs(Math.sqrt(1.73 + 1 + 6) - Math.sqrt(40))).toBeGreaterThan(3); // what the paper prints is not √40
  });
});

describe('rotations of basis vectors (hand-computed)', () => {
  const cases: [string, Vec3, number, Vec3, Vec3][] = [
    ['90° about z: x → y', vec3(0, 0, 1), Math.PI / 2, vec3(1, 0, 0), vec3(0, 1, 0)],
    ['90° about x: y → z', vec3(1, 0, 0), Math.PI / 2, vec3(0, 1, 0), vec3(0, 0, 1)],
    ['90° about y: z → x', vec3(0, 1, 0), Math.PI / 2, vec3(0, 0, 1), vec3(1, 0, 0)],
    ['120° about (1,1,1): x → y', vec3(1, 1, 1), (2 * Math.PI) / 3, vec3(1, 0, 0), vec3(0, 1, 0)],
    ['180° about (1,1,0) (unnormalized axis): x → y', vec3(1, 1, 0), Math.PI, vec3(1, 0, 0), vec3(0, 1, 0)],
    ['−90° about z: (1, 2, 3) → (2, −1, 3)', vec3(0, 0, 1), -Math.PI / 2, vec3(1, 2, 3), vec3(2, -1, 3)],
  ];
  it.each(cases)('%s', (_name, axis, angle, v, expected) => {
    const q = fromAxisAngle(axis, angle);
    expectVec3Close(rotateVector(q, v), expected, 1e-15);
    expectVec3Close(rotateVectorFast(q, v), expected, 1e-15);
  });

  it('rotateVector of the zero quaternion throws', () => {
    expect(() => rotateVector(quat(0, 0, 0, 0), vec3(1, 0, 0))).toThrow(/zero quaternion/);
  });
});

describe('rotation properties (fast-check)', () => {
  it('rotateVector (q·p·q⁻¹) equals rotateVectorFast for unit q', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbVec3(), (q, v) => {
        expectVec3Close(rotateVectorFast(q, v), rotateVector(q, v), 1e-12);
      }),
    );
  });

  it('rotateVector equals the literal Hamilton products q·[0, v]·q⁻¹ for any non-zero q', () => {
    fc.assert(
      fc.property(arbNonZeroQuat(), arbVec3(), (q, v) => {
        const n2 = q.s * q.s + q.x * q.x + q.y * q.y + q.z * q.z;
        const full = mul(mul(q, quat(0, v.x, v.y, v.z)), scale(conj(q), 1 / n2));
        expect(Math.abs(full.s)).toBeLessThan(1e-9);
        expectVec3Close(rotateVector(q, v), vec3(full.x, full.y, full.z), 1e-10);
      }),
    );
  });

  it('a rotation keeps lengths and q and k·q turn the same way', () => {
    fc.assert(
      fc.property(
        arbNonZeroQuat(),
        arbVec3(),
        arbComponent(5).filter((k) => Math.abs(k) > 0.1),
        (q, v, k) => {
          const r = rotateVector(q, v);
          expectClose(lengthVec3(r), lengthVec3(v), 1e-12);
          expectVec3Close(rotateVector(scale(q, k), v), r, 1e-10);
        },
      ),
    );
  });

  it('composition: q₂·q₁ turns first by q₁, then by q₂ (§3.4)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), arbVec3(), (q1, q2, v) => {
        expectVec3Close(rotateVector(mul(q2, q1), v), rotateVector(q2, rotateVector(q1, v)), 1e-12);
      }),
    );
  });

  it('the axis is fixed and the angle between v⟂ and its image is the rotation angle', () => {
    fc.assert(
      fc.property(arbUnitVec3(), fc.double({ min: 0.01, max: 3.1, noNaN: true }), (n, angle) => {
        const q = fromAxisAngle(n, angle);
        expectVec3Close(rotateVector(q, n), n, 1e-12);
        // a vector ⟂ n: n × (any axis not parallel to n)
        const helper = Math.abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
        const w = vec3(
          n.y * helper.z - n.z * helper.y,
          n.z * helper.x - n.x * helper.z,
          n.x * helper.y - n.y * helper.x,
        );
        const r = rotateVector(q, w);
        const cos = (w.x * r.x + w.y * r.y + w.z * r.z) / (lengthVec3(w) * lengthVec3(r));
        expectClose(Math.acos(Math.max(-1, Math.min(1, cos))), angle, 1e-6);
      }),
    );
  });
});

describe('fromUnitVectors', () => {
  it('x → y is 90° about z', () => {
    expectQuatClose(
      fromUnitVectors(vec3(1, 0, 0), vec3(0, 1, 0)),
      quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2),
      1e-15,
    );
  });

  it('equal vectors give the identity', () => {
    expectQuatClose(fromUnitVectors(vec3(0, 0, 1), vec3(0, 0, 1)), quat(1, 0, 0, 0), 1e-15);
  });

  it.each([
    ['x → −x', vec3(1, 0, 0)],
    ['y → −y', vec3(0, 1, 0)],
    ['z → −z', vec3(0, 0, 1)],
    ['(1,1,1)/√3 → its opposite', vec3(1 / SQRT3, 1 / SQRT3, 1 / SQRT3)],
  ])('opposite vectors: %s is a 180° turn about an axis ⟂ a', (_name, a) => {
    const b = vec3(-a.x, -a.y, -a.z);
    const q = fromUnitVectors(a, b);
    expect(Math.abs(q.s)).toBeLessThan(1e-15);
    expectClose(Math.hypot(q.x, q.y, q.z), 1, 1e-15);
    expect(Math.abs(q.x * a.x + q.y * a.y + q.z * a.z)).toBeLessThan(1e-15);
    expectVec3Close(rotateVector(q, a), b, 1e-15);
  });

  it('turns a into b for random unit vectors, including opposite and nearly opposite ones', () => {
    fc.assert(
      fc.property(
        arbUnitVec3(),
        arbUnitVec3(),
        fc.constantFrom('random', 'opposite', 'nearly'),
        (a, c, kind) => {
          let b = c;
          if (kind === 'opposite') b = vec3(-a.x, -a.y, -a.z);
          if (kind === 'nearly') {
            const p = vec3(-a.x + 1e-7 * c.x, -a.y + 1e-7 * c.y, -a.z + 1e-7 * c.z);
            const n = Math.hypot(p.x, p.y, p.z);
            b = vec3(p.x / n, p.y / n, p.z / n);
          }
          const q = fromUnitVectors(a, b);
          expectClose(Math.hypot(q.s, q.x, q.y, q.z), 1, 1e-14);
          expectVec3Close(rotateVector(q, a), b, 1e-12);
        },
      ),
    );
  });
});
