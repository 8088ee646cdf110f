/**
 * A reveal.js plugin for decks that embed Quaternion Lab: the presenter's keys step the derivation
 * on the current slide before they move on. → / PageDown / Space / N step every embed of the slide
 * to its last step, then reveal goes on (fragments, then the next slide); ← / PageUp / Shift+Space /
 * P step back first. Entering a slide shows the first step (coming from before it) or the last
 * (coming back from after it), or keeps each embed's step with `onEnter: 'keep'`.
 *
 * It talks to the embeds only through the message API (./host.ts), so the deck and the app may be
 * on different origins. Built as the self-contained module dist/quaternion-lab-reveal.js.
 *
 * @example
 * import QuaternionLab from './quaternion-lab-reveal.js';
 * Reveal.initialize({ plugins: [QuaternionLab], quaternionLab: { onEnter: 'keep' } });
 */
import { connectEmbed, type EmbedConnection } from './host';
import { parsePassKeyMessage } from './protocol';

/** The parts of reveal.js's API the plugin uses. */
export interface RevealDeck {
  getConfig(): { quaternionLab?: QuaternionLabOptions };
  getCurrentSlide(): HTMLElement | undefined;
  getIndices(slide?: HTMLElement): { h: number; v?: number };
  getRevealElement?(): HTMLElement | null;
  on(type: string, listener: (event: Event) => void): void;
  isOverview(): boolean;
  isPaused(): boolean;
  isOverlayOpen?(): boolean;
  next(): void;
  prev(): void;
}

export interface QuaternionLabOptions {
  /** Which iframes are Quaternion Lab embeds (default: marked data-qlab, or with embed=1 in src). */
  readonly selector?: string;
  /** What entering a slide does to its embeds' steps: 'reset' (default) or 'keep'. */
  readonly onEnter?: 'reset' | 'keep';
}

const DEFAULT_SELECTOR = 'iframe[data-qlab], iframe[src*="embed=1"]';

/** The direction a key moves in, or null for a key the plugin leaves to reveal. */
export function keyDirection(event: KeyboardEvent): 'next' | 'prev' | null {
  if (event.altKey || event.ctrlKey || event.metaKey) return null;
  switch (event.key) {
    case 'ArrowRight':
    case 'PageDown':
    case 'n':
    case 'N':
      return event.shiftKey ? null : 'next';
    case ' ':
      return event.shiftKey ? 'prev' : 'next';
    case 'ArrowLeft':
    case 'PageUp':
    case 'p':
    case 'P':
      return event.shiftKey ? null : 'prev';
    default:
      return null;
  }
}

/** One embed: its connection and the step it will show once the commands sent so far arrive. */
class TrackedEmbed {
  private expected: number | null = null;

  constructor(
    readonly frame: HTMLIFrameElement,
    readonly src: string,
    readonly connection: EmbedConnection,
  ) {
    connection.onState(() => (this.expected = null));
  }

  private step(): { step: number; total: number } | null {
    const state = this.connection.state;
    if (state === null || state.total === 0) return null;
    return { step: this.expected ?? state.step, total: state.total };
  }

  /** Steps once in `direction` if the derivation has a step there; says whether it did. */
  move(direction: 'next' | 'prev'): boolean {
    const at = this.step();
    if (at === null) return false;
    if (direction === 'next' ? at.step >= at.total : at.step <= 1) return false;
    this.expected = at.step + (direction === 'next' ? 1 : -1);
    if (direction === 'next') this.connection.next();
    else this.connection.prev();
    return true;
  }

  /** Shows the first step, or the last (goto is clamped to the steps there are). */
  enter(from: 'before' | 'after'): void {
    this.expected = null;
    this.connection.goto(from === 'before' ? 1 : Number.MAX_SAFE_INTEGER);
  }
}

function install(deck: RevealDeck): void {
  const options = deck.getConfig().quaternionLab ?? {};
  const selector = options.selector ?? DEFAULT_SELECTOR;
  const tracked = new Map<HTMLIFrameElement, TrackedEmbed>();

  /** The embeds of a slide in document order, connected once their frame has an address. */
  const embedsOf = (slide: HTMLElement | undefined): TrackedEmbed[] => {
    if (slide === undefined) return [];
    const frames = [...slide.querySelectorAll<HTMLIFrameElement>(selector)];
    return frames.flatMap((frame) => {
      const src = frame.getAttribute('src') ?? '';
      if (src === '') return [];
      let embed = tracked.get(frame);
      if (embed === undefined || embed.src !== src) {
        embed?.connection.disconnect();
        embed = new TrackedEmbed(frame, src, connectEmbed(frame));
        tracked.set(frame, embed);
      }
      return [embed];
    });
  };

  const onKey = (event: KeyboardEvent): void => {
    const direction = keyDirection(event);
    if (direction === null || deck.isOverview() || deck.isPaused() || deck.isOverlayOpen?.()) return;
    const embeds = embedsOf(deck.getCurrentSlide());
    const ordered = direction === 'next' ? embeds : [...embeds].reverse();
    if (!ordered.some((embed) => embed.move(direction))) return;
    // the embed took the key: reveal must not also move on
    event.preventDefault();
    event.stopImmediatePropagation();
  };
  // capture on window runs before reveal's keydown listener on the document
  window.addEventListener('keydown', onKey, true);

  const onSlide = (event: Event): void => {
    const { currentSlide, previousSlide } = event as Event & {
      currentSlide?: HTMLElement;
      previousSlide?: HTMLElement;
    };
    const embeds = embedsOf(currentSlide ?? deck.getCurrentSlide());
    if (options.onEnter === 'keep' || previousSlide === undefined) return;
    const position = (slide?: HTMLElement): number => {
      const { h, v } = deck.getIndices(slide);
      return h * 10_000 + (v ?? 0);
    };
    const from = position(previousSlide) > position(currentSlide) ? 'after' : 'before';
    for (const embed of embeds) embed.enter(from);
  };
  deck.on('slidechanged', onSlide);

  // A presenter who clicked into a frame: the embed hands a key past its last (or first) step back,
  // and the deck moves on and takes the focus, so the next keys reach it again.
  const onMessage = (event: MessageEvent): void => {
    const note = parsePassKeyMessage(event.data);
    if (note === null) return;
    const embed = embedsOf(deck.getCurrentSlide()).find((e) => e.frame.contentWindow === event.source);
    if (embed === undefined) return;
    const origin = new URL(embed.src, location.href).origin;
    if (origin !== 'null' && event.origin !== origin) return;
    embed.frame.blur();
    window.focus();
    if (note.direction === 'next') deck.next();
    else deck.prev();
  };
  window.addEventListener('message', onMessage);
  deck.on('ready', () => embedsOf(deck.getCurrentSlide()));
}

/** The plugin object: `Reveal.initialize({ plugins: [QuaternionLab] })`. */
const QuaternionLab = {
  id: 'quaternion-lab',
  init(deck: RevealDeck): void {
    install(deck);
  },
};

export default QuaternionLab;
