// Typesetting the lines of working. A keystroke changes most lines of a derivation (every value
// after the changed coefficient), and KaTeX, the layout and the paint of 16 new lines take ten
// times a frame. Only the few lines in sight need to be there in the next frame: those are
// typeset at once, the others when the page is idle or when they scroll near, whichever is first.
import type { Lang } from '../../i18n/lang';
import { renderLimitedMath } from './limited-math';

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
   * Typesets the queued lines that are in or near sight now, once they are in the document; the
   * others follow in idle time or as they scroll near.
   */
  flush(): void;
  dispose(): void;
}

/**
 * How far outside the viewport a line is typeset at once (a fraction of the viewport's height): a
 * little, for a line cut by the viewport's edge. Lines further off are typeset when idle or when
 * they scroll within `SCROLL_NEAR` of it.
 */
const NEAR = 0.1;
const SCROLL_NEAR = 0.25;
/** Idle time left below which the next line waits for the next idle period (a line takes a few ms). */
const IDLE_SLACK_MS = 6;

const idleApi = typeof requestIdleCallback === 'function';
/** Idle time, or within `IDLE_TIMEOUT_MS` when the page is never idle (an animation), or in Safari soon. */
const IDLE_TIMEOUT_MS = 1000;
const whenIdle = (task: (deadline?: IdleDeadline) => void): number =>
  idleApi ? requestIdleCallback(task, { timeout: IDLE_TIMEOUT_MS }) : window.setTimeout(task, 50);
const cancelIdle = (id: number): void => (idleApi ? cancelIdleCallback(id) : clearTimeout(id));

/** Whether `box` (laid out) is in the viewport or within `NEAR` of it. */
function near(box: HTMLElement): boolean {
  // The item's box, not the formula's: a step out of sight is not laid out inside (lazy-steps.css),
  // and measuring inside it would lay it out.
  const rect = (box.parentElement ?? box).getBoundingClientRect();
  const margin = innerHeight * NEAR;
  return rect.bottom >= -margin && rect.top <= innerHeight + margin;
}

/**
 * `typesetDone`: told of the lines typeset, once they are in the document (their width can then be
 * checked). A line waiting is marked `aria-busy` and is kept in the order of the document.
 */
export function createLineTypesetter(typesetDone: (boxes: HTMLElement[]) => void): LineTypesetter {
  const waiting = new Map<HTMLElement, { readonly latex: string; readonly lang: Lang }>();
  let idle = 0;
  const run = (boxes: HTMLElement[]) => {
    for (const box of boxes) {
      const job = waiting.get(box);
      if (!job) continue;
      waiting.delete(box);
      observer?.unobserve(box);
      box.removeAttribute('aria-busy');
      typesetLine(box, job.latex, job.lang);
    }
    if (boxes.length) typesetDone(boxes);
  };
  /** Forgets the lines no longer in the document (a newer keystroke replaced them). */
  const prune = () => {
    for (const box of waiting.keys())
      if (!box.isConnected) {
        waiting.delete(box);
        observer?.unobserve(box);
      }
  };
  const observer =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver(
          (entries) => run(entries.filter((e) => e.isIntersecting).map((e) => e.target as HTMLElement)),
          { rootMargin: `${SCROLL_NEAR * 100}% 0px` },
        );
  const idleWork = (deadline?: IdleDeadline) => {
    idle = 0;
    prune();
    const order = [...waiting.keys()];
    // At least one line, then as many as the idle period holds.
    let next = 0;
    do run(order.slice(next, ++next));
    while (next < order.length && (deadline?.timeRemaining() ?? 0) > IDLE_SLACK_MS);
    if (waiting.size) idle = whenIdle(idleWork);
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
    flush() {
      prune();
      const boxes = [...waiting.keys()];
      // The first measurement lays out the list, with the waiting lines still empty (cheap).
      run(boxes.filter(near));
      for (const box of waiting.keys()) observer?.observe(box);
      if (!waiting.size || idle) return;
      idle = whenIdle(idleWork);
    },
    dispose() {
      removeEventListener('beforeprint', all);
      cancelIdle(idle);
      observer?.disconnect();
      waiting.clear();
    },
  };
}
