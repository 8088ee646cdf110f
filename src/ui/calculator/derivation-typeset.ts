// Typesetting the lines of working. A keystroke changes most lines of a derivation (every value
// after the changed coefficient), and KaTeX, the layout and the paint of 16 new lines take ten
// times a frame. Only the few lines in sight need to be there in the next frame: those are
// typeset first, as many as a budget allows before the frame and the rest right after it, the
// others when the page is idle or when they scroll near, whichever is first. So are the items out
// of sight whose line a key changed (`refill`): they keep the old working meanwhile, unrendered. A long line is
// typeset as pieces (../engine/line-pieces.ts), a few per task, so that no task holds the page
// for longer than about a frame, whatever the size of the derivation.
import type { Lang } from '../../i18n/lang';
import { lineFormulas, type LineFormulas } from '../engine/line-pieces';
import { idleSlices } from '../idle';
import { putFormula, renderLimitedMath } from './limited-math';
import { createTypesetCache } from './typeset-cache';

/**
 * Typeset pieces by their LaTeX. Some lines stay the same while a student types (the given values,
 * the stages before the changed factor); KaTeX then runs only for the new ones. The cache holds
 * the typeset node itself (nothing changes a formula once typeset): it is moved into a new line
 * while no line holds it, and cloned when one does (even a line not yet in the page: the same
 * LaTeX can come twice in one rendering).
 */
const typeset = createTypesetCache<Node>(400);

/** Typesets `latex` into the empty `element` now (from the cache when it was typeset before). */
function typesetFormula(element: HTMLElement, latex: string, lang: Lang): void {
  const cached = typeset.get(latex);
  if (cached) {
    element.append(cached.parentNode ? cached.cloneNode(true) : cached);
    return;
  }
  if (!renderLimitedMath(element, latex, lang)) return; // shown as source: not worth keeping
  const first = element.firstChild;
  if (first) typeset.set(latex, first);
}

/** A line in progress: its formulas, and how many of them are in. */
interface Job {
  readonly formulas: readonly string[];
  done: number;
  readonly lang: Lang;
}

/** Puts the job's next formula into `math`. */
function typesetNext(math: HTMLElement, job: Job): void {
  putFormula(math, job.formulas, job.done++, (into, latex) => typesetFormula(into, latex, job.lang));
}

/**
 * The job for the line `line`, typeset as `formulas` (when the worker cut it, else cut here); null
 * when it is too long to typeset (shown collapsed at once).
 */
function jobFor(
  math: HTMLElement,
  line: string,
  lang: Lang,
  formulas: LineFormulas = lineFormulas(line),
): Job | null {
  if (!('collapsed' in formulas)) return { formulas, done: 0, lang };
  renderLimitedMath(math, `\\displaystyle ${line}`, lang, {}, formulas.collapsed);
  return null;
}

/** Typesets the line of working `line` into the empty `math` now, all its pieces. */
export function typesetLine(math: HTMLElement, line: string, lang: Lang): void {
  const job = jobFor(math, line, lang);
  while (job && job.done < job.formulas.length) typesetNext(math, job);
}

/** Whether all of `job` was typeset before (putting it in again costs no KaTeX). */
const cachedJob = (job: Job) => job.formulas.every((latex) => typeset.has(latex));

export interface LineTypesetter {
  /**
   * Typesets `line` into the empty `math`: now when `now` or cached, else queued until `flush`.
   * `formulas`: the line's formulas when cut already (see `jobFor`).
   */
  line(math: HTMLElement, line: string, lang: Lang, now: boolean, formulas?: LineFormulas): void;
  /**
   * Fills `item` (a list's item, in the document) with `fill`: now unless `later`, else it keeps
   * what it shows, `aria-busy`, until the page is idle, it comes near the viewport, or the page is
   * printed (a key then removes and builds only the items in sight). Either way the item's fill
   * asked for before is given up: the latest wins.
   */
  refill(item: HTMLElement, fill: () => void, later: boolean): void;
  /**
   * Typesets the queued lines that are in sight now, once they are in the document, as many as a
   * budget allows (a long one its first pieces); the others follow in idle slices, those in sight
   * or as they scroll near first, as do the items to refill. `inSight` tells which are (default:
   * measured, which lays the changed page out once more before its frame).
   */
  flush(inSight?: (box: HTMLElement) => boolean): void;
  dispose(): void;
}

/**
 * Lines in the viewport, a line cut by its edge included, are typeset at once; the others when
 * idle or when they scroll within `SCROLL_NEAR` of it (a fraction of the viewport's height).
 */
const SCROLL_NEAR = 0.25;

/**
 * How long the whole lines in sight may take to typeset before the frame that shows them (a
 * keystroke's few changed lines take less; a long line's pieces, costly to lay out, come in slices).
 */
const IN_SIGHT_MS = 24;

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

/** Calls `run` with the observed lines that scroll within SCROLL_NEAR of the viewport. */
function nearLines(run: (boxes: HTMLElement[]) => void): IntersectionObserver | null {
  if (typeof IntersectionObserver === 'undefined') return null;
  return new IntersectionObserver(
    (entries) => run(entries.filter((e) => e.isIntersecting).map((e) => e.target as HTMLElement)),
    { rootMargin: `${SCROLL_NEAR * 100}% 0px` },
  );
}

/**
 * Watches the items waiting for a refill while they show their old content: one that a jump
 * (End, a drag of the scrollbar) or a shift of the lines above brings into sight is refilled in
 * the animation frame that would show it, before its paint (the observer of `nearLines` tells only
 * after that frame). `refill` is given the waiting items in the viewport.
 */
function watchStale(stale: () => HTMLElement[], refill: (items: HTMLElement[]) => void) {
  let frame = 0;
  const options = { capture: true, passive: true };
  const stop = () => {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    removeEventListener('scroll', soon, options);
  };
  const check = () => {
    frame = 0;
    const items = stale();
    if (items.length === 0) return stop();
    // All read before any is refilled (a refill between two reads would lay the page out per item).
    const seen = items.filter((item) => item.isConnected && inViewport(item));
    if (seen.length > 0) refill(seen);
  };
  function soon() {
    if (!frame) frame = requestAnimationFrame(check);
  }
  return {
    /** Checks in the next frame, and in each frame that scrolls while items wait. */
    watch() {
      if (typeof requestAnimationFrame !== 'function') return;
      soon();
      addEventListener('scroll', soon, options);
    },
    stop,
  };
}

/**
 * Printing (or saving as PDF) shows every line, and a copy of the page's text (select all) takes
 * every line selected: `all` puts in what still waits (`waiting`) before either. A copy in the
 * expression's field selects none of them, and waits for nothing. Returns how to stop.
 */
function beforeTakingAll(waiting: () => Iterable<HTMLElement>, all: () => void): () => void {
  const copied = () => {
    const selection = getSelection();
    if (selection && [...waiting()].some((box) => selection.containsNode(box, true))) all();
  };
  addEventListener('beforeprint', all);
  addEventListener('copy', copied);
  return () => {
    removeEventListener('beforeprint', all);
    removeEventListener('copy', copied);
  };
}

/** Work waiting for the page to be idle: a line's formulas, or an item's refill. */
type Waiting = Job | { readonly refill: () => void };

/**
 * `typesetDone`: told of the lines typeset, once they are in the document (their width can then be
 * checked). A line waiting is marked `aria-busy`, as is an item waiting for its refill; the waiting
 * work is done in the order it was asked for (the document's), that in sight or near first.
 */
export function createLineTypesetter(typesetDone: (boxes: HTMLElement[]) => void): LineTypesetter {
  const waiting = new Map<HTMLElement, Waiting>();
  /** Lines and items in sight or scrolled near: their work goes before the others. */
  const first = new Set<HTMLElement>();
  /** While an item is refilled: the lines its fill typeset at once (else `null`). */
  let refilling: HTMLElement[] | null = null;
  const forget = (box: HTMLElement) => {
    waiting.delete(box);
    first.delete(box);
    near?.unobserve(box);
  };
  /** No longer waiting: its work is done, or given up for newer work. */
  const release = (box: HTMLElement) => {
    forget(box);
    box.removeAttribute('aria-busy');
  };
  /** Refills a waiting item now; the lines its fill queued go next. */
  const refillNow = (item: HTMLElement, fill: () => void) => {
    release(item);
    refilling = [];
    fill();
    const typeset = refilling;
    refilling = null;
    if (typeset.length > 0) typesetDone(typeset);
  };
  /** One piece of the first line waiting, or one refill; false when none is left. */
  const step = (): boolean => {
    const [box] = first.size > 0 ? first : waiting.keys();
    if (!box) return false;
    const work = waiting.get(box);
    if (!work || !box.isConnected) {
      forget(box);
      return true;
    }
    if ('refill' in work) refillNow(box, work.refill);
    else {
      typesetNext(box, work);
      if (work.done === work.formulas.length) done(box);
    }
    return true;
  };
  const done = (box: HTMLElement) => {
    release(box);
    typesetDone([box]);
  };
  /** Typesets all of a waiting line now. */
  const finish = (box: HTMLElement, job: Job) => {
    while (job.done < job.formulas.length) typesetNext(box, job);
    done(box);
  };
  const slices = idleSlices(step, IDLE_TIMEOUT_MS);
  const near = nearLines((boxes) => {
    for (const box of boxes) if (waiting.has(box)) first.add(box);
    if (boxes.length) slices.runNow();
  });
  const staleItems = () => [...waiting].flatMap(([box, work]) => ('refill' in work ? [box] : []));
  // In sight: refilled before the frame, their lines too (the few of a viewport: no budget).
  const stale = watchStale(staleItems, (items) => {
    for (const item of items) refillNow(item, (waiting.get(item) as { refill: () => void }).refill);
    for (const [box, job] of [...waiting])
      if (!('refill' in job) && items.some((item) => item.contains(box))) finish(box, job);
  });
  const stopTaking = beforeTakingAll(
    () => waiting.keys(),
    () => {
      while (step());
    },
  );
  return {
    line(math, line, lang, now, formulas) {
      const job = jobFor(math, line, lang, formulas);
      if (!job) return;
      if (cachedJob(job) || (now && job.formulas.length === 1)) {
        while (job.done < job.formulas.length) typesetNext(math, job);
        refilling?.push(math);
        return;
      }
      math.setAttribute('aria-busy', 'true');
      waiting.set(math, job);
      // A line of an item refilled in idle time goes next: the item is in, its line not yet.
      if (now || refilling) first.add(math);
      if (refilling) near?.observe(math);
    },
    refill(item, fill, later) {
      // A refill asked for before, not done yet: this one replaces it.
      if (waiting.has(item)) release(item);
      if (!later) return fill();
      item.setAttribute('aria-busy', 'true');
      waiting.set(item, { refill: fill });
    },
    flush(inSight = measured) {
      // The lines no longer in the document were replaced by a newer keystroke.
      for (const box of waiting.keys()) if (!box.isConnected) forget(box);
      // All read before any is written (a line put in between would lay the page out per line).
      const seen = [...waiting].filter(
        (entry): entry is [HTMLElement, Job] => !('refill' in entry[1]) && inSight(entry[0]),
      );
      // The whole lines in sight go in now, as many as IN_SIGHT_MS allows; a long line's pieces, and
      // the lines that did not fit, first in the slices (the first of them before this frame too).
      const start = performance.now();
      for (const [box, job] of seen) {
        if (job.formulas.length === 1 && performance.now() - start < IN_SIGHT_MS) finish(box, job);
        else first.add(box);
      }
      for (const box of waiting.keys()) near?.observe(box);
      if (staleItems().length > 0) stale.watch();
      if (first.size > 0) slices.runNow();
      else slices.start();
    },
    dispose() {
      stopTaking();
      slices.stop();
      stale.stop();
      for (const box of [...waiting.keys()]) forget(box);
      near?.disconnect();
    },
  };
}
