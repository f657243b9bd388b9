// A view's picture to keep ("Save image", "Copy image"): its panes drawn again larger by the stage (stage.ts,
// pictures()), put together as the page lays them out, on the page's background with the panes' borders and the
// captions laid over them, then encoded as a PNG and named after the demo and its state. The stage's canvas is
// clear where no scene draws (the card shows through it on the page), so the background is painted here first:
// the PNG is opaque, in the colours the reader sees. Loaded at the first click on Save or Copy, not with the views.
import { writeUrlParams } from '../params/url.ts';
import type { ParamValue, Schema } from '../params/schema.ts';
import { currentPalette } from './palette.ts';
import type { PaneCopy } from './stage.ts';

interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

function boundsOf(elements: readonly HTMLElement[]): Box {
  const box = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
  for (const element of elements) {
    const r = element.getBoundingClientRect();
    box.left = Math.min(box.left, r.left);
    box.top = Math.min(box.top, r.top);
    box.right = Math.max(box.right, r.right);
    box.bottom = Math.max(box.bottom, r.bottom);
  }
  return box;
}

/** A pane's border as the page draws it (CSS pixels of the page, the context scaled to them). */
function strokeBorder(context: CanvasRenderingContext2D, element: HTMLElement): void {
  const style = getComputedStyle(element);
  const width = parseFloat(style.borderTopWidth);
  if (!(width > 0) || style.borderTopStyle === 'none') return;
  const r = element.getBoundingClientRect();
  context.beginPath();
  context.roundRect(r.left + width / 2, r.top + width / 2, r.width - width, r.height - width, Math.max(0, parseFloat(style.borderTopLeftRadius) - width / 2));
  context.lineWidth = width;
  context.strokeStyle = style.borderTopColor;
  context.stroke();
}

/** The text the page lays over a pane (an inset's caption: the stage's pictureOf treats the pane's siblings so), in
 * its font and colour. */
function writeOverlays(context: CanvasRenderingContext2D, element: HTMLElement): void {
  for (const sibling of element.parentElement?.children ?? []) {
    const text = sibling.textContent.trim();
    if (sibling === element || !(sibling instanceof HTMLElement) || !text) continue;
    const r = sibling.getBoundingClientRect();
    if (r.width <= 0 || r.height <= 0) continue;
    const style = getComputedStyle(sibling);
    context.font = `${style.fontStyle} ${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
    context.fillStyle = style.color;
    context.textBaseline = 'middle';
    context.fillText(text, r.left, r.top + r.height / 2);
  }
}

/** The panes' copies put together as the page shows them now: one opaque canvas of the box that holds their elements,
 * at the copies' density; null without any. */
export function composeView(copies: readonly PaneCopy[]): HTMLCanvasElement | null {
  if (!copies.length) return null;
  const density = Math.min(...copies.map((c) => c.density));
  const box = boundsOf(copies.map((c) => c.element));
  const canvas = document.createElement('canvas');
  canvas.width = Math.round((box.right - box.left) * density);
  canvas.height = Math.round((box.bottom - box.top) * density);
  const context = canvas.getContext('2d');
  if (!context || canvas.width < 1 || canvas.height < 1) return null;
  context.fillStyle = currentPalette().background;
  context.fillRect(0, 0, canvas.width, canvas.height);
  context.setTransform(density, 0, 0, density, -box.left * density, -box.top * density);
  for (const copy of copies) {
    strokeBorder(context, copy.element);
    writeOverlays(context, copy.element);
  }
  // The pictures go on whole pixels at their own size (a single pane's fills the canvas pixel for pixel), over the
  // borders, as the stage's canvas lies over the page.
  context.setTransform(1, 0, 0, 1, 0, 0);
  for (const copy of copies) {
    const r = copy.element.getBoundingClientRect();
    const x = Math.round((r.left - box.left) * density);
    const y = Math.round((r.top + copy.top * r.height - box.top) * density);
    const scale = density / copy.density;
    context.drawImage(copy.canvas, x, y, Math.round(copy.canvas.width * scale), Math.round(copy.canvas.height * scale));
  }
  return canvas;
}

/** A canvas encoded as a PNG. */
export function pngOf(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser could not encode the picture'))), 'image/png');
  });
}

/** The longest a picture's name gets before ".png": parameters past it are left out, each whole. */
const NAME_MOST = 96;

/** Letters, digits, '.' and '-' are kept; any run of other characters becomes one '_'. */
function safeForName(text: string): string {
  return text.replace(/[^A-Za-z0-9.-]+/g, '_');
}

/** A picture's file name: the demo's id, then each parameter that differs from its default as the demo's link writes
 * it (the schema's order and text), its name and value run together: `rotate-vector-axis0_0_1-angle45.png`. Safe on
 * any file system, and at most NAME_MOST characters before the extension. */
export function pictureName(id: string, schema: Schema, params: Readonly<Record<string, ParamValue>>): string {
  let name = safeForName(id);
  for (const [key, value] of writeUrlParams(schema, params, new URLSearchParams())) {
    const part = `-${safeForName(key)}${safeForName(value)}`;
    if (name.length + part.length > NAME_MOST) break;
    name += part;
  }
  return `${name}.png`;
}
