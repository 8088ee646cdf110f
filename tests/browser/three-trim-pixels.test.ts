// vite-three-trim.ts and vite-three-members.ts change no picture: every 3D view, built with and
// without them, draws the same canvas pixels and exports the same PNG bytes, in the light and the
// dark theme, and the GPU gets the same shaders (as translated after preprocessing: the trim removes
// only dead branches, the members' pass only JavaScript).
import { mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { build, loadConfigFromFile, preview, type PluginOption, type PreviewServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launchChromium, type LaunchedBrowser } from './chromium';
import { newPage, waitForDrawnCanvas } from './page';

/** The views that draw with three.js, each in a state that stays still once drawn. */
const VIEWS = [
  'view=rotation&axis=1,1,1&angle=100&point=2,0,1',
  'view=gimbal&alpha=30&beta=20&gamma=20',
  'view=gimbal&beta=-90',
  'view=interpolation&play=0&t=0.3',
  'view=s3',
] as const;

/** The build's edits of three.js: its trim, and the members nothing calls (vite-three-members.ts). */
const THREE_TRIMS = ['qlab:three-trim', 'qlab:three-members'];

const isPlugin = (p: unknown): p is { name: string } => typeof p === 'object' && p !== null && 'name' in p;

/** The app built as vite.config.ts says, with or without three's trim, into a new folder. */
async function buildApp(trimThree: boolean): Promise<string> {
  const outDir = mkdtempSync(join(tmpdir(), `qlab-three-${trimThree ? 'trimmed' : 'untrimmed'}-`));
  const loaded = await loadConfigFromFile({ command: 'build', mode: 'production' }, 'vite.config.ts');
  if (!loaded) throw new Error('vite.config.ts not found');
  const plugins = (loaded.config.plugins ?? [])
    .flat(Infinity as 1)
    .filter((p: PluginOption) => trimThree || !isPlugin(p) || !THREE_TRIMS.includes(p.name));
  const all = (loaded.config.plugins ?? []).flat(Infinity as 1).length;
  expect(plugins.length).toBe(all - (trimThree ? 0 : THREE_TRIMS.length));
  await build({
    ...loaded.config,
    configFile: false,
    plugins,
    logLevel: 'error',
    build: { ...loaded.config.build, outDir, emptyOutDir: true, sourcemap: false },
  });
  return outDir;
}

/** The size of the chunk that holds three.js. */
function sceneKitBytes(dir: string): number {
  const file = readdirSync(join(dir, 'assets')).find((name) => /^scene-kit-.*\.js$/.test(name));
  if (!file) throw new Error(`no scene-kit chunk in ${dir}`);
  return statSync(join(dir, 'assets', file)).size;
}

interface Served {
  readonly dir: string;
  readonly server: PreviewServer;
  readonly base: string;
}

async function serve(dir: string): Promise<Served> {
  const server = await preview({
    configFile: false,
    logLevel: 'error',
    build: { outDir: dir },
    preview: { port: 0, host: '127.0.0.1' },
  });
  const base = server.resolvedUrls?.local[0];
  if (!base) throw new Error('vite preview did not report an address');
  return { dir, server, base };
}

/**
 * Waits until every canvas' frame loop is idle: no frame asked for and no animation running
 * (`data-settled`, see src/scene/frame-loop.ts). The scenes draw only on demand, so the picture
 * then stays as it is.
 */
async function waitForSettled(page: Page): Promise<void> {
  await page.waitForFunction(
    () => {
      const canvases = [...document.querySelectorAll('canvas')];
      return canvases.length > 0 && canvases.every((c) => c.dataset.settled === 'true');
    },
    undefined,
    { timeout: 30_000 },
  );
}

interface Picture {
  /** Each canvas' pixels as a PNG data URL. */
  readonly canvases: readonly string[];
  /** The first scene's 1280×720 export (the view's PNG button), base64. */
  readonly exported: string;
  /** The shaders as the GPU got them (ANGLE's translation, after the GLSL preprocessor), sorted. */
  readonly shaders: readonly string[];
  readonly errors: readonly string[];
}

/** In the page, before its scripts: notes every shader's translated source on `window`. */
function recordShaders(): void {
  const proto = WebGL2RenderingContext.prototype;
  const compile = proto.compileShader;
  const seen = new Set<string>();
  (window as unknown as { qlabShaders: Set<string> }).qlabShaders = seen;
  proto.compileShader = function (shader: WebGLShader) {
    compile.call(this, shader);
    const debug = this.getExtension('WEBGL_debug_shaders');
    if (!debug) throw new Error('no WEBGL_debug_shaders');
    seen.add(debug.getTranslatedShaderSource(shader));
  };
}

async function picture(
  chromium: LaunchedBrowser,
  url: string,
  colorScheme: 'light' | 'dark',
): Promise<Picture> {
  const { page, errors } = await newPage(chromium.browser, { colorScheme, acceptDownloads: true });
  await page.addInitScript(recordShaders);
  try {
    await page.goto(url);
    await page.locator('canvas').first().waitFor();
    const count = await page.locator('canvas').count();
    for (let i = 0; i < count; i++) {
      // A stub reached after all throws in the page: say which, rather than only that nothing drew.
      await waitForDrawnCanvas(page, `:nth-match(canvas, ${i + 1})`).catch((error: unknown) => {
        throw new Error(`${url}: canvas ${i + 1} not drawn; page errors: ${errors.join('\n') || 'none'}`, {
          cause: error,
        });
      });
    }
    await waitForSettled(page);
    const canvases = await page.$$eval('canvas', (all) =>
      all.map((c) => (c as HTMLCanvasElement).toDataURL()),
    );
    await page.locator('.scene-export summary').first().click();
    const download = page.waitForEvent('download');
    await page.locator('.scene-export button[data-size="1280x720"]').first().click();
    const file = await (await download).path();
    const shaders = await page.evaluate(() =>
      [...(window as unknown as { qlabShaders: Set<string> }).qlabShaders].sort(),
    );
    return { canvases, exported: readFileSync(file).toString('base64'), shaders, errors };
  } finally {
    await page.context().close();
  }
}

describe('three.js trimmed vs untrimmed build', () => {
  let chromium: LaunchedBrowser;
  let builds: Served[] = [];

  beforeAll(async () => {
    // One build after the other: the machine's cores are shared.
    const untrimmed = await buildApp(false);
    const trimmed = await buildApp(true);
    builds = await Promise.all([untrimmed, trimmed].map(serve));
    chromium = await launchChromium();
  }, 240_000);

  afterAll(async () => {
    await chromium?.close();
    for (const { dir, server } of builds) {
      await server.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('the trim is in the build: the trimmed scene chunk is smaller', () => {
    const [untrimmed, trimmed] = builds.map(({ dir }) => sceneKitBytes(dir));
    expect(trimmed!).toBeLessThan(untrimmed! * 0.9);
  });

  for (const theme of ['light', 'dark'] as const) {
    for (const view of VIEWS) {
      it(`${view} (${theme}): same canvas pixels and PNG export`, async () => {
        const before = await picture(chromium, `${builds[0]!.base}?${view}&lang=en`, theme);
        const after = await picture(chromium, `${builds[1]!.base}?${view}&lang=en`, theme);
        expect(before.errors).toEqual([]);
        expect(after.errors).toEqual([]);
        expect(before.shaders.length).toBeGreaterThan(1);
        expect(after.shaders).toEqual(before.shaders);
        expect(after.canvases.length).toBe(before.canvases.length);
        after.canvases.forEach((png, i) =>
          expect(png === before.canvases[i], `canvas ${i + 1} differs`).toBe(true),
        );
        expect(after.exported === before.exported, 'exported PNG differs').toBe(true);
      });
    }
  }
});
