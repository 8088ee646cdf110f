// Lines of math wider than their column scroll sideways. A scrolling box must be reachable by
// keyboard (WCAG 2.1.1, axe's scrollable-region-focusable), so exactly the boxes that overflow
// become tab stops, rechecked when the layout changes.
//
// Measuring a box reads its scrollWidth, which lays the page out if anything changed since the last
// frame (and lays out a box that `content-visibility` was skipping). So a keystroke measures only
// the boxes it put in, after they were painted, and all boxes are measured again only when the
// column's width changes (a resized window, a font that arrived), not when new lines make it taller.

export interface OverflowWatch {
  /** Rechecks `boxes` (the ones just put in), or every box when none are given. */
  update(boxes?: Iterable<HTMLElement>): void;
  dispose(): void;
}

/** Makes `box` a labelled tab stop exactly when its content is wider than it. */
function mark(box: HTMLElement, label: string): void {
  const overflows = box.scrollWidth > box.clientWidth + 1;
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

/** Watches the boxes matching `selector` inside `root`; `label` names a focusable box for screen readers. */
export function watchOverflow(root: HTMLElement, selector: string, label: string): OverflowWatch {
  const all = () => root.querySelectorAll<HTMLElement>(selector);
  const update = (boxes: Iterable<HTMLElement> = all()) => {
    for (const box of boxes) if (box.isConnected) mark(box, label);
  };
  if (typeof ResizeObserver === 'undefined') {
    update();
    return { update, dispose() {} };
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
  return { update, dispose: () => observer.disconnect() };
}
