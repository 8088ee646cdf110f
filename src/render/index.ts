/**
 * Renderers: Display trees, derivations and values as LaTeX, plain text and JSON. The KaTeX DOM
 * wrapper is not exported here (it imports CSS); import './katex' in the browser.
 */
export type { RenderOptions } from './options';
export { DEFAULT_OPTIONS, resolveOptions } from './options';
export { displayToLatex, derivationToLatex, derivationRows } from './latex';
export type { DerivationLatexOptions } from './latex';
export { derivationToBeamer } from './beamer';
export type { BeamerOptions } from './beamer';
export { displayToText, derivationToText } from './text';
export { valueToJson, derivationToJson } from './json';
export type { ValueJson, StepJson, DerivationJson } from './json';
export { katexOptions } from './katex-settings';
export { latexText } from './latex-text';
