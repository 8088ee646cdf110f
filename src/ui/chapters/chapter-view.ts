// The chapter view (`?view=chapter-2` … `chapter-5`): the guided path through the paper. It is a
// function over the chapter data of src/i18n/chapters: prose with inline math, display formulas,
// worked examples computed live (the calculator's derivation panel), the paper-check notes beside
// the corrected working, and links into the scene views. Text goes in through the DOM only.
import './chapters.css';
import { CHAPTERS, chapterOfView, chapterStrings as str, sectionAnchor } from '../../i18n/chapters';
import type { Block, Chapter, Inline, Section } from '../../i18n/chapters';
import type { ExampleBlock, SceneBlock } from '../../i18n/chapters/types';
import type { Lang } from '../../i18n/lang';
import { viewTitles } from '../../i18n/shell-strings';
import { renderMath } from '../../render/katex';
import { mountDerivationPanel } from '../calculator/derivation-panel';
import { h } from '../dom';
import { watchOverflow } from '../overflow';
import { readState } from '../url-state';
import type { MountView, ViewContext } from '../view-contract';
import { renderExercise } from './exercise-block';
import { renderPaperNotes } from './paper-notes';

/**
 * The URL of another view, keeping the language. Commas stay readable (`axis=0,0,-1`, as the scene
 * views document their parameters); URLSearchParams reads them either way.
 */
export function viewUrl(view: string, lang: Lang, params: Readonly<Record<string, string>> = {}): string {
  return `?${new URLSearchParams({ view, ...params, lang }).toString().replace(/%2C/g, ',')}`;
}

function renderInline(parts: readonly Inline[], lang: Lang): Node[] {
  return parts.map((part) => {
    if ('text' in part) return document.createTextNode(part.text[lang]);
    const span = h('span', { class: 'chapter-math' });
    renderMath(span, part.math);
    return span;
  });
}

interface Mounted {
  dispose(): void;
}

function renderExample(block: ExampleBlock, lang: Lang, number: string, mounted: Mounted[]): HTMLElement {
  const panel = h('div', { class: 'chapter-example-body' });
  const figure = h(
    'figure',
    { class: 'chapter-example', 'data-testid': 'chapter-example', 'data-expr': block.expr },
    h(
      'figcaption',
      {},
      h('span', { class: 'chapter-example-label' }, `${str.example[lang]} ${number}`),
      ' ',
      block.caption[lang],
    ),
    panel,
  );
  mounted.push(
    mountDerivationPanel(panel, {
      expr: block.expr,
      lang,
      notation: block.notation ?? 'sum',
      numbers: 'exact',
      compact: block.expanded !== true,
    }),
  );
  return figure;
}

function renderScene(block: SceneBlock, lang: Lang): HTMLElement {
  const href = viewUrl(block.view, lang, block.params);
  return h(
    'p',
    { class: 'chapter-scene' },
    h(
      'a',
      { href, class: 'chapter-scene-link', 'data-testid': 'scene-link' },
      h('span', { class: 'chapter-scene-view' }, `${str.openView[lang]}: ${viewTitles[block.view][lang]}`),
      h('span', { class: 'chapter-scene-caption' }, block.caption[lang]),
    ),
  );
}

interface Counters {
  example(): string;
  exercise(): string;
}

function renderBlock(block: Block, lang: Lang, counters: Counters, mounted: Mounted[]): HTMLElement {
  switch (block.type) {
    case 'paragraph':
      return h('p', {}, ...renderInline(block.parts, lang));
    case 'list':
      return h('ul', {}, ...block.items.map((item) => h('li', {}, ...renderInline(item, lang))));
    case 'formula': {
      const div = h('div', { class: 'chapter-formula' });
      renderMath(div, block.latex, { displayMode: true });
      return div;
    }
    case 'example':
      return renderExample(block, lang, counters.example(), mounted);
    case 'paper-check':
      return renderPaperNotes(block.paperCheck, lang);
    case 'scene':
      return renderScene(block, lang);
    case 'exercise':
      return renderExercise(block, lang, counters.exercise(), renderInline);
  }
}

function renderSection(section: Section, lang: Lang, mounted: Mounted[]): HTMLElement {
  const id = sectionAnchor(section.number);
  let examples = 0;
  let exercises = 0;
  const counters: Counters = {
    example: () => `${section.number}.${++examples}`,
    exercise: () => `${section.number}.${++exercises}`,
  };
  const heading = h('h3', { id, tabindex: '-1' }, `${section.number} ${section.title[lang]}`);
  return h(
    'section',
    { class: 'chapter-section', 'aria-labelledby': id },
    heading,
    ...section.blocks.map((block) => renderBlock(block, lang, counters, mounted)),
  );
}

function chapterTitle(chapter: Chapter, lang: Lang): string {
  return `${chapter.number} ${chapter.title[lang]}`;
}

/** Previous / next chapter; `place` tells the top bar from the bottom one (distinct labels). */
function renderChapterNav(chapter: Chapter, lang: Lang, place: 'top' | 'bottom'): HTMLElement {
  const index = CHAPTERS.indexOf(chapter);
  const previous = CHAPTERS[index - 1];
  const next = CHAPTERS[index + 1];
  const link = (target: Chapter | undefined, rel: 'prev' | 'next') =>
    target
      ? h(
          'a',
          { href: viewUrl(`chapter-${target.number}`, lang), rel, class: `chapter-nav-${rel}` },
          h('span', { class: 'chapter-nav-label' }, rel === 'prev' ? str.previous[lang] : str.next[lang]),
          h('span', { class: 'chapter-nav-title' }, chapterTitle(target, lang)),
        )
      : h('span', { class: `chapter-nav-${rel} chapter-nav-none` });
  const label = `${str.chapterNavigation[lang]}${place === 'bottom' ? ` (${chapterTitle(chapter, lang)})` : ''}`;
  return h('nav', { class: 'chapter-nav', 'aria-label': label }, link(previous, 'prev'), link(next, 'next'));
}

function renderContents(chapter: Chapter, lang: Lang): HTMLElement {
  return h(
    'nav',
    { class: 'chapter-toc', 'aria-label': str.contents[lang] },
    h(
      'ol',
      {},
      ...chapter.sections.map((section) =>
        h(
          'li',
          {},
          h(
            'a',
            { href: `#${sectionAnchor(section.number)}` },
            h('span', { class: 'chapter-toc-number' }, section.number),
            ' ',
            section.title[lang],
          ),
        ),
      ),
    ),
  );
}

/**
 * The section id in a URL fragment (`#sec-3-3`, percent-encoded or not), or null when there is
 * none. A malformed escape (`#%`, `#%E0%A4%A`) cannot name one of our ids, which are plain ASCII.
 */
export function sectionFromHash(hash: string): string | null {
  const raw = hash.replace(/^#/, '');
  if (raw === '') return null;
  try {
    return decodeURIComponent(raw);
  } catch {
    return null;
  }
}

/**
 * Jumps to a section without a navigation: a fragment navigation would fire `popstate`, and the
 * app shell re-renders the whole view on `popstate`. The fragment still goes into the URL (so a
 * link to a section can be shared) through replaceState, which fires nothing.
 */
function goToSection(root: HTMLElement, id: string, smooth: boolean): boolean {
  const heading = root.querySelector<HTMLElement>(`#${CSS.escape(id)}`);
  if (!heading) return false;
  heading.scrollIntoView({ behavior: smooth ? 'smooth' : 'auto', block: 'start' });
  heading.focus({ preventScroll: true });
  return true;
}

export const mountChapterView: MountView = (container: HTMLElement, context: ViewContext) => {
  const { lang } = context;
  const chapter = chapterOfView(readState(context.params).view) ?? CHAPTERS[0];
  if (!chapter) throw new Error('no chapters');
  const mounted: Mounted[] = [];
  const titleId = `chapter-${chapter.number}-title`;
  const article = h(
    'article',
    { class: 'chapter', 'aria-labelledby': titleId, lang, 'data-testid': 'chapter' },
    renderChapterNav(chapter, lang, 'top'),
    h(
      'header',
      { class: 'chapter-header' },
      h('p', { class: 'chapter-kicker' }, `${str.chapter[lang]} ${chapter.number}`),
      h('h2', { id: titleId }, chapterTitle(chapter, lang)),
      h('p', { class: 'chapter-summary' }, chapter.summary[lang]),
    ),
    renderContents(chapter, lang),
    ...chapter.sections.map((section) => renderSection(section, lang, mounted)),
    renderChapterNav(chapter, lang, 'bottom'),
  );

  const onClick = (event: MouseEvent) => {
    if (event.button !== 0 || event.ctrlKey || event.metaKey || event.shiftKey || event.altKey) return;
    const anchor = (event.target as Element).closest('a');
    const href = anchor?.getAttribute('href');
    if (!href?.startsWith('#')) return;
    if (goToSection(article, href.slice(1), true)) {
      event.preventDefault();
      history.replaceState(history.state, '', `${location.pathname}${location.search}${href}`);
    }
  };
  article.addEventListener('click', onClick);
  container.replaceChildren(article);
  const overflow = watchOverflow(article, '.chapter-formula', str.wideFormula[lang]);
  const section = sectionFromHash(location.hash);
  if (section) goToSection(article, section, false);

  return {
    dispose() {
      article.removeEventListener('click', onClick);
      overflow.dispose();
      for (const m of mounted) m.dispose();
      container.replaceChildren();
    },
  };
};
