// "Share / embed": the link to the current state and a ready <iframe> snippet for slides. Both are
// built from the URL, which holds the whole state.
import { h } from './dom';
import type { Lang } from '../i18n/lang';
import { share } from '../i18n/share-strings';
import { applyChanges, stateChanges, type ParamChanges } from './url-state';

/** The page's address with `changes` applied (null removes a parameter). */
export function currentUrl(changes: ParamChanges = {}): string {
  const url = new URL(location.href);
  applyChanges(url.searchParams, changes);
  return url.href;
}

/** An iframe snippet for a slide; the title is what screen readers announce for the frame. */
export function iframeSnippet(src: string, title: string): string {
  const attr = (value: string) => value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  return `<iframe src="${attr(src)}" title="${attr(title)}" width="960" height="540" style="border:0" allow="clipboard-write"></iframe>`;
}

function copyField(label: string, value: string, multiline: boolean, lang: Lang): HTMLElement {
  const id = `share-${label.replace(/\W+/g, '-').toLowerCase()}`;
  const field = multiline
    ? h('textarea', { id, class: 'share-field mono-field', rows: '3', readonly: true })
    : h('input', { id, class: 'share-field mono-field', type: 'text', readonly: true });
  field.value = value;
  const status = h('span', { class: 'copy-status', role: 'status' });
  const copy = h('button', { type: 'button', class: 'copy' }, share.copy[lang]);
  copy.addEventListener('click', () => {
    field.select();
    navigator.clipboard.writeText(value).then(
      () => (status.textContent = share.copied[lang]),
      () => (status.textContent = share.copyFailed[lang]),
    );
  });
  return h(
    'div',
    { class: 'share-row' },
    h('label', { for: id }, label),
    field,
    h('div', {}, copy, ' ', status),
  );
}

/** Opens the dialog (a native <dialog>: Escape closes it, focus is trapped and returned). */
export function openShareDialog(lang: Lang, title: string): void {
  const embedUrl = currentUrl(stateChanges({ embed: true }));
  const close = h('button', { type: 'button', class: 'copy' }, share.close[lang]);
  const dialog = h(
    'dialog',
    { class: 'share-dialog', 'aria-labelledby': 'share-title', 'data-testid': 'share-dialog' },
    h('h2', { id: 'share-title' }, share.title[lang]),
    copyField(share.link[lang], currentUrl(), false, lang),
    copyField(share.embedLink[lang], embedUrl, false, lang),
    copyField(share.snippet[lang], iframeSnippet(embedUrl, title), true, lang),
    h('p', { class: 'hint' }, share.snippetHint[lang]),
    close,
  );
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  document.body.append(dialog);
  dialog.showModal();
}
