// Lines of math wider than their column scroll sideways. A scrolling box must be reachable by
// keyboard (WCAG 2.1.1, axe's scrollable-region-focusable), so exactly the boxes that overflow
// become tab stops, rechecked when the layout changes.

export interface OverflowWatch {
  /** Rechecks now (after new content was put in). */
  update(): void;
  dispose(): void;
}

/** Watches the boxes matching `selector` inside `root`; `label` names a focusable box for screen readers. */
export function watchOverflow(root: HTMLElement, selector: string, label: string): OverflowWatch {
  const update = () => {
    for (const box of root.querySelectorAll<HTMLElement>(selector)) {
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
  };
  if (typeof ResizeObserver === 'undefined') {
    update();
    return { update, dispose() {} };
  }
  // Size changes of the root cover new content, opened <details> and a resized window.
  const observer = new ResizeObserver(update);
  observer.observe(root);
  // KaTeX's fonts arrive after the first layout and widen the formulas without resizing the root.
  void document.fonts?.ready.then(update);
  return { update, dispose: () => observer.disconnect() };
}
