// The welcome: a short bilingual intro and the live slerp view, whose orientation comes from src/math.
import type { Quat } from '../math';
import type { Lang } from '../i18n/lang';
import { ui } from '../i18n/ui-strings';
import { h } from './dom';

/** `[s, (x, y, z)]` rounded for the live readout, in the paper's bracket notation. */
function formatOrientation(q: Quat, lang: Lang): string {
  const n = (v: number) => v.toLocaleString(lang, { minimumFractionDigits: 3, maximumFractionDigits: 3 });
  const sep = lang === 'de' ? ';' : ',';
  return `q = [${n(q.s)}${sep} (${n(q.x)}${sep} ${n(q.y)}${sep} ${n(q.z)})]`;
}

/** Renders the welcome into `container`; returns a function that releases the scene. */
export function renderWelcome(container: HTMLElement, lang: Lang): () => void {
  const readout = h('output', { class: 'readout', 'data-testid': 'orientation' });
  const scene = h('div', {
    class: 'scene',
    'data-testid': 'scene',
    role: 'img',
    'aria-label': ui.sceneLabel[lang],
  });
  container.append(
    h(
      'section',
      { class: 'welcome' },
      h('p', { class: 'tagline' }, ui.tagline[lang]),
      h('p', { class: 'intro' }, ui.intro[lang]),
      h('figure', { class: 'card' }, scene, h('figcaption', {}, ui.sceneCaption[lang], ' ', readout)),
    ),
  );

  let disposed = false;
  let dispose = () => {
    disposed = true;
  };
  // three.js is loaded only when this view needs it, so the text appears at once.
  import('../scene/spin-view')
    .then(({ mountSpinView }) => {
      if (disposed) return;
      const view = mountSpinView(scene, (q) => (readout.textContent = formatOrientation(q, lang)));
      dispose = () => view.dispose();
    })
    .catch(() => scene.replaceChildren(h('p', { class: 'no-webgl', role: 'alert' }, ui.noWebgl[lang])));
  return () => dispose();
}
