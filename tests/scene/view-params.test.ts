import { describe, expect, it } from 'vitest';
import { vec3 } from '../../src/math';
import {
  DEFAULT_KEYS,
  formatKeys,
  formatNumber,
  parseKeys,
  parseNumber,
  parseVec3,
  readCamera,
  readGimbalParams,
  readInterpolationParams,
  readRotationParams,
  rotationViewParams,
} from '../../src/scene/view-params';

const q = (s: string) => new URLSearchParams(s);

describe('view URL parameters', () => {
  it.each([
    ['1.5', 1.5],
    [' -2 ', -2],
    ['', 7],
    ['abc', 7],
    ['Infinity', 7],
    ['1e3', 100],
  ])('parseNumber(%j) with fallback 7, max 100', (raw, expected) => {
    expect(parseNumber(raw, 7, -100, 100)).toBe(expected);
  });

  it.each([
    ['0,0,-1', vec3(0, 0, -1)],
    ['1.5, 2 ,3', vec3(1.5, 2, 3)],
    ['1,2', null],
    ['1,2,3,4', null],
    ['1,,3', null],
    ['a,b,c', null],
  ])('parseVec3(%j)', (raw, expected) => {
    expect(parseVec3(raw)).toEqual(expected);
  });

  it('formats numbers short and without -0', () => {
    expect(formatNumber(-0.00001)).toBe('0');
    expect(formatNumber(59.99999999)).toBe('60');
    expect(formatNumber(1.23456, 2)).toBe('1.23');
  });

  it("defaults the rotation view to the paper's §3.3 example and ignores bad values", () => {
    expect(readRotationParams(q(''))).toEqual({
      axis: vec3(0, 0, -1),
      angleDeg: 60,
      point: vec3(0, 2, 6),
      play: false,
    });
    const r = readRotationParams(q('axis=0,0,0&angle=x&point=1,2&play=1'));
    expect(r).toEqual({ axis: vec3(0, 0, -1), angleDeg: 60, point: vec3(0, 2, 6), play: true });
    expect(readRotationParams(q('axis=1,1,0&angle=-45&point=3,0,0')).axis).toEqual(vec3(1, 1, 0));
  });

  it('builds the link the calculator uses (angle in radians in, degrees in the URL)', () => {
    const params = rotationViewParams({ axis: vec3(0, 0, -1), angle: Math.PI / 3, point: vec3(0, 2, 6) });
    expect(params).toEqual({ view: 'rotation', axis: '0,0,-1', angle: '60', point: '0,2,6' });
    const back = readRotationParams(new URLSearchParams(params));
    expect(back.angleDeg).toBe(60);
    expect(back.point).toEqual(vec3(0, 2, 6));
  });

  it('reads the gimbal angles clamped to their slider ranges', () => {
    expect(readGimbalParams(q('alpha=10&beta=120&gamma=-400'))).toEqual({ alpha: 10, beta: 90, gamma: -180 });
  });

  it('round-trips keyframes and rejects malformed ones', () => {
    expect(parseKeys(formatKeys(DEFAULT_KEYS))).toEqual(DEFAULT_KEYS);
    expect(parseKeys('1,2,3')).toBeNull();
    expect(parseKeys('1,2,3;4,5')).toBeNull();
    expect(readInterpolationParams(q('keys=oops&t=2&dur=0')).keys).toBe(DEFAULT_KEYS);
    expect(readInterpolationParams(q('t=2&dur=0'))).toMatchObject({ t: 1, duration: 0.5, play: true });
    expect(readInterpolationParams(q('play=0')).play).toBe(false);
  });

  it('reads a camera position, not the origin', () => {
    expect(readCamera(q('cam=1,2,3'))).toEqual(vec3(1, 2, 3));
    expect(readCamera(q('cam=0,0,0'))).toBeNull();
    expect(readCamera(q(''))).toBeNull();
  });
});
