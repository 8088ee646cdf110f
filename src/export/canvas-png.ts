/**
 * A canvas' pixels as a PNG Blob: for the scene views' export (scene-png.ts) and the working's
 * (math-image.ts). On its own, so that a 3D view's export does not load KaTeX and the engine
 * with math-image.ts.
 */
export function canvasToBlob(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) =>
    canvas.toBlob(
      (blob) => (blob ? resolve(blob) : reject(new Error('the canvas gave no PNG'))),
      'image/png',
    ),
  );
}
