import { describe, expect, it } from 'vitest';
import {
  createQuat,
  cross,
  fromPaperEuler,
  degToRad,
  dotVec3,
  fromAxisAngle,
  lengthVec3,
  normalizeVec3,
  rotateVector,
  scaleVec3,
  subVec3,
  vec3,
} from '../../src/math';
import type { Quat, Vec3 } from '../../src/math';
import {
  INTERPOLATION_METHODS,
  keyframes,
  lerpEuler,
  orientationAt,
  orientationAtTo,
  segmentOf,
  tipPath,
} from '../../src/scene/interpolation-model';
import { DEFAULT_KEYS } from '../../src/scene/view-params';

const near = (a: Vec3, b: Vec3, eps = 1e-9) => lengthVec3(subVec3(a, b)) < eps;
const sameTurn = (p: Quat, q: Quat) =>
  [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)].every((v) => near(rotateVector(p, v), rotateVector(q, v)));
const NOSE = vec3(1, 0, 0);
const steps = (path: Vec3[]) => path.slice(1).map((p, i) => lengthVec3(subVec3(p, path[i]!)));

describe('interpolation model', () => {
  const frames = keyframes(DEFAULT_KEYS);

  it('splits t into segments with key i at t = i/(n − 1)', () => {
    expect(segmentOf(3, 0)).toEqual({ i: 0, h: 0 });
    expect(segmentOf(3, 0.25)).toEqual({ i: 0, h: 0.5 });
    expect(segmentOf(3, 0.75)).toEqual({ i: 1, h: 0.5 });
    expect(segmentOf(3, 1)).toEqual({ i: 1, h: 1 });
    expect(segmentOf(2, 7)).toEqual({ i: 0, h: 1 });
  });

  it('interpolates Euler angles linearly', () => {
    expect(lerpEuler({ alpha: 0, beta: 10, gamma: -20 }, { alpha: 90, beta: 30, gamma: 20 }, 0.25)).toEqual({
      alpha: 22.5,
      beta: 15,
      gamma: -10,
    });
  });

  it('all four methods pass through every keyframe', () => {
    for (const method of INTERPOLATION_METHODS) {
      DEFAULT_KEYS.forEach((_, i) => {
        expect(sameTurn(orientationAt(frames, method, i / (DEFAULT_KEYS.length - 1)), frames.quats[i]!)).toBe(
          true,
        );
      });
    }
  });

  it('about one fixed axis all four agree: a turn about z from 0° to 120° is 60° at the middle', () => {
    const f = keyframes([
      { alpha: 0, beta: 0, gamma: 0 },
      { alpha: 120, beta: 0, gamma: 0 },
    ]);
    const expected = fromAxisAngle(vec3(0, 0, 1), Math.PI / 3);
    for (const method of INTERPOLATION_METHODS)
      expect(sameTurn(orientationAt(f, method, 0.5), expected)).toBe(true);
  });

  it('slerp runs at constant speed on one circle, nlerp on the same circle at varying speed, Euler elsewhere', () => {
    const f = keyframes([DEFAULT_KEYS[0]!, DEFAULT_KEYS[1]!]);
    const slerpPath = tipPath(f, 'slerp', NOSE, 40);
    const nlerpPath = tipPath(f, 'nlerp', NOSE, 40);
    const eulerPath = tipPath(f, 'euler', NOSE, 40);
    const s = steps(slerpPath);
    expect(Math.max(...s) - Math.min(...s)).toBeLessThan(1e-9);
    const n = steps(nlerpPath);
    // for a large turn nlerp is clearly faster in the middle than at the ends
    expect(n[20]! / n[0]!).toBeGreaterThan(1.3);
    // the slerp tip circle: the plane through three of its points; nlerp's tips lie on it too
    const [a, b, c] = [slerpPath[0]!, slerpPath[20]!, slerpPath[40]!];
    const normal = normalizeVec3(cross(subVec3(b, a), subVec3(c, a)));
    const offset = dotVec3(normal, a);
    for (const p of nlerpPath) expect(Math.abs(dotVec3(normal, p) - offset)).toBeLessThan(1e-9);
    // the Euler path leaves that plane (the detour)
    const worst = Math.max(...eulerPath.map((p) => Math.abs(dotVec3(normal, p) - offset)));
    expect(worst).toBeGreaterThan(0.1);
  });

  it('squad is smooth through an inner key, piecewise slerp has a corner there', () => {
    const eps = 1e-4;
    const turnOfDirection = (method: 'squad' | 'slerp') => {
      const tip = (t: number) => rotateVector(orientationAt(frames, method, t), NOSE);
      const before = normalizeVec3(subVec3(tip(0.5), tip(0.5 - eps)));
      const after = normalizeVec3(subVec3(tip(0.5 + eps), tip(0.5)));
      return Math.acos(Math.min(1, dotVec3(before, after)));
    };
    expect(turnOfDirection('squad')).toBeLessThan(0.01);
    expect(turnOfDirection('slerp')).toBeGreaterThan(0.2);
  });

  it('tip paths stay on the unit sphere and start and end at the keys', () => {
    for (const method of INTERPOLATION_METHODS) {
      const path = tipPath(frames, method, NOSE, 30);
      expect(path).toHaveLength(31);
      for (const p of path) expect(Math.abs(lengthVec3(p) - 1)).toBeLessThan(1e-12);
      expect(near(path[0]!, rotateVector(frames.quats[0]!, NOSE))).toBe(true);
      expect(near(path[30]!, scaleVec3(rotateVector(frames.quats[2]!, NOSE), 1))).toBe(true);
    }
  });

  it('orientationAtTo writes into one reused quaternion what orientationAt returns, for every method', () => {
    const out = createQuat();
    for (let k = 0; k <= 40; k++) {
      const t = k / 40;
      for (const method of INTERPOLATION_METHODS) {
        expect(orientationAtTo(out, frames, method, t)).toBe(out);
        expect(out).toEqual(orientationAt(frames, method, t));
      }
    }
  });

  it("the euler method is the paper's Euler angles interpolated linearly", () => {
    const t = 0.3;
    const { i, h } = segmentOf(frames.euler.length, t);
    const e = lerpEuler(frames.euler[i]!, frames.euler[i + 1]!, h);
    const expected = fromPaperEuler(degToRad(e.alpha), degToRad(e.beta), degToRad(e.gamma));
    expect(orientationAtTo(createQuat(), frames, 'euler', t)).toEqual(expected);
  });
});
