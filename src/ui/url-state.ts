// The app's state lives in the URL, so that a reload, a shared link or a lecture slide shows the same
// thing. This module is the one place that knows the parameter names and their defaults: the app's
// (view, lang, expr, …) and the views' own (axis, alpha, keys, a, …). Views read and write their
// parameters through the functions here; the number and vector formats come from
// src/scene/view-params.ts, which knows no names.
//
// Reading never throws: a missing or malformed value falls back to the default.
import { isLang, type Lang } from '../i18n/lang';
import { lengthVec3, radToDeg, type Quat, type Vec3 } from '../math';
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

/** Changes for `ViewContext.setParams`: a value per parameter name, null to remove it. */
export type ParamChanges = Record<string, string | null>;

export const VIEWS = [
  'calc',
  'rotation',
  'gimbal',
  'interpolation',
  'hamilton',
  'chapter-2',
  'chapter-3',
  'chapter-4',
  'chapter-5',
  'check',
  's3',
] as const;
export type ViewName = (typeof VIEWS)[number];

export type Notation = 'sum' | 'bracket';
export type NumberMode = 'exact' | 'decimal';
export type ReadingMode = 'all' | 'step';
export type Theme = 'light' | 'dark' | 'system';
/** What the calculator shows: everything, or (for slides) only the derivation. */
export type CalcPanels = 'all' | 'derivation';

export interface AppState {
  readonly view: ViewName;
  /** Language from the URL, or null to use the remembered/browser language. */
  readonly lang: Lang | null;
  /** The calculator's expression, or null when the URL has none. */
  readonly expr: string | null;
  readonly notation: Notation;
  readonly numbers: NumberMode;
  readonly mode: ReadingMode;
  /** Step shown in step-by-step mode, 1-based; null for "the last one". */
  readonly step: number | null;
  readonly embed: boolean;
  readonly present: boolean;
  readonly theme: Theme;
  readonly show: CalcPanels;
}

export const DEFAULT_STATE: AppState = {
  view: 'calc',
  lang: null,
  expr: null,
  notation: 'sum',
  numbers: 'exact',
  mode: 'all',
  step: null,
  embed: false,
  present: false,
  theme: 'system',
  show: 'all',
};

function oneOf<T extends string>(value: string | null, allowed: readonly T[], fallback: T): T {
  return allowed.includes(value as T) ? (value as T) : fallback;
}

function flag(value: string | null): boolean {
  return value === '1' || value === 'true';
}

/** Reads the state from a query string; unknown or malformed values fall back to the defaults. */
export function readState(search: string | URLSearchParams): AppState {
  const params = typeof search === 'string' ? new URLSearchParams(search) : search;
  const lang = params.get('lang');
  const step = Number.parseInt(params.get('step') ?? '', 10);
  return {
    view: oneOf(params.get('view'), VIEWS, DEFAULT_STATE.view),
    lang: isLang(lang) ? lang : null,
    expr: params.get('expr'),
    notation: oneOf(params.get('notation'), ['sum', 'bracket'] as const, DEFAULT_STATE.notation),
    numbers: oneOf(params.get('numbers'), ['exact', 'decimal'] as const, DEFAULT_STATE.numbers),
    mode: oneOf(params.get('mode'), ['all', 'step'] as const, DEFAULT_STATE.mode),
    step: Number.isSafeInteger(step) && step >= 1 ? step : null,
    embed: flag(params.get('embed')),
    present: flag(params.get('present')),
    theme: oneOf(params.get('theme'), ['light', 'dark', 'system'] as const, DEFAULT_STATE.theme),
    show: oneOf(params.get('show'), ['all', 'derivation'] as const, DEFAULT_STATE.show),
  };
}

/**
 * The parameters for `changes` of the app state, ready for `setParams` or a link: a value equal to
 * its default becomes null (removed), so that shared links stay short.
 */
export function stateChanges(changes: Partial<AppState>): ParamChanges {
  const out: ParamChanges = {};
  const set = (name: string, value: string | null | undefined, fallback: string | null) => {
    if (value !== undefined) out[name] = value === fallback ? null : value;
  };
  const bool = (value: boolean | undefined) => (value === undefined ? undefined : value ? '1' : null);
  set('view', changes.view, DEFAULT_STATE.view);
  set('lang', changes.lang, null);
  set('expr', changes.expr, null);
  set('notation', changes.notation, DEFAULT_STATE.notation);
  set('numbers', changes.numbers, DEFAULT_STATE.numbers);
  set('mode', changes.mode, DEFAULT_STATE.mode);
  set(
    'step',
    changes.step === undefined ? undefined : changes.step === null ? null : String(changes.step),
    null,
  );
  set('embed', bool(changes.embed), null);
  set('present', bool(changes.present), null);
  set('theme', changes.theme, DEFAULT_STATE.theme);
  set('show', changes.show, DEFAULT_STATE.show);
  return out;
}

/** Applies parameter changes to `params` (null removes a parameter); returns `params`. */
export function applyChanges(params: URLSearchParams, changes: ParamChanges): URLSearchParams {
  for (const [name, value] of Object.entries(changes)) {
    if (value === null) params.delete(name);
    else params.set(name, value);
  }
  return params;
}

/**
 * Writes the state's non-default values into `params` (which may hold a view's own parameters, kept
 * as they are). Defaults are left out so that shared links stay short.
 */
export function writeState(
  state: AppState,
  params: URLSearchParams = new URLSearchParams(),
): URLSearchParams {
  return applyChanges(params, stateChanges(state));
}

/** The query string of a link that opens `expr` in the calculator. */
export function calculatorQuery(expr: string, lang: Lang): string {
  return new URLSearchParams({ view: 'calc', lang, expr }).toString();
}

// ---- Check my working (`view=check`): the task is `expr`, the student's lines `work` ----

/** The longest `work` read from a URL: as many lines as a student writes, not a flood. */
const MAX_WORK_LENGTH = 20000;

export interface CheckSettings {
  /** The student's lines of working, in order (empty lines kept: nothing typed is lost). */
  readonly lines: readonly string[];
  /** The chapter exercise being worked on (`exercise=2-1`), or null. */
  readonly exercise: string | null;
}

/** `work=line\nline…` (newline-separated, \r\n read too) and `exercise=id`. */
export function readCheckParams(params: URLSearchParams): CheckSettings {
  const work = (params.get('work') ?? '').slice(0, MAX_WORK_LENGTH);
  const exercise = params.get('exercise');
  return {
    lines: work === '' ? [] : work.split(/\r\n|\r|\n/),
    exercise: exercise !== null && /^[\w-]{1,40}$/.test(exercise) ? exercise : null,
  };
}

/** The change that keeps the lines in the URL; no lines (or only one empty one) remove `work`. */
export function workChange(lines: readonly string[]): ParamChanges {
  const work = lines.join('\n');
  return { work: work === '' ? null : work };
}

/** The query string that opens the check view on `task` (and, from a chapter, its exercise). */
export function checkQuery(task: string, lang: Lang, exercise?: string): string {
  return new URLSearchParams({
    view: 'check',
    lang,
    expr: task,
    ...(exercise !== undefined && { exercise }),
  }).toString();
}

/**
 * The origins whose pages may drive an embed (`?origin=a,b`), or null when the parameter is absent
 * or empty (then any origin may).
 */
export function readEmbedOrigins(params: URLSearchParams): string[] | null {
  const raw = params.get('origin');
  if (raw === null) return null;
  const origins = raw
    .split(',')
    .map((origin) => origin.trim())
    .filter((origin) => origin !== '');
  return origins.length > 0 ? origins : null;
}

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

export interface RotationSettings {
  /** Rotation axis (not necessarily unit length, never zero). */
  readonly axis: Vec3;
  /** Angle in degrees, counter-clockwise about the axis by the right-hand rule. */
  readonly angleDeg: number;
  readonly point: Vec3;
  /** Run the turn once when opened (`play=1`). */
  readonly play: boolean;
}

/** The rotation view: `axis=0,0,-1&angle=60&point=0,2,6&play=1`. */
export function readRotationParams(params: URLSearchParams): RotationSettings {
  return {
    axis: parseAxis(params.get('axis')) ?? DEFAULT_ROTATION.axis,
    angleDeg: readRanged(params, 'angle', DEFAULT_ROTATION.angleDeg),
    point: parseVec3(params.get('point')) ?? DEFAULT_ROTATION.point,
    play: params.get('play') === '1',
  };
}

export function rotationChanges(r: Omit<RotationSettings, 'play'>): ParamChanges {
  return { axis: formatVec3(r.axis), angle: formatNumber(r.angleDeg), point: formatVec3(r.point) };
}

/** What the calculator knows about a rotation q·p·q*: axis, angle in RADIANS, the point. */
export interface RotationLink {
  readonly axis: Vec3;
  readonly angle: number;
  readonly point: Vec3;
}

/**
 * The parameters that open the rotation view on this rotation, e.g. for a link
 * `?` + new URLSearchParams(rotationViewParams(r)). The calculator calls this.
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

/** The query string that opens the rotation view on `r` and turns it once. */
export function rotationViewQuery(r: RotationLink, lang: Lang): string {
  return new URLSearchParams({ ...rotationViewParams(r), lang, play: '1' }).toString();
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

export interface S3Settings {
  /** The turn q about `axis` (never zero) by `angleDeg` degrees, as in the rotation view. */
  readonly axis: Vec3;
  readonly angleDeg: number;
  /** The ends of the interpolation path, unit quaternions. */
  readonly a: Quat;
  readonly b: Quat;
}

/** The S³ view: `axis=1,1,1&angle=120` (q, as the rotation view has it), `a=w,x,y,z&b=w,x,y,z`. */
export function readS3Params(params: URLSearchParams): S3Settings {
  return {
    axis: parseAxis(params.get('axis')) ?? DEFAULT_S3.axis,
    angleDeg: readRanged(params, 'angle', DEFAULT_S3.angleDeg),
    a: parseUnitQuat(params.get('a')) ?? DEFAULT_S3.a,
    b: parseUnitQuat(params.get('b')) ?? DEFAULT_S3.b,
  };
}

export function s3Changes(s: S3Settings): ParamChanges {
  return {
    axis: formatVec3(s.axis),
    angle: formatNumber(s.angleDeg),
    a: formatQuat(s.a),
    b: formatQuat(s.b),
  };
}

// ---- Embeds ----

/** How an embedded calculator shows its input: in full, one compact line, or not at all. */
export type InputMode = 'full' | 'compact' | 'hidden';

/**
 * `input=full|compact|hidden`. A slide is derivation-first, so an embed defaults to `compact`, and
 * `show=derivation` (the older way to say it) to `hidden`; outside an embed the input is in full.
 */
export function readInputMode(params: URLSearchParams): InputMode {
  const state = readState(params);
  if (!state.embed) return 'full';
  const fallback: InputMode = state.show === 'derivation' ? 'hidden' : 'compact';
  return oneOf(params.get('input'), ['full', 'compact', 'hidden'] as const, fallback);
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
