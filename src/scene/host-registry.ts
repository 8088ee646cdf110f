// Which renderer host draws into which container: the PNG export finds a view's picture here
// without importing the renderer (and with it three.js) itself.
import type { RendererHost } from './renderer-host';

const hosts = new WeakMap<HTMLElement, RendererHost>();

/** The host drawing into `container`, if any (the PNG export finds a view's picture this way). */
export function hostOf(container: HTMLElement): RendererHost | undefined {
  return hosts.get(container);
}

export function registerHost(container: HTMLElement, host: RendererHost): void {
  hosts.set(container, host);
}

export function forgetHost(container: HTMLElement): void {
  hosts.delete(container);
}
