/**
 * Math as images for slides and documents: LaTeX typeset by KaTeX (our one wrapper, our safe
 * settings) into an SVG whose <foreignObject> holds the KaTeX HTML with its CSS and fonts inside, and
 * a PNG drawn from that SVG at any scale. The SVG is self-contained (it loads nothing), so a PNG
 * drawn from it leaves the canvas untainted.
 */
import type { Derivation } from '../symbolic';
import { derivationToLatex, type DerivationLatexOptions } from '../render/latex';
import { renderMath } from '../render/katex';
import { canvasToBlob } from './canvas-png';
import { katexCss, usedFontFamilies } from './katex-css';

export interface MathImageOptions {
  /** Size of the math's base font in CSS pixels (default 24). */
  readonly fontSize?: number;
  /** Space around the math in CSS pixels (default 16). */
  readonly padding?: number;
  /** Ink colour (default near-black). */
  readonly color?: string;
  /** Background colour; null for transparent (default white, as on a slide). */
  readonly background?: string | null;
}

export interface PngOptions {
  /** Pixels per CSS pixel of the SVG (default 2; 1 to 8). */
  readonly scale?: number;
}

const XHTML = 'http://www.w3.org/1999/xhtml';
const SVG = 'http://www.w3.org/2000/svg';

function escapeAttribute(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** CSS text inside an XML <style>: only `<` and `&` need care, and a CDATA section takes both. */
function cdata(text: string): string {
  return `<![CDATA[${text.replace(/]]>/g, ']]]]><![CDATA[>')}]]>`;
}

/**
 * The SVG source for `latex` (display style). Typesets it off-screen in this document to measure it,
 * waits for its fonts, and embeds the CSS it needs.
 * @throws when KaTeX rejects the LaTeX (our renderers' output never is: tests check that)
 */
export async function latexToSvgText(latex: string, options: MathImageOptions = {}): Promise<string> {
  const fontSize = options.fontSize ?? 24;
  const padding = options.padding ?? 16;
  const color = options.color ?? '#111111';
  const background = options.background === undefined ? '#ffffff' : options.background;

  const stage = document.createElement('div');
  stage.setAttribute('aria-hidden', 'true');
  stage.style.cssText = `position:fixed;left:-100000px;top:0;display:inline-block;font-size:${fontSize}px;color:${color}`;
  const math = document.createElement('div');
  math.style.cssText = 'display:inline-block';
  stage.append(math);
  document.body.append(stage);
  try {
    const rendered = renderMath(math, latex, { displayMode: true });
    if (!rendered.ok) throw new Error(`KaTeX could not typeset the LaTeX: ${rendered.message}`);
    // The measurement is only right once the KaTeX fonts have arrived.
    await document.fonts.ready;
    // A display block is as wide as its container; the math itself is the .katex-html's width.
    const display = math.querySelector('.katex-display');
    if (display instanceof HTMLElement) display.style.margin = '0';
    const box = (math.querySelector('.katex-html') ?? math).getBoundingClientRect();
    const width = Math.ceil(box.width + 2 * padding);
    const height = Math.ceil(math.getBoundingClientRect().height + 2 * padding);
    const css = await katexCss(usedFontFamilies(math));
    const body = new XMLSerializer().serializeToString(math);
    const fill = background === null ? 'transparent' : background;
    return (
      `<svg xmlns="${SVG}" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">` +
      `<foreignObject x="0" y="0" width="${width}" height="${height}">` +
      `<div xmlns="${XHTML}" style="${escapeAttribute(
        `box-sizing:border-box;width:${width}px;height:${height}px;padding:${padding}px;` +
          `background:${fill};color:${color};font-size:${fontSize}px;text-align:left`,
      )}">` +
      `<style>${cdata(css)}</style>${body}</div></foreignObject></svg>`
    );
  } finally {
    stage.remove();
  }
}

export async function latexToSvg(latex: string, options: MathImageOptions = {}): Promise<Blob> {
  return new Blob([await latexToSvgText(latex, options)], { type: 'image/svg+xml' });
}

/** Draws an SVG (source text) onto a canvas at `scale` and encodes it as PNG. */
export async function svgToPng(svg: string, options: PngOptions = {}): Promise<Blob> {
  const scale = Math.min(8, Math.max(1, options.scale ?? 2));
  const size = /<svg[^>]*\swidth="(\d+)"[^>]*\sheight="(\d+)"/.exec(svg);
  if (!size) throw new Error('the SVG has no width and height');
  const width = Number(size[1]);
  const height = Number(size[2]);
  const image = new Image();
  // A data: URL, not a blob: URL, so that Chromium treats the image as same-origin.
  image.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(svg)}`;
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(width * scale);
  canvas.height = Math.round(height * scale);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('no 2D canvas');
  ctx.drawImage(image, 0, 0, canvas.width, canvas.height);
  return canvasToBlob(canvas);
}

export async function latexToPng(latex: string, options: MathImageOptions & PngOptions = {}): Promise<Blob> {
  return svgToPng(await latexToSvgText(latex, options), options);
}

/** The derivation's LaTeX as the app shows it (align* block), without the on-screen highlight marks. */
function imageLatex(derivation: Derivation, render: Partial<DerivationLatexOptions>): string {
  return derivationToLatex(derivation, { ...render, marks: 'none' });
}

/**
 * @example const blob = await derivationToSvg(calc.derivation, { lang: 'de' }); downloadBlob(blob, 'rotation.svg');
 */
export function derivationToSvg(
  derivation: Derivation,
  render: Partial<DerivationLatexOptions> = {},
  image: MathImageOptions = {},
): Promise<Blob> {
  return latexToSvg(imageLatex(derivation, render), image);
}

export function derivationToPng(
  derivation: Derivation,
  render: Partial<DerivationLatexOptions> = {},
  image: MathImageOptions & PngOptions = {},
): Promise<Blob> {
  return latexToPng(imageLatex(derivation, render), image);
}
