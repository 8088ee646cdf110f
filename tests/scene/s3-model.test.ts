import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createVec3, cross, dotVec3, lengthVec3, quat, subVec3, vec3 } from '../../src/math';
import type { Quat, Vec3 } from '../../src/math';
import { slerp } from '../../src/math';
import {
  POINT_RADIUS,
  TICKS,
  VIEW_RADIUS,
  bodyCircles,
  drawnPoint,
  greatCircle,
  interpolationPath,
  movingPointsTo,
  projectCurve,
  s3Model,
  stereographic,
  unproject,
} from '../../src/scene/s3-model';
import { arbUnitQuat, arbUnitVec3, expectClose, expectQuatClose, expectVec3Close } from '../math/helpers';

// Expected values are computed here from the definitions, independently of the module: the turn
// by θ about n̂ is [cos(θ/2), sin(θ/2)·n̂] written out by hand, not src/math's fromAxisAngle.
const turn = (n: Vec3, theta: number): Quat => {
  const s = Math.sin(theta / 2);
  return quat(Math.cos(theta / 2), s * n.x, s * n.y, s * n.z);
};
const neg = (q: Quat) => quat(-q.s, -q.x, -q.y, -q.z);
const dot4 = (a: Quat, b: Quat) => a.s * b.s + a.x * b.x + a.y * b.y + a.z * b.z;
const angle4 = (a: Quat, b: Quat) => Math.acos(Math.min(1, Math.max(-1, dot4(a, b))));

describe('stereographic projection from −1', () => {
  it('sends 1 to the origin and −1 to infinity', () => {
    expect(stereographic(quat(1, 0, 0, 0))).toEqual(vec3(0, 0, 0));
    expect(stereographic(quat(-1, 0, 0, 0))).toBeNull();
    expect(drawnPoint(quat(-1, 0, 0, 0))).toEqual({ at: null, distance: Infinity, clamped: true });
  });

  it('sends i, j, k to the unit points of the axes (by the formula (x, y, z)/(1 + w), w = 0)', () => {
    expectVec3Close(stereographic(quat(0, 1, 0, 0))!, vec3(1, 0, 0));
    expectVec3Close(stereographic(quat(0, 0, -1, 0))!, vec3(0, -1, 0));
    expectVec3Close(stereographic(quat(0, 0, 0, 1))!, vec3(0, 0, 1));
  });

  it('puts every pure unit quaternion (a half turn) on the unit sphere, at its own vector', () => {
    fc.assert(
      fc.property(arbUnitVec3(), (n) => {
        const p = stereographic(quat(0, n.x, n.y, n.z))!;
        expectClose(lengthVec3(p), 1, 1e-12);
        expectVec3Close(p, n, 1e-12);
      }),
    );
  });

  it('puts a turn by θ ∈ [0, 2π) about n̂ at tan(θ/4)·n̂', () => {
    fc.assert(
      fc.property(arbUnitVec3(), fc.double({ min: 0, max: 6, noNaN: true }), (n, theta) => {
        const p = stereographic(turn(n, theta))!;
        const r = Math.tan(theta / 4);
        expectVec3Close(p, vec3(r * n.x, r * n.y, r * n.z), 1e-9);
      }),
    );
  });

  it('maps −q to the inversion of q’s image in the unit sphere: p ↦ −p/|p|²', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const p = stereographic(q);
        fc.pre(p !== null && lengthVec3(p) > 1e-3 && lengthVec3(p) < 1e3);
        const p2 = dotVec3(p!, p!);
        expectVec3Close(stereographic(neg(q))!, vec3(-p!.x / p2, -p!.y / p2, -p!.z / p2), 1e-8);
      }),
    );
  });

  it('is undone by unproject, both ways', () => {
    fc.assert(
      fc.property(arbUnitQuat(), (q) => {
        const p = stereographic(q);
        fc.pre(p !== null && lengthVec3(p) < 1e4);
        expectQuatClose(unproject(p!), q, 1e-7);
      }),
    );
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -50, max: 50, noNaN: true }),
          fc.double({ min: -50, max: 50, noNaN: true }),
        ),
        fc.double({ min: -50, max: 50, noNaN: true }),
        ([x, y], z) => {
          const q = unproject(vec3(x, y, z));
          expectClose(Math.hypot(q.s, q.x, q.y, q.z), 1, 1e-12);
          expectVec3Close(stereographic(q)!, vec3(x, y, z), 1e-9);
        },
      ),
    );
  });

  it('is accurate next to −1, where 1 + w cancels', () => {
    // the turn by 2π − ε about z: image tan((2π − ε)/4)·ẑ = cot(ε/4)·ẑ
    const eps = 1e-6;
    const p = stereographic(turn(vec3(0, 0, 1), 2 * Math.PI - eps))!;
    expectClose(p.z, 1 / Math.tan(eps / 4), 1e-9);
  });
});

describe('great circles', () => {
  it('through ±1 project to lines through the origin (the turns about one axis)', () => {
    fc.assert(
      fc.property(arbUnitVec3(), (n) => {
        const circle = greatCircle(quat(1, 0, 0, 0), quat(0, n.x, n.y, n.z), 90);
        for (const run of projectCurve(circle, 1e6)) {
          for (const p of run)
            expect(lengthVec3(cross(p, n))).toBeLessThan(1e-9 * Math.max(1, lengthVec3(p)));
        }
      }),
    );
  });

  it('not through −1 project to circles (coplanar points equidistant from one centre)', () => {
    fc.assert(
      fc.property(arbUnitQuat(), arbUnitQuat(), (p, r) => {
        // u: r made perpendicular to p and normalized (Gram–Schmidt, here in the test)
        const d = dot4(p, r);
        const raw = quat(r.s - d * p.s, r.x - d * p.x, r.y - d * p.y, r.z - d * p.z);
        const m = Math.hypot(raw.s, raw.x, raw.y, raw.z);
        fc.pre(m > 0.1);
        const u = quat(raw.s / m, raw.x / m, raw.y / m, raw.z / m);
        // how close the circle comes to −1 (a line there): keep away from it
        fc.pre(Math.hypot(p.s, u.s) < 0.95);
        const points = projectCurve(greatCircle(p, u, 24), 1e9).flat();
        expect(points.length).toBe(25);
        const [a, b, c] = [points[0]!, points[8]!, points[16]!];
        const ab = subVec3(b, a),
          ac = subVec3(c, a);
        const normal = cross(ab, ac);
        // circumcentre of a, b, c: a + (|ac|²(n × ab) + |ab|²(ac × n))/(2|n|²)
        const n2 = dotVec3(normal, normal);
        const t1 = cross(normal, ab),
          t2 = cross(ac, normal);
        const k1 = dotVec3(ac, ac) / (2 * n2),
          k2 = dotVec3(ab, ab) / (2 * n2);
        const centre = vec3(
          a.x + k1 * t1.x + k2 * t2.x,
          a.y + k1 * t1.y + k2 * t2.y,
          a.z + k1 * t1.z + k2 * t2.z,
        );
        const radius = lengthVec3(subVec3(a, centre));
        const unitNormal = vec3(normal.x / Math.sqrt(n2), normal.y / Math.sqrt(n2), normal.z / Math.sqrt(n2));
        for (const q of points) {
          expect(Math.abs(dotVec3(subVec3(q, a), unitNormal))).toBeLessThan(1e-6 * Math.max(1, radius));
          expectClose(lengthVec3(subVec3(q, centre)), radius, 1e-6);
        }
      }),
    );
  });

  it('are cut where they leave the view and go on when they come back', () => {
    // the circle through 1 and i runs out along +x to infinity and comes back along −x
    const runs = projectCurve(greatCircle(quat(1, 0, 0, 0), quat(0, 1, 0, 0), 720));
    expect(runs).toHaveLength(2);
    for (const p of runs.flat()) expect(lengthVec3(p)).toBeLessThanOrEqual(VIEW_RADIUS);
  });

  it('the body circles pass through q and −q, and each is the turn about one body axis', () => {
    const q = turn(vec3(0.6, 0, 0.8), 1.1);
    const circles = bodyCircles(q, 720);
    expect(circles.map((c) => c.axis)).toEqual(['x', 'y', 'z']);
    const pq = stereographic(q)!;
    const pmq = stereographic(neg(q))!;
    for (const circle of circles) {
      const all = circle.runs.flat();
      const nearest = (target: Vec3) => Math.min(...all.map((p) => lengthVec3(subVec3(p, target))));
      expect(nearest(pq)).toBeLessThan(1e-9);
      expect(nearest(pmq)).toBeLessThan(0.05);
    }
  });
});

describe('clamping', () => {
  it('draws a far point on the view sphere in its own direction and says how far it is', () => {
    // −q for q = 30° about z: −[cos 15°, sin 15°·ẑ] has w = −cos 15°, so its image is −sin 15°/(1 − cos 15°)·ẑ = −cot(7.5°)·ẑ
    const q = turn(vec3(0, 0, 1), Math.PI / 6);
    const far = drawnPoint(neg(q));
    expect(far.clamped).toBe(true);
    expectClose(far.distance, 1 / Math.tan(Math.PI / 24), 1e-9);
    expectVec3Close(far.at!, vec3(0, 0, -POINT_RADIUS));
    const near = drawnPoint(q);
    expect(near.clamped).toBe(false);
    expectClose(near.distance, Math.tan(Math.PI / 24), 1e-12);
  });
});

describe('slerp and nlerp on the projected sphere', () => {
  const a = turn(vec3(0, 0, 1), Math.PI / 2);
  const b = turn(vec3(1, 0, 0), (5 * Math.PI) / 6);

  it('tick at t = 0, 0.1, …, 1, from a to b', () => {
    const path = interpolationPath(a, b);
    expect(path.slerpTicks).toHaveLength(TICKS + 1);
    expect(path.nlerpTicks).toHaveLength(TICKS + 1);
    expect(path.flipped).toBe(false);
    for (const ticks of [path.slerpTicks, path.nlerpTicks]) {
      expectVec3Close(ticks[0]!, stereographic(a)!);
      expectVec3Close(ticks[TICKS]!, stereographic(b)!);
    }
  });

  it('both stay on the great circle through a and b; slerp at even steps, nlerp not', () => {
    const path = interpolationPath(a, b);
    const onS3 = (ticks: typeof path.slerpTicks) => ticks.map((t) => unproject(t!));
    // the plane of a and b in 4D: the residual of a tick after projecting onto span(a, b⊥)
    const d = dot4(a, b);
    const raw = quat(b.s - d * a.s, b.x - d * a.x, b.y - d * a.y, b.z - d * a.z);
    const m = Math.hypot(raw.s, raw.x, raw.y, raw.z);
    const u = quat(raw.s / m, raw.x / m, raw.y / m, raw.z / m);
    const residual = (q: Quat) => {
      const ca = dot4(q, a),
        cu = dot4(q, u);
      return Math.hypot(
        q.s - ca * a.s - cu * u.s,
        q.x - ca * a.x - cu * u.x,
        q.y - ca * a.y - cu * u.y,
        q.z - ca * a.z - cu * u.z,
      );
    };
    const omega = Math.acos(d);
    const slerpSteps: number[] = [];
    const nlerpSteps: number[] = [];
    const sq = onS3(path.slerpTicks),
      nq = onS3(path.nlerpTicks);
    for (let k = 0; k <= TICKS; k++) {
      expect(residual(sq[k]!)).toBeLessThan(1e-9);
      expect(residual(nq[k]!)).toBeLessThan(1e-9);
      if (k > 0) {
        slerpSteps.push(angle4(sq[k - 1]!, sq[k]!));
        nlerpSteps.push(angle4(nq[k - 1]!, nq[k]!));
      }
    }
    for (const step of slerpSteps) expectClose(step, omega / TICKS, 1e-7);
    // nlerp goes slower at the ends and faster in the middle of the arc
    expect(nlerpSteps[0]!).toBeLessThan(omega / TICKS - 1e-3);
    expect(nlerpSteps[TICKS / 2]!).toBeGreaterThan(omega / TICKS + 1e-3);
    // the sampled arc lies on the same circle
    for (const p of path.runs.flat()) expect(residual(unproject(p))).toBeLessThan(1e-9);
  });

  it('go to −b, the same rotation the shorter way, when a·b < 0', () => {
    const path = interpolationPath(a, neg(b));
    expect(path.flipped).toBe(true);
    expectQuatClose(path.end, b);
    expectVec3Close(path.slerpTicks[TICKS]!, stereographic(b)!);
    expectVec3Close(path.minusBPoint.at!, stereographic(b)!);
  });

  it('have their sides across the path, in the plane of its circle', () => {
    const path = interpolationPath(a, b);
    const image = (t: number) => stereographic(slerp(a, b, t))!;
    const normal = cross(subVec3(image(0.5), image(0)), subVec3(image(1), image(0)));
    for (let k = 0; k <= TICKS; k++) {
      const t = k / TICKS;
      const tangent = subVec3(image(Math.min(1, t + 1e-6)), image(Math.max(0, t - 1e-6)));
      const side = path.slerpSides[k]!;
      expectClose(lengthVec3(side), 1, 1e-12);
      expect(Math.abs(dotVec3(side, tangent)) / lengthVec3(tangent)).toBeLessThan(1e-5);
      expect(Math.abs(dotVec3(side, normal)) / lengthVec3(normal)).toBeLessThan(1e-9);
      expectClose(lengthVec3(path.nlerpSides[k]!), 1, 1e-12);
    }
  });

  it('on a line through the origin (a and b turns about one axis) have one fixed side', () => {
    const path = interpolationPath(turn(vec3(0, 1, 0), 0.4), turn(vec3(0, 1, 0), 2));
    const side = path.slerpSides[3]!;
    expect(Math.abs(side.y)).toBeLessThan(1e-9);
    expectClose(lengthVec3(side), 1, 1e-12);
    for (const s of path.nlerpSides) expectVec3Close(s!, side);
  });

  it('moving points (per frame) agree with the ticks', () => {
    const path = interpolationPath(a, b);
    const s = createVec3(),
      n = createVec3();
    for (let k = 0; k <= TICKS; k++) {
      const shown = movingPointsTo(s, n, a, b, k / TICKS);
      expect(shown).toEqual({ slerp: true, nlerp: true });
      expectVec3Close(s, path.slerpTicks[k]!, 1e-12);
      expectVec3Close(n, path.nlerpTicks[k]!, 1e-12);
    }
  });
});

describe('the S³ model', () => {
  it('draws q, −q and the axis line for a turn about n̂', () => {
    const n = vec3(1, 1, 1);
    const model = s3Model(n, (2 * Math.PI) / 3, a0, b0);
    // q = ½(1 + i + j + k): image (½, ½, ½)/(3/2) = (⅓, ⅓, ⅓); −q: −(½, ½, ½)/(½) = −(1, 1, 1)
    expectQuatClose(model.q, quat(0.5, 0.5, 0.5, 0.5));
    expectVec3Close(model.qPoint.at!, vec3(1 / 3, 1 / 3, 1 / 3));
    expectVec3Close(model.minusQPoint.at!, vec3(-1, -1, -1));
    expectVec3Close(model.axis, vec3(1 / Math.sqrt(3), 1 / Math.sqrt(3), 1 / Math.sqrt(3)));
  });

  it("keeps the previous model's path while a and b stay, and computes a new one when one changes", () => {
    const n = vec3(0, 0, 1);
    const first = s3Model(n, 0.5, a0, b0);
    const turned = s3Model(n, 1.5, quat(1, 0, 0, 0), quat(0, 1, 0, 0), first);
    expect(turned.path).toBe(first.path);
    const moved = s3Model(n, 1.5, a0, turn(vec3(1, 0, 0), 2), turned);
    expect(moved.path).not.toBe(first.path);
    expect(moved.path).toEqual(interpolationPath(a0, turn(vec3(1, 0, 0), 2)));
  });

  it("keeps each view's path: another view's model in between evicts nothing", () => {
    const n = vec3(0, 0, 1);
    const other = turn(vec3(1, 0, 0), 2);
    const mine = s3Model(n, 0.5, a0, b0);
    const theirs = s3Model(n, 0.5, a0, other);
    expect(s3Model(n, 1, a0, b0, mine).path).toBe(mine.path);
    expect(s3Model(n, 1, a0, other, theirs).path).toBe(theirs.path);
    // without a previous model (a view's first) the path is its own
    expect(s3Model(n, 1, a0, b0).path).not.toBe(mine.path);
  });
});

const a0 = quat(1, 0, 0, 0);
const b0 = quat(0, 1, 0, 0);

describe('a turn by 360°', () => {
  it('is −1 up to rounding, drawn as at infinity rather than at 10¹⁶', () => {
    const q = turn(vec3(0, 0, 1), 2 * Math.PI);
    expect(drawnPoint(q)).toEqual({ at: null, distance: Infinity, clamped: true });
  });
});
