// The view of conjugate-norm-inverse: the plane through 0 spanned by the real unit 1 (across) and the
// direction û of q's vector part (up). q = q₀ + |q⃗| û, q* = q₀ − |q⃗| û and q⁻¹ = q*/N²(q) all lie in
// it, as complex numbers do in theirs: the conjugate is the mirror image in the real axis, the
// inverse is the conjugate shrunk (or stretched) by 1/N², and q q⁻¹ lands on 1. Drawn flat, at the
// scale viewScale() (the longest of 1, N and 1/N is 1.25 long), with the unit circle.
import { Scene } from 'three';
import { currentPalette } from '../../stage/palette.ts';
import { Arrow, circle, flatAxes, marker, Polyline, setLabelAnchor, textLabel } from '../../stage/primitives/index.ts';
import { flatCamera } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { viewScale, type ConjugateNormInverseOutputs, type ConjugateNormInverseParams } from './index.ts';

export function createView({ track }: ViewTools): DemoView<ConjugateNormInverseParams, ConjugateNormInverseOutputs> {
  const palette = currentPalette();
  const halo = palette.background;
  const scene = new Scene();
  const camera = flatCamera(1.6, 1.6, { far: 20 });
  const planeAxes = flatAxes(track, palette.axis, 1.55, 1.5, { radius: 0.008, headLength: 0.07, headRadius: 0.026 });
  const realLabel = textLabel(track, 'real part', palette.axis, 0.16, halo);
  realLabel.position.set(1.25, -0.14, 0);
  setLabelAnchor(realLabel, 1.25, 0, 0);
  const upLabel = textLabel(track, 'along û', palette.axis, 0.16, halo);
  upLabel.position.set(0.34, 1.42, 0);
  setLabelAnchor(upLabel, 0, 1.42, 0);
  const unit = circle(track, palette.neutral, 1, [0, 0, 1], 0.9);
  const normCircle = circle(track, palette.input, 1, [0, 0, 1], 0.45);
  const unitLabel = textLabel(track, 'N = 1', palette.neutral, 0.15, halo);

  const mirror = new Polyline(track, palette.neutral, 2, { dash: { size: 0.05, gap: 0.04 } });

  const q = new Arrow(track, palette.input, { label: 'q', labelHalo: halo });
  const conj = new Arrow(track, palette.accent, { label: 'q*', labelHalo: halo });
  const inv = new Arrow(track, palette.output, { label: 'q⁻¹', labelHalo: halo });
  // When q⁻¹ and q* are drawn on top of each other, one arrow with one label says which they are:
  // equal (N(q) = 1 exactly), or only as close as the drawing can show.
  const invSame = new Arrow(track, palette.output, { label: 'q⁻¹ = q*', labelHalo: halo });
  const invNear = new Arrow(track, palette.output, { label: 'q⁻¹ ≈ q*', labelHalo: halo });
  const one = marker(track, palette.output, 0.05);
  const oneLabel = textLabel(track, 'q q⁻¹ = 1', palette.output, 0.17, halo);
  const zeroDot = marker(track, palette.input, 0.05);
  const zeroLabel = textLabel(track, 'q = 0: no inverse', palette.text, 0.2, halo);
  // Just above and to the right of the dot at 0, clear of both axes.
  zeroLabel.center.set(-0.04, -0.15);
  setLabelAnchor(zeroLabel, 0, 0, 0);
  scene.add(planeAxes, realLabel, upLabel, unit, unitLabel, normCircle, mirror, conj, q, inv, invSame, invNear, one, oneLabel, zeroDot, zeroLabel);

  return {
    panes: [{ name: 'main', label: 'The plane of 1 and q’s vector part, with q, q* and q⁻¹', scene, camera }],
    update(_p, o) {
      const k = viewScale(o.norm);
      const q0 = o.zero ? 0 : (o.conjugate[0] ?? 0);
      const v = o.vectorLength;
      unit.scale.setScalar(k);
      unitLabel.position.set(-0.72 * k, -0.72 * k - 0.09, 0.01);
      setLabelAnchor(unitLabel, -Math.SQRT1_2 * k, -Math.SQRT1_2 * k, 0.01);
      normCircle.visible = !o.zero && !o.isUnit;
      normCircle.scale.setScalar(Math.max(o.norm * k, 1e-6));
      q.visible = !o.zero;
      conj.visible = !o.zero && v > 0;
      q.set([0, 0, 0], [q0 * k, v * k, 0]);
      conj.set([0, 0, 0], [q0 * k, -v * k, 0]);
      mirror.set([q0 * k, v * k, -0.01], [q0 * k, -v * k, -0.01]);
      mirror.visible = !o.zero && v > 0;
      // q⁻¹ = q*/N²: its scalar part along 1, its vector part along −û.
      const invTip: [number, number, number] | null = o.inverse ? [o.inverse[0] * k, -Math.hypot(o.inverse[1], o.inverse[2], o.inverse[3]) * k, 0.01] : null;
      // Closer than a label's height (0.2): drawn as one arrow. Exactly equal only for N(q) = 1 exactly.
      const together = invTip !== null && Math.hypot(invTip[0] - q0 * k, invTip[1] + v * k) < 0.2;
      const shown = !invTip ? null : !together ? inv : o.unitExact ? invSame : invNear;
      for (const a of [inv, invSame, invNear]) {
        a.visible = a === shown;
        if (a === shown && invTip) a.set([0, 0, 0], invTip);
      }
      conj.visible = conj.visible && !together;
      one.visible = o.product !== null;
      oneLabel.visible = o.product !== null;
      one.position.set(k, 0, 0.02);
      oneLabel.position.set(k + 0.1, 0.17, 0.02);
      setLabelAnchor(oneLabel, k, 0, 0.02);
      zeroDot.visible = o.zero;
      zeroLabel.visible = o.zero;
    },
  };
}
