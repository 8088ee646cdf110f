import { describe, expect, it } from 'vitest';
import { vec3 } from '../../src/math';
import {
  COORDINATE_LIMIT,
  DEFAULT_KEYS,
  formatKeys,
  formatNumber,
  parseKeys,
  parseNumber,
  parseAxis,
  parseVec3,
  unitAxis,
  withinLimit,
} from '../../src/scene/view-params';

describe('view URL parameter formats', () => {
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

  it('round-trips keyframes and rejects malformed ones', () => {
    expect(parseKeys(formatKeys(DEFAULT_KEYS))).toEqual(DEFAULT_KEYS);
    expect(parseKeys('1,2,3')).toBeNull();
    expect(parseKeys('1,2,3;4,5')).toBeNull();
  });
});

describe('hostile values', () => {
  it.each(['NaN', 'Infinity', '-Infinity', '1e308,0,0', '0,-1e7,0', '1,2,3,', '1;2;3', '0x10,0,0'])(
    'parseVec3(%j) refuses what is not three finite coordinates within ±1e6',
    (raw) => {
      expect(parseVec3(raw)).toBeNull();
    },
  );

  it('keeps coordinates up to the limit', () => {
    expect(parseVec3(`${COORDINATE_LIMIT},-${COORDINATE_LIMIT},0`)).toEqual(
      vec3(COORDINATE_LIMIT, -COORDINATE_LIMIT, 0),
    );
    expect(withinLimit(vec3(0, 0, COORDINATE_LIMIT * 1.01))).toBe(false);
  });

  it.each([
    ['1e200,0,0', vec3(1, 0, 0)],
    ['1e-200,0,0', vec3(1, 0, 0)],
    ['5e-324,0,-5e-324', vec3(Math.SQRT1_2, 0, -Math.SQRT1_2)],
    ['1e308,1e308,0', vec3(Math.SQRT1_2, Math.SQRT1_2, 0)],
  ])('parseAxis(%j) gives the unit axis without overflow', (raw, expected) => {
    const axis = parseAxis(raw);
    expect(axis).not.toBeNull();
    expect(axis!.x).toBeCloseTo(expected.x, 12);
    expect(axis!.y).toBeCloseTo(expected.y, 12);
    expect(axis!.z).toBeCloseTo(expected.z, 12);
  });

  it.each(['0,0,0', '-0,0,0', 'Infinity,0,0', 'NaN,1,1', '1e309,0,0', ''])('parseAxis(%j) is null', (raw) => {
    expect(parseAxis(raw)).toBeNull();
  });

  it('keeps an axis of ordinary size as typed', () => {
    expect(parseAxis('0,3,4')).toEqual(vec3(0, 3, 4));
    expect(parseAxis('1e6,0,0')).toEqual(vec3(1e6, 0, 0));
    expect(parseAxis('0,0,1e-6')).toEqual(vec3(0, 0, 1e-6));
    expect(parseAxis('0,0,1e-7')).toEqual(vec3(0, 0, 1));
    expect(unitAxis(vec3(0, 3, 4))).toEqual(vec3(0, 0.6, 0.8));
  });

  it('unitAxis refuses non-finite vectors', () => {
    expect(unitAxis(vec3(Number.NaN, 1, 0))).toBeNull();
    expect(unitAxis(vec3(0, 0, 0))).toBeNull();
  });

  it('refuses keyframes with angles beyond ±720° or too many keys', () => {
    expect(parseKeys('0,0,0;1e308,1e308,1e308')).toBeNull();
    expect(parseKeys('0,0,0;721,0,0')).toBeNull();
    expect(parseKeys('0,0,0;-720,720,0')).toEqual([
      { alpha: 0, beta: 0, gamma: 0 },
      { alpha: -720, beta: 720, gamma: 0 },
    ]);
    expect(parseKeys(Array(9).fill('0,0,0').join(';'))).toBeNull();
    expect(parseKeys('0,0,0;;1,1,1')).toBeNull();
  });
});
