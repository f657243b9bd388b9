// The stage's one WebGL2 context, and its canvas. Multisampled (4×, smooth edges) where a GPU draws; where the
// browser draws in software (no usable GPU: a virtual machine, a blocklisted driver, a remote desktop) every sample
// of every pixel is the CPU's work, so there the views are drawn without it: a frame then costs about 40% less, and
// a page load's first picture a third less (docs/performance.md).

/** Renderers that draw on the CPU: Chromium's SwiftShader, Mesa's llvmpipe and softpipe, Windows' WARP ("Microsoft
 * Basic Render Driver"). */
const SOFTWARE = /swiftshader|llvmpipe|softpipe|basic render|software/i;

/** Whether a WebGL renderer's name (WEBGL_debug_renderer_info's unmasked one, else RENDERER's) is a software one. */
export function drawsInSoftware(renderer: string): boolean {
  return SOFTWARE.test(renderer);
}

/** The renderer's name: RENDERER's where it is one (Firefox gives it there, and warns that the extension is
 * deprecated), else the extension's (Chromium and Safari say "WebKit WebGL" there). */
function rendererName(gl: WebGL2RenderingContext): string {
  const plain: unknown = gl.getParameter(gl.RENDERER);
  if (typeof plain === 'string' && plain !== 'WebKit WebGL') return plain;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name: unknown = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  return typeof name === 'string' ? name : '';
}

/** The page's one canvas, in a layer over the page that scrolls with it (stage.ts: fitCanvas); not yet in the page. */
function stageCanvas(): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.className = 'stage-canvas';
  canvas.setAttribute('aria-hidden', 'true');
  canvas.tabIndex = -1;
  return canvas;
}

function context(canvas: HTMLCanvasElement, antialias: boolean): WebGL2RenderingContext | null {
  try {
    return canvas.getContext('webgl2', { antialias, alpha: true, premultipliedAlpha: true, powerPreference: 'low-power' });
  } catch {
    return null;
  }
}

/**
 * A canvas and its WebGL2 context, or null where the browser gives none. A multisampled one is asked for first (on a
 * GPU that is the one kept, with nothing more to pay); if its renderer draws in software, a second canvas gets one
 * without samples and the first is given back at once (or kept, if the browser gives no second).
 */
export function stageContext(): { canvas: HTMLCanvasElement; context: WebGL2RenderingContext } | null {
  if (typeof WebGL2RenderingContext === 'undefined') return null;
  const canvas = stageCanvas();
  const first = context(canvas, true);
  if (!first) return null;
  if (!drawsInSoftware(rendererName(first))) return { canvas, context: first };
  const plain = stageCanvas();
  const second = context(plain, false);
  if (!second) return { canvas, context: first };
  first.getExtension('WEBGL_lose_context')?.loseContext();
  return { canvas: plain, context: second };
}
