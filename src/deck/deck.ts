// The demo lecture deck (reveal.js from npm). Builds the embeds' iframes from the slides' data-qlab-*
// attributes, and on slides with data-qlab-steps drives the embedded derivation from the deck's own
// fragments: one invisible fragment per step after the first, and the embed always shows step
// 1 + (fragments shown). Setting the step absolutely (goto) rather than next/prev keeps the two in
// line when reveal shows or hides several fragments at once (jumping back to a slide, the overview).
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
import './deck.css';
import { connectEmbed, type EmbedConnection } from '../embed/host';
import { applyChanges, readState, stateChanges } from '../ui/url-state';
import { DECK_CONFIG } from './reveal-config';

type Lang = 'de' | 'en';

const STEP_LABEL: Record<Lang, (step: number, total: number) => string> = {
  de: (step, total) => `Schritt ${step} von ${total}`,
  en: (step, total) => `Step ${step} of ${total}`,
};
const FRAME_TITLE: Record<Lang, string> = {
  de: 'Quaternion Lab, eingebettet',
  en: 'Quaternion Lab, embedded',
};

/** The deck's language: ?lang=en, else German (the course's language). */
function deckLang(): Lang {
  return readState(location.search).lang === 'en' ? 'en' : 'de';
}

/**
 * The app's URL for one embed, relative to this page (src/deck/index.html both in the dev server
 * and in dist/), so the deck works from any host and sub-path.
 */
function embedSrc(section: HTMLElement, lang: Lang): string {
  const { view } = readState(new URLSearchParams({ view: section.dataset.qlabView ?? 'calc' }));
  const expr = section.dataset.qlabExpr;
  const changes = stateChanges({
    embed: true,
    view,
    lang,
    theme: 'light',
    ...(expr === undefined ? {} : { expr }),
    // The derivation alone, one step at a time: the deck's fragments are its controls.
    ...(section.hasAttribute('data-qlab-steps') ? ({ mode: 'step', show: 'derivation' } as const) : {}),
  });
  const params = applyChanges(new URLSearchParams(), changes);
  // The slide's own view parameters (axis=…&angle=…), as the deck's author wrote them.
  for (const [name, value] of new URLSearchParams(section.dataset.qlabParams ?? '')) params.set(name, value);
  return `../../index.html?${params.toString()}`;
}

interface SteppedSlide {
  readonly section: HTMLElement;
  readonly embed: EmbedConnection;
  readonly markers: HTMLElement;
  readonly count: HTMLElement;
}

const lang = deckLang();
document.documentElement.lang = lang;
const stepped = new Map<HTMLElement, SteppedSlide>();

/**
 * Starts the embed of `section`: its iframe gets its address, and on a stepped slide the counter,
 * the fragment markers and the connection to the embed's message API.
 */
function loadEmbed(section: HTMLElement, frame: HTMLIFrameElement): void {
  frame.src = embedSrc(section, lang);
  if (!section.hasAttribute('data-qlab-steps')) return;
  const count = document.createElement('p');
  count.className = 'qlab-count';
  count.dataset.testid = 'deck-step';
  count.setAttribute('aria-live', 'polite');
  const markers = document.createElement('div');
  markers.className = 'qlab-markers';
  markers.setAttribute('aria-hidden', 'true');
  section.append(count, markers);
  const slide: SteppedSlide = { section, embed: connectEmbed(frame), markers, count };
  stepped.set(section, slide);
  slide.embed.onState(({ step, total }) => {
    count.textContent = total > 0 ? STEP_LABEL[lang](step, total) : '';
    matchFragments(slide, total);
  });
}

// Embeds load when their slide is near (the current one or a neighbour), not all at once: a deck
// with many live 3D scenes would otherwise start with as many WebGL contexts, which browsers limit.
// Once loaded an embed stays, so going back finds it as it was.
const unloaded = new Map<HTMLElement, HTMLIFrameElement>();
for (const section of document.querySelectorAll<HTMLElement>('section[data-qlab-view]')) {
  const frame = document.createElement('iframe');
  frame.className = 'qlab-frame';
  frame.title = FRAME_TITLE[lang];
  section.append(frame);
  unloaded.set(section, frame);
}

function loadNear(current: HTMLElement): void {
  const here = deck.getIndices(current).h;
  for (const [section, frame] of unloaded) {
    if (Math.abs(deck.getIndices(section).h - here) > 1) continue;
    unloaded.delete(section);
    loadEmbed(section, frame);
  }
}

const deck = new Reveal(DECK_CONFIG);

/** Gives the slide one fragment per step after the first (again when the expression changed). */
function matchFragments(slide: SteppedSlide, total: number): void {
  const wanted = Math.max(0, total - 1);
  if (slide.markers.children.length === wanted) return;
  const markers = Array.from({ length: wanted }, () => {
    const marker = document.createElement('span');
    marker.className = 'fragment qlab-step';
    return marker;
  });
  slide.markers.replaceChildren(...markers);
  if (deck.isReady()) {
    deck.syncFragments(slide.section);
    syncStep(slide.section);
  }
}

/** Shows the embed's step that matches the slide's fragments. */
function syncStep(section: Element | null | undefined): void {
  const slide = section instanceof HTMLElement ? stepped.get(section) : undefined;
  if (!slide) return;
  slide.embed.goto(1 + slide.markers.querySelectorAll('.qlab-step.visible').length);
}

interface FragmentEvent extends Event {
  readonly fragment: HTMLElement;
}
interface SlideEvent extends Event {
  readonly currentSlide: HTMLElement;
}

const onFragment = (event: Event) => syncStep((event as FragmentEvent).fragment.closest('section'));
deck.on('fragmentshown', onFragment);
deck.on('fragmenthidden', onFragment);
deck.on('slidechanged', (event) => {
  const current = (event as SlideEvent).currentSlide;
  loadNear(current);
  syncStep(current);
});

void deck.initialize().then(() => {
  loadNear(deck.getCurrentSlide());
  syncStep(deck.getCurrentSlide());
});
