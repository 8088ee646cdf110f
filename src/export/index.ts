/**
 * Exports for slides and documents: a derivation (or any LaTeX) as SVG and PNG, a scene view as PNG
 * at a chosen resolution, and a download helper. Browser only (they typeset and draw in the page).
 * The derivation as LaTeX for Beamer is in src/render (derivationToBeamer).
 */
export type { MathImageOptions, PngOptions } from './math-image';
export {
  derivationToPng,
  derivationToSvg,
  latexToPng,
  latexToSvg,
  latexToSvgText,
  svgToPng,
} from './math-image';
export type { SnapshotCamera, SnapshotRenderer, SnapshotSource } from './scene-png';
export { exportCanvasPng, isExportSize, MAX_EXPORT_SIZE } from './scene-png';
export { downloadBlob, fileNameFor, SHORT_NAME_LENGTH, shortFileName } from './download';
