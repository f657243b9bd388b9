// Label layout: before each draw, a 3D label keeps a readable size on screen (growing in a small view, and moving
// off the point it names by as much as it grew), stays clear of that point, and comes into its view when it is
// partly out of it, or out of it while what it names is in it. textLabel (text-label.ts) runs keepReadable from each
// label's onBeforeRender; the functions read the label's matrices and the camera's, and change only the label's scale
// and this draw's matrix.
import { PROJECTOR_LABEL, projectorOn } from '../projector.ts';
import { Vector3, Vector4 } from 'three';
import type { Camera, Object3D, Sprite, WebGLRenderer } from 'three';

/** The least font size, in CSS pixels, a label is drawn at: in a phone's small views a world-sized label would shrink
 * below reading size, so it grows to this instead (views large enough draw it at its world size). */
export const MIN_LABEL_CSS_PX = 14;
/** The font size and the padding of a label's canvas, in canvas pixels (text-label.ts draws at these). */
export const LABEL_FONT_PX = 64;
export const LABEL_PAD_PX = 24;
const labelViewport = new Vector4();
const labelAt = new Vector3();
const anchorAt = new Vector3();
const labelAnchors = new WeakMap<Sprite, Vector3>();
const labelBases = new WeakMap<Sprite, { readonly x: number; readonly y: number }>();
const tipPoints = new WeakMap<Object3D, Vector3>();

/** Records a label's size in world units at its world height (textLabel calls it), so that the pane's placement
 * pass (label-placement.ts) knows which sprites are labels and how large each is meant to be. */
export function registerLabel(label: Sprite, baseX: number, baseY: number): void {
  labelBases.set(label, { x: baseX, y: baseY });
}

/** A label's size at its world height, or undefined for a sprite that is not a label. */
export function labelBase(object: Object3D): { readonly x: number; readonly y: number } | undefined {
  return labelBases.get(object as Sprite);
}

/** The point a label names (in its parent's space), if it was given one. */
export function labelAnchor(label: Sprite): Vector3 | undefined {
  return labelAnchors.get(label);
}

/** Says where an object's tip is (an arrow's head, in the object's own space): no label may cover it. */
export function setTipPoint(object: Object3D, x: number, y: number, z: number): void {
  setPoint(tipPoints, object, x, y, z);
}

/** Sets an object's point in one of the maps above (made the first time, then reused). */
function setPoint<K extends Object3D>(points: WeakMap<K, Vector3>, object: K, x: number, y: number, z: number): void {
  const point = points.get(object);
  if (point) point.set(x, y, z);
  else points.set(object, new Vector3(x, y, z));
}

/** An object's tip (in its own space), if it has one. */
export function tipPoint(object: Object3D): Vector3 | undefined {
  return tipPoints.get(object);
}

/** Says which point (in the label's parent's space) a label names: a label that grows to stay readable moves away
 * from that point so that the gap between its edge and the point stays, and it does not cover what it names. */
export function setLabelAnchor(label: Sprite, x: number, y: number, z: number): void {
  setPoint(labelAnchors, label, x, y, z);
}

/** Before each draw: the label at its world height, or larger where its font would be under MIN_LABEL_CSS_PX (and
 * moved away from its anchor, if it has one, by half its growth); then, if it is partly out of the view, or out of
 * it while what it names is in it, moved in until all of it shows. Changes only the label's scale and this draw's
 * matrix. Each label made by textLabel runs it from onBeforeRender; exported for its unit test. */
export function keepReadable(sprite: Sprite, renderer: WebGLRenderer, camera: Camera, baseX: number, baseY: number): void {
  const m = sprite.matrixWorld.elements;
  const boostNow = sprite.scale.y / baseY;
  const worldHeight = Math.hypot(m[4], m[5], m[6]) / boostNow;
  labelAt.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const p = camera.projectionMatrix.elements;
  const w = (p[11]) * labelAt.z + (p[15]);
  if (!(w > 0) || !(worldHeight > 0)) return;
  renderer.getCurrentViewport(labelViewport);
  const devicePx = (worldHeight * (p[5]) * labelViewport.w) / (2 * w);
  const minCss = MIN_LABEL_CSS_PX * (projectorOn() ? PROJECTOR_LABEL : 1);
  const minPx = ((minCss * (LABEL_FONT_PX + LABEL_PAD_PX)) / LABEL_FONT_PX) * renderer.getPixelRatio();
  const boost = devicePx < minPx ? minPx / devicePx : 1;
  if (boost !== 1 || boostNow !== 1) {
    sprite.scale.set(baseX * boost, baseY * boost, 1);
    const anchor = labelAnchors.get(sprite);
    labelAt.copy(sprite.position);
    if (anchor) {
      // Keep the gap between the label's edge and its anchor: move out by the growth of half its height.
      const away = labelAt.sub(anchor);
      const gap = away.length();
      if (gap > 0) away.multiplyScalar(1 + ((boost - 1) * baseY) / 2 / gap);
      away.add(anchor);
    }
    sprite.matrix.compose(labelAt, sprite.quaternion, sprite.scale);
    if (sprite.parent) sprite.matrixWorld.multiplyMatrices(sprite.parent.matrixWorld, sprite.matrix);
    else sprite.matrixWorld.copy(sprite.matrix);
  }
  keepInView(sprite, camera);
}

/** Moves a label that covers the point it names off that point, then a label that is partly out of its view (past
 * an edge by less than its size), or whose anchor is in the view (or within the label's size of it), in until all of
 * it shows, and off its anchor again if coming in put it there. */
function keepInView(sprite: Sprite, camera: Camera): void {
  const m = sprite.matrixWorld.elements;
  const p = camera.projectionMatrix.elements;
  const c = labelAt.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const w = (p[11]) * c.z + (p[15]);
  if (!(w > 0)) return;
  // Sprites face the camera: in view space the label is a rectangle of its world width and height, placed by its
  // `center` (the point of the rectangle at its position; 0.5, 0.5 unless a view says otherwise).
  const width = Math.hypot(m[0], m[1], m[2]);
  const height = Math.hypot(m[4], m[5], m[6]);
  const midX = c.x + (0.5 - sprite.center.x) * width;
  const midY = c.y + (0.5 - sprite.center.y) * height;
  const halfX = ((p[0]) * width) / 2 / w;
  const halfY = ((p[5]) * height) / 2 / w;
  let ndcX = ((p[0]) * midX + (p[8]) * c.z + (p[12])) / w;
  let ndcY = ((p[5]) * midY + (p[9]) * c.z + (p[13])) / w;
  // A margin round the point a label names, so that its halo clears an arrowhead there: a fifth of its height.
  const marginY = 0.2 * halfY;
  const marginX = (marginY * (p[0])) / (p[5]);
  // Over the point it names (a long label beyond an arrow's tip reaches back over the head): away from that point,
  // along the line from it to the label, until clear.
  const anchor = anchorNdc(sprite, camera);
  let [sx, sy] = anchor ? clearOf(anchor, ndcX, ndcY, halfX + marginX, halfY + marginY) : [0, 0];
  ndcX += sx;
  ndcY += sy;
  // Wholly out of sight, it comes in only if what it names is on screen, or within a label's size of it (an
  // arrow's tip at the very edge).
  const gone = Math.abs(ndcX) - halfX >= 1 || Math.abs(ndcY) - halfY >= 1;
  const named = gone && anchor !== null && Math.abs(anchor.x) <= 1 + 2 * halfX && Math.abs(anchor.y) <= 1 + 2 * halfY;
  const dx = inward(ndcX, halfX, named);
  let dy = inward(ndcY, halfY, named);
  // Moved in sideways onto the point it names (an arrow's tip at the edge): up or down off that point.
  if (anchor && dx !== 0 && dy === 0) dy = offAnchor(anchor, ndcX + dx, ndcY, halfX + marginX, halfY + marginY, halfY);
  sx += dx;
  sy += dy;
  if (sx === 0 && sy === 0) return;
  c.x += (sx * w) / (p[0]);
  c.y += (sy * w) / (p[5]);
  c.applyMatrix4(camera.matrixWorld);
  sprite.matrixWorld.setPosition(c);
}

/** The point a label names, in normalised device coordinates (in a scratch vector), or null (no anchor, or outside
 * the camera's depth range). */
function anchorNdc(sprite: Sprite, camera: Camera): Vector3 | null {
  const anchor = labelAnchors.get(sprite);
  if (!anchor) return null;
  const a = anchorAt.copy(anchor);
  if (sprite.parent) a.applyMatrix4(sprite.parent.matrixWorld);
  a.project(camera);
  return Math.abs(a.z) <= 1 ? a : null;
}

/** The shift (normalised device coordinates) that takes a label centred at (x, y), reaching `reachX` and `reachY`
 * each side (its half size and a margin), off the point `a`, along the line from a to the label: [0, 0] if it does
 * not cover a. */
function clearOf(a: Vector3, x: number, y: number, reachX: number, reachY: number): [number, number] {
  const ox = x - a.x;
  const oy = y - a.y;
  if (Math.abs(ox) >= reachX || Math.abs(oy) >= reachY) return [0, 0];
  const len = Math.hypot(ox, oy);
  const [ux, uy] = len > 0 ? [ox / len, oy / len] : [0, 1];
  const t = Math.min(ux !== 0 ? (reachX - Math.abs(ox)) / Math.abs(ux) : Infinity, uy !== 0 ? (reachY - Math.abs(oy)) / Math.abs(uy) : Infinity);
  return [t * ux, t * uy];
}

/** How far up or down (normalised device coordinates) a label centred at (x, y), reaching `reachX` and `reachY` each
 * side (its half size `halfY` and a margin), must move so as not to cover the point `a`: 0 if it does not; else just
 * clear of it, above where there is room in the view, below otherwise. */
function offAnchor(a: Vector3, x: number, y: number, reachX: number, reachY: number, halfY: number): number {
  if (Math.abs(a.x - x) >= reachX || Math.abs(a.y - y) >= reachY) return 0;
  const above = a.y + reachY;
  return (above + halfY <= 1 ? above : a.y - reachY) - y;
}

/** How far (in normalised device coordinates) a label centred at `at`, `half` wide each side, must move to lie
 * within [−1, 1]: 0 if it does, if it is wider than the view, or if it is wholly out of sight and `always` is false. */
function inward(at: number, half: number, always: boolean): number {
  if (half >= 1 || (!always && (at - half >= 1 || at + half <= -1))) return 0;
  if (at + half > 1) return 1 - half - at;
  if (at - half < -1) return -1 + half - at;
  return 0;
}
