// The gimbal-lock view (paper §4): three nested rings driven by the paper's Euler angles
// M = Rx(γ)·Ry(β)·Rz(α), and beside it the same aeroplane turned by a quaternion. URL parameters
// (see src/ui/url-state-views.ts): `alpha`, `beta`, `gamma` (degrees), `cam` (Euler scene camera), `qcam`
// (quaternion scene camera).
import './views.css';
import { degToRad, fromPaperEuler, radToDeg, toPaperEuler, vec3, type Quat, type Vec3 } from '../../math';
import type { Lang } from '../../i18n/lang';
import { dragStrings as drag } from '../../i18n/drag-strings';
import { gimbalStrings as s } from '../../i18n/views-strings';
import { gimbalModel, turnQuaternion, type GimbalModel } from '../../scene/gimbal-model';
import { createGimbalScene, createQuaternionScene } from '../../scene/gimbal-scene';
import type { EulerDegrees } from '../../scene/view-params';
import { h } from '../dom';
import { cameraChange, gimbalChanges, readCamera, readGimbalParams } from '../url-state-views';
import type { MountView } from '../view-contract';
import {
  batchedParams,
  button,
  formatLocal,
  rejectedParamsNote,
  sceneBox,
  sliderField,
  withWebgl,
} from './controls';
import { quatCameraScene, quatText, sceneOptions, viewSection } from './view-parts';

const STEP_DEG = 15;
const AXES: [string, Vec3][] = [
  ['x', vec3(1, 0, 0)],
  ['y', vec3(0, 1, 0)],
  ['z', vec3(0, 0, 1)],
];

/** The Euler angles the rings show, the quaternion the second aeroplane shows, the turn frame. */
interface GimbalState {
  angles: EulerDegrees;
  q: Quat;
  frame: 'world' | 'object';
}

const eulerQuat = (a: EulerDegrees): Quat =>
  fromPaperEuler(degToRad(a.alpha), degToRad(a.beta), degToRad(a.gamma));

function statusText(model: GimbalModel, lang: Lang): string {
  return model.state === 'locked'
    ? s.locked[lang]
    : model.state === 'near-lock'
      ? s.nearLock[lang]
      : s.free[lang];
}

/** Free / near the lock / locked, for the rings. */
function createStatus(lang: Lang) {
  const element = h('p', {
    class: 'status',
    role: 'status',
    'aria-live': 'polite',
    'data-testid': 'gimbal-status',
  });
  return {
    element,
    show(model: GimbalModel) {
      element.textContent = statusText(model, lang);
      element.dataset.state = model.state;
    },
  };
}

/** The quaternion and the Euler angles read back from it (which in the lock are not unique). */
function createQuatReadout(lang: Lang) {
  const q = h('output', { class: 'readout', 'data-testid': 'gimbal-q' });
  const euler = h('output', { class: 'readout muted', 'data-testid': 'gimbal-q-euler' });
  return {
    element: h('div', { class: 'readouts' }, q, euler),
    show(value: Quat) {
      q.textContent = quatText(value, lang);
      // Tolerance 1e-6: in the lock, where only α ± γ is known, say so rather than print noise.
      const e = toPaperEuler(value, 1e-6);
      const d = (v: number) => `${formatLocal(radToDeg(v), lang, 1)}°`;
      euler.textContent =
        `${s.eulerOfQ[lang]}: α = ${d(e.alpha)}, β = ${d(e.beta)}, γ = ${d(e.gamma)} ${e.singular ? s.singular[lang] : ''}`.trim();
    },
  };
}

/**
 * The three angle sliders and the button into the lock; `changed` runs after each change made in
 * them, `show` puts one made elsewhere into them.
 */
function createAngleInputs(state: GimbalState, lang: Lang, changed: () => void) {
  const slider = (name: keyof EulerDegrees, label: string, limit: number) =>
    sliderField(
      label,
      state.angles[name],
      { min: -limit, max: limit, step: 1 },
      (v) => ((state.angles = { ...state.angles, [name]: v }), changed()),
      name,
    );
  const beta = slider('beta', s.beta[lang], 90);
  const lockButton = button(
    s.makeLock[lang],
    () => {
      state.angles = { ...state.angles, beta: 90 };
      beta.set(90);
      changed();
    },
    { 'data-testid': 'make-lock' },
  );
  const sliders = {
    alpha: slider('alpha', s.alpha[lang], 180),
    beta,
    gamma: slider('gamma', s.gamma[lang], 180),
  };
  return {
    elements: [
      sliders.alpha.element,
      beta.element,
      sliders.gamma.element,
      h('div', { class: 'button-row' }, lockButton),
    ],
    /** Shows the angles after a change made elsewhere (a ring dragged in the scene). */
    show() {
      for (const name of ['alpha', 'beta', 'gamma'] as const) sliders[name].set(state.angles[name]);
    },
  };
}

/** Turns of the quaternion aeroplane by ±15° about x, y, z, in the world or the object frame. */
function createTurnInputs(state: GimbalState, lang: Lang, turned: () => void) {
  const frameButtons = (['world', 'object'] as const).map((f) =>
    button(
      f === 'world' ? s.world[lang] : s.object[lang],
      () => {
        state.frame = f;
        frameButtons.forEach((b, i) => b.setAttribute('aria-pressed', String((i === 0) === (f === 'world'))));
      },
      { 'aria-pressed': String(f === state.frame) },
    ),
  );
  const turnButtons = AXES.flatMap(([name, axis]) =>
    [STEP_DEG, -STEP_DEG].map((deg) => {
      const label = `${name} ${deg > 0 ? '+' : '−'}${STEP_DEG}°`;
      return button(
        label,
        () => {
          state.q = turnQuaternion(state.q, axis, deg, state.frame);
          turned();
        },
        { 'aria-label': `${s.turn[lang]} ${label}`, 'data-testid': `turn-${name}${deg > 0 ? '+' : '-'}` },
      );
    }),
  );
  const syncButton = button(s.fromEuler[lang], () => {
    state.q = eulerQuat(state.angles);
    turned();
  });
  return [
    h(
      'div',
      { class: 'button-row', role: 'group', 'aria-label': s.frame[lang] },
      h('span', {}, `${s.frame[lang]}:`),
      ...frameButtons,
    ),
    h('div', { class: 'button-row', role: 'group', 'aria-label': s.turn[lang] }, ...turnButtons),
    h('div', { class: 'button-row' }, syncButton),
  ];
}

export const mountGimbalView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams);
  const angles = readGimbalParams(context.params);
  const state: GimbalState = { angles, q: eulerQuat(angles), frame: 'world' };
  let model = gimbalModel(angles.alpha, angles.beta, angles.gamma);

  const eulerBox = sceneBox(s.eulerLabel[lang], 'gimbal-euler');
  const quatBox = sceneBox(s.quatLabel[lang], 'gimbal-quat');
  const eulerScene = withWebgl(eulerBox, lang, () =>
    createGimbalScene(eulerBox, model, {
      ...sceneOptions(lang, s.eulerLabel[lang], readCamera(context.params), (cam) =>
        url.set(cameraChange('cam', cam)),
      ),
      drag: {
        angle: (ring) => state.angles[ring],
        set(ring, degrees) {
          state.angles = { ...state.angles, [ring]: degrees };
          angleInputs.show();
          anglesChanged();
        },
        end: () => url.flush(),
      },
    }),
  );
  const quatScene = quatCameraScene(
    quatBox,
    { beside: eulerScene, lang, label: s.quatLabel[lang], params: context.params, url },
    (options) => createQuaternionScene(quatBox, state.q, options),
  );

  const status = createStatus(lang);
  const readout = createQuatReadout(lang);
  const showQuat = () => {
    readout.show(state.q);
    quatScene?.update(state.q);
  };
  const anglesChanged = () => {
    model = gimbalModel(state.angles.alpha, state.angles.beta, state.angles.gamma);
    state.q = eulerQuat(state.angles);
    eulerScene?.update(model);
    status.show(model);
    showQuat();
    url.set(gimbalChanges(state.angles));
  };
  const angleInputs = createAngleInputs(state, lang, anglesChanged);
  const turnInputs = createTurnInputs(state, lang, showQuat);

  status.show(model);
  showQuat();
  container.replaceChildren(
    viewSection({
      id: 'gimbal',
      title: s.title[lang],
      intro: s.intro[lang],
      embedded: context.embedded,
      lang,
      picture: h(
        'div',
        {},
        h('div', { class: 'gimbal-scenes' }, eulerBox, eulerScene ? quatBox : null),
        context.embedded ? null : h('p', { class: 'scene-caption' }, s.quatIntro[lang]),
      ),
      panel: [
        ...angleInputs.elements,
        status.element,
        h('p', { class: 'hint' }, s.lockHow[lang]),
        eulerScene ? h('p', { class: 'hint' }, drag.gimbalHint[lang]) : null,
        ...turnInputs,
        readout.element,
        rejectedParamsNote('gimbal', context.params, lang),
      ],
    }),
  );
  return {
    dispose() {
      url.flush();
      eulerScene?.dispose();
      quatScene?.dispose();
    },
  };
};
