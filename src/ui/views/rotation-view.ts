// The rotation view: p turned about n̂ by θ, p′ = q·p·q*, with its own controls. Its state lives in
// the URL (`axis`, `angle`, `point`, `cam`, `play`; see src/ui/url-state-views.ts), which is how the
// calculator drives it: it links to `?view=rotation&…` (rotationViewQuery).
import './views.css';
import { lengthVec3, vec3, type Vec3 } from '../../math';
import { hardening } from '../../i18n/hardening-strings';
import type { Lang } from '../../i18n/lang';
import { common, rotationStrings as s } from '../../i18n/views-strings';
import { dragStrings as drag } from '../../i18n/drag-strings';
import { axisAngleNear, rotationModel, type RotationModel } from '../../scene/rotation-model';
import type { RotationDragCallbacks } from '../../scene/rotation-drag';
import { createRotationScene } from '../../scene/rotation-scene';
import { formatNumber, withinLimit } from '../../scene/view-params';
import { h } from '../dom';
import { calculatorQuery } from '../url-state';
import { cameraChange, readCamera, readRotationParams, rotationChanges } from '../url-state-views';
import type { MountView } from '../view-contract';
import {
  axisField,
  batchedParams,
  button,
  fieldMessage,
  formatLocal,
  prefersReducedMotion,
  rejectedParamsNote,
  sceneBox,
  sliderField,
  vec3Field,
  withWebgl,
} from './controls';
import { orbitHint, playOnce, quatText, sceneOptions, viewSection } from './view-parts';

const PLAY_MS = 2000;

const AXIS_PRESETS: [string, Vec3][] = [
  ['+x', vec3(1, 0, 0)],
  ['−x', vec3(-1, 0, 0)],
  ['+y', vec3(0, 1, 0)],
  ['−y', vec3(0, -1, 0)],
  ['+z', vec3(0, 0, 1)],
  ['−z', vec3(0, 0, -1)],
];

/** What the user set: the axis, the angle in degrees, the point. */
interface RotationState {
  axis: Vec3;
  angleDeg: number;
  point: Vec3;
}

function vecText(name: string, v: Vec3, lang: Lang): string {
  const n = (x: number) => formatLocal(x, lang);
  return `${name} = (${n(v.x)}; ${n(v.y)}; ${n(v.z)})`;
}

/** q, p′ and the two lengths, which a rotation keeps equal. */
function createReadouts(lang: Lang) {
  const q = h('output', { class: 'readout', 'data-testid': 'rotation-q' });
  const image = h('output', { class: 'readout', 'data-testid': 'rotation-image' });
  const lengths = h('output', { class: 'readout muted' });
  return {
    element: h('div', { class: 'readouts' }, q, image, lengths),
    show(model: RotationModel) {
      q.textContent = quatText(model.q, lang);
      image.textContent = vecText('p′ = q·p·q*', model.image, lang);
      const length = (v: Vec3) => formatLocal(lengthVec3(v), lang);
      lengths.textContent = `${s.lengths[lang]}: |p| = ${length(model.point)} = |p′| = ${length(model.image)}`;
    },
  };
}

/**
 * Axis (with presets), angle and point; `changed` runs after every valid change of `state` made in
 * them, `show` puts a change made elsewhere into them.
 */
function createRotationInputs(state: RotationState, lang: Lang, changed: () => void) {
  const { element: message, accept } = fieldMessage(changed);
  const axisInput = axisField(s.axis[lang], state.axis, lang, message, (axis) =>
    accept(() => (state.axis = axis)),
  );
  const presets = h(
    'div',
    { class: 'presets', role: 'group', 'aria-label': s.presets[lang] },
    ...AXIS_PRESETS.map(([name, v]) =>
      button(name, () => accept(() => ((state.axis = v), axisInput.set(v))), {
        'aria-label': `${s.axis[lang]} ${name}`,
      }),
    ),
  );
  const angleField = sliderField(
    s.angle[lang],
    state.angleDeg,
    { min: -360, max: 360, step: 1 },
    (v) => accept(() => (state.angleDeg = v)),
    'angle',
  );
  const pointField = vec3Field(
    s.point[lang],
    state.point,
    (v) => {
      if (!v) return void (message.textContent = common.badNumber[lang]);
      if (!withinLimit(v)) return void (message.textContent = hardening.tooLarge[lang]);
      accept(() => (state.point = v));
    },
    'point',
  );
  return {
    elements: [axisInput.element, presets, angleField.element, pointField.element, message],
    /** Shows `state` in the fields after it changed elsewhere (a drag in the scene). */
    show() {
      message.textContent = '';
      axisInput.set(state.axis);
      angleField.set(state.angleDeg);
      pointField.set(state.point);
    },
  };
}

/** Rounds to `digits` decimals, as the URL keeps it, so that a reload shows what a drag left. */
const round = (v: number, digits: number) => Number(v.toFixed(digits));
const roundVec3 = (v: Vec3, digits: number) =>
  vec3(round(v.x, digits), round(v.y, digits), round(v.z, digits));

/** The calculation q·p·q* of this rotation in the calculator's language (decimal points). */
export function rotationExpression(state: RotationState): string {
  const n = (v: number) => formatNumber(v);
  const { axis, point } = state;
  const p = `${n(point.x)}i + ${n(point.y)}j + ${n(point.z)}k`.replace(/\+ -/g, '- ');
  return `q = rot((${n(axis.x)}, ${n(axis.y)}, ${n(axis.z)}), ${n(state.angleDeg)}°); p = ${p}; q · p · q*`;
}

/** The link that opens this rotation's calculation in the calculator; follows every change. */
function calculatorLink(lang: Lang) {
  const link = h('a', { class: 'calc-link', 'data-testid': 'rotation-calc-link' }, drag.calculatorLink[lang]);
  return {
    element: h('p', {}, link),
    show: (state: RotationState) => (link.href = `?${calculatorQuery(rotationExpression(state), lang)}`),
  };
}

/** What a drag in the scene does to the state: the fields follow, the URL is written batched. */
function dragCallbacks(state: RotationState, changed: (fromDrag: boolean) => void): RotationDragCallbacks {
  return {
    turn(q) {
      const { axis, angleDeg } = axisAngleNear(q, state.axis);
      state.axis = roundVec3(axis, 4);
      state.angleDeg = round(angleDeg, 2);
      changed(true);
    },
    point(p) {
      state.point = roundVec3(p, 2);
      changed(true);
    },
    axis(n) {
      state.axis = roundVec3(n, 4);
      changed(true);
    },
    end: () => changed(false),
  };
}

export const mountRotationView: MountView = (container, context) => {
  const { lang } = context;
  const url = batchedParams(context.setParams, 150);
  const settings = readRotationParams(context.params);
  const state: RotationState = { axis: settings.axis, angleDeg: settings.angleDeg, point: settings.point };
  let model = rotationModel(state.axis, state.angleDeg, state.point);

  const box = sceneBox(s.sceneLabel[lang], 'rotation-scene');
  const readouts = createReadouts(lang);
  const link = calculatorLink(lang);
  const show = () => {
    model = rotationModel(state.axis, state.angleDeg, state.point);
    player.pause();
    scene?.update(model);
    readouts.show(model);
    link.show(state);
    url.set(rotationChanges(state));
  };
  const scene = withWebgl(box, lang, () =>
    createRotationScene(box, model, {
      ...sceneOptions(lang, s.sceneLabel[lang], readCamera(context.params), (cam) =>
        context.setParams(cameraChange('cam', cam)),
      ),
      formatAngle: (deg) => `${formatLocal(deg, lang, 1)}°`,
      // During a drag the URL is written at most every 150 ms, at its end at once.
      drag: dragCallbacks(state, (fromDrag) => {
        if (fromDrag) {
          inputs.show();
          show();
        } else url.flush();
      }),
    }),
  );

  // Play: the turn from 0 to θ, slerp(1, q, t), drawn frame by frame by the renderer host.
  const player = playOnce(
    lang,
    scene?.host,
    PLAY_MS,
    (t) => scene?.showTurn(t),
    () => scene?.showTurn(1),
  );

  const inputs = createRotationInputs(state, lang, () => {
    show();
    url.flush();
  });

  readouts.show(model);
  link.show(state);
  container.replaceChildren(
    viewSection({
      id: 'rotation',
      title: s.title[lang],
      intro: s.intro[lang],
      embedded: context.embedded,
      lang,
      picture: box,
      panel: [
        ...inputs.elements,
        h('div', { class: 'play-row' }, player.button, h('span', { class: 'muted' }, s.playHint[lang])),
        readouts.element,
        link.element,
        scene ? h('p', { class: 'hint' }, drag.rotationHint[lang]) : null,
        orbitHint(lang, context.embedded),
        rejectedParamsNote('rotation', context.params, lang),
      ],
    }),
  );
  if (settings.play && !prefersReducedMotion()) player.play();

  return {
    dispose() {
      url.flush();
      scene?.dispose();
    },
  };
};
