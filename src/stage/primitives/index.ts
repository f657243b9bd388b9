// Reusable visual pieces of the 3D views: a labelled arrow, lettered axes, the unit sphere, an angle
// arc, the rotation-plane disc, a fading trail, a point marker and text labels. Each piece creates
// its resources through `track`, so the demo's tracker disposes them on unmount. Arrows and markers
// are unlit (flat colours), which keeps them crisp and lets tests read their exact colour.
import {
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DoubleSide,
  Group,
  Line,
  LineBasicMaterial,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  RingGeometry,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  Vector3,
  Vector4,
} from 'three';
import type { Camera, WebGLRenderer } from 'three';
import type { Vec3 } from '../../math/index.ts';

export type Track = <T>(resource: T) => T;

const UP = new Vector3(0, 1, 0);
const tmpA = new Vector3();
const tmpB = new Vector3();
const tmpQ = new Quaternion();

/** The least font size, in CSS pixels, a label is drawn at: in a phone's small views a world-sized label would shrink
 * below reading size, so it grows to this instead (views large enough draw it at its world size). */
export const MIN_LABEL_CSS_PX = 14;
const LABEL_FONT_PX = 64;
const LABEL_PAD_PX = 24;
const labelViewport = new Vector4();
const labelAt = new Vector3();
const anchorAt = new Vector3();
const labelAnchors = new WeakMap<Sprite, Vector3>();

/** Says which point (in the label's parent's space) a label names: a label that grows to stay readable moves away
 * from that point so that the gap between its edge and the point stays, and it does not cover what it names. */
export function setLabelAnchor(label: Sprite, x: number, y: number, z: number): void {
  const anchor = labelAnchors.get(label);
  if (anchor) anchor.set(x, y, z);
  else labelAnchors.set(label, new Vector3(x, y, z));
}

/** Before each draw: the label at its world height, or larger where its font would be under MIN_LABEL_CSS_PX (and
 * moved away from its anchor, if it has one, by half its growth); then, if it is partly out of the view, or out of
 * it while what it names is in it, moved in until all of it shows. Changes only the label's scale and this draw's
 * matrix. Each label made by textLabel runs it from onBeforeRender; exported for its unit test. */
export function keepReadable(sprite: Sprite, renderer: WebGLRenderer, camera: Camera, baseX: number, baseY: number): void {
  const m = sprite.matrixWorld.elements;
  const boostNow = sprite.scale.y / baseY;
  const worldHeight = Math.hypot(m[4] as number, m[5] as number, m[6] as number) / boostNow;
  labelAt.setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const p = camera.projectionMatrix.elements;
  const w = (p[11] as number) * labelAt.z + (p[15] as number);
  if (!(w > 0) || !(worldHeight > 0)) return;
  renderer.getCurrentViewport(labelViewport);
  const devicePx = (worldHeight * (p[5] as number) * labelViewport.w) / (2 * w);
  const minPx = ((MIN_LABEL_CSS_PX * (LABEL_FONT_PX + LABEL_PAD_PX)) / LABEL_FONT_PX) * renderer.getPixelRatio();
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
  const w = (p[11] as number) * c.z + (p[15] as number);
  if (!(w > 0)) return;
  // Sprites face the camera: in view space the label is a rectangle of its world width and height, placed by its
  // `center` (the point of the rectangle at its position; 0.5, 0.5 unless a view says otherwise).
  const width = Math.hypot(m[0] as number, m[1] as number, m[2] as number);
  const height = Math.hypot(m[4] as number, m[5] as number, m[6] as number);
  const midX = c.x + (0.5 - sprite.center.x) * width;
  const midY = c.y + (0.5 - sprite.center.y) * height;
  const halfX = ((p[0] as number) * width) / 2 / w;
  const halfY = ((p[5] as number) * height) / 2 / w;
  let ndcX = ((p[0] as number) * midX + (p[8] as number) * c.z + (p[12] as number)) / w;
  let ndcY = ((p[5] as number) * midY + (p[9] as number) * c.z + (p[13] as number)) / w;
  // A margin round the point a label names, so that its halo clears an arrowhead there: a fifth of its height.
  const marginY = 0.2 * halfY;
  const marginX = (marginY * (p[0] as number)) / (p[5] as number);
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
  c.x += (sx * w) / (p[0] as number);
  c.y += (sy * w) / (p[5] as number);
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

/** A text label that always faces the camera; `height` is its height in world units (at least MIN_LABEL_CSS_PX on
 * screen). */
export function textLabel(track: Track, text: string, color: string, height = 0.18, halo = 'rgba(255,255,255,0.85)'): Sprite {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const fontPx = LABEL_FONT_PX;
  const font = `italic 600 ${fontPx}px "Times New Roman", "STIX Two Text", Georgia, serif`;
  let width = fontPx;
  if (ctx) {
    ctx.font = font;
    width = Math.ceil(ctx.measureText(text).width) + LABEL_PAD_PX;
  }
  canvas.width = Math.max(width, 32);
  canvas.height = fontPx + LABEL_PAD_PX;
  if (ctx) {
    ctx.font = font;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.lineJoin = 'round';
    ctx.lineWidth = 12;
    ctx.strokeStyle = halo;
    ctx.strokeText(text, canvas.width / 2, canvas.height / 2);
    ctx.fillStyle = color;
    ctx.fillText(text, canvas.width / 2, canvas.height / 2);
  }
  const texture = track(new CanvasTexture(canvas));
  texture.colorSpace = SRGBColorSpace;
  const material = track(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  const sprite = new Sprite(material);
  sprite.renderOrder = 10;
  const baseX = (height * canvas.width) / canvas.height;
  sprite.scale.set(baseX, height, 1);
  sprite.onBeforeRender = (renderer, _scene, camera) => keepReadable(sprite, renderer, camera, baseX, height);
  return sprite;
}

export interface ArrowOptions {
  radius?: number;
  headLength?: number;
  headRadius?: number;
  label?: string;
  labelHalo?: string;
  opacity?: number;
}

/** An arrow from `from` to `to` (a cylinder shaft and a cone head), with an optional letter at its tip. */
export class Arrow extends Group {
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private readonly label: Sprite | null;
  readonly material: MeshBasicMaterial;
  private readonly headLength: number;

  constructor(track: Track, color: string, options: ArrowOptions = {}) {
    super();
    const radius = options.radius ?? 0.025;
    this.headLength = options.headLength ?? 0.16;
    const headRadius = options.headRadius ?? radius * 2.8;
    const opacity = options.opacity ?? 1;
    this.material = track(
      new MeshBasicMaterial({ color: new Color(color), transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }),
    );
    const shaftGeometry = track(new CylinderGeometry(radius, radius, 1, 16, 1));
    shaftGeometry.translate(0, 0.5, 0);
    const headGeometry = track(new ConeGeometry(headRadius, this.headLength, 24, 1));
    headGeometry.translate(0, -this.headLength / 2, 0);
    this.shaft = new Mesh(shaftGeometry, this.material);
    this.head = new Mesh(headGeometry, this.material);
    this.add(this.shaft, this.head);
    this.label = options.label ? textLabel(track, options.label, color, 0.2, options.labelHalo) : null;
    if (this.label) this.add(this.label);
  }

  /** Points the arrow from `from` to `to`; a zero-length arrow is hidden. */
  set(from: Vec3, to: Vec3): this {
    const start = tmpA.set(from[0], from[1], from[2]);
    const dir = tmpB.set(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
    const length = dir.length();
    this.visible = length > 1e-9;
    if (!this.visible) return this;
    dir.divideScalar(length);
    const headLength = Math.min(this.headLength, length * 0.5);
    tmpQ.setFromUnitVectors(UP, dir);
    this.position.copy(start);
    this.quaternion.copy(tmpQ);
    this.shaft.scale.set(1, Math.max(length - headLength, 1e-6), 1);
    this.head.position.set(0, length, 0);
    this.head.scale.set(1, headLength / this.headLength, 1);
    if (this.label) {
      this.label.position.set(0, length + 0.16, 0);
      setLabelAnchor(this.label, 0, length, 0);
    }
    return this;
  }
}

/** Three axes through the origin, each a thin arrow with its letter (x, y, z or i, j, k). */
export function axes(
  track: Track,
  colors: readonly [string, string, string],
  letters: readonly [string, string, string] = ['x', 'y', 'z'],
  length = 1.35,
  halo?: string,
): Group {
  const group = new Group();
  const ends: Vec3[] = [
    [length, 0, 0],
    [0, length, 0],
    [0, 0, length],
  ];
  ends.forEach((end, i) => {
    const arrow = new Arrow(track, colors[i]!, { radius: 0.008, headLength: 0.08, headRadius: 0.028, label: letters[i]!, labelHalo: halo });
    arrow.set([0, 0, 0], end);
    group.add(arrow);
  });
  return group;
}

/** A circle as a line loop, of radius r, centred at the origin, in the plane with the given normal. */
export function circle(track: Track, color: string, radius = 1, normal: Vec3 = [0, 0, 1], opacity = 1, segments = 96): Line {
  const positions = new Float32Array((segments + 1) * 3);
  for (let i = 0; i <= segments; i++) {
    const t = (i / segments) * Math.PI * 2;
    positions.set([Math.cos(t) * radius, Math.sin(t) * radius, 0], i * 3);
  }
  const geometry = track(new BufferGeometry());
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  const material = track(new LineBasicMaterial({ color: new Color(color), transparent: opacity < 1, opacity }));
  const line = new Line(geometry, material);
  line.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), new Vector3(normal[0], normal[1], normal[2]).normalize());
  return line;
}

/** The unit sphere: a faint surface with its equator and two meridians. */
export function unitSphere(track: Track, color: string, radius = 1): Group {
  const group = new Group();
  const surface = new Mesh(
    track(new SphereGeometry(radius, 48, 24)),
    track(new MeshBasicMaterial({ color: new Color(color), transparent: true, opacity: 0.07, depthWrite: false })),
  );
  group.add(surface);
  group.add(circle(track, color, radius, [0, 0, 1], 0.45));
  group.add(circle(track, color, radius, [1, 0, 0], 0.3));
  group.add(circle(track, color, radius, [0, 1, 0], 0.3));
  return group;
}

/** A small sphere marking a point. */
export function marker(track: Track, color: string, radius = 0.045): Mesh {
  return new Mesh(track(new SphereGeometry(radius, 20, 12)), track(new MeshBasicMaterial({ color: new Color(color) })));
}

/**
 * An arc of `angle` radians about `axis` through the origin, starting at the tip of `from`'s
 * component perpendicular to the axis and offset along the axis like the tip (the path a rotated
 * vector's tip sweeps). Rebuilt in place.
 */
export class AngleArc extends Line {
  private readonly positions: Float32Array;
  private readonly segments: number;

  constructor(track: Track, color: string, segments = 128) {
    const positions = new Float32Array((segments + 1) * 3);
    const geometry = track(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    super(geometry, track(new LineBasicMaterial({ color: new Color(color) })));
    this.positions = positions;
    this.segments = segments;
  }

  set(axis: Vec3, from: Vec3, angle: number): this {
    const u = tmpA.set(axis[0], axis[1], axis[2]).normalize();
    const v = tmpB.set(from[0], from[1], from[2]);
    const along = u.clone().multiplyScalar(v.dot(u));
    const perp = v.clone().sub(along);
    const radius = perp.length();
    this.visible = radius > 1e-6 && Math.abs(angle) > 1e-9;
    if (!this.visible) return this;
    const e1 = perp.clone().divideScalar(radius);
    const e2 = new Vector3().crossVectors(u, e1);
    for (let i = 0; i <= this.segments; i++) {
      const t = (i / this.segments) * angle;
      const c = Math.cos(t) * radius;
      const s = Math.sin(t) * radius;
      this.positions[i * 3] = along.x + e1.x * c + e2.x * s;
      this.positions[i * 3 + 1] = along.y + e1.y * c + e2.y * s;
      this.positions[i * 3 + 2] = along.z + e1.z * c + e2.z * s;
    }
    const attr = this.geometry.getAttribute('position') as BufferAttribute;
    attr.needsUpdate = true;
    this.geometry.computeBoundingSphere();
    return this;
  }
}

/** A translucent disc in the plane perpendicular to `normal`, centred on `center`: the plane of rotation. */
export class RotationPlaneDisc extends Mesh {
  constructor(track: Track, color: string, opacity = 0.12) {
    super(
      track(new RingGeometry(0, 1, 64, 1)),
      track(new MeshBasicMaterial({ color: new Color(color), transparent: true, opacity, side: DoubleSide, depthWrite: false })),
    );
  }

  set(normal: Vec3, center: Vec3, radius: number): this {
    this.visible = radius > 1e-6;
    this.position.set(center[0], center[1], center[2]);
    this.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), tmpA.set(normal[0], normal[1], normal[2]).normalize());
    this.scale.setScalar(Math.max(radius, 1e-6));
    return this;
  }
}

/** A polyline of the last `capacity` points, fading from old (transparent) to new (opaque). */
export class Trail extends Line {
  private readonly positions: Float32Array;
  private readonly colors: Float32Array;
  private readonly capacity: number;
  private pointCount = 0;

  constructor(track: Track, color: string, capacity = 256) {
    const positions = new Float32Array(capacity * 3);
    const colors = new Float32Array(capacity * 4);
    const geometry = track(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    geometry.setAttribute('color', new BufferAttribute(colors, 4));
    geometry.setDrawRange(0, 0);
    super(geometry, track(new LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false })));
    this.positions = positions;
    this.colors = colors;
    this.capacity = capacity;
    const c = new Color(color);
    for (let i = 0; i < capacity; i++) this.colors.set([c.r, c.g, c.b, 1], i * 4);
  }

  /** Replaces the trail with these points (oldest first); only the last `capacity` are kept. */
  setPoints(points: readonly Vec3[], fade = true): this {
    const pts = points.slice(-this.capacity);
    this.pointCount = pts.length;
    pts.forEach((p, i) => {
      this.positions.set(p, i * 3);
      this.colors[i * 4 + 3] = fade && pts.length > 1 ? 0.15 + (0.85 * i) / (pts.length - 1) : 1;
    });
    this.geometry.setDrawRange(0, this.pointCount);
    (this.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    (this.geometry.getAttribute('color') as BufferAttribute).needsUpdate = true;
    this.geometry.computeBoundingSphere();
    this.visible = this.pointCount > 1;
    return this;
  }
}
