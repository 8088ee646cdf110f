// Formulas fitted to a slide's frame. CSS lays an embed out for its frame (styles.css, "Embedded
// views"); what CSS cannot know is how wide and tall a typeset line turns out. This scales the
// working's type down, just as far as needed, until every line fits its box and the shown steps fit
// the frame, but never below a readable size.

/** The smallest math font an embed may shrink to: 11 px, on a projector frame 2.6% of its height. */
export function readableFloor(frameHeight: number, presenting: boolean): number {
  return presenting ? Math.max(11, frameHeight * 0.026) : 11;
}

/** True when some line of working or the result is wider than its box, or the steps taller than theirs. */
function overflows(output: HTMLElement, stepMode: boolean): boolean {
  const wide = [...output.querySelectorAll<HTMLElement>('.step-math, .result')].some(
    (box) => box.scrollWidth > box.clientWidth + 1,
  );
  const steps = output.querySelector<HTMLElement>('.steps');
  // All steps at once may scroll inside their list; step by step, what is shown must fit.
  return wide || (stepMode && steps !== null && steps.scrollHeight > steps.clientHeight + 1);
}

/** Largest scale in [floor, 1] (of the unscaled size) at which nothing overflows, found by bisection. */
function fit(output: HTMLElement, presenting: boolean): void {
  output.style.setProperty('--fit', '1');
  const stepMode = output.querySelector('.step.current') !== null;
  if (!overflows(output, stepMode)) return;
  const math = output.querySelector<HTMLElement>('.step-math .katex, .result .katex');
  const size = math ? Number.parseFloat(getComputedStyle(math).fontSize) : 16;
  let low = Math.min(1, readableFloor(innerHeight, presenting) / size);
  let high = 1;
  for (let i = 0; i < 7; i++) {
    const mid = (low + high) / 2;
    output.style.setProperty('--fit', String(mid));
    if (overflows(output, stepMode)) high = mid;
    else low = mid;
  }
  output.style.setProperty('--fit', String(low));
}

/**
 * Keeps the calculator's working in `root` fitted while the frame resizes and the working changes
 * (a step, a new expression, KaTeX's fonts arriving).
 */
export function attachEmbedFit(root: HTMLElement): () => void {
  let pending = 0;
  const schedule = () => {
    pending ||= requestAnimationFrame(() => {
      pending = 0;
      const output = root.querySelector<HTMLElement>('.view-calc .output');
      if (output && !output.hidden) {
        // Our own writes of --fit change only the style attribute, which the observer ignores.
        fit(output, document.documentElement.classList.contains('presenting'));
      }
    });
  };
  const mutations = new MutationObserver(schedule);
  mutations.observe(root, { childList: true, subtree: true, attributeFilter: ['hidden', 'class'] });
  window.addEventListener('resize', schedule);
  void document.fonts?.ready.then(schedule);
  schedule();
  return () => {
    cancelAnimationFrame(pending);
    mutations.disconnect();
    window.removeEventListener('resize', schedule);
  };
}
