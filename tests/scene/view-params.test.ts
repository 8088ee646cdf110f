import { describe, expect, it } from 'vitest';
import { vec3 } from '../../src/math';
import {
  DEFAULT_KEYS,
  formatKeys,
  formatNumber,
  parseKeys,
  parseNumber,
  parseVec3,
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
