// The 3D views' parameters in the URL (rotation, gimbal, interpolation, Hamilton triangle, S³):
// their names, defaults, ranges and which given values could not be used. Apart from url-state.ts
// (the app's and the calculator's parameters) so that the calculator's first paint does not load
// the number and vector formats of the 3D views (src/scene/view-params.ts) and src/math with them.
//
// Reading never throws: a missing or malformed value falls back to the default.
import type { Quat, Vec3 } from '../math';
import { lengthVec3 } from '../math';
import { UNITS, type SignedUnit, type Unit } from '../scene/hamilton-model';
import {
  DEFAULT_KEYS,
  DEFAULT_ROTATION,
  DEFAULT_S3,
  decimal,
  formatKeys,
  formatNumber,
  formatQuat,
  formatVec3,
  parseAxis,
  parseKeys,
  usableAxis,
  parseNumber,
  parseUnitQuat,
  parseVec3,
  type EulerDegrees,
} from '../scene/view-params';
import type { ParamChanges, ViewName } from './url-state';

// ---- The 3D views (angles in degrees, vectors as `x,y,z`, decimal point `.`) ----

/** A 3D view's camera: `cam` (every view), `qcam` (the gimbal view's quaternion scene). */
export type CameraParam = 'cam' | 'qcam';

/** A camera position, null when malformed, too far or at the origin (no view direction). */
function parseCamera(raw: string | null): Vec3 | null {
  const cam = parseVec3(raw);
  return cam && lengthVec3(cam) > 1e-6 ? cam : null;
}

/** Camera position from `cam`, null when absent, malformed or at the origin (no view direction). */
export function readCamera(params: URLSearchParams): Vec3 | null {
  return parseCamera(params.get('cam'));
}

/** The gimbal view's second camera, `qcam`, null when absent or malformed. */
export function readQuatCamera(params: URLSearchParams): Vec3 | null {
  return parseCamera(params.get('qcam'));
}

/** The ranges numeric view parameters are clamped to. */
const RANGES = {
  angle: [-720, 720],
  alpha: [-180, 180],
  beta: [-90, 90],
  gamma: [-180, 180],
  t: [0, 1],
  dur: [0.5, 120],
} as const satisfies Record<string, readonly [number, number]>;

function readRanged(params: URLSearchParams, name: keyof typeof RANGES, fallback: number): number {
  const [min, max] = RANGES[name];
  return parseNumber(params.get(name), fallback, min, max);
}

/** The change that remembers a camera position (already formatted `x,y,z`). */
export function cameraChange(param: CameraParam, position: string): ParamChanges {
  return { [param]: position };
}

/** A turn as the axis–angle views (rotation, S³) keep it: `axis=x,y,z&angle=degrees`. */
export interface TurnSettings {
  /** Rotation axis (not necessarily unit length, never zero). */
  readonly axis: Vec3;
  /** Angle in degrees, counter-clockwise about the axis by the right-hand rule. */
  readonly angleDeg: number;
}

/** `axis` and `angle`, each falling back to `fallback`'s on its own. */
function readTurn(params: URLSearchParams, fallback: TurnSettings): TurnSettings {
  return {
    axis: parseAxis(params.get('axis')) ?? fallback.axis,
    angleDeg: readRanged(params, 'angle', fallback.angleDeg),
  };
}

const turnChanges = (t: TurnSettings): ParamChanges => ({
  axis: formatVec3(t.axis),
  angle: formatNumber(t.angleDeg),
});

export interface RotationSettings extends TurnSettings {
  readonly point: Vec3;
  /** Run the turn once when opened (`play=1`). */
  readonly play: boolean;
}

/** The rotation view: `axis=0,0,-1&angle=60&point=0,2,6&play=1`. */
export function readRotationParams(params: URLSearchParams): RotationSettings {
  return {
    ...readTurn(params, DEFAULT_ROTATION),
    point: parseVec3(params.get('point')) ?? DEFAULT_ROTATION.point,
    play: params.get('play') === '1',
  };
}

export function rotationChanges(r: Omit<RotationSettings, 'play'>): ParamChanges {
  return { ...turnChanges(r), point: formatVec3(r.point) };
}

/** The gimbal view: `alpha=…&beta=…&gamma=…`, clamped to the sliders' ranges. */
export function readGimbalParams(params: URLSearchParams): EulerDegrees {
  return {
    alpha: readRanged(params, 'alpha', 30),
    beta: readRanged(params, 'beta', 20),
    gamma: readRanged(params, 'gamma', 20),
  };
}

export function gimbalChanges(angles: EulerDegrees): ParamChanges {
  return {
    alpha: formatNumber(angles.alpha),
    beta: formatNumber(angles.beta),
    gamma: formatNumber(angles.gamma),
  };
}

export interface InterpolationSettings {
  readonly keys: readonly EulerDegrees[];
  /** Position in [0, 1] from the first key (0) to the last (1). */
  readonly t: number;
  readonly play: boolean;
  /** Seconds for one run from the first to the last key. */
  readonly duration: number;
}

/** The interpolation view: `keys=a,b,g;a,b,g;…`, `t=0..1`, `play=0|1`, `dur=seconds`. */
export function readInterpolationParams(params: URLSearchParams): InterpolationSettings {
  return {
    keys: parseKeys(params.get('keys')) ?? DEFAULT_KEYS,
    t: readRanged(params, 't', 0),
    play: params.get('play') !== '0',
    duration: readRanged(params, 'dur', 6),
  };
}

/** Changes of the interpolation view; `playing: true` removes `play` (playing is the default). */
export function interpolationChanges(changes: {
  readonly t?: number;
  readonly playing?: boolean;
  readonly keys?: readonly EulerDegrees[];
}): ParamChanges {
  const out: ParamChanges = {};
  if (changes.playing !== undefined) out.play = changes.playing ? null : '0';
  if (changes.t !== undefined) out.t = formatNumber(changes.t, 3);
  if (changes.keys !== undefined) out.keys = formatKeys(changes.keys);
  return out;
}

export interface HamiltonSettings {
  readonly a: SignedUnit;
  readonly b: SignedUnit;
}

/** A factor `1`, `i`, `j`, `k` with an optional leading `-` (or `−`). */
function parseUnit(raw: string | null): SignedUnit | null {
  if (raw === null) return null;
  const negative = raw.startsWith('-') || raw.startsWith('−');
  const unit = raw.replace(/^[-−]/, '');
  return (UNITS as readonly string[]).includes(unit) ? { unit: unit as Unit, negative } : null;
}

const formatUnit = (u: SignedUnit) => `${u.negative ? '-' : ''}${u.unit}`;

/** The Hamilton triangle: `a=i&b=-j` (default i · j). */
export function readHamiltonParams(params: URLSearchParams): HamiltonSettings {
  return {
    a: parseUnit(params.get('a')) ?? { unit: 'i', negative: false },
    b: parseUnit(params.get('b')) ?? { unit: 'j', negative: false },
  };
}

export function hamiltonChanges(h: HamiltonSettings): ParamChanges {
  return { a: formatUnit(h.a), b: formatUnit(h.b) };
}

export interface S3Settings extends TurnSettings {
  /** The ends of the interpolation path, unit quaternions (q is the turn, as in the rotation view). */
  readonly a: Quat;
  readonly b: Quat;
}

/** The S³ view: `axis=1,1,1&angle=120` (q, as the rotation view has it), `a=w,x,y,z&b=w,x,y,z`. */
export function readS3Params(params: URLSearchParams): S3Settings {
  return {
    ...readTurn(params, DEFAULT_S3),
    a: parseUnitQuat(params.get('a')) ?? DEFAULT_S3.a,
    b: parseUnitQuat(params.get('b')) ?? DEFAULT_S3.b,
  };
}

export function s3Changes(s: S3Settings): ParamChanges {
  return { ...turnChanges(s), a: formatQuat(s.a), b: formatQuat(s.b) };
}

// ---- Which of a view's parameters could not be used as given ----

/** True when a parameter's text is usable as it stands (not replaced by a default, not clamped). */
type ParamCheck = (raw: string) => boolean;

const inRange =
  (name: keyof typeof RANGES): ParamCheck =>
  (raw) => {
    const [min, max] = RANGES[name];
    const value = decimal(raw);
    return value >= min && value <= max;
  };
const ranged = (...names: (keyof typeof RANGES)[]) =>
  Object.fromEntries(names.map((name) => [name, inRange(name)]));
const isCamera: ParamCheck = (raw) => parseCamera(raw) !== null;

// an axis replaced by its unit vector (1e200,0,0) was not used as given either
const isAxis: ParamCheck = (raw) => {
  const v = parseVec3(raw, Number.MAX_VALUE);
  return v !== null && usableAxis(v) === v;
};
// a quaternion is normalized as the view says; only one that cannot be (malformed, zero) is refused
const isUnitQuat: ParamCheck = (raw) => parseUnitQuat(raw) !== null;

const PARAM_CHECKS: Partial<Record<ViewName, Record<string, ParamCheck>>> = {
  rotation: {
    axis: isAxis,
    ...ranged('angle'),
    point: (raw) => parseVec3(raw) !== null,
    cam: isCamera,
  },
  gimbal: { ...ranged('alpha', 'beta', 'gamma'), cam: isCamera, qcam: isCamera },
  interpolation: { keys: (raw) => parseKeys(raw) !== null, ...ranged('t', 'dur'), cam: isCamera },
  hamilton: { a: (raw) => parseUnit(raw) !== null, b: (raw) => parseUnit(raw) !== null },
  s3: { axis: isAxis, ...ranged('angle'), a: isUnitQuat, b: isUnitQuat, cam: isCamera, qcam: isCamera },
};

/**
 * The names of `view`'s parameters in `params` whose values were malformed, not finite or out of
 * range, so that the view shows a default or a clamped value instead (and can say so).
 */
export function rejectedParams(view: ViewName, params: URLSearchParams): string[] {
  const checks = PARAM_CHECKS[view] ?? {};
  return Object.entries(checks)
    .filter(([name, check]) => {
      const raw = params.get(name);
      return raw !== null && !check(raw);
    })
    .map(([name]) => name);
}
