// The interpolation view (paper §5.1): Euler-angle lerp, nlerp, slerp and squad through the same
// keyframes, animated together. URL parameters (see src/ui/url-state-views.ts): `keys=a,b,g;…` (the
// paper's Euler angles in degrees), `t`, `play=0|1`, `dur` (seconds per run), `cam`.
// A keyframe can be posed: its row's "Pose" toggle shows it (t at that key, the animation paused)
// and turns the four aeroplanes into arcballs; dragging one turns the keyframe, and its fields, the
// text form and `keys` follow live (interpolation-pose.ts gives the angles).
import './views.css';
import type { Lang } from '../../i18n/lang';
import { poseStrings as ps } from '../../i18n/pose-strings';
import { interpolationStrings as s } from '../../i18n/views-strings';
import {
  INTERPOLATION_METHODS,
  keyOrientation,
  keyframes,
  type InterpolationMethod,
} from '../../scene/interpolation-model';
import { poseFollower } from '../../scene/interpolation-pose';
import type { EulerDegrees } from '../../scene/view-params';
import { METHOD_COLORS, createInterpolationScene } from '../../scene/interpolation-scene';
import { h } from '../dom';
import { cameraChange, interpolationChanges, readCamera, readInterpolationParams } from '../url-state-views';
import type { MountView } from '../view-contract';
import {
  batchedParams,
  prefersReducedMotion,
  rejectedParamsNote,
  sceneBox,
  sliderField,
  withWebgl,
} from './controls';
import { keyframeEditor } from './keyframe-editor';
import { orbitHint, playToggle, sceneOptions, viewSection } from './view-parts';

/** The four methods' colours beside their names. */
function legend(names: Record<InterpolationMethod, string>, lang: Lang): HTMLElement {
  return h(
    'ul',
    { class: 'legend', 'aria-label': s.legend[lang] },
    ...INTERPOLATION_METHODS.map((m) =>
      h(
        'li',
        {},
        h('span', {
          class: 'swatch',
          style: `background:#${METHOD_COLORS[m].toString(16).padStart(6, '0')}`,
        }),
        names[m],
      ),
    ),
  );
}

/** The line under the editor that says what posing does, and which keyframe is posed. */
function poseHint(lang: Lang) {
  const element = h(
    'p',
    { class: 'hint pose-hint', role: 'status', 'data-testid': 'pose-hint' },
    ps.idle[lang],
  );
  return {
    element,
    show(index: number | null, key?: EulerDegrees) {
      if (index === null || !key) return void (element.textContent = ps.idle[lang]);
      // gimbal lock at β = ±90° (+ whole turns): cos β = 0, the sign of sin β tells which
      const b = (key.beta * Math.PI) / 180;
      const lock = Math.abs(Math.cos(b)) < 1e-9 ? (Math.sin(b) > 0 ? ps.lockedPlus : ps.lockedMinus) : null;
      element.textContent = `${ps.posingStart[lang]} ${index + 1} ${ps.posing[lang]}${lock ? ` ${lock[lang]}` : ''}`;
      element.dataset.locked = String(lock !== null);
    },
  };
}

export const mountInterpolationView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams);
  const settings = readInterpolationParams(context.params);
  /** The position shown, 0 (first key) to 1 (last); while playing it runs on to 1.25 (a pause). */
  let t = settings.t;
  const names = { euler: s.euler[lang], nlerp: s.nlerp[lang], slerp: s.slerp[lang], squad: s.squad[lang] };

  let current: EulerDegrees[] = [...settings.keys];
  /** The keyframe being posed by dragging, or null. */
  let posedAt: number | null = null;
  const hint = poseHint(lang);
  const pose = poseFollower(
    () => (posedAt === null ? null : current[posedAt]!),
    (key) => editor.setPosed(key),
    () => url.flush(),
  );

  const box = sceneBox(s.sceneLabel[lang], 'interpolation-scene');
  const scene = withWebgl(box, lang, () =>
    createInterpolationScene(box, keyframes(settings.keys), {
      ...sceneOptions(lang, s.sceneLabel[lang], readCamera(context.params), (cam) =>
        url.set(cameraChange('cam', cam)),
      ),
      names,
      pose,
    }),
  );

  const player = playToggle(lang, scene !== null, {
    start() {
      editor.pose(null); // playing ends posing: the pose is no longer what is shown
      url.set(interpolationChanges({ playing: true }));
      if (t >= 1) t = 0;
      scene?.host.setAnimation((delta) => {
        // One run takes `duration` seconds; at the end it waits a moment and starts again.
        t += delta / (settings.duration * 1000);
        const shown = Math.min(t, 1);
        if (t > 1.25) t = 0;
        scene.show(shown);
        tField.set(shown);
        return true;
      });
    },
    stop() {
      scene?.host.setAnimation(null);
      url.set(interpolationChanges({ playing: false, t }));
    },
  });
  const tField = sliderField(
    s.t[lang],
    t,
    { min: 0, max: 1, step: 0.001 },
    (v) => {
      player.pause();
      editor.pose(null);
      t = v;
      scene?.show(t);
      url.set(interpolationChanges({ t }));
    },
    't',
  );
  /** Shows the posed keyframe (t at its key, paused) and the arcballs, or ends posing (null). */
  const showPosed = (index: number | null) => {
    posedAt = index;
    const key = index === null ? undefined : current[index];
    hint.show(index, key);
    if (index === null || !key) return void scene?.pose(null);
    player.pause();
    t = index / (current.length - 1);
    tField.set(t);
    scene?.show(t);
    scene?.pose(keyOrientation(key));
    url.set(interpolationChanges({ t }));
  };
  const editor = keyframeEditor(
    settings.keys,
    lang,
    (next) => {
      current = next;
      scene?.setKeys(keyframes(next));
      url.set(interpolationChanges({ keys: next }));
      const key = posedAt === null ? undefined : next[posedAt];
      if (key) {
        scene?.pose(keyOrientation(key));
        hint.show(posedAt, key);
      }
    },
    scene ? { posed: showPosed } : undefined,
  );

  container.replaceChildren(
    viewSection({
      id: 'interpolation',
      title: s.title[lang],
      intro: s.intro[lang],
      embedded: context.embedded,
      lang,
      picture: h('div', {}, box, legend(names, lang)),
      panel: [
        tField.element,
        h('div', { class: 'play-row' }, player.button),
        editor.element,
        scene ? hint.element : null,
        h('p', { class: 'hint' }, s.whatToSee[lang]),
        orbitHint(lang, context.embedded),
        rejectedParamsNote('interpolation', context.params, lang),
      ],
    }),
  );
  scene?.show(t);
  if (settings.play && !prefersReducedMotion()) player.play();
  return {
    dispose() {
      url.flush();
      scene?.dispose();
    },
  };
};
