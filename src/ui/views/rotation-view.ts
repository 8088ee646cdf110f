// The rotation view (issue 4 §2): p turned about n̂ by θ, p′ = q·p·q*, with its own controls. Its
// state lives in the URL (`axis`, `angle`, `point`, `cam`, `play`; see src/scene/view-params.ts),
// which is how the calculator drives it: it links to `?view=rotation&…` (rotationViewParams).
import './views.css';
import { lengthVec3, vec3, type Vec3 } from '../../math';
import type { Lang } from '../../i18n/lang';
import { common, rotationStrings as s } from '../../i18n/views-strings';
import { rotationModel, type RotationModel } from '../../scene/rotation-model';
import { createRotationScene } from '../../scene/rotation-scene';
import { formatNumber, formatVec3, readCamera, readRotationParams } from '../../scene/view-params';
import { h } from '../dom';
import type { MountView } from '../view-contract';
import {
  button,
  formatLocal,
  prefersReducedMotion,
  sceneBox,
  sliderField,
  vec3Field,
  withWebgl,
} from './controls';

const PLAY_MS = 2000;

const AXIS_PRESETS: [string, Vec3][] = [
  ['+x', vec3(1, 0, 0)],
  ['−x', vec3(-1, 0, 0)],
  ['+y', vec3(0, 1, 0)],
  ['−y', vec3(0, -1, 0)],
  ['+z', vec3(0, 0, 1)],
  ['−z', vec3(0, 0, -1)],
];

function quatText(m: RotationModel, lang: Lang): string {
  const n = (v: number) => formatLocal(v, lang);
  return `q = [${n(m.q.s)}; (${n(m.q.x)}; ${n(m.q.y)}; ${n(m.q.z)})]`;
}

function vecText(name: string, v: Vec3, lang: Lang): string {
  const n = (x: number) => formatLocal(x, lang);
  return `${name} = (${n(v.x)}; ${n(v.y)}; ${n(v.z)})`;
}

export const mountRotationView: MountView = (container, context) => {
  const { lang } = context;
  const settings = readRotationParams(context.params);
  let axis = settings.axis;
  let angleDeg = settings.angleDeg;
  let point = settings.point;
  let model = rotationModel(axis, angleDeg, point);

  const box = sceneBox(s.sceneLabel[lang], 'rotation-scene');
  const qOut = h('output', { class: 'readout', 'data-testid': 'rotation-q' });
  const imageOut = h('output', { class: 'readout', 'data-testid': 'rotation-image' });
  const lengthOut = h('output', { class: 'readout muted' });
  const message = h('p', { class: 'field-error', role: 'status', 'aria-live': 'polite' });

  const scene = withWebgl(box, lang, () =>
    createRotationScene(box, model, {
      label: `${s.sceneLabel[lang]}. ${common.orbitHint[lang]}`,
      lostMessage: common.contextLost[lang],
      camera: readCamera(context.params),
      saveCamera: (cam) => context.setParams({ cam }),
      formatAngle: (deg) => `${formatLocal(deg, lang, 1)}°`,
    }),
  );

  const showReadout = () => {
    qOut.textContent = quatText(model, lang);
    imageOut.textContent = `${vecText('p′ = q·p·q*', model.image, lang)}`;
    lengthOut.textContent = `${s.lengths[lang]}: |p| = ${formatLocal(lengthVec3(model.point), lang)} = |p′| = ${formatLocal(lengthVec3(model.image), lang)}`;
  };
  const apply = () => {
    model = rotationModel(axis, angleDeg, point);
    stop();
    scene?.update(model);
    showReadout();
    context.setParams({ axis: formatVec3(axis), angle: formatNumber(angleDeg), point: formatVec3(point) });
  };

  const axisField = vec3Field(
    s.axis[lang],
    axis,
    (v) => {
      if (!v) return void (message.textContent = s.badNumber[lang]);
      if (lengthVec3(v) === 0) return void (message.textContent = s.zeroAxis[lang]);
      message.textContent = '';
      axis = v;
      apply();
    },
    'axis',
  );
  const presets = h(
    'div',
    { class: 'presets', role: 'group', 'aria-label': s.presets[lang] },
    ...AXIS_PRESETS.map(([name, v]) =>
      button(
        name,
        () => {
          axis = v;
          axisField.set(v);
          message.textContent = '';
          apply();
        },
        { 'aria-label': `${s.axis[lang]} ${name}` },
      ),
    ),
  );
  const angleField = sliderField(
    s.angle[lang],
    angleDeg,
    { min: -360, max: 360, step: 1 },
    (v) => {
      angleDeg = v;
      apply();
    },
    'angle',
  );
  const pointField = vec3Field(
    s.point[lang],
    point,
    (v) => {
      if (!v) return void (message.textContent = s.badNumber[lang]);
      message.textContent = '';
      point = v;
      apply();
    },
    'point',
  );

  // Play: the turn from 0 to θ, slerp(1, q, t), drawn frame by frame by the renderer host.
  let playing = false;
  const playButton = button(common.play[lang], () => (playing ? stop() : play()), { 'data-testid': 'play' });
  function stop() {
    if (!playing) return;
    playing = false;
    scene?.host.setAnimation(null);
    scene?.showTurn(1);
    playButton.textContent = common.play[lang];
  }
  function play() {
    if (!scene) return;
    playing = true;
    playButton.textContent = common.pause[lang];
    let elapsed = 0;
    scene.host.setAnimation((delta) => {
      elapsed += delta;
      const t = Math.min(1, elapsed / PLAY_MS);
      scene.showTurn(t);
      if (t >= 1) {
        playing = false;
        playButton.textContent = common.play[lang];
      }
      return t < 1;
    });
  }

  showReadout();
  container.replaceChildren(
    h(
      'section',
      { class: 'scene-view', 'aria-labelledby': 'rotation-title' },
      h('h2', { id: 'rotation-title' }, s.title[lang]),
      context.embedded ? null : h('p', { class: 'view-intro' }, s.intro[lang]),
      h(
        'div',
        { class: 'scene-layout' },
        box,
        h(
          'div',
          { class: 'panel' },
          axisField.element,
          presets,
          angleField.element,
          pointField.element,
          message,
          h('div', { class: 'play-row' }, playButton, h('span', { class: 'muted' }, s.playHint[lang])),
          h('div', { class: 'readouts' }, qOut, imageOut, lengthOut),
          context.embedded ? null : h('p', { class: 'hint' }, common.orbitHint[lang]),
        ),
      ),
    ),
  );
  if (settings.play && !prefersReducedMotion()) play();

  return {
    dispose() {
      scene?.dispose();
    },
  };
};
