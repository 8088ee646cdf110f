// WCAG 2 contrast of CSS colours as getComputedStyle gives them (`rgb(…)`, `rgba(…)`), in Node.

/** Relative luminance of an `rgb()`/`rgba()` colour (sRGB, WCAG 2). */
export function luminance(css: string): number {
  const channels = (css.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number);
  if (channels.length < 3) throw new Error(`not an rgb() colour: ${css}`);
  const [r, g, b] = channels.map((v) => {
    const c = v / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
}

/** The contrast ratio (1 to 21) of two colours, whichever is lighter. */
export function contrastRatio(a: string, b: string): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((m, n) => n - m);
  return (hi! + 0.05) / (lo! + 0.05);
}
