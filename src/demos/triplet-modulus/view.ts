// The 3D view of triplet-modulus: the product z₁z₂ as a point of the space with axes 1, i, j, drawn
// at the scale where |z₁||z₂| is 1, against the sphere of that radius, which the modulus law says the
// tip must reach. For triplets the tip misses it (the gap is drawn in teal). With the fourth unit the
// product has a k part, a fourth direction at right angles to the other three; it is drawn at right
// angles to the (1, i, j) part, and the hypotenuse then ends exactly on the sphere (Pythagoras).
import { cross, length3, normalize3, scale3, type Vec3 } from '../../math/index.ts';
import { Arrow, marker, Rod, setLabelAnchor, textLabel, unitSphere } from '../../stage/primitives/index.ts';
import { currentPalette } from '../../stage/palette.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { TripletModulusOutputs, TripletModulusParams } from './index.ts';

const CAMERA: Vec3 = [1.3, -4.0, 1.65];
/** The axes' length, each way: the sphere of radius 1 and the letters at the ends fit in the pane. */
const AXIS_LENGTH = 1.3;

/** The direction the k part is drawn in: across both the (1, i, j) part and the line of sight. */
export function kDirection(part: Vec3): Vec3 {
  const c = cross(part, normalize3(CAMERA));
  if (length3(c) > 1e-6 * Math.max(1, length3(part))) return normalize3(c);
  return [0, 0, 1];
}

export function createView({ track }: ViewTools): DemoView<TripletModulusParams, TripletModulusOutputs> {
  // The site's colours: i red and j green, as everywhere; the real axis 1 in the axis grey (as in hypersphere).
  const palette = currentPalette();
  const view = standardScene(track, { eye: CAMERA, axes: { letters: ['1', 'i', 'j'], colors: [palette.axis, palette.x, palette.y], length: AXIS_LENGTH }, fov: 34 });
  const { halo } = view;

  const sphere = unitSphere(track, palette.neutral, 1);
  const sphereLabel = textLabel(track, 'radius |z1| |z2|', palette.neutral, 0.15, halo);
  sphereLabel.position.set(0.8, -0.2, 0.78);
  // It names the sphere: the point of the sphere just behind it.
  setLabelAnchor(sphereLabel, ...normalize3([0.8, -0.2, 0.78]));
  sphere.add(sphereLabel);

  const product = new Arrow(track, palette.output, { label: 'z1 z2', labelHalo: halo });
  const part = new Arrow(track, palette.output, { label: '1, i, j part', labelHalo: halo });
  const gap = new Rod(track, palette.accent);
  const target = marker(track, palette.accent, 0.05);
  const kPart = new Arrow(track, palette.input, { radius: 0.02, label: 'k part', labelHalo: halo });
  const hypotenuse = new Rod(track, palette.input, { radius: 0.01, opacity: 0.7 });
  const onSphere = marker(track, palette.input, 0.05);
  const zeroLabel = textLabel(track, 'z1 z2 = 0', palette.text, 0.18, halo);
  setLabelAnchor(zeroLabel, 0, 0, 0);
  // The negative half of each axis, faint: the product often lands there.
  const tails = [0, 1, 2].map((i) => new Rod(track, palette.neutral, { radius: 0.006, opacity: 0.6 }).set([0, 0, 0], [i === 0 ? -AXIS_LENGTH : 0, i === 1 ? -AXIS_LENGTH : 0, i === 2 ? -AXIS_LENGTH : 0]));
  view.scene.add(...tails, sphere, gap, target, hypotenuse, product, part, kPart, onSphere, zeroLabel);

  return {
    panes: [view.pane('3D view of the product against the sphere of radius |z₁||z₂|')],
    update(p, o) {
      const radius = Math.sqrt(o.lhs);
      const k = radius > 0 ? 1 / radius : 1;
      const tip: Vec3 = scale3([o.product[0]!, o.product[1]!, o.product[2]!], k);
      const len = length3(tip);
      sphere.visible = radius > 0;
      zeroLabel.visible = !(o.rhs > 0);
      const quaternion = p.fourth;
      product.visible = !quaternion;
      part.visible = quaternion;
      (quaternion ? part : product).set([0, 0, 0], tip);
      // Triplets: from the tip to where the law wants it, on the sphere along the same direction.
      const showGap = !quaternion && radius > 0 && len > 1e-9 && !o.holds;
      gap.visible = showGap;
      target.visible = showGap;
      if (showGap) {
        const want = normalize3(tip);
        gap.set(tip, want);
        target.position.set(want[0], want[1], want[2]);
      }
      // Quaternions: the k part at right angles to the rest, closing the right triangle on the sphere.
      const kValue = quaternion ? (o.product[3] ?? 0) * k : 0;
      const showK = quaternion && Math.abs(kValue) > 1e-9;
      kPart.visible = showK;
      hypotenuse.visible = quaternion && radius > 0;
      onSphere.visible = quaternion && radius > 0;
      let end: Vec3 = tip;
      if (showK) {
        const d = scale3(kDirection(tip), Math.abs(kValue));
        end = [tip[0] + d[0], tip[1] + d[1], tip[2] + d[2]];
        kPart.set(tip, end);
      }
      if (quaternion && radius > 0) {
        hypotenuse.set([0, 0, 0], end);
        onSphere.position.set(end[0], end[1], end[2]);
      }
    },
  };
}
