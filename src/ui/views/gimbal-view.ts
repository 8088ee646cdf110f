// The gimbal-lock view (issue 4 §2, paper §4): three nested rings driven by the paper's Euler angles
// M = Rx(γ)·Ry(β)·Rz(α), and beside it the same aeroplane turned by a quaternion. URL parameters:
// `alpha`, `beta`, `gamma` (degrees), `cam` (Euler scene camera), `qcam` (quaternion scene camera).
import './views.css';
import { degToRad, fromPaperEuler, radToDeg, toPaperEuler, vec3, type Quat, type Vec3 } from '../../math';
import type { Lang } from '../../i18n/lang';
import { common, gimbalStrings as s } from '../../i18n/views-strings';
import { gimbalModel, turnQuaternion, type GimbalModel } from '../../scene/gimbal-model';
import { createGimbalScene, createQuaternionScene } from '../../scene/gimbal-scene';
import { formatNumber, parseVec3, readCamera, readGimbalParams } from '../../scene/view-params';
import { h } from '../dom';
import type { MountView } from '../view-contract';
import { batchedParams, button, formatLocal, sceneBox, sliderField, withWebgl } from './controls';

const STEP_DEG = 15;

function statusText(model: GimbalModel, lang: Lang): string {
  return model.state === 'locked'
    ? s.locked[lang]
    : model.state === 'near-lock'
      ? s.nearLock[lang]
      : s.free[lang];
}

export const mountGimbalView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams);
  let angles = readGimbalParams(context.params);
  const modelOf = () => gimbalModel(angles.alpha, angles.beta, angles.gamma);
  const eulerQuat = () =>
    fromPaperEuler(degToRad(angles.alpha), degToRad(angles.beta), degToRad(angles.gamma));
  let model = modelOf();
  let q: Quat = eulerQuat();
  let frame: 'world' | 'object' = 'world';

  const eulerBox = sceneBox(s.eulerLabel[lang], 'gimbal-euler');
  const quatBox = sceneBox(s.quatLabel[lang], 'gimbal-quat');
  const sceneOptions = (label: string, camParam: string) => ({
    label: `${label}. ${common.orbitHint[lang]}`,
    lostMessage: common.contextLost[lang],
    camera: camParam === 'cam' ? readCamera(context.params) : readQuatCamera(),
    saveCamera: (cam: string) => url.set({ [camParam]: cam }),
  });
  const readQuatCamera = (): Vec3 | null => parseVec3(context.params.get('qcam'));
  const eulerScene = withWebgl(eulerBox, lang, () =>
    createGimbalScene(eulerBox, model, sceneOptions(s.eulerLabel[lang], 'cam')),
  );
  const quatScene = eulerScene
    ? withWebgl(quatBox, lang, () =>
        createQuaternionScene(quatBox, q, sceneOptions(s.quatLabel[lang], 'qcam')),
      )
    : (quatBox.remove(), null);

  const status = h('p', {
    class: 'status',
    role: 'status',
    'aria-live': 'polite',
    'data-testid': 'gimbal-status',
  });
  const qOut = h('output', { class: 'readout', 'data-testid': 'gimbal-q' });
  const qEulerOut = h('output', { class: 'readout muted', 'data-testid': 'gimbal-q-euler' });

  const showQuat = () => {
    const n = (v: number) => formatLocal(v, lang);
    qOut.textContent = `q = [${n(q.s)}; (${n(q.x)}; ${n(q.y)}; ${n(q.z)})]`;
    // Tolerance 1e-6: in the lock, where only α ± γ is known, say so rather than print noise.
    const e = toPaperEuler(q, 1e-6);
    const d = (v: number) => `${formatLocal(radToDeg(v), lang, 1)}°`;
    qEulerOut.textContent =
      `${s.eulerOfQ[lang]}: α = ${d(e.alpha)}, β = ${d(e.beta)}, γ = ${d(e.gamma)} ${e.singular ? s.singular[lang] : ''}`.trim();
    quatScene?.update(q);
  };
  const apply = () => {
    model = modelOf();
    q = eulerQuat();
    eulerScene?.update(model);
    status.textContent = statusText(model, lang);
    status.dataset.state = model.state;
    showQuat();
    url.set({
      alpha: formatNumber(angles.alpha),
      beta: formatNumber(angles.beta),
      gamma: formatNumber(angles.gamma),
    });
  };

  const sliders = {
    alpha: sliderField(
      s.alpha[lang],
      angles.alpha,
      { min: -180, max: 180, step: 1 },
      (v) => ((angles = { ...angles, alpha: v }), apply()),
      'alpha',
    ),
    beta: sliderField(
      s.beta[lang],
      angles.beta,
      { min: -90, max: 90, step: 1 },
      (v) => ((angles = { ...angles, beta: v }), apply()),
      'beta',
    ),
    gamma: sliderField(
      s.gamma[lang],
      angles.gamma,
      { min: -180, max: 180, step: 1 },
      (v) => ((angles = { ...angles, gamma: v }), apply()),
      'gamma',
    ),
  };
  const lockButton = button(
    s.makeLock[lang],
    () => {
      angles = { ...angles, beta: 90 };
      sliders.beta.set(90);
      apply();
    },
    { 'data-testid': 'make-lock' },
  );

  const frameButtons = (['world', 'object'] as const).map((f) =>
    button(
      f === 'world' ? s.world[lang] : s.object[lang],
      () => {
        frame = f;
        frameButtons.forEach((b, i) => b.setAttribute('aria-pressed', String((i === 0) === (f === 'world'))));
      },
      { 'aria-pressed': String(f === frame) },
    ),
  );
  const axes: [string, Vec3][] = [
    ['x', vec3(1, 0, 0)],
    ['y', vec3(0, 1, 0)],
    ['z', vec3(0, 0, 1)],
  ];
  const turnButtons = axes.flatMap(([name, axis]) =>
    [STEP_DEG, -STEP_DEG].map((deg) =>
      button(
        `${name} ${deg > 0 ? '+' : '−'}${STEP_DEG}°`,
        () => {
          q = turnQuaternion(q, axis, deg, frame);
          showQuat();
        },
        {
          'aria-label': `${s.turn[lang]} ${name} ${deg > 0 ? '+' : '−'}${STEP_DEG}°`,
          'data-testid': `turn-${name}${deg > 0 ? '+' : '-'}`,
        },
      ),
    ),
  );
  const syncButton = button(s.fromEuler[lang], () => {
    q = eulerQuat();
    showQuat();
  });

  status.textContent = statusText(model, lang);
  status.dataset.state = model.state;
  showQuat();
  container.replaceChildren(
    h(
      'section',
      { class: 'scene-view', 'aria-labelledby': 'gimbal-title' },
      h('h2', { id: 'gimbal-title' }, s.title[lang]),
      context.embedded ? null : h('p', { class: 'view-intro' }, s.intro[lang]),
      h(
        'div',
        { class: 'scene-layout' },
        h(
          'div',
          {},
          h('div', { class: 'gimbal-scenes' }, eulerBox, eulerScene ? quatBox : null),
          context.embedded ? null : h('p', { class: 'scene-caption' }, s.quatIntro[lang]),
        ),
        h(
          'div',
          { class: 'panel' },
          sliders.alpha.element,
          sliders.beta.element,
          sliders.gamma.element,
          h('div', { class: 'button-row' }, lockButton),
          status,
          h('p', { class: 'hint' }, s.lockHow[lang]),
          h(
            'div',
            { class: 'button-row', role: 'group', 'aria-label': s.frame[lang] },
            h('span', {}, `${s.frame[lang]}:`),
            ...frameButtons,
          ),
          h('div', { class: 'button-row', role: 'group', 'aria-label': s.turn[lang] }, ...turnButtons),
          h('div', { class: 'button-row' }, syncButton),
          h('div', { class: 'readouts' }, qOut, qEulerOut),
        ),
      ),
    ),
  );
  return {
    dispose() {
      url.flush();
      eulerScene?.dispose();
      quatScene?.dispose();
    },
  };
};
