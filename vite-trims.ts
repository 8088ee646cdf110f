// The build's edits of third-party code, one entry in vite.config.ts' plugin list: three.js without
// the renderer features the scenes never use and without the members nothing calls, KaTeX without
// what our LaTeX never reaches and with its font metrics in a denser form, the demo deck's reveal.js
// without the parts the deck never reaches.
import type { Plugin } from 'vite';
import { katexTrim } from './vite-katex-trim.ts';
import { revealTrim } from './vite-reveal-trim.ts';
import { threeMembers } from './vite-three-members.ts';
import { threeTrim } from './vite-three-trim.ts';

export function trims(): Plugin[] {
  return [threeTrim(), threeMembers(), katexTrim(), revealTrim()];
}
