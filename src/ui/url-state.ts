// The app's state lives in the URL, so that a reload, a shared link or a lecture slide shows the same
// thing. This module and url-state-views.ts are the only places that know the parameter names and
// their defaults: here the app's (view, lang, expr, …), the calculator's, the check view's and the
// embed's; there the 3D views' own (axis, alpha, keys, a, …), apart so that the shell and the
// calculator do not load the 3D views' number and vector formats.
//
// Reading never throws: a missing or malformed value falls back to the default.
import { isLang, type Lang } from '../i18n/lang';
import { radToDeg } from '../math/polar';
import type { Vec3 } from '../math/vec3';
import { formatNumber, formatVec3 } from '../scene/url-numbers';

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

// ---- The calculator's link to the rotation view (the view's own parameters: url-state-views.ts) ----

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
