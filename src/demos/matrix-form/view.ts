// The 3D view of matrix-form: the axes, the axis u, the vector v, and eq. 11's three terms drawn head
// to tail, t1 = v(2q0² − 1) from the origin, t2 = 2(q⃗·v)q⃗ from the tip of t1, t3 = ±2q0(q⃗×v) from
// the tip of t2, ending at the tip of w = Q v Q*, which is drawn from the origin as well.
import { add3, length3, normalize3, scale3, sub3, type Vec3 } from '../../math/index.ts';
import { currentScheme } from '../../stage/palette.ts';
import { Arrow, RotationAxis, setLabelAnchor, textLabel } from '../../stage/primitives/index.ts';
import { setZoom, standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { MatrixFormOutputs, MatrixFormParams } from './index.ts';

/** Colours of the three terms (each also has its label t₁, t₂, t₃), per colour scheme. */
export const TERM_COLOURS = {
  light: ['#0b7285', '#c2255c', '#8f5b00'],
  dark: ['#3bc9db', '#f783ac', '#ffd43b'],
} as const;

export function createView({ track }: ViewTools): DemoView<MatrixFormParams, MatrixFormOutputs> {
  const view = standardScene(track, { eye: [5.0, 3.3, 2.9], target: [0, 0, 0.15] });
  const { palette, halo } = view;
  const colours = TERM_COLOURS[currentScheme()];
  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo });
  const input = new Arrow(track, palette.input, { label: 'v', labelHalo: halo });
  const output = new Arrow(track, palette.output, { label: 'w', labelHalo: halo });
  // Thicker than v's arrow: t1 = v(2q0² − 1) lies along v and must show around it.
  const terms = colours.map((c) => new Arrow(track, c, { radius: 0.032, headLength: 0.13, headRadius: 0.085 }));
  const labels = colours.map((c, i) => textLabel(track, `t${'₁₂₃'[i]}`, c, 0.2, halo));
  view.scene.add(axis, input, output, ...terms, ...labels);

  return {
    panes: [view.pane('3D view of the three terms adding up to w')],
    update(p, o) {
      const u = o.unitAxis;
      axis.set(u, Math.max(1.5, length3(p.v) + 0.3));
      input.set([0, 0, 0], p.v);
      output.set([0, 0, 0], o.w);
      // Zoom out (without moving the camera, so that orbiting is not disturbed) when the path is long.
      const extent = Math.max(1.5, length3(p.v), length3(o.afterT1), length3(o.afterT2));
      setZoom(view.camera, Math.min(1, 1.5 / extent));
      const starts: Vec3[] = [[0, 0, 0], o.afterT1, o.afterT2];
      const ends: Vec3[] = [o.afterT1, o.afterT2, o.w];
      // Labels sit beside the middle of each term, pushed away from the middle of the whole path.
      const centre = scale3(add3(add3(o.afterT1, o.afterT2), o.w), 1 / 4);
      terms.forEach((arrow, i) => {
        arrow.set(starts[i]!, ends[i]!);
        const label = labels[i]!;
        label.visible = arrow.visible && length3(sub3(ends[i]!, starts[i]!)) > 0.05;
        const mid = scale3(add3(starts[i]!, ends[i]!), 0.5);
        const away = sub3(mid, centre);
        const push = length3(away) > 1e-6 ? scale3(normalize3(away), 0.2) : ([0, 0, 0.2] as Vec3);
        label.position.set(...add3(mid, push));
        setLabelAnchor(label, ...mid);
      });
    },
  };
}
