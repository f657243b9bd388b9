// The views of double-cover. Main pane (3D): the axis u, the object (two arrows p and s, turned by
// R(q)) over a faint copy of where it started, and a coil that records the path of p's tip, rising
// a little with each turn so that the second turn lies above the first. Two insets, flat dials:
//  - "object": a hand at the angle θ over a spiral that goes round twice from 0° to 720°;
//  - "q": the circle of q = cos(θ/2) + û sin(θ/2) in the plane of 1 and û, with q and −q on it:
//    the quaternion goes round once from 0° to 720°, and sits at −1 when the object is back at 360°.
import { Scene } from 'three';
import { add3, scale3, type Vec3 } from '../../math/index.ts';
import { Arrow, circle, flatAxes, marker, Rod, RotationAxis, setLabelAnchor, textLabel, Trail } from '../../stage/primitives/index.ts';
import { flatCamera, standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { DoubleCoverOutputs, DoubleCoverParams } from './index.ts';

/** Length of the object's pointer p, its side arrow s, and the radius and rise per turn of the coil. */
export const POINTER = 1.25;
export const SIDE = 0.6;
const COIL_RADIUS = 1.45;
const COIL_RISE = 0.24;
/** Radii of the object dial's spiral at 0° and at 720°. */
export const SPIRAL_FROM = 0.42;
export const SPIRAL_TO = 0.92;

export function createView({ track }: ViewTools): DemoView<DoubleCoverParams, DoubleCoverOutputs> {
  // ---- main: the object in 3D
  const view = standardScene(track, { eye: [4.9, 3.3, 2.9], target: [0, 0, 0.2] });
  const { palette, halo } = view;
  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo });
  // The faint copy is thinner than the object, so that when the object is back it lies inside it.
  const ghostP = new Arrow(track, palette.neutral, { radius: 0.02, headLength: 0.16, headRadius: 0.05, opacity: 0.4 });
  const ghostS = new Arrow(track, palette.neutral, { radius: 0.02, headLength: 0.13, headRadius: 0.05, opacity: 0.4 });
  const pointer = new Arrow(track, palette.output, { radius: 0.035, headLength: 0.2, label: 'p', labelHalo: halo });
  const side = new Arrow(track, palette.accent, { radius: 0.035, headLength: 0.16, label: 's', labelHalo: halo });
  const coil = new Trail(track, palette.output, 400);
  view.scene.add(axis, ghostP, ghostS, coil, pointer, side);

  // ---- inset: the object's angle θ on a dial
  const dialScene = new Scene();
  const dialCamera = flatCamera(1.55);
  const dialCircle = circle(track, palette.neutral, 1, [0, 0, 1], 0.6);
  const zeroTick = new Rod(track, palette.neutral).set([0.9, 0, 0], [1.12, 0, 0]);
  const zeroLabel = textLabel(track, '0°', palette.text, 0.22, halo);
  zeroLabel.position.set(1.2, -0.24, 0);
  setLabelAnchor(zeroLabel, 1.01, 0, 0);
  const spiral = new Trail(track, palette.output, 400);
  const hand = new Arrow(track, palette.output, { radius: 0.03, headLength: 0.16 });
  dialScene.add(dialCircle, zeroTick, zeroLabel, spiral, hand);

  // ---- inset: q and −q on their circle
  const qScene = new Scene();
  const qCamera = flatCamera(1.55);
  const qCircle = circle(track, palette.neutral, 1, [0, 0, 1], 0.6);
  // The real axis (q0) and the û axis; their names sit inside the circle, q's labels outside it.
  const planeAxes = flatAxes(track, palette.neutral, 1.3, 1.3, { radius: 0.01, headLength: 0.08, headRadius: 0.03 });
  const plusOne = textLabel(track, '1', palette.text, 0.22, halo);
  plusOne.position.set(0.84, -0.17, 0);
  setLabelAnchor(plusOne, 1, 0, 0);
  const minusOne = textLabel(track, '−1', palette.text, 0.22, halo);
  minusOne.position.set(-0.8, -0.17, 0);
  setLabelAnchor(minusOne, -1, 0, 0);
  const uName = textLabel(track, 'û', palette.text, 0.24, halo);
  uName.position.set(0.16, 0.8, 0);
  setLabelAnchor(uName, 0, 0.8, 0);
  const qArc = new Trail(track, palette.output, 400);
  const usedMarker = marker(track, palette.output, 0.085);
  const otherMarker = marker(track, palette.neutral, 0.07);
  const labelQ = { output: textLabel(track, 'q', palette.output, 0.24, halo), neutral: textLabel(track, 'q', palette.neutral, 0.24, halo) };
  const labelMinus = { output: textLabel(track, '−q', palette.output, 0.24, halo), neutral: textLabel(track, '−q', palette.neutral, 0.24, halo) };
  qScene.add(qCircle, planeAxes, plusOne, minusOne, uName, qArc, otherMarker, usedMarker, labelQ.output, labelQ.neutral, labelMinus.output, labelMinus.neutral);

  return {
    panes: [
      view.pane('3D view of the turning object (faint: where it started)'),
      { name: 'dial', label: 'The object: θ', scene: dialScene, camera: dialCamera, size: 'inset' },
      { name: 'q', label: 'q = cos(θ/2) + û sin(θ/2)', scene: qScene, camera: qCamera, size: 'inset' },
    ],
    update(p, o) {
      const u = o.unitAxis;
      axis.set(u, 1.55);
      ghostP.set([0, 0, 0], scale3(o.start, POINTER));
      ghostS.set([0, 0, 0], scale3(o.side, SIDE));
      pointer.set([0, 0, 0], scale3(o.w, POINTER));
      side.set([0, 0, 0], scale3(o.flag, SIDE));

      // The coil and the spiral: one point every 2° from 0 to θ.
      const coilPoints: Vec3[] = [];
      const spiralPoints: Vec3[] = [];
      for (let t = 0; ; t = Math.min(p.angle, t + 2)) {
        const r = (t * Math.PI) / 180;
        const c = Math.cos(r);
        const s = Math.sin(r);
        coilPoints.push(add3(add3(scale3(o.start, COIL_RADIUS * c), scale3(o.side, COIL_RADIUS * s)), scale3(u, (COIL_RISE * t) / 360)));
        const rr = SPIRAL_FROM + ((SPIRAL_TO - SPIRAL_FROM) * t) / 720;
        spiralPoints.push([rr * c, rr * s, 0]);
        if (t >= p.angle) break;
      }
      coil.setPoints(coilPoints);
      spiral.setPoints(spiralPoints, false);
      const th = (p.angle * Math.PI) / 180;
      hand.set([0, 0, 0], [0.98 * Math.cos(th), 0.98 * Math.sin(th), 0]);

      // q on its circle: (q0, q⃗·û) = (cos(θ/2), sin(θ/2)) for q, the opposite point for −q.
      const sign = p.negate ? -1 : 1;
      const half = th / 2;
      const usedAt: Vec3 = [sign * Math.cos(half), sign * Math.sin(half), 0];
      const otherAt: Vec3 = [-usedAt[0], -usedAt[1], 0];
      usedMarker.position.set(...usedAt);
      otherMarker.position.set(...otherAt);
      const arcPoints: Vec3[] = [];
      const start = p.negate ? Math.PI : 0;
      for (let t = 0; ; t = Math.min(half, t + Math.PI / 180)) {
        arcPoints.push([Math.cos(start + t), Math.sin(start + t), 0]);
        if (t >= half) break;
      }
      qArc.setPoints(arcPoints, false);
      const usedLabel = p.negate ? labelMinus.output : labelQ.output;
      const otherLabel = p.negate ? labelQ.neutral : labelMinus.neutral;
      for (const l of [labelQ.output, labelQ.neutral, labelMinus.output, labelMinus.neutral]) l.visible = l === usedLabel || l === otherLabel;
      usedLabel.position.set(usedAt[0] * 1.27, usedAt[1] * 1.27, 0);
      otherLabel.position.set(otherAt[0] * 1.27, otherAt[1] * 1.27, 0);
      setLabelAnchor(usedLabel, ...usedAt);
      setLabelAnchor(otherLabel, ...otherAt);
    },
  };
}
