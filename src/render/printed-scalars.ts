/**
 * The printed text of exact values, kept by value. A derivation shows equal scalars in several
 * steps, often as new objects (the `check` and `order-matters` steps repeat the simplified result),
 * and the result panel and the export print them again. For a product of five general quaternions
 * these are scalars of a thousand terms, and printing them is most of the cost of a derivation's
 * LaTeX. The key is the scalar's canonical key (equal exactly when the canonical data is equal,
 * and the printers read nothing else), so a kept text is the text the printer would give.
 */
import type { Scalar } from '../algebra';
import { canonicalKey } from '../algebra';

/** How much text (keys and printed texts, in characters) stays kept: a few large derivations. */
const KEPT_CHARS = 2_000_000;

export class PrintedScalars {
  /** canonical key → (options key → printed text), least recently used first */
  private readonly texts = new Map<string, Map<string, string>>();
  private chars = 0;

  constructor(private readonly limit = KEPT_CHARS) {}

  /** The text of `value` under `options` (a key for the print options), printed only when new. */
  print(value: Scalar, options: string, printer: () => string): string {
    const key = canonicalKey(value);
    const byOptions = this.texts.get(key) ?? new Map<string, string>();
    // Moved to the end, so the eviction below removes the least recently used first.
    this.texts.delete(key);
    this.texts.set(key, byOptions);
    const kept = byOptions.get(options);
    if (kept !== undefined) return kept;
    const text = printer();
    byOptions.set(options, text);
    this.chars += (byOptions.size === 1 ? key.length : 0) + text.length;
    this.evict();
    return text;
  }

  private evict(): void {
    for (const [key, byOptions] of this.texts) {
      if (this.chars <= this.limit || this.texts.size === 1) return;
      this.texts.delete(key);
      this.chars -= key.length;
      for (const text of byOptions.values()) this.chars -= text.length;
    }
  }
}
