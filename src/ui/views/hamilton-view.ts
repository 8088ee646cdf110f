// The Hamilton triangle (issue 4 §2, paper figure 1) as an interactive SVG: pick two units, see the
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
  type Unit,
} from '../../scene/hamilton-model';
import { h } from '../dom';
import type { MountView } from '../view-contract';
import { button, nextId } from './controls';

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

function parseUnit(raw: string | null, fallback: SignedUnit): SignedUnit {
  if (raw === null) return fallback;
  const negative = raw.startsWith('-') || raw.startsWith('−');
  const unit = raw.replace(/^[-−]/, '');
  return (UNITS as readonly string[]).includes(unit) ? { unit: unit as Unit, negative } : fallback;
}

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

export const mountHamiltonView: MountView = (container, context) => {
  const { lang } = context;
  let a = parseUnit(context.params.get('a'), { unit: 'i', negative: false });
  let b = parseUnit(context.params.get('b'), { unit: 'j', negative: false });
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
    const head = svg('path', { d: 'M0,0 L10,5 L0,10 z', class: cls });
    marker.append(head);
    defs.append(marker);
  }
  root.append(defs);
  // The three arcs i → j → k → i along the circle, shortened so they end at the node circles.
  const arcs = {} as Record<'i' | 'j' | 'k', SVGPathElement>;
  for (const from of ['i', 'j', 'k'] as const) {
    const to = NEXT[from];
    const start = at(ANGLE[from] + 17);
    const end = at(ANGLE[from] + 120 - 17);
    const path = svg('path', {
      d: `M${start[0]},${start[1]} A${RADIUS},${RADIUS} 0 0 1 ${end[0]},${end[1]}`,
      class: 'arc',
      'marker-end': `url(#${markerId})`,
      'data-arc': `${from}${to}`,
    });
    arcs[from] = path;
    root.append(path);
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

  const productOut = h('p', { class: 'product', 'data-testid': 'hamilton-product', 'aria-live': 'polite' });
  const explainOut = h('p', { 'data-testid': 'hamilton-explanation' });
  const swapOut = h('p', { class: 'muted' });

  const picker = (label: string, get: () => SignedUnit, set: (u: SignedUnit) => void, testId: string) => {
    const unitButtons = UNITS.map((u) =>
      button(
        u,
        () => {
          set({ ...get(), unit: u });
          update();
        },
        { 'aria-pressed': 'false', 'data-testid': `${testId}-${u}`, 'aria-label': `${label}: ${u}` },
      ),
    );
    const minus = button(
      '−',
      () => {
        set({ ...get(), negative: !get().negative });
        update();
      },
      {
        'aria-pressed': 'false',
        'aria-label': `${label}: ${s.negative[lang]}`,
        'data-testid': `${testId}-minus`,
      },
    );
    const refresh = () => {
      const u = get();
      unitButtons.forEach((btn, i) => btn.setAttribute('aria-pressed', String(UNITS[i] === u.unit)));
      minus.setAttribute('aria-pressed', String(u.negative));
    };
    const element = h(
      'div',
      { class: 'field' },
      h('span', { class: 'field-label' }, label),
      h('div', { class: 'button-row', role: 'group', 'aria-label': label }, minus, ...unitButtons),
    );
    return { element, refresh };
  };
  const first = picker(
    s.first[lang],
    () => a,
    (u) => (a = u),
    'first',
  );
  const second = picker(
    s.second[lang],
    () => b,
    (u) => (b = u),
    'second',
  );

  function update() {
    first.refresh();
    second.refresh();
    const p = hamiltonProduct(a, b);
    const text = `${formatSignedUnit(a)} · ${formatSignedUnit(b)} = ${formatSignedUnit(p.result)}`;
    productOut.textContent = text;
    centreText.textContent = formatSignedUnit(p.result);
    explainOut.textContent = explanation(p, lang);
    const rev = hamiltonProduct(b, a);
    swapOut.textContent =
      p.rule === 'with-arrow' || p.rule === 'against-arrow'
        ? fill(s.notCommutative[lang], {
            ba: `${formatSignedUnit(b)} · ${formatSignedUnit(a)}`,
            rev: formatSignedUnit(rev.result),
          })
        : '';
    for (const u of ['i', 'j', 'k'] as const) {
      nodes[u].classList.toggle('active', u === a.unit || u === b.unit);
      nodes[u].classList.toggle(
        'result',
        (p.rule === 'with-arrow' || p.rule === 'against-arrow') && u === p.result.unit,
      );
      arcs[u].classList.remove('active', 'against');
      arcs[u].setAttribute('marker-end', `url(#${markerId})`);
    }
    // Highlight the arc walked from a to b: the arrow a → b, or the arrow b → a walked backwards.
    if (p.rule === 'with-arrow' || p.rule === 'against-arrow') {
      const from = (p.rule === 'with-arrow' ? a.unit : b.unit) as 'i' | 'j' | 'k';
      arcs[from].classList.add('active');
      if (p.rule === 'against-arrow') arcs[from].classList.add('against');
      arcs[from].setAttribute('marker-end', `url(#${markerHotId})`);
    }
    context.setParams({ a: `${a.negative ? '-' : ''}${a.unit}`, b: `${b.negative ? '-' : ''}${b.unit}` });
  }

  container.replaceChildren(
    h(
      'section',
      { class: 'scene-view', 'aria-labelledby': 'hamilton-title' },
      h('h2', { id: 'hamilton-title' }, s.title[lang]),
      context.embedded ? null : h('p', { class: 'view-intro' }, s.intro[lang]),
      h(
        'div',
        { class: 'hamilton' },
        h('div', { 'data-testid': 'hamilton-diagram' }, root),
        h('div', { class: 'panel' }, first.element, second.element, productOut, explainOut, swapOut),
      ),
    ),
  );
  update();
  return { dispose() {} };
};
