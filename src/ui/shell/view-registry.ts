// Which module draws which `?view=`. Each is imported only when shown (vite splits them into their
// own chunks), so the calculator's first paint never waits for three.js.
import type { ViewName } from '../url-state';
import type { MountView } from '../view-contract';

const chapter = () => import('../chapters/chapter-view').then((m) => m.mountChapterView);

const loaders: Record<ViewName, () => Promise<MountView>> = {
  calc: () => import('../calculator/calculator-view').then((m) => m.mountCalculatorView),
  rotation: () => import('../views/rotation-view').then((m) => m.mountRotationView),
  gimbal: () => import('../views/gimbal-view').then((m) => m.mountGimbalView),
  interpolation: () => import('../views/interpolation-view').then((m) => m.mountInterpolationView),
  hamilton: () => import('../views/hamilton-view').then((m) => m.mountHamiltonView),
  'chapter-2': chapter,
  'chapter-3': chapter,
  'chapter-4': chapter,
  'chapter-5': chapter,
  check: () => import('../check/check-view').then((m) => m.mountCheckView),
  s3: () => import('../views/s3-view').then((m) => m.mountS3View),
};

export function loadView(view: ViewName): Promise<MountView> {
  return loaders[view]();
}
