// The 3D view of hamilton-product: the vector parts p⃗ and q⃗, the parallelogram they span (its area
// is |p⃗×q⃗|), and the two cross products p⃗×q⃗ and q⃗×p⃗ = −p⃗×q⃗ standing on it in opposite directions.
// Drawn at the scale viewScale() (the longest arrow 1.4 long).
import { BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, MeshBasicMaterial } from 'three';
import { scale3 } from '../../math/index.ts';
import { Arrow, Polyline } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { viewScale, type HamiltonProductOutputs, type HamiltonProductParams } from './index.ts';

export function createView({ track }: ViewTools): DemoView<HamiltonProductParams, HamiltonProductOutputs> {
  const view = standardScene(track, { eye: [4.2, -1.6, 3.6], target: [0, 0, 0.1], axes: { length: 1.5 } });
  const { palette, halo } = view;
  const faceGeometry = track(new BufferGeometry());
  const facePositions = new Float32Array(6 * 3);
  faceGeometry.setAttribute('position', new BufferAttribute(facePositions, 3));
  const face = new Mesh(
    faceGeometry,
    track(new MeshBasicMaterial({ color: new Color(palette.input), transparent: true, opacity: 0.13, side: DoubleSide, depthWrite: false })),
  );
  const edges = new Polyline(track, palette.neutral, 3, { opacity: 0.8 });

  const p = new Arrow(track, palette.input, { label: 'p', labelHalo: halo });
  const q = new Arrow(track, palette.accent, { label: 'q', labelHalo: halo });
  const pxq = new Arrow(track, palette.output, { label: 'p×q', labelHalo: halo });
  const qxp = new Arrow(track, palette.neutral, { label: 'q×p', labelHalo: halo });
  view.scene.add(face, edges, p, q, pxq, qxp);

  return {
    panes: [view.pane('3D view of the vector parts and their cross products')],
    update(_params, o) {
      const k = viewScale(o);
      const a = scale3(o.pv, k);
      const b = scale3(o.qv, k);
      p.set([0, 0, 0], a);
      q.set([0, 0, 0], b);
      pxq.set([0, 0, 0], scale3(o.pxq, k));
      qxp.set([0, 0, 0], scale3(o.qxp, k));
      const ab = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
      facePositions.set([0, 0, 0, ...a, ...ab, 0, 0, 0, ...ab, ...b]);
      faceGeometry.getAttribute('position').needsUpdate = true;
      faceGeometry.computeBoundingSphere();
      edges.setPoints([...a, ...ab, ...b]);
      face.visible = !o.commute;
      edges.visible = !o.commute;
    },
  };
}
