// "PNG" on every 3D view: the picture rendered once more at a slide's or poster's resolution.
import { downloadBlob, exportCanvasPng, fileNameFor } from '../../export';
import type { Lang } from '../../i18n/lang';
import { common } from '../../i18n/views-strings';
import { hostOf } from '../../scene/renderer-host';
import { h } from '../dom';

const SIZES = [
  [1280, 720],
  [1920, 1080],
  [3840, 2160],
] as const;

/** A small menu in the corner of `box` that saves its scene as PNG at a chosen size. */
export function addScenePngExport(box: HTMLElement, lang: Lang): void {
  const status = h('span', { class: 'scene-export-status', role: 'status' });
  const buttons = SIZES.map(([width, height]) => {
    const b = h(
      'button',
      { type: 'button', class: 'btn', 'data-size': `${width}x${height}` },
      `${width}×${height}`,
    );
    b.addEventListener('click', () => {
      const host = hostOf(box);
      if (!host) return;
      status.textContent = '';
      exportCanvasPng(host, width, height).then(
        (blob) =>
          downloadBlob(
            blob,
            fileNameFor(box.getAttribute('aria-label') ?? 'scene', `${width}x${height}.png`),
          ),
        () => (status.textContent = common.exportFailed[lang]),
      );
    });
    return b;
  });
  box.append(
    h(
      'details',
      { class: 'scene-export' },
      h('summary', { 'aria-label': common.exportPng[lang] }, 'PNG'),
      h('div', { class: 'scene-export-menu' }, ...buttons, status),
    ),
  );
}
