// The pieces every scene view is built from: the section with its title and intro, the options a
// 3D scene gets, a play/pause button, and the quaternion readout. One definition each, so the views
// look and behave alike.
import type { Quat, Vec3 } from '../../math';
import type { Lang } from '../../i18n/lang';
import { lecture } from '../../i18n/lecture-strings';
import { common } from '../../i18n/views-strings';
import { h } from '../dom';
import type { ParamChanges } from '../url-state';
import { cameraChange, readQuatCamera } from '../url-state-views';
import { button, formatLocal, withWebgl } from './controls';

export interface ViewSection {
  /** Used for the heading's id (`${id}-title`). */
  readonly id: string;
  readonly title: string;
  /** The paragraph under the title; left out in an embed, where the slide says it. */
  readonly intro: string;
  readonly embedded: boolean;
  /** The language of the embed's panel toggle. */
  readonly lang: Lang;
  /** `scene-layout` (scene beside the panel) unless the view lays out its own way. */
  readonly layoutClass?: string;
  /** The picture side: the scene(s) and what goes under them. */
  readonly picture: Node;
  /** The control panel's children, top to bottom (null and '' are left out). */
  readonly panel: readonly (Node | string | null)[];
}

/**
 * The button that folds an embed's control panel over the picture and away again. Only small frames
 * show it (styles.css, "Embedded views"); larger ones have the panel beside the picture.
 */
function panelToggle(panel: HTMLElement, lang: Lang): HTMLButtonElement {
  const toggle = h(
    'button',
    {
      type: 'button',
      class: 'btn panel-toggle',
      'aria-expanded': 'false',
      'aria-controls': panel.id,
      'data-testid': 'panel-toggle',
    },
    lecture.controls[lang],
  );
  toggle.addEventListener('click', () => {
    const open = toggle.getAttribute('aria-expanded') !== 'true';
    toggle.setAttribute('aria-expanded', String(open));
    panel.classList.toggle('panel-open', open);
  });
  return toggle;
}

/** The view's section: title, intro, then picture and control panel side by side. */
export function viewSection(view: ViewSection): HTMLElement {
  const titleId = `${view.id}-title`;
  const panel = h('div', { class: 'panel', id: `${view.id}-panel` }, ...view.panel);
  return h(
    'section',
    { class: 'scene-view', 'aria-labelledby': titleId },
    h(
      'div',
      { class: 'view-head' },
      h('h2', { id: titleId }, view.title),
      view.embedded ? panelToggle(panel, view.lang) : null,
    ),
    view.embedded ? null : h('p', { class: 'view-intro' }, view.intro),
    h('div', { class: view.layoutClass ?? 'scene-layout' }, view.picture, panel),
  );
}

/** The orbit hint under a panel, which an embed leaves out (the presenter knows it). */
export function orbitHint(lang: Lang, embedded: boolean): HTMLElement | null {
  return embedded ? null : h('p', { class: 'hint' }, common.orbitHint[lang]);
}

/** What every 3D scene is given: its label (with the orbit hint), the lost-context message, its camera. */
export interface SceneOptions {
  label: string;
  lostMessage: string;
  camera: Vec3 | null;
  saveCamera: (cam: string) => void;
}

/** The {@link SceneOptions} of a scene labelled `label`, starting at `camera`. */
export function sceneOptions(
  lang: Lang,
  label: string,
  camera: Vec3 | null,
  saveCamera: (cam: string) => void,
): SceneOptions {
  return {
    label: `${label}. ${common.orbitHint[lang]}`,
    lostMessage: common.contextLost[lang],
    camera,
    saveCamera,
  };
}

/** Where {@link quatCameraScene} is: beside which scene, in which language, and the URL it works with. */
export interface QuatCameraPlace {
  /** The view's main scene; null when it has none (no WebGL). */
  readonly beside: unknown;
  readonly lang: Lang;
  readonly label: string;
  readonly params: URLSearchParams;
  readonly url: { set(changes: ParamChanges): void };
}

/**
 * The second picture beside a view's main scene (the gimbal view's aeroplanes, the S³ view's double
 * cover) on the quaternion camera `qcam`, read from the URL and saved to it. Mounted only when the
 * main scene is: without WebGL one "needs WebGL" message is enough, so `box` leaves the page and
 * the result is null.
 */
export function quatCameraScene<T>(
  box: HTMLElement,
  place: QuatCameraPlace,
  mount: (options: SceneOptions) => T,
): T | null {
  const { beside, lang, label, params, url } = place;
  if (beside === null) {
    box.remove();
    return null;
  }
  const saveCamera = (cam: string) => url.set(cameraChange('qcam', cam));
  return withWebgl(box, lang, () => mount(sceneOptions(lang, label, readQuatCamera(params), saveCamera)));
}

/** `q = [s; (x; y; z)]` with the page's decimal separator. */
export function quatText(q: Quat, lang: Lang): string {
  const n = (v: number) => formatLocal(v, lang);
  return `q = [${n(q.s)}; (${n(q.x)}; ${n(q.y)}; ${n(q.z)})]`;
}

export interface PlayToggle {
  /** The Play/Pause button (`data-testid="play"`). */
  readonly button: HTMLButtonElement;
  readonly playing: boolean;
  play(): void;
  pause(): void;
  /** The animation ended by itself: the button offers Play again. */
  ended(): void;
}

/**
 * A Play/Pause button over an animation. `start` runs when playing begins (not when there is no
 * scene to play in: `canPlay` false), `stop` when the user pauses or the view interrupts it.
 */
export function playToggle(
  lang: Lang,
  canPlay: boolean,
  animation: { start(): void; stop(): void },
): PlayToggle {
  let playing = false;
  const setPlaying = (value: boolean) => {
    playing = value;
    toggle.textContent = value ? common.pause[lang] : common.play[lang];
  };
  const play = () => {
    if (!canPlay) return;
    setPlaying(true);
    animation.start();
  };
  const pause = () => {
    if (!playing) return;
    setPlaying(false);
    animation.stop();
  };
  const toggle = button(common.play[lang], () => (playing ? pause() : play()), { 'data-testid': 'play' });
  return {
    button: toggle,
    get playing() {
      return playing;
    },
    play,
    pause,
    ended: () => setPlaying(false),
  };
}

/** What draws a view's frames (the scene's renderer host): one step per frame until it says stop. */
interface AnimationHost {
  setAnimation(step: ((deltaMs: number) => boolean) | null): void;
}

/**
 * A Play button for an animation that runs once, t from 0 to 1 in `durationMs`, drawn frame by
 * frame by `host`: `show(t)` draws the frame, `rest()` what stays when it is stopped.
 */
export function playOnce(
  lang: Lang,
  host: AnimationHost | undefined,
  durationMs: number,
  show: (t: number) => void,
  rest: () => void,
): PlayToggle {
  const player = playToggle(lang, host !== undefined, {
    start() {
      let elapsed = 0;
      host?.setAnimation((delta) => {
        elapsed += delta;
        const t = Math.min(1, elapsed / durationMs);
        show(t);
        if (t >= 1) player.ended();
        return t < 1;
      });
    },
    stop() {
      host?.setAnimation(null);
      rest();
    },
  });
  return player;
}
