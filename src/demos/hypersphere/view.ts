// The three panes of hypersphere, from low dimension to high:
//  "circle": the unit circle of the plane spanned by 1 and û, projected from −1 onto the line of û;
//  "sphere": a sphere projected from its bottom point −1 onto the plane through its equator (great
//            circles through ±1 become lines through the centre; the equator stays where it is);
//  "space":  the 3-sphere projected into space: 1 at the centre, the great circles through 1 and i,
//            j, k as the three axis lines, the half-turns on the unit sphere, and q and −q.
import { Color, DoubleSide, Mesh, MeshBasicMaterial, RingGeometry, Scene, type Sprite, Vector3 } from 'three';
import type { Vec3 } from '../../math/index.ts';
import { currentPalette, type Palette } from '../../stage/palette.ts';
import { Arrow, circle, marker, Polyline, Rod, setLabelAnchor, textLabel, unitSphere, type Track } from '../../stage/primitives/index.ts';
import { flatCamera, standardScene } from '../../stage/scene.ts';
import type { DemoView, Pane } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { HypersphereOutputs, HypersphereParams } from './index.ts';

/** Beyond this distance from the centre the main pane shows q as an arrow at the edge. */
export const EDGE = 2.2;
/** Beyond this the 1D and 2D insets stop drawing the projected point. */
const INSET_EDGE = 1.55;
const FAR = 8;
/** The dashes of the lines through −1. */
const DASH = { size: 0.08, gap: 0.06 };

const scaled = (u: Vec3, s: number): Vec3 => [u[0] * s, u[1] * s, u[2] * s];

interface PaneView {
  readonly pane: Pane;
  update(o: HypersphereOutputs): void;
}

/** A way to put labels into one scene: text in a colour naming a point, drawn beside it from its `center` (cx, cy). */
function labelsIn(track: Track, scene: Scene, halo: string, height: number) {
  return (text: string, colour: string, at: Vec3, cx = 0.5, cy = 0.5, h = height): Sprite => {
    const l = textLabel(track, text, colour, h, halo);
    l.position.set(at[0], at[1], at[2]);
    setLabelAnchor(l, ...at);
    l.center.set(cx, cy);
    scene.add(l);
    return l;
  };
}

/** Puts a label (drawn beside its position by its `center`) at the point it names. */
function nameAt(label: Sprite, point: { readonly x: number; readonly y: number; readonly z: number }): void {
  label.position.set(point.x, point.y, point.z);
  setLabelAnchor(label, point.x, point.y, point.z);
}

/** A label's place: the point, and which point of the label is at it (its center). */
type Placed = readonly [at: Vec3, cx: number, cy: number];

/** How an inset draws the plane of 1 and û: where the point with û-part `a` and real part `b` lies, and its sizes. */
interface InsetStyle {
  at(a: number, b: number): Vec3;
  /** The radii of the dots at ±1, of q and of p. */
  readonly dots: { readonly pole: number; readonly q: number; readonly p: number };
  /** Where the names of 1, −1 and û sit. */
  readonly names: { readonly one: Placed; readonly minusOne: Placed; readonly u: Placed };
  /** The height of q's and p's labels. */
  readonly labelHeight: number;
  /** The vertical anchor of p's label (it sits under p). */
  readonly pLabelCy: number;
  /** How far from the centre p is still drawn. */
  readonly edge: number;
  /** The ray from −1 runs to q or on to p, whichever is further, but no more than this across (p far out). */
  readonly rayReach: number;
  /** The words that name q instead of its letter when it is −1 and has no image (in the letter's place). */
  readonly noImage?: string;
}

/** What the circle and the sphere insets share: the points ±1 and the names of 1, −1 and û; q on the circle or the
 * sphere, p where the ray from −1 through q meets the line or the plane, and the ray (absent at q = −1, which has no
 * image). Gives the update. */
function projectedPoint(track: Track, scene: Scene, palette: Palette, label: ReturnType<typeof labelsIn>, style: InsetStyle) {
  const top = marker(track, palette.axis, style.dots.pole);
  top.position.set(...style.at(0, 1));
  const pole = marker(track, palette.axis, style.dots.pole);
  pole.position.set(...style.at(0, -1));
  scene.add(top, pole);
  const { one, minusOne, u } = style.names;
  label('1', palette.axis, ...one);
  const minusOneName = label('−1', palette.axis, ...minusOne);
  label('û', palette.output, ...u);
  const ray = new Polyline(track, palette.accent);
  const q = marker(track, palette.output, style.dots.q);
  const p = marker(track, palette.output, style.dots.p);
  const qLabel = label('q', palette.output, [0, 0, 0], -0.3, -0.1, style.labelHeight);
  const noImage = style.noImage ? label(style.noImage, palette.text, [0, 0, 0], -0.08, -0.1, style.labelHeight * 0.8) : null;
  const pLabel = label('p', palette.output, [0, 0, 0], 0.5, style.pLabelCy, style.labelHeight);
  // A half-turn has q on the line (or the plane) already: its image p is q itself, named once.
  const same = label('p = q', palette.output, [0, 0, 0], -0.3, -0.1, style.labelHeight);
  scene.add(ray, q, p);
  return (o: HypersphereOutputs): void => {
    const [su, cr] = o.circlePoint; // (û-part, real part) of q on its great circle
    const along = o.along; // tan(θ/4), null at −1
    q.position.set(...style.at(su, cr));
    nameAt(qLabel, q.position);
    nameAt(same, q.position);
    // At q = −1 the words (if any) name both q and −1.
    if (noImage) nameAt(noImage, q.position);
    const worded = noImage !== null && along === null;
    if (noImage) noImage.visible = worded;
    minusOneName.visible = !worded;
    const onLine = Math.abs(cr) < 1e-9;
    same.visible = onLine;
    qLabel.visible = !worded && !onLine;
    p.visible = along !== null && Math.abs(along) <= style.edge;
    pLabel.visible = p.visible && !onLine;
    if (along !== null) {
      p.position.set(...style.at(along, 0));
      nameAt(pLabel, p.position);
      const reach = Math.max(1 + cr, Math.min(1, style.rayReach / Math.max(Math.abs(along), 1e-9)));
      ray.set(style.at(0, -1), style.at(along * reach, -1 + reach));
    }
    ray.visible = along !== null;
  };
}

/** "circle": the unit circle of the plane of 1 and û, drawn in the x–y plane (û to the right, the real part up),
 * projected from −1 onto the line of û. */
function circleInset(track: Track, palette: Palette): PaneView {
  const scene = new Scene();
  scene.add(circle(track, palette.neutral, 1, [0, 0, 1], 0.9));
  scene.add(new Polyline(track, palette.output, 2, { opacity: 0.8 }).set([-FAR, 0, 0], [FAR, 0, 0]));
  scene.add(new Polyline(track, palette.neutral, 2, { dash: DASH, opacity: 0.6 }).set([0, -1.3, 0], [0, 1.3, 0]));
  const label = labelsIn(track, scene, palette.background, 0.2);
  const place = projectedPoint(track, scene, palette, label, {
    at: (a, b) => [a, b, 0],
    dots: { pole: 0.045, q: 0.055, p: 0.045 },
    names: { one: [[0.06, 1.04, 0], 0, 0], minusOne: [[-0.08, -1.04, 0], 1, 1], u: [[2.2, 0.04, 0], 1, 0] },
    labelHeight: 0.22,
    pLabelCy: 1.25,
    edge: INSET_EDGE,
    rayReach: 4,
    noImage: 'q = −1: no image',
  });
  return {
    // A caption short enough for one line in a phone's small inset.
    pane: { name: 'circle', label: '1D: circle → line', scene, camera: flatCamera(1.65, 1.45, { distance: 10, far: 50 }), size: 'inset' },
    update: place,
  };
}

/** "sphere": a sphere projected from its bottom point −1 onto the plane through its equator (great circles through
 * ±1 become lines through the centre; the equator stays where it is). The real axis is up (z), û across (x). */
function sphereInset(track: Track): PaneView {
  const view = standardScene(track, { eye: [2.6, -5.6, 2.5], target: [0, 0, 0.05], fov: 32, axes: false });
  const { palette, scene } = view;
  scene.add(unitSphere(track, palette.neutral));
  const plane = new Mesh(
    track(new RingGeometry(0, 2.2, 64, 1)),
    track(new MeshBasicMaterial({ color: new Color(palette.accent), transparent: true, opacity: 0.08, side: DoubleSide, depthWrite: false })),
  );
  scene.add(plane);
  scene.add(circle(track, palette.accent, 1, [0, 0, 1], 0.9));
  // Four great circles through ±1 (meridians) and the lines they project to.
  for (const az of [0, 45, 90, 135]) {
    const a = (az * Math.PI) / 180;
    scene.add(circle(track, palette.neutral, 1, [-Math.sin(a), Math.cos(a), 0], az === 0 ? 0.75 : 0.35));
    const line = new Polyline(track, az === 0 ? palette.output : palette.neutral, 2, { opacity: az === 0 ? 0.8 : 0.4 });
    scene.add(line.set([-2.2 * Math.cos(a), -2.2 * Math.sin(a), 0], [2.2 * Math.cos(a), 2.2 * Math.sin(a), 0]));
  }
  const update = projectedPoint(track, scene, palette, labelsIn(track, scene, view.halo, 0.24), {
    at: (a, b) => [a, 0, b],
    dots: { pole: 0.05, q: 0.06, p: 0.05 },
    names: { one: [[0, 0, 1.08], 0.5, 0], minusOne: [[0, 0, -1.08], 0.5, 1], u: [[2.25, 0, 0], 0, 0.5] },
    labelHeight: 0.24,
    pLabelCy: 1.2,
    edge: 2.2,
    rayReach: 3,
  });
  return { pane: view.pane('2D: sphere → plane', { name: 'sphere', size: 'inset' }), update };
}

/** The 3-sphere's fixed frame in space: the unit sphere (the half-turns), 1 at the centre, and the great circles
 * through 1 and i, j, k as the three axis lines, with ±i, ±j, ±k marked. */
function spaceFrame(track: Track, scene: Scene, palette: Palette, halo: string): void {
  const axisColours = [palette.x, palette.y, palette.z];
  const units: [string, Vec3][] = [
    ['i', [1, 0, 0]],
    ['j', [0, 1, 0]],
    ['k', [0, 0, 1]],
  ];
  scene.add(unitSphere(track, palette.neutral));
  units.forEach(([name, u], i) => {
    // The great circle through 1 and this unit passes through −1 too, so it projects to a whole line.
    scene.add(new Polyline(track, axisColours[i]!, 2, { opacity: 0.75 }).set(scaled(u, -FAR), scaled(u, FAR)));
    for (const s of [1, -1]) {
      const m = marker(track, axisColours[i]!, 0.04);
      m.position.set(u[0] * s, u[1] * s, u[2] * s);
      const l = textLabel(track, s > 0 ? name : `−${name}`, axisColours[i]!, 0.24, halo);
      nameAt(l, m.position);
      l.center.set(-0.2, -0.2);
      scene.add(m, l);
    }
  });
  const one = marker(track, palette.axis, 0.05);
  const oneLabel = textLabel(track, '1', palette.axis, 0.26, halo);
  oneLabel.center.set(1.3, 1.2);
  setLabelAnchor(oneLabel, 0, 0, 0);
  scene.add(one, oneLabel);
  // The unit sphere's name, short enough to sit beside it in a phone's small view: below it and to the right.
  const halfTurns = textLabel(track, 'the half-turns', palette.text, 0.18, halo);
  nameAt(halfTurns, new Vector3(0.55, -0.45, -0.7).normalize());
  halfTurns.center.set(-0.05, 1.05);
  scene.add(halfTurns);
}

/** "space": the 3-sphere projected into space, with q and −q, the way q has come along the line of û, and, when q
 * is too far out to draw (or at infinity, q = −1), arrows at the edge that say so. */
function spacePane(track: Track): PaneView {
  const view = standardScene(track, { eye: [6.0, 4.0, 3.3], fov: 34, far: 200, axes: false });
  const { palette, halo, scene } = view;
  spaceFrame(track, scene, palette, halo);
  const uLine = new Polyline(track, palette.output, 2, { dash: DASH, opacity: 0.9 });
  const legOut = new Rod(track, palette.output, { radius: 0.018 });
  const legBack = new Rod(track, palette.output, { radius: 0.018 });
  const qMark = marker(track, palette.output, 0.075);
  const qLabel = textLabel(track, 'q', palette.output, 0.3, halo);
  qLabel.center.set(-0.25, -0.15);
  const minusMark = marker(track, palette.neutral, 0.06);
  const minusLabel = textLabel(track, '−q', palette.neutral, 0.26, halo);
  minusLabel.center.set(-0.2, 1.1);
  const edgeArrow = new Arrow(track, palette.output, { radius: 0.03, headLength: 0.22, headRadius: 0.09 });
  const edgeFar = textLabel(track, 'q is far out', palette.output, 0.22, halo);
  const edgeInf = textLabel(track, 'q = −1: at infinity', palette.output, 0.22, halo);
  const edgeArrowBack = new Arrow(track, palette.output, { radius: 0.03, headLength: 0.22, headRadius: 0.09 });
  // The notes sit beside the edge arrow, not beyond it (beyond would leave the view).
  for (const l of [edgeFar, edgeInf]) l.center.set(-0.08, 0.5);
  scene.add(uLine, legOut, legBack, qMark, qLabel, minusMark, minusLabel, edgeArrow, edgeArrowBack, edgeFar, edgeInf);

  /** Shows a point (q or −q) at its image if that is near enough to draw, else hides it. */
  const show = (mark: Mesh, label: Sprite, image: Vec3 | null, distance: number | null): boolean => {
    const near = image !== null && (distance ?? 0) <= EDGE;
    mark.visible = label.visible = near;
    if (image && near) {
      mark.position.set(image[0], image[1], image[2]);
      nameAt(label, mark.position);
    }
    return near;
  };

  return {
    pane: view.pane('3D: the 3-sphere of unit quaternions projected into space', { name: 'space' }),
    update(o) {
      const u = o.unitAxis;
      const along = o.along;
      uLine.set(scaled(u, -FAR), scaled(u, FAR));
      const t = o.turns; // 0 … 2
      const image = o.image;
      const near = show(qMark, qLabel, image, o.distance);
      // The way q has come: out along +û; past 360° also in from the far side along −û.
      legOut.set([0, 0, 0], scaled(u, t < 1 ? Math.min(along ?? EDGE, EDGE) : EDGE));
      legBack.visible = t > 1 && along !== null;
      if (t > 1 && along !== null) legBack.set(scaled(u, -EDGE), scaled(u, Math.max(along, -EDGE)));
      const far = !near;
      edgeArrow.visible = far;
      edgeArrowBack.visible = image === null;
      edgeFar.visible = far && image !== null;
      edgeInf.visible = image === null;
      if (far) {
        const side = along === null || along > 0 ? 1 : -1;
        edgeArrow.set(scaled(u, side * (EDGE - 0.45)), scaled(u, side * EDGE));
        const at = side * (EDGE - 0.55);
        edgeFar.position.set(u[0] * at, u[1] * at, u[2] * at);
        edgeInf.position.copy(edgeFar.position);
        for (const l of [edgeFar, edgeInf]) setLabelAnchor(l, u[0] * at, u[1] * at, u[2] * at);
        if (image === null) edgeArrowBack.set(scaled(u, -(EDGE - 0.45)), scaled(u, -EDGE));
      }
      show(minusMark, minusLabel, o.minusImage, o.minusDistance);
    },
  };
}

export function createView({ track }: ViewTools): DemoView<HypersphereParams, HypersphereOutputs> {
  const panes = [circleInset(track, currentPalette()), sphereInset(track), spacePane(track)];
  return {
    panes: panes.map((v) => v.pane),
    update(_p, o) {
      for (const v of panes) v.update(o);
    },
  };
}
