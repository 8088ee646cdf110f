// The interpolation view (issue 4 §2, paper §5.1): Euler-angle lerp, nlerp, slerp and squad through
// the same keyframes, animated together. URL parameters: `keys=a,b,g;…` (the paper's Euler angles in
// degrees), `t`, `play=0|1`, `dur` (seconds per run), `cam` (see src/scene/view-params.ts).
import './views.css';
import { common, interpolationStrings as s } from '../../i18n/views-strings';
import { INTERPOLATION_METHODS, keyframes } from '../../scene/interpolation-model';
import { METHOD_COLORS, createInterpolationScene } from '../../scene/interpolation-scene';
import {
  formatKeys,
  formatNumber,
  parseKeys,
  readCamera,
  readInterpolationParams,
} from '../../scene/view-params';
import { h } from '../dom';
import type { MountView } from '../view-contract';
import {
  batchedParams,
  button,
  nextId,
  prefersReducedMotion,
  sceneBox,
  sliderField,
  withWebgl,
} from './controls';

export const mountInterpolationView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams);
  const settings = readInterpolationParams(context.params);
  let frames = keyframes(settings.keys);
  let t = settings.t;
  const names = { euler: s.euler[lang], nlerp: s.nlerp[lang], slerp: s.slerp[lang], squad: s.squad[lang] };

  const box = sceneBox(s.sceneLabel[lang], 'interpolation-scene');
  const scene = withWebgl(box, lang, () =>
    createInterpolationScene(box, frames, {
      label: `${s.sceneLabel[lang]}. ${common.orbitHint[lang]}`,
      lostMessage: common.contextLost[lang],
      camera: readCamera(context.params),
      saveCamera: (cam) => url.set({ cam }),
      names,
    }),
  );

  const tField = sliderField(
    s.t[lang],
    t,
    { min: 0, max: 1, step: 0.001 },
    (v) => {
      pause();
      t = v;
      scene?.show(t);
      url.set({ t: formatNumber(t, 3) });
    },
    't',
  );

  let playing = false;
  const playButton = button(common.play[lang], () => (playing ? pause() : play()), { 'data-testid': 'play' });
  function pause() {
    if (!playing) return;
    playing = false;
    scene?.host.setAnimation(null);
    playButton.textContent = common.play[lang];
    url.set({ play: '0', t: formatNumber(t, 3) });
  }
  function play() {
    if (!scene) return;
    playing = true;
    playButton.textContent = common.pause[lang];
    url.set({ play: null });
    if (t >= 1) t = 0;
    scene.host.setAnimation((delta) => {
      // One run takes `duration` seconds; at the end it waits a moment and starts again.
      t += delta / (settings.duration * 1000);
      const shown = Math.min(t, 1);
      if (t > 1.25) t = 0;
      scene.show(shown);
      tField.set(shown);
      return true;
    });
  }

  const keysId = nextId('keys');
  const keysInput = h('input', {
    id: keysId,
    type: 'text',
    value: formatKeys(settings.keys),
    spellcheck: 'false',
    'data-testid': 'keys',
    class: 'keys-input mono-field',
  });
  const keysError = h('p', { class: 'field-error', role: 'status', 'aria-live': 'polite' });
  keysInput.addEventListener('change', () => {
    const keys = parseKeys(keysInput.value);
    if (!keys) {
      keysError.textContent =
        lang === 'de'
          ? 'Bitte 2 bis 8 Tripel „α,β,γ“ mit ; getrennt.'
          : 'Please give 2 to 8 triples “α,β,γ” separated by ;.';
      return;
    }
    keysError.textContent = '';
    frames = keyframes(keys);
    scene?.setKeys(frames);
    url.set({ keys: formatKeys(keys) });
  });

  const legend = h(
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

  container.replaceChildren(
    h(
      'section',
      { class: 'scene-view', 'aria-labelledby': 'interpolation-title' },
      h('h2', { id: 'interpolation-title' }, s.title[lang]),
      context.embedded ? null : h('p', { class: 'view-intro' }, s.intro[lang]),
      h(
        'div',
        { class: 'scene-layout' },
        h('div', {}, box, legend),
        h(
          'div',
          { class: 'panel' },
          tField.element,
          h('div', { class: 'play-row' }, playButton),
          h(
            'div',
            { class: 'field' },
            h('label', { for: keysId, class: 'field-label' }, s.keys[lang]),
            keysInput,
            keysError,
          ),
          h('p', { class: 'hint' }, s.whatToSee[lang]),
          context.embedded ? null : h('p', { class: 'hint' }, common.orbitHint[lang]),
        ),
      ),
    ),
  );
  scene?.show(t);
  if (settings.play && !prefersReducedMotion()) play();
  return {
    dispose() {
      url.flush();
      scene?.dispose();
    },
  };
};
