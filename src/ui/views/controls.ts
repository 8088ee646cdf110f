// Small labelled form controls shared by the views, and the WebGL-or-message guard. Text goes in
// through h() (textContent), never innerHTML.
import type { Lang } from '../../i18n/lang';
import { common } from '../../i18n/views-strings';
import { hardening, rejectedParamsMessage } from '../../i18n/hardening-strings';
import { WebglUnavailableError, webgl2Available } from '../../scene/graphics-probe';
import { vec3, type Vec3 } from '../../math';
import { usableAxis } from '../../scene/view-params';
import { h } from '../dom';
import type { ParamChanges, ViewName } from '../url-state';
import { rejectedParams } from '../url-state-views';
import { addScenePngExport } from './scene-export';

let uid = 0;
/** A unique id for label/input pairs. */
export function nextId(prefix: string): string {
  return `${prefix}-${++uid}`;
}

/** A number in the page's language (German decimal comma), at most `digits` decimals. */
export function formatLocal(value: number, lang: Lang, digits = 3): string {
  const v = Math.abs(value) < 0.5 * 10 ** -digits ? 0 : value;
  return v.toLocaleString(lang, { maximumFractionDigits: digits, minimumFractionDigits: 0 });
}

export interface SliderField {
  readonly element: HTMLElement;
  readonly range: HTMLInputElement;
  readonly number: HTMLInputElement;
  set(value: number): void;
}

/**
 * A range slider with a number box beside it, both labelled, kept in step. `onChange` gets every
 * valid value (from either); an empty or non-numeric box is ignored until it is valid again.
 */
export function sliderField(
  label: string,
  value: number,
  range: { min: number; max: number; step: number },
  onChange: (value: number) => void,
  testId?: string,
): SliderField {
  const id = nextId('slider');
  const attrs = { min: String(range.min), max: String(range.max), step: String(range.step) };
  const slider = h('input', { type: 'range', id, ...attrs, value: String(value), 'data-testid': testId });
  const number = h('input', {
    type: 'number',
    ...attrs,
    step: 'any',
    value: String(value),
    'aria-label': label,
    'data-testid': testId ? `${testId}-number` : undefined,
  });
  slider.addEventListener('input', () => {
    number.value = slider.value;
    onChange(Number(slider.value));
  });
  number.addEventListener('input', () => {
    const v = number.valueAsNumber;
    if (!Number.isFinite(v)) return;
    const clamped = Math.min(range.max, Math.max(range.min, v));
    slider.value = String(clamped);
    onChange(clamped);
  });
  const element = h('div', { class: 'field slider-field' }, h('label', { for: id }, label), slider, number);
  return {
    element,
    range: slider,
    number,
    set(v) {
      slider.value = String(v);
      number.value = String(Math.round(v * 1000) / 1000);
    },
  };
}

export interface Vec3Field {
  readonly element: HTMLFieldSetElement;
  set(v: Vec3): void;
}

/** Three labelled number inputs x, y, z in a fieldset; `onChange` gets the vector or null when a box is not a number. */
export function vec3Field(
  legend: string,
  value: Vec3,
  onChange: (v: Vec3 | null) => void,
  testId: string,
): Vec3Field {
  const inputs = (['x', 'y', 'z'] as const).map((name) =>
    h('input', {
      type: 'number',
      step: 'any',
      value: String(value[name]),
      'aria-label': `${legend}: ${name}`,
      'data-testid': `${testId}-${name}`,
    }),
  );
  const read = () => {
    const [x, y, z] = inputs.map((i) => i.valueAsNumber) as [number, number, number];
    onChange([x, y, z].every(Number.isFinite) ? vec3(x, y, z) : null);
  };
  inputs.forEach((i) => i.addEventListener('input', read));
  const element = h(
    'fieldset',
    { class: 'field vec3-field' },
    h('legend', {}, legend),
    ...inputs.map((input, k) => h('label', {}, h('span', { class: 'coord' }, 'xyz'[k]), input)),
  );
  return {
    element,
    set(v) {
      inputs[0]!.value = String(v.x);
      inputs[1]!.value = String(v.y);
      inputs[2]!.value = String(v.z);
    },
  };
}

/**
 * The message line under a group of fields, and `accept` for a valid change: the message is
 * cleared, the change made, then `changed` runs. Refusals write their text into `element`.
 */
export function fieldMessage(changed: () => void): {
  readonly element: HTMLElement;
  readonly accept: (change: () => void) => void;
} {
  const element = h('p', { class: 'field-error', role: 'status', 'aria-live': 'polite' });
  return {
    element,
    accept: (change) => {
      element.textContent = '';
      change();
      changed();
    },
  };
}

/**
 * The rotation-axis field of the axis–angle views: any finite direction will do (1e200 or 1e-200
 * become the unit vector along them); a malformed or zero one is refused with its text in `message`.
 */
export function axisField(
  legend: string,
  value: Vec3,
  lang: Lang,
  message: HTMLElement,
  accept: (axis: Vec3) => void,
): Vec3Field {
  return vec3Field(
    legend,
    value,
    (v) => {
      if (!v) return void (message.textContent = common.badNumber[lang]);
      const axis = usableAxis(v);
      if (!axis) return void (message.textContent = common.zeroAxis[lang]);
      accept(axis);
    },
    'axis',
  );
}

/** A button with text content. */
export function button(
  text: string,
  onClick: () => void,
  attrs: Record<string, string> = {},
): HTMLButtonElement {
  const b = h('button', { type: 'button', class: 'btn', ...attrs }, text);
  b.addEventListener('click', onClick);
  return b;
}

/**
 * The scene container every WebGL view draws into (`data-testid="scene"`). Its exported PNG is named
 * after `extraClass` without "-scene" (`rotation-scene` → `qlab-rotation-1080p.png`).
 */
export function sceneBox(label: string, extraClass = ''): HTMLElement {
  return h('div', {
    class: `scene view-scene ${extraClass}`.trim(),
    'data-testid': 'scene',
    'aria-label': label,
    role: 'group',
    'data-export-name': extraClass.replace(/-scene$/, '') || 'scene',
  });
}

/**
 * Runs `mount` when WebGL2 is available; otherwise (or when the browser refuses the renderer's
 * context) puts the bilingual "needs WebGL" message into `box`, with nothing on the console. Any
 * other failure is a bug: the box says the view failed, and the error goes to the console.
 * Returns null when there is no scene.
 */
export function withWebgl<T>(box: HTMLElement, lang: Lang, mount: () => T): T | null {
  const message = (text: string, testId: string) =>
    box.replaceChildren(h('p', { class: 'no-webgl', role: 'alert', 'data-testid': testId }, text));
  if (!webgl2Available()) {
    message(common.noWebgl[lang], 'no-webgl');
    return null;
  }
  try {
    const mounted = mount();
    addScenePngExport(box, lang);
    return mounted;
  } catch (error) {
    if (error instanceof WebglUnavailableError) message(common.noWebgl[lang], 'no-webgl');
    else {
      console.error('The scene failed to mount:', error);
      message(hardening.viewFailed[lang], 'view-failed');
    }
    return null;
  }
}

/**
 * The note under a view's controls naming the URL parameters it could not use as given (`view`'s
 * own, see url-state-views.ts), or null when all were fine.
 */
export function rejectedParamsNote(view: ViewName, params: URLSearchParams, lang: Lang): HTMLElement | null {
  const names = rejectedParams(view, params);
  if (names.length === 0) return null;
  return h(
    'p',
    { class: 'field-error', role: 'status', 'data-testid': 'param-notice' },
    rejectedParamsMessage(names, lang),
  );
}

/** True when the user asked the system for less motion (no autoplay then). */
export function prefersReducedMotion(): boolean {
  return window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
}

/**
 * Collects URL changes and writes them at most every `ms` milliseconds (browsers throttle
 * history.replaceState when a slider or an animation calls it on every frame).
 */
export function batchedParams(
  setParams: (changes: ParamChanges) => void,
  ms = 200,
): { set(changes: ParamChanges): void; flush(): void } {
  let pending: ParamChanges = {};
  let timer: ReturnType<typeof setTimeout> | null = null;
  const flush = () => {
    if (timer) clearTimeout(timer);
    timer = null;
    if (Object.keys(pending).length === 0) return;
    const changes = pending;
    pending = {};
    setParams(changes);
  };
  return {
    set(changes) {
      pending = { ...pending, ...changes };
      timer ??= setTimeout(flush, ms);
    },
    flush,
  };
}
