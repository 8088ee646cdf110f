// Lines of math wider than their column scroll sideways. A scrolling box must be reachable by
// keyboard (WCAG 2.1.1, axe's scrollable-region-focusable), so exactly the boxes that overflow
// become tab stops, rechecked when the layout changes.
//
// Measuring a box reads its scrollWidth, which lays the page out if anything changed since the last
// frame, and lays out a box that `content-visibility: auto` is skipping (a step out of sight, a
// piece of a long line): on a long derivation that was hundreds of milliseconds in one task. So
// boxes are measured only once the frame that shows them is painted, all read before any is marked
// (one layout, not one per box), and never while skipped: a skipped box is a tab stop (unlabelled:
// it may not scroll) until it comes into sight, which lays it out anyway. A keystroke measures only the boxes it put in, and
// all boxes are measured again only when the column's width changes (a resized window, a font
// that arrived), not when new lines make it taller.
import { cancelIdle, whenIdle } from './idle';

export interface OverflowWatch {
  /** Rechecks every box now (the column's width changed). */
  update(): void;
  /**
   * Boxes just put in: tab stops until measured once their frame is painted and the page is idle
   * (measured right after the change, their widths would make the browser lay the page out before
   * it can paint, and a key typed meanwhile goes first). A box that `content-visibility` skips
   * then is measured when it comes into sight.
   */
  measureLater(boxes: Iterable<HTMLElement>): void;
  dispose(): void;
}

/** Put-in boxes are measured within this time even when the page is never idle (an animation). */
const MEASURE_TIMEOUT_MS = 300;

/**
 * `wide`: a labelled tab stop (it scrolls sideways); `narrow`: none; `pending`: not measured yet
 * (put in, or skipped by `content-visibility`), a tab stop that the keyboard can reach in case it
 * scrolls, but not labelled as wide: most lines are not.
 */
type Fit = 'wide' | 'narrow' | 'pending';

function mark(box: HTMLElement, fit: Fit, label: string): void {
  if (fit === 'narrow') {
    box.removeAttribute('tabindex');
    box.removeAttribute('role');
    box.removeAttribute('aria-label');
    return;
  }
  box.setAttribute('tabindex', '0');
  if (fit === 'wide' && box.getAttribute('aria-label') !== label) {
    box.setAttribute('role', 'group');
    box.setAttribute('aria-label', label);
  }
}

/** Inside content that `content-visibility: auto` skips (reading its size would lay it out). */
function skipped(box: HTMLElement): boolean {
  return typeof box.checkVisibility === 'function' && !box.checkVisibility({ contentVisibilityAuto: true });
}

/** Watches the boxes matching `selector` inside `root`; `label` names a focusable box for screen readers. */
export function watchOverflow(root: HTMLElement, selector: string, label: string): OverflowWatch {
  const all = () => root.querySelectorAll<HTMLElement>(selector);
  /**
   * Boxes to measure, each a tab stop meanwhile: a tab stop too many is harmless, a scrolling box
   * out of the keyboard's reach is not.
   */
  const later = new Set<HTMLElement>();
  let frame = 0;
  let idle = 0;

  /** Reads every width first, then marks: a mark between two reads would force a layout each. */
  const measure = (boxes: Iterable<HTMLElement>) => {
    const read: [HTMLElement, boolean][] = [];
    for (const box of boxes) if (box.isConnected) read.push([box, box.scrollWidth > box.clientWidth + 1]);
    for (const [box, overflows] of read) mark(box, overflows ? 'wide' : 'narrow', label);
  };
  /** Measures the boxes laid out now in one batch; the skipped ones stay tab stops until seen. */
  const measureLaidOut = () => {
    idle = 0;
    const now = [...later].filter((box) => !box.isConnected || !skipped(box));
    for (const box of now) later.delete(box);
    measure(now);
    for (const box of later) if (!box.hasAttribute('tabindex')) mark(box, 'pending', label);
  };
  const cancel = () => {
    cancelAnimationFrame(frame);
    cancelIdle(idle);
    frame = idle = 0;
  };
  /** Measures the boxes in `later` once the next frame is painted and the page is idle. */
  const schedule = () => {
    cancel();
    frame = requestAnimationFrame(() => {
      frame = 0;
      idle = whenIdle(measureLaidOut, MEASURE_TIMEOUT_MS);
    });
  };
  const measureLater = (boxes: Iterable<HTMLElement>) => {
    for (const box of boxes) {
      later.add(box);
      mark(box, 'pending', label);
    }
    schedule();
  };
  const update = () => {
    for (const box of all()) later.add(box);
    cancel();
    measureLaidOut();
  };
  // A skipped step come into sight is laid out for the coming frame: its boxes still to measure
  // are measured once that frame is painted, when reading costs nothing (read now, between the
  // events of one frame, each read would lay the page out once more). So is the box of a piece
  // of a long line come into sight: the piece may be wider, or narrower than the placeholder that
  // stood in for it.
  const shown = (event: Event) => {
    const target = event.target;
    if ((event as Event & { skipped?: boolean }).skipped !== false || !(target instanceof Element)) return;
    const around = target.parentElement?.closest<HTMLElement>(selector);
    if (around) later.add(around);
    const inside = [...target.querySelectorAll<HTMLElement>(selector)].filter((box) => later.has(box));
    if (inside.length > 0 || (around && later.has(around))) schedule();
  };
  root.addEventListener('contentvisibilityautostatechange', shown, { capture: true });
  const stop = () => {
    cancel();
    later.clear();
    root.removeEventListener('contentvisibilityautostatechange', shown, { capture: true });
  };
  if (typeof ResizeObserver === 'undefined') {
    update();
    return { update, measureLater, dispose: stop };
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
    measureLater,
    dispose() {
      observer.disconnect();
      stop();
    },
  };
}
