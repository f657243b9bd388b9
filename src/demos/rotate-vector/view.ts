// The 3D view of rotate-vector: the i, j, k axes, the rotation axis through the origin, v, the
// rotated w, the arc w's tip sweeps from v, and the disc of the plane of rotation.
import { dot3, scale3 } from '../../math/index.ts';
import { AngleArc, Arrow, RotationAxis, RotationPlaneDisc } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { RotateVectorOutputs, RotateVectorParams } from './index.ts';

export function createView({ track }: ViewTools): DemoView<RotateVectorParams, RotateVectorOutputs> {
  const view = standardScene(track, { eye: [4.2, 2.8, 2.5], target: [0, 0, 0.15] });
  const { palette, halo } = view;
  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo });
  const disc = new RotationPlaneDisc(track, palette.output, 0.13);
  const arc = new AngleArc(track, palette.output);
  const input = new Arrow(track, palette.input, { label: 'v', labelHalo: halo });
  const output = new Arrow(track, palette.output, { label: 'w', labelHalo: halo });
  view.scene.add(disc, axis, arc, input, output);

  return {
    panes: [view.pane('3D view of the rotation')],
    update(p, o) {
      const u = o.unitAxis;
      axis.set(u, Math.max(1.7, Math.hypot(...p.v) + 0.4));
      input.set([0, 0, 0], p.v);
      output.set([0, 0, 0], o.w);
      const along = dot3(p.v, u);
      const perp = Math.sqrt(Math.max(0, dot3(p.v, p.v) - along * along));
      disc.set(u, scale3(u, along), perp);
      const turn = ((p.operator === 'qvq*' ? 1 : -1) * o.turn * Math.PI) / 180;
      arc.set(u, p.v, turn);
    },
  };
}
