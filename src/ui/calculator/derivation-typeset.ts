// Typesetting the lines of working. A keystroke changes most lines of a derivation (every value
// after the changed coefficient), and KaTeX, the layout and the paint of 16 new lines take ten
// times a frame. Only the few lines in sight need to be there in the next frame: those are
// typeset at once, the others when the page is idle or when they scroll near, whichever is first.
import type { Lang } from '../../i18n/lang';
import { renderLimitedMath } from './limited-math';
import { cancelIdle, whenIdle } from '../idle';

/**
 * Typeset lines by their LaTeX. Some lines stay the same while a student types (the given values,
 * the stages before the changed factor); KaTeX then runs only for the new ones. The cache holds
 * the typeset node itself (nothing changes a formula once typeset): it is moved into a new line
 * while no line holds it, and cloned when one does (even a line not yet in the page: the same
 * LaTeX can come twice in one rendering).
 */
const typeset = new Map<string, Node>();
const TYPESET_CACHE_LIMIT = 400;

/** Typesets `latex` into the empty `math` now (from the cache when it was typeset before). */
export function typesetLine(math: HTMLElement, latex: string, lang: Lang): void {
  const cached = typeset.get(latex);
  if (cached) {
    math.append(cached.parentNode ? cached.cloneNode(true) : cached);
    return;
  }
  if (!renderLimitedMath(math, latex, lang)) return; // collapsed or shown as source: not worth keeping
  if (typeset.size >= TYPESET_CACHE_LIMIT) typeset.clear();
  const first = math.firstChild;
  if (first) typeset.set(latex, first);
}

/** Whether `latex` was typeset before (putting it in again costs no KaTeX). */
export function isTypeset(latex: string): boolean {
  return typeset.has(latex);
}

export interface LineTypesetter {
  /** Typesets `latex` into the empty `math`: now when `now` or cached, else queued until `flush`. */
  line(math: HTMLElement, latex: string, lang: Lang, now: boolean): void;
  /**
   * Typesets the queued lines that are in sight now, once they are in the document; the others
   * follow in idle time or as they scroll near. `inSight` tells which are (default: measured, which
   * lays the changed page out once more before its frame).
   */
  flush(inSight?: (box: HTMLElement) => boolean): void;
  dispose(): void;
}

/**
 * Lines in the viewport, a line cut by its edge included, are typeset at once; the others when
 * idle or when they scroll within `SCROLL_NEAR` of it (a fraction of the viewport's height).
 */
const SCROLL_NEAR = 0.25;
/** Idle time left below which a line waits for the next idle period (a line takes a few ms). */
const IDLE_SLACK_MS = 6;

/** A waiting line is typeset within this time even when the page is never idle (an animation). */
const IDLE_TIMEOUT_MS = 1000;

/**
 * How much of a line must be in the viewport for it to count as in sight: less than this shows only
 * the item's padding (calculator.css, `.step`), and the line follows right after the frame.
 */
const EDGE_PX = 8;

/**
 * Whether `element` (laid out) is in the viewport. For a line, pass its item, not the formula: a
 * step out of sight is not laid out inside (lazy-steps.css), and measuring inside would lay it out.
 */
export function inViewport(element: Element): boolean {
  const rect = element.getBoundingClientRect();
  return rect.bottom >= EDGE_PX && rect.top <= innerHeight - EDGE_PX;
}
const measured = (box: HTMLElement) => inViewport(box.parentElement ?? box);

/**
 * Calls `run` for each added line when the page is idle: one idle callback per line, all asked for
 * at once, so that they run in the same idle period, each its own task, and the next keystroke's
 * answer (a higher priority) goes between two lines instead of waiting for all of them. A line that
 * waits for a longer idle period still comes within IDLE_TIMEOUT_MS of being added: each new
 * request is given only the time left, not a fresh timeout.
 */
function idleLines(run: (box: HTMLElement) => void) {
  const idle = new Map<HTMLElement, number>();
  const request = (box: HTMLElement, since: number) => {
    const left = Math.max(1, IDLE_TIMEOUT_MS - (performance.now() - since));
    idle.set(
      box,
      whenIdle((deadline) => {
        idle.delete(box);
        const late = deadline && !deadline.didTimeout && deadline.timeRemaining() < IDLE_SLACK_MS;
        if (late && left > 1) request(box, since);
        else run(box);
      }, left),
    );
  };
  return {
    add(box: HTMLElement): void {
      if (!idle.has(box)) request(box, performance.now());
    },
    remove(box: HTMLElement): void {
      const id = idle.get(box);
      if (id !== undefined) cancelIdle(id);
      idle.delete(box);
    },
  };
}

/** Calls `run` with the observed lines that scroll within SCROLL_NEAR of the viewport. */
function nearLines(run: (boxes: HTMLElement[]) => void): IntersectionObserver | null {
  if (typeof IntersectionObserver === 'undefined') return null;
  return new IntersectionObserver(
    (entries) => run(entries.filter((e) => e.isIntersecting).map((e) => e.target as HTMLElement)),
    { rootMargin: `${SCROLL_NEAR * 100}% 0px` },
  );
}

/**
 * `typesetDone`: told of the lines typeset, once they are in the document (their width can then be
 * checked). A line waiting is marked `aria-busy` and is kept in the order of the document.
 */
export function createLineTypesetter(typesetDone: (boxes: HTMLElement[]) => void): LineTypesetter {
  const waiting = new Map<HTMLElement, { readonly latex: string; readonly lang: Lang }>();
  const run = (boxes: HTMLElement[]) => {
    for (const box of boxes) {
      const job = waiting.get(box);
      if (!job) continue;
      forget(box);
      box.removeAttribute('aria-busy');
      typesetLine(box, job.latex, job.lang);
    }
    if (boxes.length) typesetDone(boxes);
  };
  const near = nearLines(run);
  const idle = idleLines((box) => run([box]));
  const forget = (box: HTMLElement) => {
    waiting.delete(box);
    near?.unobserve(box);
    idle.remove(box);
  };
  // Printing (or saving as PDF) shows every line: the ones still waiting are typeset first.
  const all = () => run([...waiting.keys()].filter((box) => box.isConnected));
  addEventListener('beforeprint', all);
  return {
    line(math, latex, lang, now) {
      if (now || isTypeset(latex)) {
        typesetLine(math, latex, lang);
        return;
      }
      math.setAttribute('aria-busy', 'true');
      waiting.set(math, { latex, lang });
    },
    flush(inSight = measured) {
      // The lines no longer in the document were replaced by a newer keystroke.
      for (const box of waiting.keys()) if (!box.isConnected) forget(box);
      run([...waiting.keys()].filter(inSight));
      for (const box of waiting.keys()) {
        near?.observe(box);
        idle.add(box);
      }
    },
    dispose() {
      removeEventListener('beforeprint', all);
      for (const box of [...waiting.keys()]) forget(box);
      near?.disconnect();
    },
  };
}
