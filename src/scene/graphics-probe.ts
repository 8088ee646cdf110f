// What the browser's graphics can do, asked once per page: WebGL2 or not, and software rasterized
// or not. Apart from renderer-host.ts, so that a view can check for WebGL (and say why it cannot
// draw) without loading three.js.

/** What a probe context tells about the graphics: WebGL2 or not, and whether it is rasterized in software. */
interface GraphicsProbe {
  readonly webgl2: boolean;
  readonly software: boolean;
}

let probed: GraphicsProbe | null = null;

/** Renderer names of the software rasterizers (Chromium's SwiftShader, Mesa's llvmpipe, Windows' WARP). */
const SOFTWARE_RENDERER = /swiftshader|llvmpipe|softpipe|software|basic render/i;

/**
 * Probes once per page with a throw-away context, released at once (browsers cap the number of
 * live contexts). Checked before three.js creates its renderer, because three logs an error to the
 * console when it cannot get a context.
 */
export function probeGraphics(): GraphicsProbe {
  if (probed) return probed;
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return (probed = { webgl2: false, software: false });
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return (probed = { webgl2: true, software: SOFTWARE_RENDERER.test(name) });
  } catch {
    return (probed = { webgl2: false, software: false });
  }
}

/**
 * Thrown by {@link createRendererHost} when the browser refuses a WebGL context, so that views tell
 * "no WebGL here" apart from a scene that failed for any other reason (a bug).
 */
export class WebglUnavailableError extends Error {
  constructor(cause: unknown) {
    super('WebGL is not available', { cause });
    this.name = 'WebglUnavailableError';
  }
}

/** True when the browser gives a WebGL2 context. */
export function webgl2Available(): boolean {
  return probeGraphics().webgl2;
}
