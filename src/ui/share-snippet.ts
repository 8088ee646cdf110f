// What the Share dialog gives a lecturer, built from their choices: the embed link and the <iframe>
// snippet for a slide. Pure functions of the page's URL, so they are tested without a browser.
import type { Lang } from '../i18n/lang';
import {
  applyChanges,
  readState,
  stateChanges,
  type InputMode,
  type ReadingMode,
  type Theme,
  type ViewName,
} from './url-state';

/** The slide's frame: a fixed size in CSS pixels, or the whole slide (`fill`: 100% × 100%). */
export type FrameSize = { readonly width: number; readonly height: number } | 'fill';

export const FRAME_PRESETS = {
  '960x540': { width: 960, height: 540 },
  '640x360': { width: 640, height: 360 },
  '800x600': { width: 800, height: 600 },
  fill: 'fill',
} as const satisfies Record<string, FrameSize>;
export type FramePreset = keyof typeof FRAME_PRESETS;

export interface EmbedChoices {
  readonly view: ViewName;
  readonly reading: ReadingMode;
  readonly input: InputMode;
  readonly present: boolean;
  readonly theme: Theme;
  readonly lang: Lang;
  readonly frame: FramePreset;
}

/** The choices a dialog opened on `href` starts with: this view, step by step, the derivation alone. */
export function defaultChoices(href: string, lang: Lang): EmbedChoices {
  const state = readState(new URL(href).searchParams);
  return {
    view: state.view,
    reading: 'step',
    input: 'hidden',
    present: state.present,
    theme: state.theme,
    lang,
    frame: '960x540',
  };
}

/**
 * The embed link for `choices`. The view shown on `href` keeps its own parameters (expression,
 * step, axis, camera, …); another view starts from its defaults.
 */
export function embedUrl(href: string, choices: EmbedChoices): string {
  const url = new URL(href);
  const sameView = readState(url.searchParams).view === choices.view;
  const params = sameView ? url.searchParams : new URLSearchParams();
  applyChanges(
    params,
    stateChanges({
      view: choices.view,
      embed: true,
      present: choices.present,
      theme: choices.theme,
      lang: choices.lang,
    }),
  );
  if (choices.view === 'calc') {
    // `mode=step` is written out even though it is not the app's default: a slide steps.
    params.set('mode', choices.reading);
    if (choices.reading === 'all') params.delete('step');
    // show=derivation says "derivation only" to older embeds as well; input says the rest.
    applyChanges(params, stateChanges({ show: choices.input === 'hidden' ? 'derivation' : 'all' }));
    params.set('input', choices.input);
  }
  url.search = params.toString();
  return url.href;
}

const attr = (value: string) => value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** An iframe snippet for a slide; the title is what screen readers announce for the frame. */
export function iframeSnippet(
  src: string,
  title: string,
  frame: FrameSize = FRAME_PRESETS['960x540'],
): string {
  const size =
    frame === 'fill'
      ? 'style="width:100%;height:100%;border:0"'
      : `width="${frame.width}" height="${frame.height}" style="border:0"`;
  return `<iframe src="${attr(src)}" title="${attr(title)}" ${size} allow="clipboard-write"></iframe>`;
}
