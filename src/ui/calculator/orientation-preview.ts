// Beside the result: a rotation on a small aeroplane, with its numbers. For a rotation q·p·q* that
// is q (the result is the turned point, no rotation); for any other quaternion result the result
// read as a rotation (q/‖q‖). three.js is loaded only after the first derivation is on screen.
import type { Quat } from '../../math/quat';
import { exactEquals, normalize, quat } from '../../math/quat';
import { calc } from '../../i18n/calc-strings';
import { preview } from '../../i18n/phone-strings';
import type { Lang } from '../../i18n/lang';
import { toNumber } from '../../algebra';
import type { Value } from '../../symbolic';
import type { OrientationView } from '../../scene/orientation-view';
import { h } from '../dom';

/** The value as a float quaternion when it is a quaternion with numbers only and not zero. */
export function asRotation(value: Value): Quat | null {
  if (value.kind !== 'quaternion') return null;
  const [s, x, y, z] = [value.s, value.x, value.y, value.z].map((c) => toNumber(c));
  if ([s, x, y, z].some((c) => c === null || c === undefined || !Number.isFinite(c))) return null;
  const q = quat(s!, x!, y!, z!);
  return q.s === 0 && q.x === 0 && q.y === 0 && q.z === 0 ? null : q;
}

/** One formatter per language: `toLocaleString` with options builds a new one on every call. */
const formatters = new Map<Lang, Intl.NumberFormat>();

function formatQuat(q: Quat, lang: Lang): string {
  let format = formatters.get(lang);
  if (!format) {
    format = new Intl.NumberFormat(lang, { minimumFractionDigits: 3, maximumFractionDigits: 3 });
    formatters.set(lang, format);
  }
  const n = (v: number) => format.format(v);
  const sep = lang === 'de' ? ';' : ',';
  return `[${n(q.s)}${sep} (${n(q.x)}${sep} ${n(q.y)}${sep} ${n(q.z)})]`;
}

/** Runs `task` once the page has painted and is idle (in browsers without requestIdleCallback: soon). */
function afterPaint(task: () => void): void {
  if ('requestIdleCallback' in window) requestIdleCallback(task, { timeout: 1500 });
  else setTimeout(task, 200);
}

/** Runs `task` once the next frame is painted (a task queued from the frame's callback). */
function afterFrame(task: () => void): void {
  requestAnimationFrame(() => setTimeout(task));
}

export interface OrientationPreview {
  readonly element: HTMLElement;
  /**
   * Shows `value` read as a rotation; with `rotation` (the q of a calculated q·p·q*) that q instead,
   * or nothing when q has no numbers.
   */
  show(value: Value | null, rotation?: Value | null): void;
  dispose(): void;
}

export function createOrientationPreview(lang: Lang): OrientationPreview {
  const box = h('div', {
    class: 'scene preview-scene',
    'data-testid': 'scene',
    'data-export-name': 'calc-preview',
  });
  const caption = h('span', { class: 'preview-caption' }, calc.asRotation[lang]);
  // The target's numbers, not the animation's: they stay put while the aeroplane turns.
  const readout = h('output', { class: 'readout', 'data-testid': 'orientation' });
  const element = h(
    'figure',
    { class: 'preview', hidden: true },
    box,
    h('figcaption', {}, caption, ' ', readout),
  );
  let view: OrientationView | null = null;
  let loading: Promise<void> | null = null;
  let latest: Quat | null = null;
  let disposed = false;

  // Both imports pull in three.js, so both wait until a result is there to show.
  const load = () =>
    (loading ??= Promise.all([import('../../scene/orientation-view'), import('../views/controls')]).then(
      ([{ mountOrientationView }, { prefersReducedMotion, withWebgl }]) => {
        if (disposed) return;
        view = withWebgl(box, lang, () =>
          mountOrientationView(box, {
            label: box.dataset.label ?? calc.asRotationLabel[lang],
            lostMessage: calc.webglLost[lang],
            still: prefersReducedMotion(),
          }),
        );
        view?.setTarget(latest);
      },
    )).catch(() => {
      // The 3D chunk did not load (offline without it, say): the calculator does without.
      element.remove();
    });

  let retargeting = false;
  const retargetAfterFrame = () => {
    if (retargeting) return;
    retargeting = true;
    afterFrame(() => {
      retargeting = false;
      if (!disposed) view?.setTarget(latest);
    });
  };

  return {
    element,
    show(value, rotation) {
      const ofRotation = rotation !== undefined && rotation !== null;
      const before = latest;
      latest = ofRotation ? asRotation(rotation) : value ? asRotation(value) : null;
      element.hidden = latest === null;
      element.dataset.reads = ofRotation ? 'rotation' : 'result';
      if (latest === null) return;
      caption.textContent = ofRotation ? preview.rotationQ[lang] : calc.asRotation[lang];
      box.dataset.label = ofRotation ? preview.rotationQLabel[lang] : calc.asRotationLabel[lang];
      readout.textContent = formatQuat(normalize(latest), lang);
      // The same target (a keystroke in p of q·p·q*): no new turn, whose frames would cost the
      // keystroke's frame time. A new one starts once the keystroke's frame is painted: drawing
      // the scene (software WebGL on many lecture PCs) would otherwise lengthen that frame.
      if (view) {
        if (!before || !exactEquals(before, latest)) retargetAfterFrame();
      }
      // three.js waits until the derivation is on screen and the browser is idle.
      else if (!loading) afterPaint(() => void load());
    },
    dispose() {
      disposed = true;
      view?.dispose();
    },
  };
}
