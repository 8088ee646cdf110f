// The Hamilton triangle (paper figure 1) as an interactive SVG: pick two units, see the
// product (computed by src/math's `mul`) and which way round the triangle explains its sign.
// URL parameters: `a`, `b` — the factors as 1, i, j, k, optionally with a leading minus (`-j`).
import './views.css';
import type { Lang } from '../../i18n/lang';
import { fill, hamiltonStrings as s } from '../../i18n/views-strings';
import {
  UNITS,
  formatSignedUnit,
  hamiltonProduct,
  type HamiltonProduct,
  type SignedUnit,
} from '../../scene/hamilton-model';
import { h } from '../dom';
import { hamiltonChanges, readHamiltonParams, type HamiltonSettings } from '../url-state-views';
import type { MountView } from '../view-contract';
import { button, nextId, rejectedParamsNote } from './controls';
import { viewSection } from './view-parts';

const SVG = 'http://www.w3.org/2000/svg';
const CENTRE = 200;
const RADIUS = 125;
/** i at the top, then clockwise j and k (y grows downwards in SVG), as the paper's figure. */
const ANGLE: Record<'i' | 'j' | 'k', number> = { i: -90, j: 30, k: 150 };
const NEXT: Record<'i' | 'j' | 'k', 'i' | 'j' | 'k'> = { i: 'j', j: 'k', k: 'i' };

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

const at = (deg: number) => {
  const r = (deg * Math.PI) / 180;
  return [CENTRE + RADIUS * Math.cos(r), CENTRE + RADIUS * Math.sin(r)] as const;
};

function explanation(p: HamiltonProduct, lang: Lang): string {
  const a = p.a.unit;
  const b = p.b.unit;
  const third = formatSignedUnit({ unit: p.result.unit, negative: false });
  const core =
    p.rule === 'with-arrow'
      ? fill(s.withArrow[lang], { a, b, c: third })
      : p.rule === 'against-arrow'
        ? fill(s.againstArrow[lang], { a, b, c: third })
        : p.rule === 'square'
          ? fill(s.square[lang], { a })
          : s.identity[lang];
  const signs = p.a.negative || p.b.negative ? ` ${s.signs[lang]}` : '';
  return `${s.because[lang]} ${core}${signs}`;
}

/** The triangle i → j → k → i, with the arcs and nodes `show` highlights for a product. */
function createTriangle(lang: Lang) {
  const markerId = nextId('arrowhead');
  const markerHotId = nextId('arrowhead-hot');
  const root = svg('svg', { viewBox: '0 0 400 400', role: 'img', 'aria-label': s.diagramLabel[lang] });
  const defs = svg('defs', {});
  for (const [id, cls] of [
    [markerId, 'arrowhead'],
    [markerHotId, 'arrowhead hot'],
  ] as const) {
    const marker = svg('marker', {
      id,
      viewBox: '0 0 10 10',
      refX: 8,
      refY: 5,
      // in user units, so the head keeps its size on the thicker highlighted arc
      markerUnits: 'userSpaceOnUse',
      markerWidth: 16,
      markerHeight: 16,
      orient: 'auto-start-reverse',
    });
    marker.append(svg('path', { d: 'M0,0 L10,5 L0,10 z', class: cls }));
    defs.append(marker);
  }
  root.append(defs);
  // The three arcs i → j → k → i along the circle, shortened so they end at the node circles.
  const arcs = {} as Record<'i' | 'j' | 'k', SVGPathElement>;
  for (const from of ['i', 'j', 'k'] as const) {
    const start = at(ANGLE[from] + 17);
    const end = at(ANGLE[from] + 120 - 17);
    arcs[from] = svg('path', {
      d: `M${start[0]},${start[1]} A${RADIUS},${RADIUS} 0 0 1 ${end[0]},${end[1]}`,
      class: 'arc',
      'marker-end': `url(#${markerId})`,
      'data-arc': `${from}${NEXT[from]}`,
    });
    root.append(arcs[from]);
  }
  const nodes = {} as Record<'i' | 'j' | 'k', SVGGElement>;
  for (const u of ['i', 'j', 'k'] as const) {
    const [x, y] = at(ANGLE[u]);
    const g = svg('g', { class: 'node', 'data-unit': u });
    const text = svg('text', { x, y: y + 10, 'text-anchor': 'middle' });
    text.textContent = u;
    g.append(svg('circle', { cx: x, cy: y, r: 30 }), text);
    nodes[u] = g;
    root.append(g);
  }
  const centreText = svg('text', {
    x: CENTRE,
    y: CENTRE + 12,
    'text-anchor': 'middle',
    class: 'centre-product',
  });
  centreText.setAttribute('style', 'font: 600 34px system-ui, sans-serif; fill: currentColor');
  root.append(centreText);

  return {
    element: root,
    show(p: HamiltonProduct) {
      centreText.textContent = formatSignedUnit(p.result);
      const walked = p.rule === 'with-arrow' || p.rule === 'against-arrow';
      for (const u of ['i', 'j', 'k'] as const) {
        nodes[u].classList.toggle('active', u === p.a.unit || u === p.b.unit);
        nodes[u].classList.toggle('result', walked && u === p.result.unit);
        arcs[u].classList.remove('active', 'against');
        arcs[u].setAttribute('marker-end', `url(#${markerId})`);
      }
      // Highlight the arc walked from a to b: the arrow a → b, or the arrow b → a walked backwards.
      if (walked) {
        const from = (p.rule === 'with-arrow' ? p.a.unit : p.b.unit) as 'i' | 'j' | 'k';
        arcs[from].classList.add('active');
        if (p.rule === 'against-arrow') arcs[from].classList.add('against');
        arcs[from].setAttribute('marker-end', `url(#${markerHotId})`);
      }
    },
  };
}

/** Buttons for one factor: its sign and its unit 1, i, j, k. */
function unitPicker(
  label: string,
  lang: Lang,
  testId: string,
  picked: (change: Partial<SignedUnit>) => void,
) {
  const unitButtons = UNITS.map((u) =>
    button(u, () => picked({ unit: u }), {
      'aria-pressed': 'false',
      'data-testid': `${testId}-${u}`,
      'aria-label': `${label}: ${u}`,
    }),
  );
  const minus = button('−', () => picked({}), {
    'aria-pressed': 'false',
    'aria-label': `${label}: ${s.negative[lang]}`,
    'data-testid': `${testId}-minus`,
  });
  return {
    element: h(
      'div',
      { class: 'field' },
      h('span', { class: 'field-label' }, label),
      h('div', { class: 'button-row', role: 'group', 'aria-label': label }, minus, ...unitButtons),
    ),
    show(u: SignedUnit) {
      unitButtons.forEach((btn, i) => btn.setAttribute('aria-pressed', String(UNITS[i] === u.unit)));
      minus.setAttribute('aria-pressed', String(u.negative));
    },
  };
}

/** The product, why it has its sign, and (for i, j, k) that the other order differs. */
function createProductReadout(lang: Lang) {
  const product = h('p', { class: 'product', 'data-testid': 'hamilton-product', 'aria-live': 'polite' });
  const why = h('p', { 'data-testid': 'hamilton-explanation' });
  const swap = h('p', { class: 'muted' });
  return {
    elements: [product, why, swap],
    show(p: HamiltonProduct) {
      const { a, b } = p;
      product.textContent = `${formatSignedUnit(a)} · ${formatSignedUnit(b)} = ${formatSignedUnit(p.result)}`;
      why.textContent = explanation(p, lang);
      swap.textContent =
        p.rule === 'with-arrow' || p.rule === 'against-arrow'
          ? fill(s.notCommutative[lang], {
              ba: `${formatSignedUnit(b)} · ${formatSignedUnit(a)}`,
              rev: formatSignedUnit(hamiltonProduct(b, a).result),
            })
          : '';
    },
  };
}

export const mountHamiltonView: MountView = (container, context) => {
  const { lang } = context;
  const state: { -readonly [K in keyof HamiltonSettings]: SignedUnit } = readHamiltonParams(context.params);
  const triangle = createTriangle(lang);
  const readout = createProductReadout(lang);
  /** A click on a unit picks it; a click on − (no unit in the change) flips the sign. */
  const pick = (factor: 'a' | 'b') => (change: Partial<SignedUnit>) => {
    const old = state[factor];
    state[factor] = change.unit ? { ...old, unit: change.unit } : { ...old, negative: !old.negative };
    update();
  };
  const first = unitPicker(s.first[lang], lang, 'first', pick('a'));
  const second = unitPicker(s.second[lang], lang, 'second', pick('b'));

  function update() {
    first.show(state.a);
    second.show(state.b);
    const p = hamiltonProduct(state.a, state.b);
    readout.show(p);
    triangle.show(p);
    context.setParams(hamiltonChanges(state));
  }

  container.replaceChildren(
    viewSection({
      id: 'hamilton',
      title: s.title[lang],
      intro: s.intro[lang],
      embedded: context.embedded,
      lang,
      layoutClass: 'hamilton',
      picture: h('div', { 'data-testid': 'hamilton-diagram' }, triangle.element),
      panel: [
        first.element,
        second.element,
        ...readout.elements,
        rejectedParamsNote('hamilton', context.params, lang),
      ],
    }),
  );
  update();
  return { dispose() {} };
};
