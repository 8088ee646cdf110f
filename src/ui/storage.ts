// localStorage can throw (disabled storage, a full quota, sandboxed iframes, file:// in some
// browsers). Then what the user set is kept in memory for the session, so that switching views
// loses nothing (the URL carries it as well), and the page says once that it will not outlast it.
import { hardening } from '../i18n/hardening-strings';
import { isLang } from '../i18n/lang';
import { h } from './dom';

/** What could not be written to localStorage (or all values, once it threw), for this session. */
const memory = new Map<string, string>();
let noticeShown = false;

export function safeStorageGet(key: string): string | null {
  const remembered = memory.get(key);
  if (remembered !== undefined) return remembered;
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

export function safeStorageSet(key: string, value: string): void {
  try {
    localStorage.setItem(key, value);
    memory.delete(key);
  } catch {
    memory.set(key, value);
    showStorageNotice();
  }
}

/** The small notice that storage failed, once per page (`data-testid="storage-notice"`). */
function showStorageNotice(): void {
  if (noticeShown || typeof document === 'undefined') return;
  noticeShown = true;
  // After the current task: the app sets the page's language just after its first write.
  queueMicrotask(appendStorageNotice);
}

function appendStorageNotice(): void {
  const lang = isLang(document.documentElement.lang) ? document.documentElement.lang : 'en';
  const close = h('button', { type: 'button', class: 'btn' }, hardening.dismiss[lang]);
  const notice = h(
    'p',
    { class: 'hint storage-notice', role: 'status', 'data-testid': 'storage-notice' },
    hardening.storageBlocked[lang],
    ' ',
    close,
  );
  close.addEventListener('click', () => notice.remove());
  // Outside the app's root, which is replaced on every view change: the notice stays until dismissed.
  document.body.prepend(notice);
}
