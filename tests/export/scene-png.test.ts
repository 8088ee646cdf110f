// exportCanvasPng against a hand-made renderer and camera: it draws once at the asked size with pixel
// ratio 1 and the matching aspect, reads the pixels then, and puts the view back as it was.
import { describe, expect, it } from 'vitest';
import { exportCanvasPng, isExportSize, MAX_EXPORT_SIZE } from '../../src/export/scene-png';

class FakeCanvas {
  width = 0;
  height = 0;
  constructor(
    readonly clientWidth: number,
    readonly clientHeight: number,
    private readonly log: string[],
  ) {}
  toBlob(callback: (blob: Blob | null) => void, type?: string): void {
    this.log.push(`toBlob ${this.width}x${this.height} ${type}`);
    const blob = new Blob(['png'], { type: type ?? 'image/png' });
    queueMicrotask(() => callback(blob));
  }
}

function setup() {
  const log: string[] = [];
  const canvas = new FakeCanvas(640, 360, log);
  let ratio = 2;
  const renderer = {
    domElement: canvas as unknown as HTMLCanvasElement,
    getPixelRatio: () => ratio,
    setPixelRatio(r: number) {
      ratio = r;
    },
    setSize(w: number, h: number, updateStyle?: boolean) {
      canvas.width = Math.floor(w * ratio);
      canvas.height = Math.floor(h * ratio);
      log.push(`setSize ${w}x${h} ratio ${ratio} style ${String(updateStyle)}`);
    },
    render(_scene: string, camera: { aspect: number }) {
      log.push(`render ${canvas.width}x${canvas.height} aspect ${camera.aspect.toFixed(4)}`);
    },
  };
  renderer.setSize(640, 360);
  log.length = 0;
  const camera = {
    aspect: 640 / 360,
    updates: 0,
    updateProjectionMatrix() {
      this.updates++;
    },
  };
  let redraws = 0;
  const source = { renderer, scene: 'scene', camera, requestRender: () => redraws++ };
  return { log, canvas, camera, source, redraws: () => redraws, ratio: () => ratio };
}

describe('exportCanvasPng', () => {
  it('renders once at the asked size and restores the view', async () => {
    const { log, canvas, camera, source, redraws, ratio } = setup();
    const blob = await exportCanvasPng(source, 1920, 1080);
    expect(blob.type).toBe('image/png');
    expect(log).toEqual([
      'setSize 1920x1080 ratio 1 style false',
      `render 1920x1080 aspect ${(1920 / 1080).toFixed(4)}`,
      'toBlob 1920x1080 image/png',
      'setSize 640x360 ratio 2 style false',
      `render 1280x720 aspect ${(640 / 360).toFixed(4)}`,
    ]);
    expect([canvas.width, canvas.height, ratio()]).toEqual([1280, 720, 2]);
    expect(camera.aspect).toBe(640 / 360);
    expect(camera.updates).toBe(2);
    expect(redraws()).toBe(1);
  });

  it('takes a portrait size with its own aspect', async () => {
    const { log, source } = setup();
    await exportCanvasPng(source, 300, 600);
    expect(log[1]).toBe('render 300x600 aspect 0.5000');
  });

  it('refuses sizes outside whole pixels 1..MAX_EXPORT_SIZE, touching nothing', async () => {
    for (const [w, h] of [
      [0, 10],
      [10, MAX_EXPORT_SIZE + 1],
      [1.5, 10],
      [Number.NaN, 10],
      [10, Infinity],
    ] as const) {
      const { log, source } = setup();
      await expect(exportCanvasPng(source, w, h)).rejects.toBeInstanceOf(RangeError);
      expect(log).toEqual([]);
    }
    expect(isExportSize(1)).toBe(true);
    expect(isExportSize(MAX_EXPORT_SIZE)).toBe(true);
  });
});
