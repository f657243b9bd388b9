// Label placement, one pane at a time: once each label of the pane has its readable size and its place in the view
// (keepReadable, label-layout.ts), the pane's labels are kept apart. A label stays where its view put it if there
// it covers no other label, no arrow's tip or named point, and nothing the page draws over the pane (an inset's
// caption); otherwise it moves to the nearest free place around the point it names (beside it, above, below, or
// on a diagonal), the way a map puts a town's name next to its dot. The stage runs layoutLabels just before it
// draws a pane; each label then takes its place from onBeforeRender (placeLabel).
import { Matrix4, Vector3, Vector4 } from 'three';
import type { Camera, Object3D, Sprite, WebGLRenderer } from 'three';
import { keepReadable, LABEL_FONT_PX, LABEL_PAD_PX, labelAnchor, labelBase, tipPoint } from './label-layout.ts';

/** A rectangle of a pane, in CSS pixels from its top left corner, y down. */
export interface ScreenBox {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

interface Point {
  readonly x: number;
  readonly y: number;
}

/** One label of the pane as it will be drawn: where it is on screen and the point it names. */
interface Placing {
  readonly sprite: Sprite;
  box: ScreenBox;
  readonly anchor: Point | null;
}

/** Where a label was put for one camera: the world matrix the renderer will give it, and the one to draw it with. */
interface Placement {
  readonly camera: Camera;
  readonly given: Matrix4;
  readonly drawn: Matrix4;
}

/** The share of a label's height that is padding (its halo and a margin) on each side of the text. */
export const LABEL_PAD_SHARE = LABEL_PAD_PX / 2 / (LABEL_FONT_PX + LABEL_PAD_PX);
/** The gaps, as shares of a label's height, between a moved label's edge and the point it names (its padding adds
 * LABEL_PAD_SHARE more): first close, then further out where the close places are taken; the farthest only straight
 * across, above or below (on a diagonal it would be too far from what it names). */
const GAPS = [0.05, 0.45, 0.85] as const;
/** The places round a point, as the side of the label that faces it: its left edge (the label to the right of the
 * point), its bottom edge (above), and so on; `slide` runs a label above or below along the point by half its
 * width, so that one of its ends is over the point. */
const AROUND: readonly { x: number; y: number; slide?: number }[] = [
  { x: 1, y: 0 },
  { x: 1, y: -1 },
  { x: 0, y: -1 },
  { x: -1, y: -1 },
  { x: -1, y: 0 },
  { x: -1, y: 1 },
  { x: 0, y: 1 },
  { x: 1, y: 1 },
  { x: 0, y: -1, slide: 1 },
  { x: 0, y: -1, slide: -1 },
  { x: 0, y: 1, slide: 1 },
  { x: 0, y: 1, slide: -1 },
];

/** Where along an arrow (shares of its length from its tail) a moved label is told it would cover the shaft. */
const SHAFT_SAMPLES = [0.3, 0.5, 0.7, 0.85, 0.93] as const;

const placements = new WeakMap<Sprite, Placement>();
const viewport = new Vector4();
const at = new Vector3();

/** Before a pane is drawn (its scene's and camera's world matrices up to date, the renderer's viewport set to the
 * pane): sizes every label the camera sees, keeps it in view, then keeps the labels apart, off the tips and named
 * points, and clear of `keepOut` (CSS pixels of the pane, e.g. its caption). Each label keeps the result for
 * placeLabel. */
export function layoutLabels(root: Object3D, camera: Camera, renderer: WebGLRenderer, keepOut: readonly ScreenBox[] = []): void {
  renderer.getCurrentViewport(viewport);
  const ratio = renderer.getPixelRatio();
  const size = { width: viewport.z / ratio, height: viewport.w / ratio };
  const labels: Sprite[] = [];
  const points: Point[] = [];
  const shafts: Point[] = [];
  root.traverseVisible((o) => {
    if (!o.layers.test(camera.layers)) return;
    const base = labelBase(o);
    if (base) labels.push(o as Sprite);
    const tip = tipPoint(o);
    if (!tip) return;
    const p = toScreen(at.copy(tip).applyMatrix4(o.matrixWorld), camera, size);
    if (p) points.push(p);
    for (const t of SHAFT_SAMPLES) {
      const s = toScreen(at.copy(tip).multiplyScalar(t).applyMatrix4(o.matrixWorld), camera, size);
      if (s) shafts.push(s);
    }
  });
  const placing: Placing[] = [];
  for (const sprite of labels) {
    const base = labelBase(sprite)!;
    keepReadable(sprite, renderer, camera, base.x, base.y);
    const given = rendererMatrix(sprite);
    const box = screenBox(sprite, camera, size);
    const anchor = anchorOnScreen(sprite, camera, size);
    if (anchor) points.push(anchor);
    placements.set(sprite, { camera, given, drawn: sprite.matrixWorld.clone() });
    if (box && within(box, size)) placing.push({ sprite, box, anchor });
  }
  // In the order of the scene, each label takes the best place left; then, while some still overlap, each of those
  // looks again with every other label where it now is (an earlier label may step aside for a later one).
  const place = (label: Placing, others: readonly ScreenBox[]): void => {
    const box = bestPlace(label, others, points, shafts, size);
    if (box === label.box) return;
    moveOnScreen(label.sprite, camera, size, box.left - label.box.left, box.top - label.box.top);
    placements.get(label.sprite)!.drawn.copy(label.sprite.matrixWorld);
    label.box = box;
  };
  placing.forEach((label, i) => place(label, [...keepOut, ...placing.slice(0, i).map((l) => l.box)]));
  for (let round = 0; round < 2; round++) {
    for (const label of placing) {
      const others = [...keepOut, ...placing.filter((l) => l !== label).map((l) => l.box)];
      if (others.some((o) => overlap(label.box, o) > 0)) place(label, others);
    }
  }
}

/** From a label's onBeforeRender: the place layoutLabels gave it for this camera, if it was laid out for this draw
 * (its world matrix is still the one the pass saw); else keepReadable alone (a scene drawn outside the stage). */
export function placeLabel(sprite: Sprite, renderer: WebGLRenderer, camera: Camera, baseX: number, baseY: number): void {
  const placed = placements.get(sprite);
  if (placed && placed.camera === camera && placed.given.equals(sprite.matrixWorld)) sprite.matrixWorld.copy(placed.drawn);
  else keepReadable(sprite, renderer, camera, baseX, baseY);
}

/** The world matrix the renderer computes for a sprite from its position, turn and scale. */
function rendererMatrix(sprite: Sprite): Matrix4 {
  const m = new Matrix4().compose(sprite.position, sprite.quaternion, sprite.scale);
  return sprite.parent ? m.premultiply(sprite.parent.matrixWorld) : m;
}

/** A world point on the pane, in CSS pixels, or null behind the camera. */
function toScreen(world: Vector3, camera: Camera, size: { width: number; height: number }): Point | null {
  const v = world.applyMatrix4(camera.matrixWorldInverse);
  if (v.z >= 0 && camera.projectionMatrix.elements[11] !== 0) return null;
  v.applyMatrix4(camera.projectionMatrix);
  return { x: ((v.x + 1) / 2) * size.width, y: ((1 - v.y) / 2) * size.height };
}

/** Where the point a label names lands on the pane. */
function anchorOnScreen(sprite: Sprite, camera: Camera, size: { width: number; height: number }): Point | null {
  const anchor = labelAnchor(sprite);
  if (!anchor) return null;
  at.copy(anchor);
  if (sprite.parent) at.applyMatrix4(sprite.parent.matrixWorld);
  return toScreen(at, camera, size);
}

/** The rectangle a label covers on the pane, as it is drawn now (its world matrix, its `center`), or null behind
 * the camera. */
export function screenBox(sprite: Sprite, camera: Camera, size: { width: number; height: number }): ScreenBox | null {
  const m = sprite.matrixWorld.elements;
  const p = camera.projectionMatrix.elements;
  const c = at.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const w = p[11] * c.z + p[15];
  if (!(w > 0)) return null;
  const width = Math.hypot(m[0], m[1], m[2]);
  const height = Math.hypot(m[4], m[5], m[6]);
  const midX = c.x + (0.5 - sprite.center.x) * width;
  const midY = c.y + (0.5 - sprite.center.y) * height;
  const x = (((p[0] * midX + p[8] * c.z + p[12]) / w + 1) / 2) * size.width;
  const y = ((1 - (p[5] * midY + p[9] * c.z + p[13]) / w) / 2) * size.height;
  const halfX = ((p[0] * width) / 4 / w) * size.width;
  const halfY = ((p[5] * height) / 4 / w) * size.height;
  return { left: x - halfX, right: x + halfX, top: y - halfY, bottom: y + halfY };
}

/** Moves a label's drawn matrix by (dx, dy) CSS pixels on the pane, at its depth. */
function moveOnScreen(sprite: Sprite, camera: Camera, size: { width: number; height: number }, dx: number, dy: number): void {
  const p = camera.projectionMatrix.elements;
  const c = at.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const w = p[11] * c.z + p[15];
  c.x += ((2 * dx) / size.width) * (w / p[0]);
  c.y -= ((2 * dy) / size.height) * (w / p[5]);
  sprite.matrixWorld.setPosition(c.applyMatrix4(camera.matrixWorld));
}

/** The place for a label: where it is, if that is free; else the free place round the point it names (or round
 * where it is, if it names none) nearest to where it was and over the fewest arrows' shafts; else the least crowded
 * of them. */
function bestPlace(label: Placing, taken: readonly ScreenBox[], points: readonly Point[], shafts: readonly Point[], size: { width: number; height: number }): ScreenBox {
  if (crowding(label.box, taken, points, size) === 0) return label.box;
  let best = label.box;
  let bestCost = Infinity;
  for (const box of candidates(label)) {
    const over = shafts.filter((p) => p.x > box.left && p.x < box.right && p.y > box.top && p.y < box.bottom).length;
    const cost = crowding(box, taken, points, size) * 1000 + over + distance(centre(box), centre(label.box)) / height(box);
    if (cost < bestCost) {
      best = box;
      bestCost = cost;
    }
  }
  return best;
}

/** The places round the point a label names, at each gap in GAPS, in the directions AROUND. */
function candidates(label: Placing): ScreenBox[] {
  const b = label.box;
  const w = b.right - b.left;
  const h = height(b);
  // A label that names no point moves round its own place.
  const a = label.anchor ?? centre(b);
  const boxes: ScreenBox[] = [];
  GAPS.forEach((gap, i) => {
    for (const d of AROUND) {
      if (i === GAPS.length - 1 && d.x !== 0 && d.y !== 0) continue;
      const x = a.x + d.x * (w / 2 + gap * h) + ((d.slide ?? 0) * w) / 2;
      const y = a.y + d.y * (h / 2 + gap * h);
      boxes.push({ left: x - w / 2, right: x + w / 2, top: y - h / 2, bottom: y + h / 2 });
    }
  });
  return boxes;
}

/** How badly a place is crowded: 0 if it is wholly in the pane, over no other label or kept-out box, and covers no
 * tip or named point; else the overlapping area (in shares of its own) plus one for each point it covers or for
 * leaving the pane. */
function crowding(box: ScreenBox, taken: readonly ScreenBox[], points: readonly Point[], size: { width: number; height: number }): number {
  let cost = within(box, size) ? 0 : 1;
  const area = (box.right - box.left) * height(box);
  for (const other of taken) cost += overlap(box, other) / area;
  // The padding round the text is transparent but for the halo: a point may sit in its outer half.
  const inset = (LABEL_PAD_SHARE / 2) * height(box);
  for (const p of points) if (p.x > box.left + inset && p.x < box.right - inset && p.y > box.top + inset && p.y < box.bottom - inset) cost += 1;
  return cost;
}

function within(box: ScreenBox, size: { width: number; height: number }): boolean {
  return box.left >= -0.5 && box.top >= -0.5 && box.right <= size.width + 0.5 && box.bottom <= size.height + 0.5;
}

/** The area two boxes share. */
export function overlap(a: ScreenBox, b: ScreenBox): number {
  const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
  const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
  return w > 0 && h > 0 ? w * h : 0;
}

function centre(box: ScreenBox): Point {
  return { x: (box.left + box.right) / 2, y: (box.top + box.bottom) / 2 };
}

function height(box: ScreenBox): number {
  return box.bottom - box.top;
}

function distance(a: Point, b: Point): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}
