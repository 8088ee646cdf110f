// What the app shell gives every view and gets back. A view owns its container's contents; its
// settings live in the URL (so a reload, a shared link or a slide shows the same thing), which the
// shell reads into `params` and writes back through `setParams`. The shell marks the container with
// `data-view` set to the view's `?view=` name (for styles and tests), so a view need not.
import type { Lang } from '../i18n/lang';
import type { ParamChanges } from './url-state';

export interface ViewContext {
  readonly lang: Lang;
  /** The URL's query parameters when the view was mounted (read-only snapshot). */
  readonly params: URLSearchParams;
  /** Merges parameters into the URL (history.replaceState); `null` removes one. */
  readonly setParams: (changes: ParamChanges) => void;
  /** True inside `?embed=1`: no page chrome, the view fills its frame. */
  readonly embedded: boolean;
}

export interface ViewHandle {
  /** Releases everything the view holds: animation loops, WebGL contexts, listeners. */
  dispose(): void;
}

export type MountView = (container: HTMLElement, context: ViewContext) => ViewHandle;
