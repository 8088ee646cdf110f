// The app's state lives in the URL, so that a reload, a shared link or a lecture slide shows the same
// thing. This module is the one place that knows the parameter names and their defaults.
import { isLang, type Lang } from '../i18n/lang';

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
 * Writes the state's non-default values into `params` (which may hold a view's own parameters, kept
 * as they are). Defaults are left out so that shared links stay short.
 */
export function writeState(
  state: AppState,
  params: URLSearchParams = new URLSearchParams(),
): URLSearchParams {
  const set = (name: string, value: string | null, fallback: string | null) => {
    if (value === null || value === fallback) params.delete(name);
    else params.set(name, value);
  };
  set('view', state.view, DEFAULT_STATE.view);
  set('lang', state.lang, null);
  set('expr', state.expr, null);
  set('notation', state.notation, DEFAULT_STATE.notation);
  set('numbers', state.numbers, DEFAULT_STATE.numbers);
  set('mode', state.mode, DEFAULT_STATE.mode);
  set('step', state.step === null ? null : String(state.step), null);
  set('embed', state.embed ? '1' : null, null);
  set('present', state.present ? '1' : null, null);
  set('theme', state.theme, DEFAULT_STATE.theme);
  set('show', state.show, DEFAULT_STATE.show);
  return params;
}
