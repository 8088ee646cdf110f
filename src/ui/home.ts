// The first page: name, a short bilingual intro, and the live slerp view.
import type { Quat } from '../math';
import type { Lang } from '../i18n/lang';
import { ui } from '../i18n/ui-strings';
import { h } from './dom';

/** `[s, (x, y, z)]` rounded for the live readout, in the paper's bracket notation. */
function formatOrientation(q: Quat, lang: Lang): string {
  const n = (v: number) => v.toLocaleString(lang, { minimumFractionDigits: 3, maximumFractionDigits: 3 });
  return `q = [${n(q.s)}; (${n(q.x)}; ${n(q.y)}; ${n(q.z)})]`;
}

/** Renders the page; returns a function that releases the scene (WebGL context, animation loop). */
export function renderHome(root: HTMLElement, lang: Lang, setLang: (lang: Lang) => void): () => void {
  document.documentElement.lang = lang;
  const readout = h('output', { class: 'readout', 'data-testid': 'orientation' });
  const scene = h('div', {
    class: 'scene',
    'data-testid': 'scene',
    role: 'img',
    'aria-label': ui.sceneLabel[lang],
  });
  const langButtons = (['de', 'en'] as const).map((code) =>
    h(
      'button',
      { type: 'button', class: 'lang', 'aria-pressed': String(code === lang), lang: code },
      code.toUpperCase(),
    ),
  );
  langButtons.forEach((button, index) =>
    button.addEventListener('click', () => setLang(index === 0 ? 'de' : 'en')),
  );

  root.replaceChildren(
    h(
      'header',
      { class: 'top' },
      h('h1', {}, 'Quaternion Lab'),
      h('nav', { 'aria-label': ui.languageSwitch[lang] }, ...langButtons),
    ),
    h(
      'main',
      {},
      h('p', { class: 'tagline' }, ui.tagline[lang]),
      h('p', { class: 'intro' }, ui.intro[lang]),
      h('figure', { class: 'card' }, scene, h('figcaption', {}, ui.sceneCaption[lang], ' ', readout)),
    ),
  );

  // three.js is loaded only when a view needs it, so text appears at once.
  let disposed = false;
  let dispose = () => {
    disposed = true;
  };
  import('../scene/spin-view')
    .then(({ mountSpinView }) => {
      if (disposed) return;
      const view = mountSpinView(scene, (q) => (readout.textContent = formatOrientation(q, lang)));
      dispose = () => view.dispose();
    })
    .catch(() => scene.replaceChildren(h('p', { class: 'no-webgl', role: 'alert' }, ui.noWebgl[lang])));
  return () => dispose();
}
