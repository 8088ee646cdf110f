// Lines of math wider than their column scroll sideways. A scrolling box must be reachable by
// keyboard (WCAG 2.1.1, axe's scrollable-region-focusable), so exactly the boxes that overflow
// become tab stops, rechecked when the layout changes.
//
// Measuring a box reads its scrollWidth, which lays the page out if anything changed since the last
// frame, and lays out a box that `content-visibility: auto` is skipping (a step out of sight): on a
// long derivation that was hundreds of milliseconds before the first paint. So all boxes are read
// before any is marked (one layout, not one per box); a skipped box is a tab stop until it is
// measured, when it comes into sight or else one at a time when the page is idle. A keystroke
// measures only the boxes it put in, and all boxes are measured again only when the column's width
// changes (a resized window, a font that arrived), not when new lines make it taller.
import { cancelIdle, whenIdle } from './idle';

export interface OverflowWatch {
  /** Rechecks `boxes` (the ones just put in), or every box when none are given. */
  update(boxes?: Iterable<HTMLElement>): void;
  /**
   * Makes `boxes` tab stops until `update` measures them: for boxes put in now and measured later,
   * so that no wide box is out of the keyboard's reach meanwhile.
   */
  assumeWide(boxes: Iterable<HTMLElement>): void;
  dispose(): void;
}

/** Makes `box` a labelled tab stop exactly when `overflows`. */
function mark(box: HTMLElement, overflows: boolean, label: string): void {
  if (overflows && !box.hasAttribute('tabindex')) {
    box.setAttribute('tabindex', '0');
    box.setAttribute('role', 'group');
    box.setAttribute('aria-label', label);
  } else if (!overflows && box.hasAttribute('tabindex')) {
    box.removeAttribute('tabindex');
    box.removeAttribute('role');
    box.removeAttribute('aria-label');
  }
}

/** Inside content that `content-visibility: auto` skips (reading its size would lay it out). */
function skipped(box: HTMLElement): boolean {
  return typeof box.checkVisibility === 'function' && !box.checkVisibility({ contentVisibilityAuto: true });
}

/** Watches the boxes matching `selector` inside `root`; `label` names a focusable box for screen readers. */
export function watchOverflow(root: HTMLElement, selector: string, label: string): OverflowWatch {
  const all = () => root.querySelectorAll<HTMLElement>(selector);
  /** Skipped boxes not measured yet. */
  const later = new Set<HTMLElement>();
  let idle = 0;

  /** Reads every width first, then marks: a mark between two reads would force a layout each. */
  const measure = (boxes: Iterable<HTMLElement>) => {
    const read: [HTMLElement, boolean][] = [];
    for (const box of boxes) if (box.isConnected) read.push([box, box.scrollWidth > box.clientWidth + 1]);
    for (const [box, overflows] of read) mark(box, overflows, label);
  };
  /** A tab stop too many is harmless; a scrolling box out of the keyboard's reach is not. */
  const assumeWide = (boxes: Iterable<HTMLElement>) => {
    for (const box of boxes) mark(box, true, label);
  };
  /** The skipped boxes, one at a time while the page has nothing else to do. */
  const drain = (deadline?: IdleDeadline) => {
    idle = 0;
    for (const box of later) {
      later.delete(box);
      if (box.isConnected) measure([box]);
      if (!deadline || deadline.timeRemaining() < 5) break;
    }
    if (later.size > 0) idle = whenIdle(drain);
  };
  const update = (boxes: Iterable<HTMLElement> = all()) => {
    const now: HTMLElement[] = [];
    for (const box of boxes) {
      if (skipped(box)) later.add(box);
      else now.push(box);
    }
    measure(now);
    // Until measured, a skipped box counts as wide (axe, which lays it out, would find it).
    assumeWide(later);
    if (later.size > 0 && idle === 0) idle = whenIdle(drain);
  };
  // A skipped step scrolled into sight is laid out anyway: its boxes are measured then, at no cost.
  const shown = (event: Event) => {
    if ((event as Event & { skipped?: boolean }).skipped !== false || !(event.target instanceof Element))
      return;
    const inside = [...event.target.querySelectorAll<HTMLElement>(selector)].filter((box) =>
      later.delete(box),
    );
    measure(inside);
  };
  root.addEventListener('contentvisibilityautostatechange', shown, { capture: true });
  const stop = () => {
    cancelIdle(idle);
    idle = 0;
    later.clear();
    root.removeEventListener('contentvisibilityautostatechange', shown, { capture: true });
  };
  if (typeof ResizeObserver === 'undefined') {
    update();
    return { update, assumeWide, dispose: stop };
  }
  let width = -1;
  const observer = new ResizeObserver(([entry]) => {
    const now = entry?.contentRect.width ?? -1;
    if (now === width) return; // taller or shorter only: the boxes that changed were checked already
    width = now;
    update();
  });
  observer.observe(root);
  // KaTeX's fonts arrive after the first layout and widen the formulas without resizing the root.
  void document.fonts?.ready.then(() => update());
  return {
    update,
    assumeWide,
    dispose() {
      observer.disconnect();
      stop();
    },
  };
}
