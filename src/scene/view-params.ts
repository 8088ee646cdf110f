/**
 * The value formats of the scene views' URL parameters (angles in degrees, vectors as `x,y,z`,
 * decimal point `.`, keyframes as `a,b,g;a,b,g;…`) and the views' defaults. Pure and
 * three.js-free. Which parameter holds which value is known only to src/ui/url-state.ts.
 *
 * Parsing never throws: a malformed value gives null (or the fallback). Numbers must be finite and
 * within limits the scenes can draw: squaring a coordinate of 1e200 overflows to Infinity, and a
 * point of 1e308 turns into NaN on its way through q·p·q*.
 */
import { lengthVec3, quat, vec3 } from '../math';
import type { Quat, Vec3 } from '../math';
import { formatNumber, formatVec3 } from './url-numbers';

export { formatNumber, formatVec3 } from './url-numbers';

/** The paper's §3.3 example: P(0, 2, 6) turned 60° clockwise about z, i.e. +60° about (0, 0, −1). */
export const DEFAULT_ROTATION = { axis: vec3(0, 0, -1), angleDeg: 60, point: vec3(0, 2, 6) } as const;

/** A decimal number as the URL formats hold it (`-1.5`, `2e-3`): no hex, no "Infinity". */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** The finite decimal number in `raw` (spaces around it allowed), or NaN. */
export function decimal(raw: string): number {
  const text = raw.trim();
  return DECIMAL.test(text) ? Number(text) : Number.NaN;
}

/** A finite number from the parameter, clamped to [min, max], or the fallback. */
export function parseNumber(raw: string | null, fallback: number, min = -Infinity, max = Infinity): number {
  if (raw === null) return fallback;
  const value = decimal(raw);
  if (!Number.isFinite(value)) return fallback;
  return Math.min(max, Math.max(min, value));
}

/** The largest coordinate of a point or camera position the scenes accept. */
export const COORDINATE_LIMIT = 1e6;

/** The largest Euler angle (degrees) of a keyframe: two full turns either way. */
export const KEY_ANGLE_LIMIT = 720;

/** True for three finite coordinates no larger than `limit` in size. */
export function withinLimit(v: Vec3, limit = COORDINATE_LIMIT): boolean {
  return [v.x, v.y, v.z].every((c) => Number.isFinite(c) && Math.abs(c) <= limit);
}

/** Parses `x,y,z` (three finite numbers, none larger than `limit`); null when malformed. */
export function parseVec3(raw: string | null, limit = COORDINATE_LIMIT): Vec3 | null {
  if (raw === null) return null;
  const parts = raw.split(',');
  if (parts.length !== 3) return null;
  const [x, y, z] = parts.map(decimal) as [number, number, number];
  const v = vec3(x, y, z);
  return withinLimit(v, limit) ? v : null;
}

/**
 * The unit vector along `v`, or null when it has no direction (zero) or is not finite. Scaled by
 * its largest coordinate first, so that (1e200, 0, 0) and (1e-200, 0, 0) both give (1, 0, 0)
 * where x² would overflow or underflow.
 */
export function unitAxis(v: Vec3): Vec3 | null {
  const coords = [v.x, v.y, v.z];
  if (!coords.every(Number.isFinite)) return null;
  const largest = Math.max(...coords.map(Math.abs));
  if (largest === 0) return null;
  const [x, y, z] = coords.map((c) => c / largest) as [number, number, number];
  const length = Math.sqrt(x * x + y * y + z * z);
  return vec3(x / length, y / length, z / length);
}

/** Axes at least this long (and within the coordinate limit) are kept as typed. */
const MIN_AXIS_LENGTH = 1e-6;

/**
 * An axis the scenes can use: `v` itself when it is of ordinary size, so that (1, 1, 0) stays as
 * typed, else its unit vector; null when it has no direction.
 */
export function usableAxis(v: Vec3): Vec3 | null {
  const unit = unitAxis(v);
  if (!unit) return null;
  return withinLimit(v) && lengthVec3(v) >= MIN_AXIS_LENGTH ? v : unit;
}

/** Parses an axis `x,y,z` of any finite size (see {@link usableAxis}); null when malformed or zero. */
export function parseAxis(raw: string | null): Vec3 | null {
  const v = parseVec3(raw, Number.MAX_VALUE);
  return v && usableAxis(v);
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

/** Parses `a,b,g;a,b,g;…` (2 to 8 keyframes, angles within ±720°); null when malformed. */
export function parseKeys(raw: string | null): EulerDegrees[] | null {
  if (raw === null) return null;
  const triples = raw.split(';').map((triple) => parseVec3(triple, KEY_ANGLE_LIMIT));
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

/**
 * The unit quaternion along `w,x,y,z` (four finite numbers of any size, not all zero), scaled by its
 * largest component first so that neither 1e200 nor 1e-200 overflows or underflows; null when
 * malformed or zero. The S³ view's `a` and `b`.
 */
export function parseUnitQuat(raw: string | null): Quat | null {
  if (raw === null) return null;
  const parts = raw.split(',').map(decimal);
  if (parts.length !== 4 || !parts.every(Number.isFinite)) return null;
  const largest = Math.max(...parts.map(Math.abs));
  if (largest === 0) return null;
  const [w, x, y, z] = parts.map((c) => c / largest) as [number, number, number, number];
  const length = Math.sqrt(w * w + x * x + y * y + z * z);
  return quat(w / length, x / length, y / length, z / length);
}

/** `w,x,y,z` for the URL. */
export function formatQuat(q: Quat, digits = 4): string {
  return [q.s, q.x, q.y, q.z].map((c) => formatNumber(c, digits)).join(',');
}

/**
 * The S³ view's defaults: q = ½(1 + i + j + k), 120° about (1, 1, 1) (chapter 5's example), whose −q
 * is still in view at −(1, 1, 1); a path from a = 170° about x to b = 170° about z. That is nearly the
 * longest shortest path (89.6° on S³, 90° is the most: beyond it −b is nearer), where nlerp lags
 * slerp most (by about 4°), and it runs near the unit sphere, where the projection does not shrink it.
 */
export const DEFAULT_S3 = {
  axis: vec3(1, 1, 1),
  angleDeg: 120,
  a: quat(Math.cos((85 * Math.PI) / 180), Math.sin((85 * Math.PI) / 180), 0, 0),
  b: quat(Math.cos((85 * Math.PI) / 180), 0, 0, Math.sin((85 * Math.PI) / 180)),
} as const;
