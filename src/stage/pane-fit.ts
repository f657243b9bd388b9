// Where a pane's picture goes in its element, and its camera fitted to it: DOM-free, so that the label tests draw
// a pane as the stage does. A caption the page lays over the top of a pane (an inset's) gets that strip to itself:
// the picture is drawn below it, so that no part of the scene, label or arrow, hides under the caption.
import { PerspectiveCamera, type OrthographicCamera } from 'three';
import type { ScreenBox } from './primitives/label-placement.ts';

/** The picture's place in its pane (CSS pixels from the pane's top left) and what still lies over it. */
export interface PictureBox {
  readonly top: number;
  readonly width: number;
  readonly height: number;
  /** What the page draws over the picture itself, in the picture's own pixels: for its labels to keep clear of. */
  readonly keepOut: readonly ScreenBox[];
}

/** An overlay that starts within this share of a pane's height from its top is a caption across the top. */
const TOP_SHARE = 0.25;
/** The picture keeps at least this share of its pane's height, however tall the caption. */
const LEAST_SHARE = 0.6;

/** The picture of a pane `width` × `height` with `overlays` (boxes of the pane) laid over it: below the captions
 * along its top. */
export function pictureBox(width: number, height: number, overlays: readonly ScreenBox[]): PictureBox {
  let band = 0;
  for (const o of overlays) if (o.top <= TOP_SHARE * height) band = Math.max(band, o.bottom);
  const top = Math.min(band, (1 - LEAST_SHARE) * height);
  const keepOut = overlays
    .filter((o) => o.bottom > top)
    .map((o) => ({ left: o.left, right: o.right, top: Math.max(o.top, top) - top, bottom: o.bottom - top }));
  return { top, width, height: height - top, keepOut };
}

/** Fits a pane's camera to its picture's shape (width over height): a perspective camera takes the aspect; an
 * orthographic one keeps its vertical extent and widens or narrows with the picture. */
export function fitCamera(camera: PerspectiveCamera | OrthographicCamera, aspect: number): void {
  if (camera instanceof PerspectiveCamera) {
    if (Math.abs(camera.aspect - aspect) <= 1e-6) return;
    camera.aspect = aspect;
    camera.updateProjectionMatrix();
    return;
  }
  const halfHeight = (camera.top - camera.bottom) / 2;
  const halfWidth = halfHeight * aspect;
  const cx = (camera.left + camera.right) / 2;
  if (Math.abs(camera.right - camera.left - 2 * halfWidth) < 1e-9) return;
  camera.left = cx - halfWidth;
  camera.right = cx + halfWidth;
  camera.updateProjectionMatrix();
}
