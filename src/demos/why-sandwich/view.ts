// The 3D view of why-sandwich: the i, j, k axes, the vector v, the vector part q⃗ of Q, and the
// vector part of the chosen product: solid and named w when the product is a vector, faint and named
// "vector part" when its real part is not zero. A product that turns every v gets the arc of its turn,
// the turn as it is said (the reader's θ, which may exceed 180°, or −θ for Q* v Q). A product that
// also stretches (a non-unit Q) shows the two parts apart: the arc of the turn alone, from v's tip to
// the tip of v turned (N v, marked by a dot in v's colour), then a dashed line along that vector from
// there to w = s N v, the stretch (or shrink) by the factor s.
import { length3, scale3 } from '../../math/index.ts';
import { AngleArc, Arrow, marker, Polyline } from '../../stage/primitives/index.ts';
import { setZoom, standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { WhySandwichOutputs, WhySandwichParams } from './index.ts';

export function createView({ track }: ViewTools): DemoView<WhySandwichParams, WhySandwichOutputs> {
  const view = standardScene(track, { eye: [4.3, 2.9, 2.6], target: [0, 0, 0.2] });
  const { palette, halo } = view;
  const qArrow = new Arrow(track, palette.axis, { radius: 0.014, headLength: 0.12, headRadius: 0.04, label: 'q', labelHalo: halo });
  const input = new Arrow(track, palette.input, { label: 'v', labelHalo: halo });
  const w = new Arrow(track, palette.output, { label: 'w', labelHalo: halo });
  const partial = new Arrow(track, palette.output, { label: 'vector part', labelHalo: halo, opacity: 0.55 });
  const arc = new AngleArc(track, palette.output);
  const turnedTip = marker(track, palette.input);
  const stretch = new Polyline(track, palette.output, 2, { dash: { size: 0.06, gap: 0.04 } });
  view.scene.add(qArrow, arc, stretch, turnedTip, input, w, partial);

  return {
    panes: [view.pane('3D view of v, the vector part q of Q, and the product')],
    update(p, o) {
      const qv: [number, number, number] = [o.q[1], o.q[2], o.q[3]];
      qArrow.set([0, 0, 0], qv);
      input.set([0, 0, 0], p.v);
      const vec = o.vector ?? [0, 0, 0];
      w.visible = false;
      partial.visible = false;
      if (o.result !== null) {
        if (o.pure) w.set([0, 0, 0], vec);
        else partial.set([0, 0, 0], vec);
      }
      const turns = o.pure && o.alwaysPure && (o.effect === 'rotation' || o.effect === 'rotation-scale') && length3(p.v) > 0;
      if (turns) arc.set(o.effectAxis, p.v, (o.effectAngle * Math.PI) / 180);
      arc.visible = turns && arc.visible;
      const stretches = turns && o.effect === 'rotation-scale';
      turnedTip.visible = stretches;
      stretch.visible = stretches;
      if (stretches) {
        const t = o.effectTurned;
        turnedTip.position.set(t[0], t[1], t[2]);
        stretch.set(t, vec);
      }
      // Keep a very long q⃗ (a large free Q) from leaving the picture, and zoom out (without moving
      // the camera, so that orbiting is not disturbed) when v or the result is long.
      const len = length3(qv);
      if (len > 2.2) qArrow.set([0, 0, 0], scale3(qv, 2.2 / len));
      const extent = Math.max(1.5, length3(p.v), length3(vec), Math.min(len, 2.2));
      setZoom(view.camera, Math.min(1, 1.45 / extent));
    },
  };
}
