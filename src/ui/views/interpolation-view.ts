// The interpolation view (paper §5.1): Euler-angle lerp, nlerp, slerp and squad through the same
// keyframes, animated together. URL parameters (see src/ui/url-state.ts): `keys=a,b,g;…` (the
// paper's Euler angles in degrees), `t`, `play=0|1`, `dur` (seconds per run), `cam`.
import './views.css';
import type { Lang } from '../../i18n/lang';
import { interpolationStrings as s } from '../../i18n/views-strings';
import { INTERPOLATION_METHODS, keyframes, type InterpolationMethod } from '../../scene/interpolation-model';
import { METHOD_COLORS, createInterpolationScene } from '../../scene/interpolation-scene';
import { h } from '../dom';
import { cameraChange, interpolationChanges, readCamera, readInterpolationParams } from '../url-state';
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

export const mountInterpolationView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams);
  const settings = readInterpolationParams(context.params);
  /** The position shown, 0 (first key) to 1 (last); while playing it runs on to 1.25 (a pause). */
  let t = settings.t;
  const names = { euler: s.euler[lang], nlerp: s.nlerp[lang], slerp: s.slerp[lang], squad: s.squad[lang] };

  const box = sceneBox(s.sceneLabel[lang], 'interpolation-scene');
  const scene = withWebgl(box, lang, () =>
    createInterpolationScene(box, keyframes(settings.keys), {
      ...sceneOptions(lang, s.sceneLabel[lang], readCamera(context.params), (cam) =>
        url.set(cameraChange('cam', cam)),
      ),
      names,
    }),
  );

  const player = playToggle(lang, scene !== null, {
    start() {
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
      t = v;
      scene?.show(t);
      url.set(interpolationChanges({ t }));
    },
    't',
  );
  const keys = keyframeEditor(settings.keys, lang, (next) => {
    scene?.setKeys(keyframes(next));
    url.set(interpolationChanges({ keys: next }));
  });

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
        keys.element,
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
