// Which module draws which `?view=`. Each is imported only when shown (vite splits them into their
// own chunks), so the calculator's first paint never waits for three.js.
import type { ViewName } from './url-state';
import type { MountView } from './view-contract';

const loaders: Record<ViewName, () => Promise<MountView>> = {
  calc: () => import('./welcome-view').then((m) => m.mountWelcomeView),
  rotation: () => import('./welcome-view').then((m) => m.mountWelcomeView),
  gimbal: () => import('./welcome-view').then((m) => m.mountWelcomeView),
  interpolation: () => import('./welcome-view').then((m) => m.mountWelcomeView),
  hamilton: () => import('./welcome-view').then((m) => m.mountWelcomeView),
  'chapter-2': () => import('./welcome-view').then((m) => m.mountWelcomeView),
  'chapter-3': () => import('./welcome-view').then((m) => m.mountWelcomeView),
  'chapter-4': () => import('./welcome-view').then((m) => m.mountWelcomeView),
  'chapter-5': () => import('./welcome-view').then((m) => m.mountWelcomeView),
};

export function loadView(view: ViewName): Promise<MountView> {
  return loaders[view]();
}
