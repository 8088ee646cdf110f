/**
 * The CSS a piece of KaTeX output needs to look the same outside the page: the stylesheet's `.katex`
 * rules and the @font-face rules of the fonts it uses, with those fonts (woff2 only: every browser
 * that shows the image reads it) embedded as data URLs. An SVG shown as an image may load nothing
 * from outside itself, so everything it needs must be inside it.
 * Reads the page's own stylesheets (render/katex.ts imports KaTeX's), so in the single-file build the
 * fonts are already data URLs and nothing is fetched from the network.
 */

/** The font families (first name of each computed font-family) used in `root` and below. */
export function usedFontFamilies(root: Element): Set<string> {
  const families = new Set<string>();
  for (const el of [root, ...root.querySelectorAll('*')]) {
    const first = getComputedStyle(el)
      .fontFamily.split(',')[0]
      ?.trim()
      .replace(/^["']|["']$/g, '');
    if (first) families.add(first);
  }
  return families;
}

/** Reads a resource as a data: URL (data: URLs come back as they are). */
async function toDataUrl(url: string): Promise<string> {
  if (url.startsWith('data:')) return url;
  const response = await fetch(url);
  if (!response.ok) throw new Error(`could not read ${url}: ${response.status}`);
  const blob = await response.blob();
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    // readAsDataURL always yields a string
    reader.onload = () => resolve(reader.result as string);
    reader.onerror = () => reject(reader.error ?? new Error(`could not read ${url}`));
    reader.readAsDataURL(blob);
  });
}

/** The woff2 source of a @font-face `src` value, resolved against the stylesheet's address. */
export function woff2Source(src: string, base: string): string | null {
  for (const match of src.matchAll(/url\(\s*(["']?)([^"')]+)\1\s*\)\s*format\(\s*["']?woff2["']?\s*\)/g)) {
    return new URL(match[2]!, base).href;
  }
  return null;
}

function rulesOf(sheet: CSSStyleSheet): CSSRule[] {
  try {
    return [...sheet.cssRules];
  } catch {
    return []; // a cross-origin stylesheet cannot be read (and is not KaTeX's)
  }
}

const fontCache = new Map<string, Promise<string>>();

/**
 * The CSS for KaTeX output that uses `families`: every rule whose selector mentions `.katex`, and
 * a @font-face with an embedded woff2 for each KaTeX face of those families.
 */
export async function katexCss(families: ReadonlySet<string>, doc: Document = document): Promise<string> {
  const rules: Promise<string>[] = [];
  for (const sheet of doc.styleSheets) {
    const base = sheet.href ?? doc.baseURI;
    for (const rule of rulesOf(sheet)) {
      if (rule instanceof CSSStyleRule && rule.selectorText.includes('.katex')) {
        rules.push(Promise.resolve(rule.cssText));
      } else if (rule instanceof CSSFontFaceRule) {
        const family = rule.style
          .getPropertyValue('font-family')
          .trim()
          .replace(/^["']|["']$/g, '');
        if (!family.startsWith('KaTeX_') || !families.has(family)) continue;
        const url = woff2Source(rule.style.getPropertyValue('src'), base);
        if (!url) continue;
        let data = fontCache.get(url);
        if (!data) {
          data = toDataUrl(url);
          fontCache.set(url, data);
          data.catch(() => fontCache.delete(url));
        }
        const style = rule.style.getPropertyValue('font-style') || 'normal';
        const weight = rule.style.getPropertyValue('font-weight') || 'normal';
        rules.push(
          data.then(
            (href) =>
              `@font-face{font-family:${family};font-style:${style};font-weight:${weight};` +
              `src:url(${href}) format("woff2")}`,
          ),
        );
      }
    }
  }
  return (await Promise.all(rules)).join('\n');
}
