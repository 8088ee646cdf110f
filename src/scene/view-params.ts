/**
 * The value formats of the scene views' URL parameters (angles in degrees, vectors as `x,y,z`,
 * decimal point `.`, keyframes as `a,b,g;a,b,g;…`) and the views' defaults. Pure and
 * three.js-free. Which parameter holds which value is known only to src/ui/url-state.ts.
 *
 * Parsing never throws: a malformed value gives null (or the fallback).
 */
import { vec3 } from '../math';
import type { Vec3 } from '../math';

/** The paper's §3.3 example: P(0, 2, 6) turned 60° clockwise about z, i.e. +60° about (0, 0, −1). */
export const DEFAULT_ROTATION = { axis: vec3(0, 0, -1), angleDeg: 60, point: vec3(0, 2, 6) } as const;

/** A finite number from the parameter, clamped to [min, max], or the fallback. */
export function parseNumber(raw: string | null, fallback: number, min = -Infinity, max = Infinity): number {
  if (raw === null || raw.trim() === '') return fallback;
  const value = Number(raw);
  if (!Number.isFinite(value)) return fallback;
  return Math.min(max, Math.max(min, value));
}

/** Parses `x,y,z` (three finite numbers); null when malformed. */
export function parseVec3(raw: string | null): Vec3 | null {
  if (raw === null) return null;
  const parts = raw.split(',');
  if (parts.length !== 3 || parts.some((p) => p.trim() === '')) return null;
  const [x, y, z] = parts.map(Number) as [number, number, number];
  return [x, y, z].every(Number.isFinite) ? vec3(x, y, z) : null;
}

/** A number for the URL: at most `digits` decimals, no trailing zeros, no exponent, no "-0". */
export function formatNumber(value: number, digits = 4): string {
  const rounded = Number(value.toFixed(digits));
  return String(Object.is(rounded, -0) ? 0 : rounded);
}

/** `x,y,z` for the URL. */
export function formatVec3(v: Vec3, digits = 4): string {
  return `${formatNumber(v.x, digits)},${formatNumber(v.y, digits)},${formatNumber(v.z, digits)}`;
}

/** The paper's Euler angles in degrees. */
export interface EulerDegrees {
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
}

/**
 * Default keyframes of the interpolation view. Each turn between neighbours is large (about 150°), so
 * that nlerp's uneven speed and the Euler detour are plain to see.
 */
export const DEFAULT_KEYS: readonly EulerDegrees[] = [
  { alpha: 0, beta: 0, gamma: 0 },
  { alpha: 150, beta: 40, gamma: 30 },
  { alpha: -60, beta: 70, gamma: 170 },
];

/** Parses `a,b,g;a,b,g;…` (2 to 8 keyframes); null when malformed. */
export function parseKeys(raw: string | null): EulerDegrees[] | null {
  if (raw === null) return null;
  const triples = raw.split(';').map(parseVec3);
  if (triples.length < 2 || triples.length > 8) return null;
  const keys: EulerDegrees[] = [];
  for (const v of triples) {
    if (!v) return null;
    keys.push({ alpha: v.x, beta: v.y, gamma: v.z });
  }
  return keys;
}

export function formatKeys(keys: readonly EulerDegrees[]): string {
  return keys.map((k) => formatVec3(vec3(k.alpha, k.beta, k.gamma), 2)).join(';');
}
