/**
 * The URL parameters of the scene views (issue 5: "every setting of a view can be put in the URL",
 * so a reload, a shared link or a slide opens the same). Pure and three.js-free, so the calculator
 * can build a link to a view without loading three.js.
 *
 * Parameters (angles in degrees, vectors as `x,y,z`, decimal point `.`):
 * - every 3D view: `cam=x,y,z` camera position (it looks at the origin; z is up),
 * - rotation: `axis=0,0,-1&angle=60&point=0,2,6&play=1` (play: run the turn once when opened),
 * - gimbal: `alpha=…&beta=…&gamma=…` (the paper's M = Rx(γ)·Ry(β)·Rz(α)),
 * - interpolation: `keys=a,b,g;a,b,g;…` (keyframes as the paper's Euler angles α, β, γ),
 *   `t=0..1` (position shown), `play=1`, `dur=seconds` (one run from first to last key).
 *
 * Reading never throws: a missing or malformed value falls back to the default.
 */
import { lengthVec3, radToDeg, vec3 } from '../math';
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

/** Camera position from `cam`, null when absent, malformed or at the origin (no view direction). */
export function readCamera(params: URLSearchParams): Vec3 | null {
  const cam = parseVec3(params.get('cam'));
  return cam && lengthVec3(cam) > 1e-6 ? cam : null;
}

export interface RotationSettings {
  /** Rotation axis (not necessarily unit length, never zero). */
  readonly axis: Vec3;
  /** Angle in degrees, counter-clockwise about the axis by the right-hand rule. */
  readonly angleDeg: number;
  readonly point: Vec3;
  readonly play: boolean;
}

export function readRotationParams(params: URLSearchParams): RotationSettings {
  const axis = parseVec3(params.get('axis'));
  return {
    axis: axis && lengthVec3(axis) > 0 ? axis : DEFAULT_ROTATION.axis,
    angleDeg: parseNumber(params.get('angle'), DEFAULT_ROTATION.angleDeg, -720, 720),
    point: parseVec3(params.get('point')) ?? DEFAULT_ROTATION.point,
    play: params.get('play') === '1',
  };
}

/** What the calculator knows about a rotation q·p·q*: axis, angle in RADIANS, the point. */
export interface RotationLink {
  readonly axis: Vec3;
  readonly angle: number;
  readonly point: Vec3;
}

/**
 * The parameters that open the rotation view on this rotation, e.g. for a link
 * `?view=rotation&` + new URLSearchParams(rotationViewParams(r)). The calculator calls this.
 * @example rotationViewParams({ axis: vec3(0, 0, -1), angle: Math.PI / 3, point: vec3(0, 2, 6) })
 *   // { view: 'rotation', axis: '0,0,-1', angle: '60', point: '0,2,6' }
 */
export function rotationViewParams(r: RotationLink): Record<string, string> {
  return {
    view: 'rotation',
    axis: formatVec3(r.axis),
    angle: formatNumber(radToDeg(r.angle)),
    point: formatVec3(r.point),
  };
}

/** The paper's Euler angles in degrees. */
export interface EulerDegrees {
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
}

export function readGimbalParams(params: URLSearchParams): EulerDegrees {
  return {
    alpha: parseNumber(params.get('alpha'), 30, -180, 180),
    beta: parseNumber(params.get('beta'), 20, -90, 90),
    gamma: parseNumber(params.get('gamma'), 20, -180, 180),
  };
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

export interface InterpolationSettings {
  readonly keys: readonly EulerDegrees[];
  /** Position in [0, 1] from the first key (0) to the last (1). */
  readonly t: number;
  readonly play: boolean;
  /** Seconds for one run from the first to the last key. */
  readonly duration: number;
}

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

export function readInterpolationParams(params: URLSearchParams): InterpolationSettings {
  return {
    keys: parseKeys(params.get('keys')) ?? DEFAULT_KEYS,
    t: parseNumber(params.get('t'), 0, 0, 1),
    play: params.get('play') !== '0',
    duration: parseNumber(params.get('dur'), 6, 0.5, 120),
  };
}
