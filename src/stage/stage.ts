// The stage: the page's one WebGL renderer. It draws every pane of every mounted demo into that
// pane's element, on demand (only after something changed, at most once per animation frame, and
// only panes on screen), keeps the canvas aligned while the page scrolls, survives context loss,
// and exposes a small test hook (window.__quaternionExplainer, see README "Test hook").
import { Vector2, Vector3, WebGLRenderer } from 'three';
import type { Vec3 } from '../math/index.ts';
import { stageContext } from './context.ts';
import { OrbitRig } from './orbit.ts';
import { fitCamera, pictureBox, type PictureBox } from './pane-fit.ts';
import { layoutLabels, type ScreenBox } from './primitives/label-placement.ts';
import { pictureCanvas, printPictures, type PanePicture } from './print-pictures.ts';
import type { Pane } from './view.ts';

export interface PaneHandle {
  /** Asks for this pane to be drawn on the next frame. */
  request(): void;
  /** Whether the reader can orbit this pane now (its orbitTarget is set and orbitEnabled() allows). */
  canOrbit(): boolean;
  /** Puts the camera back where the view placed it. */
  resetView(): void;
  /** Lets touch gestures turn the view (otherwise a swipe scrolls the page). */
  setTouchEngaged(engaged: boolean): void;
  remove(): void;
}

/** One pane's picture, drawn again for keeping (Stage.pictures; snapshot.ts puts them together): transparent where
 * the scene drew nothing, as on the stage's canvas. */
export interface PaneCopy {
  /** The pane's element in the page. */
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** How many of the copy's pixels make one CSS pixel of the page. */
  readonly density: number;
  /** Where the picture starts in its element, as a share of the element's height (below an inset's caption). */
  readonly top: number;
}

export interface StageEvents {
  /** Called with true when the context is lost and false when it is restored. */
  onContextLost(lost: boolean): void;
}

interface MountedPane {
  readonly key: string;
  readonly element: HTMLElement;
  readonly pane: Pane;
  readonly orbit: OrbitRig | null;
  visible: boolean;
  /** How many times this pane has been drawn. */
  draws: number;
}

export interface StageStats {
  contexts: number;
  frames: number;
  drawCalls: number;
  panes: number;
  visiblePanes: number;
  /** Draws per pane key, for the test that views out of sight draw nothing. */
  drawsByPane: Record<string, number>;
  memory: { geometries: number; textures: number };
  contextLost: boolean;
}

export interface Stage {
  addPane(key: string, element: HTMLElement, pane: Pane): PaneHandle;
  /** Requests a frame for every visible pane. */
  requestAll(): void;
  /** The panes of these elements as they are now (labels and all), drawn again at `scale` times their size in device
   * pixels (less where the GPU allows less) and each copied at once: for a picture to keep (snapshot.ts). None while
   * the context is lost; a pane with no size is left out. */
  pictures(elements: readonly HTMLElement[], scale: number): PaneCopy[];
  subscribe(events: StageEvents): () => void;
  stats(): StageStats;
}

let stage: Stage | null | undefined;

/** The page's stage, created on first use; null when this browser cannot give a WebGL2 context. */
export function getStage(): Stage | null {
  if (stage === undefined) stage = createStage();
  return stage;
}

function mountLayer(canvas: HTMLCanvasElement): HTMLElement {
  const layer = document.createElement('div');
  layer.className = 'stage-layer';
  layer.setAttribute('aria-hidden', 'true');
  layer.append(canvas);
  document.body.append(layer);
  return layer;
}

/**
 * An element in full screen (a demo's figure) is shown alone, in the top layer: the layer goes into it while it is
 * there (held over the screen by its CSS, src/ui/fullscreen.css) and back to the page after, and a scroll inside it
 * moves the panes as the page's scroll does.
 */
function followFullscreen(layer: HTMLElement, requestFrame: () => void): void {
  let holder: Element | null = null;
  document.addEventListener('fullscreenchange', () => {
    holder?.removeEventListener('scroll', requestFrame);
    holder = document.fullscreenElement;
    (holder ?? document.body).append(layer);
    holder?.addEventListener('scroll', requestFrame, { passive: true });
    requestFrame();
  });
}

function createRenderer(canvas: HTMLCanvasElement, context: WebGL2RenderingContext): WebGLRenderer {
  const renderer = new WebGLRenderer({ canvas, context, antialias: context.getContextAttributes()?.antialias ?? false, alpha: true });
  renderer.setClearColor(0x000000, 0);
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.info.autoReset = true;
  return renderer;
}

/** A pane to draw this frame: its element's rectangle and its picture's box in it. */
interface Placed {
  readonly p: MountedPane;
  readonly rect: DOMRect;
  readonly picture: PictureBox;
}

/** The panes to draw this frame: shown, on screen (a viewport `width` × `height`, CSS pixels) and not empty. */
function placePanes(panes: Iterable<MountedPane>, width: number, height: number): Placed[] {
  const placed: Placed[] = [];
  for (const p of panes) {
    // In full screen, the panes of the page behind are not seen: they might lie under the screen's.
    if (!p.visible || !(document.fullscreenElement?.contains(p.element) ?? true)) continue;
    const rect = p.element.getBoundingClientRect();
    if (rect.bottom <= 0 || rect.top >= height || rect.right <= 0 || rect.left >= width) continue;
    const picture = pictureOf(p.element, rect);
    if (picture.width >= 1 && picture.height >= 1) placed.push({ p, rect, picture });
  }
  return placed;
}

/** The canvas's size grows and shrinks in steps of this many CSS pixels, so that a scroll mostly moves it. */
const CANVAS_STEP = 128;
const canvasSize = new Vector2();

/** The window's size in CSS pixels without its scrollbar, or the element's in full screen. */
function viewportSize(): { width: number; height: number } {
  const full = document.fullscreenElement;
  return full ? { width: full.clientWidth, height: full.clientHeight } : { width: document.documentElement.clientWidth, height: window.innerHeight };
}

/** One side of the canvas, for a `need` of CSS pixels with `most` left to the viewport's edge: `need` rounded up to a
 * step (no further than that edge), or the side it `has` while that holds `need` with at most one step to spare. */
function canvasSide(has: number, need: number, most: number): number {
  const fit = Math.min(most, Math.ceil(need / CANVAS_STEP) * CANVAS_STEP);
  return has >= need && has <= fit + CANVAS_STEP && has <= most ? has : fit;
}

/**
 * Sizes and places the canvas over the pictures `placed` (viewport `width` × `height`) and gives its top left corner
 * (CSS pixels from the viewport's). Only that part of the window: each frame every pixel of the canvas is cleared,
 * resolved from its samples and laid over the page, whether a pane is drawn there or not, and in software (or on a
 * phone's GPU) that costs in proportion to its area (docs/performance.md). It moves with the page's scroll (the layer it
 * is in scrolls with the page), or stays put in full screen; with nothing to draw it is hidden.
 */
function fitCanvas(renderer: WebGLRenderer, canvas: HTMLCanvasElement, placed: readonly Placed[], width: number, height: number): { left: number; top: number } {
  canvas.style.visibility = placed.length === 0 ? 'hidden' : '';
  if (placed.length === 0) return { left: 0, top: 0 };
  let left = width;
  let top = height;
  let right = 0;
  let bottom = 0;
  for (const { rect, picture } of placed) {
    left = Math.min(left, rect.left);
    top = Math.min(top, rect.bottom - picture.height);
    right = Math.max(right, rect.right);
    bottom = Math.max(bottom, rect.bottom);
  }
  left = Math.max(0, Math.floor(left));
  top = Math.max(0, Math.floor(top));
  renderer.getSize(canvasSize);
  const w = canvasSide(canvasSize.x, Math.min(width, Math.ceil(right)) - left, width - left);
  const h = canvasSide(canvasSize.y, Math.min(height, Math.ceil(bottom)) - top, height - top);
  if (w !== canvasSize.x || h !== canvasSize.y) renderer.setSize(Math.max(1, w), Math.max(1, h), true);
  const x = left + (document.fullscreenElement ? 0 : window.scrollX);
  const y = top + (document.fullscreenElement ? 0 : window.scrollY);
  canvas.style.transform = `translate(${x}px, ${y}px)`;
  return { left, top };
}

/** Renders a pane's scene into a rectangle of the canvas the size of its picture, `left` and `bottom` from the
 * canvas's bottom left corner (CSS pixels). */
function renderPane(renderer: WebGLRenderer, p: MountedPane, left: number, bottom: number, picture: PictureBox): void {
  const { scene, camera } = p.pane;
  fitCamera(camera, picture.width / picture.height);
  renderer.setViewport(left, bottom, picture.width, picture.height);
  renderer.setScissor(left, bottom, picture.width, picture.height);
  // The labels are laid out with the scene's matrices as the renderer will compute them.
  scene.updateMatrixWorld();
  camera.updateMatrixWorld();
  layoutLabels(scene, camera, renderer, picture.keepOut);
  renderer.render(scene, camera);
}

/** Draws each pane, on screen or not, into the canvas's bottom left corner and hands that corner to `take` before
 * drawing the next (drawEachAlone sizes the canvas for them first). A picture larger than the canvas is skipped. */
function drawEachPane(renderer: WebGLRenderer, panes: Iterable<MountedPane>, take: (picture: PanePicture) => void): void {
  const canvas = renderer.domElement;
  const ratio = renderer.getPixelRatio();
  renderer.setScissorTest(true);
  for (const p of panes) {
    const rect = p.element.getBoundingClientRect();
    const picture = pictureOf(p.element, rect);
    const width = Math.round(picture.width * ratio);
    const height = Math.round(picture.height * ratio);
    if (width < 1 || height < 1 || width > canvas.width || height > canvas.height) continue;
    renderPane(renderer, p, 0, 0, picture);
    take({ element: p.element, source: canvas, sx: 0, sy: canvas.height - height, width, height, top: picture.top / rect.height, share: picture.height / rect.height });
  }
}

/**
 * Draws the panes one by one, as drawEachPane does (into the canvas's corner, handing each picture to `take`), with
 * the renderer's pixel ratio `scale` times its own: the labels are laid out for that ratio, so the picture is the
 * screen's, enlarged (or as on screen, at 1: for printing). The drawing buffer is made just large enough for the
 * largest picture meanwhile (the canvas is only as large as the panes on screen need), then set back: the caller
 * draws the page's frame again before the browser shows the canvas. A buffer the GPU gives smaller than asked draws
 * nothing.
 */
function drawEachAlone(renderer: WebGLRenderer, panes: readonly MountedPane[], scale: number, take: (picture: PanePicture) => void): void {
  const size = renderer.getSize(new Vector2());
  const ratio = renderer.getPixelRatio();
  let width = 1;
  let height = 1;
  for (const p of panes) {
    const picture = pictureOf(p.element, p.element.getBoundingClientRect());
    width = Math.max(width, picture.width);
    height = Math.max(height, picture.height);
  }
  const gl = renderer.getContext();
  const most = Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, ...(gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array));
  // A CSS pixel more each way: drawEachPane rounds a picture's size in device pixels, the buffer's size is floored.
  const larger = Math.max(ratio, Math.min(ratio * scale, most / (width + 1), most / (height + 1)));
  renderer.setDrawingBufferSize(width + 1, height + 1, larger);
  try {
    const canvas = renderer.domElement;
    if (gl.drawingBufferWidth === canvas.width && gl.drawingBufferHeight === canvas.height) drawEachPane(renderer, panes, take);
  } finally {
    renderer.setDrawingBufferSize(size.x, size.y, ratio);
  }
}

/** Where a pane's picture goes in its element (rect): below what the page lays over its top (an inset's caption,
 * a sibling of the pane in its wrapper), clear of anything else laid over it. */
function pictureOf(element: HTMLElement, rect: DOMRect): PictureBox {
  const overlays: ScreenBox[] = [];
  for (const sibling of element.parentElement?.children ?? []) {
    if (sibling === element) continue;
    const r = sibling.getBoundingClientRect();
    if (r.width > 0 && r.height > 0 && r.right > rect.left && r.left < rect.right && r.bottom > rect.top && r.top < rect.bottom)
      overlays.push({ left: r.left - rect.left, top: r.top - rect.top, right: r.right - rect.left, bottom: r.bottom - rect.top });
  }
  return pictureBox(rect.width, rect.height, overlays);
}

/** The rectangle of the page (CSS pixels from the viewport's top left) a pane's picture is drawn into. */
function pictureRect(element: HTMLElement): { left: number; top: number; width: number; height: number } {
  const rect = element.getBoundingClientRect();
  const picture = pictureOf(element, rect);
  return { left: rect.left, top: rect.top + picture.top, width: picture.width, height: picture.height };
}

interface PaneSet {
  readonly byKey: ReadonlyMap<string, MountedPane>;
  anyVisible(): boolean;
  add(key: string, element: HTMLElement, pane: Pane): PaneHandle;
}

/** The mounted panes, by key and by element, and which of them are on screen; each pane's handle. */
function paneSet(requestFrame: () => void): PaneSet {
  const byKey = new Map<string, MountedPane>();
  const byElement = new Map<Element, MountedPane>();
  const onScreen = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      const p = byElement.get(entry.target);
      if (p) p.visible = entry.isIntersecting;
    }
    requestFrame();
  });
  const resized = new ResizeObserver(() => requestFrame());
  resized.observe(document.documentElement);

  function add(key: string, element: HTMLElement, pane: Pane): PaneHandle {
    if (byKey.has(key)) throw new Error(`stage: a pane named ${key} is already mounted`);
    const orbit = pane.orbitTarget ? new OrbitRig(pane.camera, element, pane.orbitTarget, () => requestFrame()) : null;
    const mounted: MountedPane = { key, element, pane, orbit, visible: false, draws: 0 };
    byKey.set(key, mounted);
    byElement.set(element, mounted);
    onScreen.observe(element);
    resized.observe(element);
    return {
      request: () => {
        orbit?.setEnabled(pane.orbitEnabled?.() ?? true);
        if (mounted.visible) requestFrame();
      },
      canOrbit: () => !!orbit && (pane.orbitEnabled?.() ?? true),
      resetView: () => {
        orbit?.reset();
        requestFrame();
      },
      setTouchEngaged: (engaged) => orbit?.setTouchEngaged(engaged),
      remove: () => {
        onScreen.unobserve(element);
        resized.unobserve(element);
        orbit?.dispose();
        byKey.delete(key);
        byElement.delete(element);
        requestFrame();
      },
    };
  }

  return {
    byKey,
    anyVisible: () => [...byKey.values()].some((p) => p.visible),
    add,
  };
}

function createStage(): Stage | null {
  const given = stageContext();
  if (!given) return null;
  const { canvas, context } = given;
  const layer = mountLayer(canvas);
  const renderer = createRenderer(canvas, context);
  // Kept from the start: once the context is lost, getExtension() gives nothing.
  const loseExtension = context.getExtension('WEBGL_lose_context');
  const listeners = new Set<StageEvents>();
  let frameRequested = false;
  let contextLost = false;
  // Set by the test hook alone (hold): layout tests that scroll the whole article look at no picture.
  let held = false;
  let frames = 0;
  let drawCalls = 0;

  function requestFrame(): void {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(drawFrame);
  }
  const panes = paneSet(requestFrame);
  followFullscreen(layer, requestFrame);

  function drawFrame(): void {
    frameRequested = false;
    if (contextLost || held) return;
    const { width, height } = viewportSize();
    const placed = placePanes(panes.byKey.values(), width, height);
    const origin = fitCanvas(renderer, canvas, placed, width, height);
    frames++;
    if (placed.length === 0) return;
    renderer.setScissorTest(false);
    renderer.clear();
    renderer.setScissorTest(true);
    const canvasHeight = renderer.getSize(canvasSize).y;
    for (const { p, rect, picture } of placed) {
      renderPane(renderer, p, rect.left - origin.left, canvasHeight - (rect.bottom - origin.top), picture);
      p.draws++;
      drawCalls += renderer.info.render.calls;
    }
  }

  const onScroll = (): void => {
    if (panes.anyVisible()) requestFrame();
  };
  window.addEventListener('scroll', onScroll, { passive: true });
  window.addEventListener('resize', () => requestFrame(), { passive: true });
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault();
    contextLost = true;
    for (const l of listeners) l.onContextLost(true);
  });
  canvas.addEventListener('webglcontextrestored', () => {
    contextLost = false;
    for (const l of listeners) l.onContextLost(false);
    requestFrame();
  });

  const api: Stage = {
    addPane: (key, element, pane) => panes.add(key, element, pane),
    requestAll: requestFrame,
    pictures(elements, scale) {
      if (contextLost) return [];
      const chosen = elements.flatMap((element) => [...panes.byKey.values()].filter((p) => p.element === element));
      const copies: PaneCopy[] = [];
      drawEachAlone(renderer, chosen, scale, (picture) => copies.push({ element: picture.element, canvas: pictureCanvas(picture), density: renderer.getPixelRatio(), top: picture.top }));
      drawFrame();
      return copies;
    },
    subscribe(events) {
      listeners.add(events);
      return () => listeners.delete(events);
    },
    stats: () => ({
      contexts: 1,
      frames,
      drawCalls,
      panes: panes.byKey.size,
      visiblePanes: [...panes.byKey.values()].filter((p) => p.visible).length,
      drawsByPane: Object.fromEntries([...panes.byKey.values()].map((p) => [p.key, p.draws])),
      memory: { geometries: renderer.info.memory.geometries, textures: renderer.info.memory.textures },
      contextLost,
    }),
  };
  installTestHook(api, panes.byKey, loseExtension, (on) => {
    held = on;
    if (!on) requestFrame();
  });
  printPictures((take) => {
    if (contextLost) return;
    drawEachAlone(renderer, [...panes.byKey.values()], 1, take);
    // The corner drawn into is on screen: the page's own frame goes back before the browser shows it.
    drawFrame();
  });
  return api;
}

/** The test hook: read-only questions about the views, for Playwright (documented in the README). */
export interface TestHook {
  /** Keys of mounted panes: "<demo>/<pane>". */
  panes(): string[];
  /** Where a world point of a pane's scene lands on the page, in CSS pixels from the viewport's top left. */
  project(key: string, point: Vec3): { x: number; y: number; visible: boolean } | null;
  /** The pane's camera: matrices (column-major, as three.js stores them) and the rect its picture is drawn into (the
   * element's, less the strip of a caption across its top). */
  camera(key: string): {
    type: string;
    position: number[];
    projectionMatrix: number[];
    matrixWorldInverse: number[];
    rect: { left: number; top: number; width: number; height: number };
  } | null;
  stats(): StageStats;
  /** Loses or restores the WebGL context (for the fault tests). */
  loseContext(): boolean;
  restoreContext(): boolean;
  /** Stops drawing frames, or starts again (drawing the frame then due): for the layout tests, which scroll the whole
   * article on several screen sizes and look at no picture, and would otherwise spend a third of their time drawing
   * in software. */
  hold(on: boolean): void;
}

declare global {
  interface Window {
    __quaternionExplainer?: TestHook;
  }
}

function installTestHook(api: Stage, panes: ReadonlyMap<string, MountedPane>, loseExt: WEBGL_lose_context | null, hold: (on: boolean) => void): void {
  window.__quaternionExplainer = {
    panes: () => [...panes.keys()],
    project(key, point) {
      const p = panes.get(key);
      if (!p) return null;
      const rect = pictureRect(p.element);
      p.pane.camera.updateMatrixWorld();
      const v = new Vector3(point[0], point[1], point[2]).project(p.pane.camera);
      return {
        x: rect.left + ((v.x + 1) / 2) * rect.width,
        y: rect.top + ((1 - v.y) / 2) * rect.height,
        visible: Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1 && Math.abs(v.z) <= 1,
      };
    },
    camera(key) {
      const p = panes.get(key);
      if (!p) return null;
      const c = p.pane.camera;
      c.updateMatrixWorld();
      const r = pictureRect(p.element);
      return {
        type: c.type,
        position: c.position.toArray(),
        projectionMatrix: c.projectionMatrix.toArray(),
        matrixWorldInverse: c.matrixWorldInverse.toArray(),
        rect: { left: r.left, top: r.top, width: r.width, height: r.height },
      };
    },
    stats: () => api.stats(),
    loseContext() {
      loseExt?.loseContext();
      return !!loseExt;
    },
    restoreContext() {
      loseExt?.restoreContext();
      return !!loseExt;
    },
    hold,
  };
}
