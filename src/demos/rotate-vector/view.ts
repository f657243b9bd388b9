// The 3D view of rotate-vector: the i, j, k axes, the rotation axis through the origin, v, the
// rotated w, the arc w's tip sweeps from v, and the disc of the plane of rotation.
import { dot3, scale3 } from '../../math/index.ts';
import { AngleArc, Arrow, RotationAxis, RotationPlaneDisc } from '../../stage/primitives/index.ts';
import { setZoom, standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { RotateVectorOutputs, RotateVectorParams } from './index.ts';

/** Closer than this, w and v cannot be told apart in the drawing. */
const NEAR = 0.05;
/** How high (along k) the picture shows an arrow's head whole, at zoom 1. */
const TOP = 1.45;

export function createView({ track }: ViewTools): DemoView<RotateVectorParams, RotateVectorOutputs> {
  const view = standardScene(track, { eye: [4.2, 2.8, 2.5], target: [0, 0, 0.15] });
  const { palette, halo } = view;
  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo });
  const disc = new RotationPlaneDisc(track, palette.output, 0.13);
  const arc = new AngleArc(track, palette.output);
  const input = new Arrow(track, palette.input, { label: 'v', labelHalo: halo });
  const output = new Arrow(track, palette.output, { label: 'w', labelHalo: halo });
  // When w lands on v (a whole turn, or v along the axis), a thinner w drawn inside v shows both, named by one label:
  // equal, or only as close as the drawing can show.
  const thin = { radius: 0.012, headLength: 0.12, headRadius: 0.04, labelHalo: halo };
  const onInput = { same: new Arrow(track, palette.output, { ...thin, label: 'w = v' }), near: new Arrow(track, palette.output, { ...thin, label: 'w ≈ v' }) };
  for (const arrow of [onInput.same, onInput.near]) {
    // Drawn over v, which it lies inside.
    arrow.material.depthTest = false;
    arrow.renderOrder = 5;
  }
  view.scene.add(disc, axis, arc, input, output, onInput.same, onInput.near);

  return {
    panes: [view.pane('3D view of the rotation')],
    update(p, o) {
      const u = o.unitAxis;
      const reach = Math.max(1.7, Math.hypot(...p.v) + 0.4);
      axis.set(u, reach);
      // An axis near k (or a v or w high up) would run out of the top of the pane: zoom out (without moving the
      // camera, so that orbiting is not disturbed) until the highest head is in.
      const high = Math.max(reach * Math.abs(u[2]), p.v[2], o.w[2]);
      setZoom(view.camera, Math.min(1, TOP / Math.max(TOP, high)));
      input.set([0, 0, 0], p.v);
      const apart = Math.hypot(o.w[0] - p.v[0], o.w[1] - p.v[1], o.w[2] - p.v[2]);
      // Equal up to rounding (a whole turn leaves w = v to 1e-16), or only near.
      const shown = apart < 1e-9 ? onInput.same : apart < NEAR ? onInput.near : output;
      for (const arrow of [output, onInput.same, onInput.near]) {
        arrow.set([0, 0, 0], o.w);
        arrow.visible &&= arrow === shown;
      }
      input.showLabel(shown === output);
      const along = dot3(p.v, u);
      const perp = Math.sqrt(Math.max(0, dot3(p.v, p.v) - along * along));
      disc.set(u, scale3(u, along), perp);
      const turn = ((p.operator === 'qvq*' ? 1 : -1) * o.turn * Math.PI) / 180;
      arc.set(u, p.v, turn);
    },
  };
}
