// "PNG" on every 3D view: the picture rendered once more at a slide's or poster's resolution.
// Not the folder's index: it would bring math-image.ts, and with it KaTeX and the engine, into every 3D view.
import { downloadBlob, shortFileName } from '../../export/download';
import { exportCanvasPng } from '../../export/scene-png';
import type { Lang } from '../../i18n/lang';
import { common } from '../../i18n/views-strings';
import { hostOf } from '../../scene/host-registry';
import { h } from '../dom';
import './scene-export.css';

/** Width, height and the short name the file gets for it. */
const SIZES = [
  [1280, 720, '720p'],
  [1920, 1080, '1080p'],
  [3840, 2160, '4k'],
] as const;

/**
 * A small menu in the corner of `box` that saves its scene as PNG at a chosen size, named after the
 * box's `data-export-name` and the size (`qlab-rotation-1080p.png`).
 */
export function addScenePngExport(box: HTMLElement, lang: Lang): void {
  const status = h('span', { class: 'scene-export-status', role: 'status' });
  const buttons = SIZES.map(([width, height, sizeName]) => {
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
        (blob) => downloadBlob(blob, shortFileName([box.dataset.exportName ?? 'scene', sizeName], 'png')),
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
