// The app shell: header with navigation and language switch, and one view at a time, chosen by the
// URL (`?view=`). Views are loaded on demand, so three.js never delays the calculator.
import { isLang, langFromNavigator, type Lang } from '../../i18n/lang';
import { phone } from '../../i18n/phone-strings';
import { shell, viewTitles } from '../../i18n/shell-strings';
import { h } from '../dom';
import '../embed.css';
import '../responsive.css';
import { safeStorageGet, safeStorageSet } from '../storage';
import {
  applyChanges,
  readInputMode,
  readState,
  writeState,
  type AppState,
  type ViewName,
} from '../url-state';
import type { MountView, ViewHandle } from '../view-contract';
import { createMenuButton } from './header-menu';
import { loadView } from './view-registry';

const LANG_KEY = 'qlab.lang';
const TOOL_VIEWS: readonly ViewName[] = ['calc', 'rotation', 'gimbal', 'interpolation', 'hamilton', 's3'];

/** URL language, else the one remembered from last time, else the browser's. */
function resolveLang(state: AppState): Lang {
  if (state.lang) return state.lang;
  const stored = safeStorageGet(LANG_KEY);
  return isLang(stored) ? stored : langFromNavigator(navigator.languages);
}

function urlFor(changes: Partial<AppState>): string {
  const state = { ...readState(location.search), ...changes };
  // A view's own parameters belong to that view: leave them behind when switching views.
  const params = changes.view ? new URLSearchParams() : new URLSearchParams(location.search);
  const query = writeState(state, params).toString();
  return query ? `?${query}` : location.pathname;
}

export function startApp(root: HTMLElement): void {
  let current: ViewHandle | null = null;
  let generation = 0;
  let fitting = false;

  const render = () => {
    const state = readState(location.search);
    const lang = resolveLang(state);
    // An embed is someone else's page (a slide): its ?lang= is the lecturer's, not the student's.
    if (!state.embed) safeStorageSet(LANG_KEY, lang);
    document.documentElement.lang = lang;
    document.documentElement.dataset.theme = state.theme;
    document.documentElement.classList.toggle('embedded', state.embed);
    document.documentElement.classList.toggle('presenting', state.present);
    // The embed's layout (styles.css, "Embedded views") reads how much of the input a slide shows.
    document.documentElement.dataset.input = readInputMode(new URLSearchParams(location.search));
    document.title = `${viewTitles[state.view][lang]} · Quaternion Lab`;

    current?.dispose();
    current = null;
    // `data-view` names the view on its container, for styles and tests alike (every view has it).
    const container = h('div', { class: `view view-${state.view}`, 'data-view': state.view });
    // A sign of life while the view's chunk loads (shown after a moment, responsive.css), beside the
    // view's container and not in it: a child in `.view` means the view has mounted.
    const loading = h(
      'p',
      { class: 'view-loading', role: 'status', 'data-testid': 'view-loading' },
      phone.loading[lang],
    );
    const main = h('main', { id: 'main', tabindex: '-1' }, loading, container);
    root.replaceChildren(...(state.embed ? [] : [renderHeader(state, lang)]), main);
    if (state.embed && !fitting) {
      // Lives as long as the page (an embed stays an embed); loaded only by embeds. It fits the
      // frame once when attached, so it may arrive after the view. A chunk that fails to load
      // (a flaky network) leaves the embed unfitted, not an error in the console.
      void import('../embed-fit').then(({ attachEmbedFit }) => attachEmbedFit(root)).catch(() => {});
      fitting = true;
    }

    const mine = ++generation;
    loadView(state.view)
      .then((mount: MountView) => {
        if (mine !== generation) return; // the user navigated on while the view loaded
        loading.remove();
        current = mount(container, {
          lang,
          params: new URLSearchParams(location.search),
          embedded: state.embed,
          setParams(changes) {
            const query = applyChanges(new URLSearchParams(location.search), changes).toString();
            history.replaceState(null, '', query ? `?${query}` : location.pathname);
          },
        });
      })
      .catch(() => {
        if (mine !== generation) return;
        loading.remove();
        container.replaceChildren(h('p', { class: 'load-error', role: 'alert' }, shell.loadFailed[lang]));
      });
  };

  const navigate = (url: string) => {
    history.pushState(null, '', url);
    render();
  };

  function renderHeader(state: AppState, lang: Lang): HTMLElement {
    const link = (view: ViewName, title: string, current: boolean) => {
      const a = h('a', { href: urlFor({ view }), class: 'nav-link' }, title);
      if (current) a.setAttribute('aria-current', 'page');
      return a;
    };
    const links = TOOL_VIEWS.map((view) => link(view, viewTitles[view][lang], view === state.view));
    // The four chapters share one entry; the chapter view has its own table of contents.
    links.push(link('chapter-2', shell.chapters[lang], state.view.startsWith('chapter-')));
    const langButton = (code: Lang) => {
      const button = h(
        'button',
        { type: 'button', class: 'lang', lang: code, 'aria-pressed': String(code === lang) },
        code.toUpperCase(),
      );
      button.addEventListener('click', () => navigate(urlFor({ lang: code })));
      return button;
    };
    const nav = h('nav', { class: 'nav', id: 'site-nav', 'aria-label': shell.navigation[lang] }, ...links);
    nav.addEventListener('click', (event) => {
      const anchor = (event.target as Element).closest('a');
      if (!anchor || event.ctrlKey || event.metaKey || event.shiftKey) return;
      event.preventDefault();
      navigate(anchor.getAttribute('href') ?? '');
    });
    const header = h(
      'header',
      { class: 'top' },
      h('a', { class: 'skip', href: '#main' }, shell.skipToContent[lang]),
      h('h1', {}, 'Quaternion Lab'),
      nav,
      h(
        'div',
        { class: 'lang-switch', role: 'group', 'aria-label': shell.language[lang] },
        langButton('de'),
        langButton('en'),
      ),
    );
    // On narrow screens the links fold behind a menu button placed before them (responsive.css).
    nav.before(createMenuButton(nav, header, phone.menu[lang]));
    return header;
  }

  window.addEventListener('popstate', render);
  hideIdleCursor();
  render();
}

/** In presentation mode the pointer disappears after two seconds without movement. */
function hideIdleCursor(): void {
  let timer = 0;
  const wake = () => {
    document.documentElement.classList.remove('cursor-idle');
    clearTimeout(timer);
    timer = window.setTimeout(() => {
      if (document.documentElement.classList.contains('presenting'))
        document.documentElement.classList.add('cursor-idle');
    }, 2000);
  };
  window.addEventListener('pointermove', wake, { passive: true });
  wake();
}
