/**
 * A scene view as a PNG at a chosen resolution (a slide, a poster), rendered once at that size and
 * independent of the size and pixel ratio the view has on screen. Written against the few parts of
 * three.js' WebGLRenderer and camera it calls, so this module does not import three.js (only
 * src/scene does); the renderer must have been made with preserveDrawingBuffer (ours is).
 */
import { canvasToBlob } from './canvas-png';

export interface SnapshotRenderer<S, C> {
  readonly domElement: HTMLCanvasElement;
  getPixelRatio(): number;
  setPixelRatio(ratio: number): void;
  setSize(width: number, height: number, updateStyle?: boolean): void;
  render(scene: S, camera: C): void;
}

export interface SnapshotCamera {
  aspect: number;
  updateProjectionMatrix(): void;
}

/** What to draw: a renderer, its scene and camera (the RendererHost's, plus its requestRender). */
export interface SnapshotSource<S, C extends SnapshotCamera> {
  // NoInfer: the scene and camera types come from `scene` and `camera`, the renderer only has to take them.
  readonly renderer: SnapshotRenderer<NoInfer<S>, NoInfer<C>>;
  readonly scene: S;
  readonly camera: C;
  /** Redraws the view on screen afterwards. */
  requestRender?(): void;
}

/** Largest side of an exported image: within every WebGL2 implementation's renderbuffer limit. */
export const MAX_EXPORT_SIZE = 8192;

/** True for a whole number of pixels from 1 to MAX_EXPORT_SIZE. */
export function isExportSize(n: number): boolean {
  return Number.isSafeInteger(n) && n >= 1 && n <= MAX_EXPORT_SIZE;
}

/**
 * Renders `source` once at `width` × `height` pixels and returns it as PNG; the view on screen is
 * put back as it was (size, pixel ratio, camera aspect) and redrawn.
 * @throws RangeError for a size that is not a whole number of pixels from 1 to 8192
 */
export async function exportCanvasPng<S, C extends SnapshotCamera>(
  source: SnapshotSource<S, C>,
  width: number,
  height: number,
): Promise<Blob> {
  if (!isExportSize(width) || !isExportSize(height))
    throw new RangeError(`image size must be whole pixels from 1 to ${MAX_EXPORT_SIZE}`);
  const { renderer, scene, camera } = source;
  const canvas = renderer.domElement;
  const ratio = renderer.getPixelRatio();
  // The canvas' CSS size: what the host sizes it to (it fills its container).
  const screenWidth = canvas.clientWidth || canvas.width / ratio;
  const screenHeight = canvas.clientHeight || canvas.height / ratio;
  const aspect = camera.aspect;
  let blob: Promise<Blob>;
  try {
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    renderer.render(scene, camera);
    // toBlob copies the pixels at once; encoding happens later, after the view is restored.
    blob = canvasToBlob(canvas);
  } finally {
    renderer.setPixelRatio(ratio);
    renderer.setSize(screenWidth, screenHeight, false);
    camera.aspect = aspect;
    camera.updateProjectionMatrix();
    renderer.render(scene, camera);
    source.requestRender?.();
  }
  return blob;
}
