// The bench's keystroke measurement, shared by browser-speed.ts and keystroke-compare.ts.

/**
 * Keystroke → painted, as a script for page.evaluate (a string: the page runs it as written, not
 * as tsx compiles it). For each expression the input event is dispatched; when the result shows
 * the new value (a mutation observer sees it at once, not at the next poll), the next animation
 * frame is awaited and a task queued from it, which runs once that frame was painted. The marks
 * `qlab-key-start` and `qlab-key-end` around each key let a trace read its CPU time.
 */
export const keystrokeScript = (expressions: readonly string[]) => `(async () => {
  const input = document.querySelector('[data-testid="expr-input"]');
  const result = document.querySelector('[data-testid="result"]');
  const settle = () => new Promise((done) => requestAnimationFrame(() => setTimeout(done, 50)));
  const out = [];
  for (const expr of ${JSON.stringify(expressions)}) {
    await settle();
    const painted = new Promise((done) => {
      const observer = new MutationObserver(() => {
        observer.disconnect();
        performance.mark('qlab-key-answer');
        requestAnimationFrame(() => setTimeout(() => done(performance.now())));
      });
      observer.observe(result, { attributes: true, attributeFilter: ['data-components'] });
    });
    performance.mark('qlab-key-start');
    const start = performance.now();
    input.value = expr;
    input.dispatchEvent(new Event('input', { bubbles: true }));
    out.push((await painted) - start);
    performance.mark('qlab-key-end');
  }
  return out;
})()`;
