// The S³ view (`?view=s3`): the unit quaternions by stereographic projection from −1, the turn q
// and −q (one rotation, two points), and the slerp/nlerp path from a to b. URL parameters (see
// src/ui/url-state-views.ts): `axis`, `angle` (q, as in the rotation view), `a`, `b` (w,x,y,z), `cam`
// (the S³ picture), `qcam` (the aeroplanes).
import './views.css';
import './s3.css';
import { degToRad, normalize, radToDeg, toPaperEuler, vec3, type Quat, type Vec3 } from '../../math';
import type { Lang } from '../../i18n/lang';
import { farPointNote, s3Strings as s } from '../../i18n/s3-strings';
import { common } from '../../i18n/views-strings';
import { POINT_RADIUS, s3Model, stereographic, type DrawnPoint, type S3Model } from '../../scene/s3-model';
import { S3_COLORS, createDoubleCoverScene, createS3Scene } from '../../scene/s3-scene';
import { DEFAULT_ROTATION, formatKeys, formatNumber } from '../../scene/view-params';
import { h } from '../dom';
import { calculatorQuery, rotationViewParams } from '../url-state';
import { cameraChange, readCamera, readS3Params, s3Changes, type S3Settings } from '../url-state-views';
import type { MountView } from '../view-contract';
import {
  axisField,
  batchedParams,
  button,
  fieldMessage,
  formatLocal,
  rejectedParamsNote,
  sceneBox,
  sliderField,
  withWebgl,
} from './controls';
import { quatField } from './quat-field';
import { orbitHint, playOnce, quatCameraScene, quatText, sceneOptions, viewSection } from './view-parts';

const PLAY_MS = 3000;

type S3State = { -readonly [K in keyof S3Settings]: S3Settings[K] };

/** Turns worth a look on S³: 1 at the origin, the half turns i, j, k on the unit sphere, chapter 5's ½(1+i+j+k). */
const Q_PRESETS: [string, Vec3, number][] = [
  ['1', vec3(1, 0, 0), 0],
  ['i', vec3(1, 0, 0), 180],
  ['j', vec3(0, 1, 0), 180],
  ['k', vec3(0, 0, 1), 180],
  ['½(1+i+j+k)', vec3(1, 1, 1), 120],
];

const n = (v: number, lang: Lang) => formatLocal(v, lang);
const pointText = (name: string, p: Vec3 | null, lang: Lang) =>
  p ? `${name} = (${n(p.x, lang)}; ${n(p.y, lang)}; ${n(p.z, lang)})` : `${name} = ∞`;

/** Axis (with presets of q) and angle of q; `changed` runs after every valid change. */
function createQInputs(state: S3State, lang: Lang, changed: () => void): HTMLElement[] {
  const { element: message, accept } = fieldMessage(changed);
  const axisInput = axisField(s.axis[lang], state.axis, lang, message, (axis) =>
    accept(() => (state.axis = axis)),
  );
  const angleField = sliderField(
    s.angle[lang],
    state.angleDeg,
    { min: -720, max: 720, step: 1 },
    (v) => accept(() => (state.angleDeg = v)),
    'angle',
  );
  const presets = h(
    'div',
    { class: 'presets', role: 'group', 'aria-label': s.presets[lang] },
    ...Q_PRESETS.map(([name, axis, angle]) =>
      button(
        `q = ${name}`,
        () =>
          accept(() => {
            state.axis = axis;
            state.angleDeg = angle;
            axisInput.set(axis);
            angleField.set(angle);
          }),
        { 'data-testid': `q-preset-${name}` },
      ),
    ),
  );
  return [axisInput.element, angleField.element, presets, message];
}

/** The fields for a and b; a zero or non-numeric entry keeps the last valid value, with a message. */
function createPathInputs(state: S3State, lang: Lang, changed: () => void): HTMLElement[] {
  const { element: message, accept } = fieldMessage(changed);
  const field = (key: 'a' | 'b', legend: string) =>
    quatField(
      legend,
      state[key],
      (q) => {
        if (!q) return void (message.textContent = common.badNumber[lang]);
        if (q.s === 0 && q.x === 0 && q.y === 0 && q.z === 0)
          return void (message.textContent = s.zeroQuat[lang]);
        accept(() => (state[key] = normalize(q)));
      },
      key,
    ).element;
  return [
    field('a', s.quatA[lang]),
    field('b', s.quatB[lang]),
    h('p', { class: 'hint' }, s.normalized[lang]),
    message,
  ];
}

/** q, −q and their images; notes for points drawn at the edge or not at all. */
function createReadouts(lang: Lang) {
  const out = (testId: string) => h('output', { class: 'readout', 'data-testid': testId });
  const q = out('s3-q');
  const minusQ = out('s3-minus-q');
  const pq = out('s3-point-q');
  const pmq = out('s3-point-minus-q');
  const notes = h('div', { class: 's3-notes', 'data-testid': 's3-notes' });
  const note = (name: string, point: DrawnPoint) =>
    point.clamped
      ? h(
          'p',
          { class: 'hint s3-far', 'data-testid': 's3-far-note' },
          farPointNote(name, point.at ? point.distance : null, POINT_RADIUS, lang),
        )
      : null;
  return {
    element: h('div', { class: 'readouts' }, q, minusQ, pq, pmq, notes),
    show(model: S3Model) {
      q.textContent = quatText(model.q, lang);
      minusQ.textContent = quatText(model.minusQ, lang).replace(/^q/, '−q');
      pq.textContent = pointText('P(q)', stereographic(model.q), lang);
      pmq.textContent = pointText('P(−q)', stereographic(model.minusQ), lang);
      const path = model.path;
      const items = [
        note('q', model.qPoint),
        note('−q', model.minusQPoint),
        note('a', path.aPoint),
        note('b', path.bPoint),
        path.flipped ? h('p', { class: 'hint', 'data-testid': 's3-flipped' }, s.flipped[lang]) : null,
      ];
      notes.replaceChildren(...items.filter((x) => x !== null));
    },
  };
}

/** The paper's Euler angles of q in degrees, as a keyframe of the interpolation view. */
function eulerKey(q: Quat) {
  const e = toPaperEuler(q);
  return { alpha: radToDeg(e.alpha), beta: radToDeg(e.beta), gamma: radToDeg(e.gamma) };
}

/** A `?…` link keeping commas readable (`axis=1,1,1`, as the views document their parameters). */
const query = (params: Record<string, string>) =>
  `?${new URLSearchParams(params).toString().replace(/%2C/g, ',')}`;

/** Links that open q in the rotation view and the calculator and a → b in the interpolation view. */
function createLinks(lang: Lang, embedded: boolean) {
  const attrs = embedded ? { target: '_blank', rel: 'noopener' } : {};
  const link = (testId: string, text: string) =>
    h('a', { class: 's3-link', 'data-testid': testId, ...attrs }, text);
  const rotation = link('s3-link-rotation', s.openRotation[lang]);
  const interpolation = link('s3-link-interpolation', s.openInterpolation[lang]);
  const calculator = link('s3-link-calc', s.openCalculator[lang]);
  return {
    element: h(
      'nav',
      { class: 's3-links', 'aria-label': s.links[lang] },
      h('ul', {}, h('li', {}, rotation), h('li', {}, interpolation), h('li', {}, calculator)),
    ),
    show(state: S3State) {
      const turn = { axis: state.axis, angle: degToRad(state.angleDeg), point: DEFAULT_ROTATION.point };
      rotation.href = query({ ...rotationViewParams(turn), lang });
      const keys = formatKeys([eulerKey(state.a), eulerKey(state.b)]);
      interpolation.href = query({ view: 'interpolation', keys, play: '1', lang });
      const a = state.axis;
      const expr = `rot((${formatNumber(a.x)}, ${formatNumber(a.y)}, ${formatNumber(a.z)}), ${formatNumber(state.angleDeg)}°)`;
      calculator.href = `?${calculatorQuery(expr, lang)}`;
    },
  };
}

/** What the colours mean. */
function legend(lang: Lang): HTMLElement {
  const hex = (c: number) => `#${c.toString(16).padStart(6, '0')}`;
  const item = (colors: number[], text: string) =>
    h('li', {}, ...colors.map((c) => h('span', { class: 'swatch', style: `background:${hex(c)}` })), text);
  return h(
    'ul',
    { class: 'legend', 'aria-label': s.legend[lang] },
    item([S3_COLORS.q], s.legendQ[lang]),
    item([S3_COLORS.minusQ], s.legendMinusQ[lang]),
    item([S3_COLORS.axisCircle], s.legendAxis[lang]),
    item([0xd62828, 0x2a9d40, 0x1d4ed8], s.legendBody[lang]),
    item([S3_COLORS.sphere], s.legendSphere[lang]),
    item([S3_COLORS.slerp], s.legendSlerp[lang]),
    item([S3_COLORS.nlerp], s.legendNlerp[lang]),
  );
}

function guide(lang: Lang): HTMLElement {
  return h(
    'section',
    { class: 's3-guide', 'aria-labelledby': 's3-guide-title', 'data-testid': 's3-guide' },
    h('h3', { id: 's3-guide-title' }, s.guideTitle[lang]),
    h('p', {}, s.guideWhat[lang]),
    h('p', {}, s.guideMinusQ[lang]),
    h('p', {}, s.guideSlerp[lang]),
  );
}

export const mountS3View: MountView = (container, context) => {
  const { lang, embedded } = context;
  const url = batchedParams(context.setParams);
  const state: S3State = { ...readS3Params(context.params) };
  const modelOf = (previous?: S3Model) =>
    s3Model(state.axis, degToRad(state.angleDeg), state.a, state.b, previous);
  let model = modelOf();

  const box = sceneBox(s.sceneLabel[lang], 's3-scene');
  const planeBox = sceneBox(s.planeLabel[lang], 's3-planes');
  const scene = withWebgl(box, lang, () =>
    createS3Scene(
      box,
      model,
      sceneOptions(lang, s.sceneLabel[lang], readCamera(context.params), (cam) =>
        url.set(cameraChange('cam', cam)),
      ),
    ),
  );
  const planes = quatCameraScene(
    planeBox,
    { beside: scene, lang, label: s.planeLabel[lang], params: context.params, url },
    (options) => createDoubleCoverScene(planeBox, model.q, options),
  );

  const player = playOnce(
    lang,
    scene?.host,
    PLAY_MS,
    (t) => scene?.showMoving(t),
    () => scene?.showMoving(null),
  );

  const readouts = createReadouts(lang);
  const links = createLinks(lang, embedded);
  const changed = () => {
    model = modelOf(model);
    player.pause();
    scene?.update(model);
    planes?.update(model.q);
    readouts.show(model);
    links.show(state);
    url.set(s3Changes(state));
  };
  readouts.show(model);
  links.show(state);

  container.replaceChildren(
    viewSection({
      id: 's3',
      title: s.title[lang],
      intro: s.intro[lang],
      embedded,
      lang,
      picture: h(
        'div',
        {},
        h('div', { class: 's3-scenes' }, box, scene ? planeBox : null),
        embedded ? null : h('p', { class: 'scene-caption' }, s.planeCaption[lang]),
        // an embed gives the frame to the pictures: the slide says what the colours mean
        embedded ? null : legend(lang),
        embedded ? null : guide(lang),
      ),
      panel: [
        h('h3', { class: 's3-group' }, s.qGroup[lang]),
        ...createQInputs(state, lang, changed),
        readouts.element,
        h('h3', { class: 's3-group' }, s.pathGroup[lang]),
        ...createPathInputs(state, lang, changed),
        h('div', { class: 'play-row' }, player.button, h('span', { class: 'muted' }, s.play[lang])),
        links.element,
        orbitHint(lang, embedded),
        rejectedParamsNote('s3', context.params, lang),
      ],
    }),
  );
  return {
    dispose() {
      url.flush();
      scene?.dispose();
      planes?.dispose();
    },
  };
};
