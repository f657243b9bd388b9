// The 3D view of ijk-table: the i, j, k axes; the left factor (purple, "left") and the right factor
// (teal, "right") as arrows; their product (orange) with its equation; the right-hand curl from the
// left factor to the right one about the product; and the cycle i → j → k → i through the axis tips.
import { Color, Mesh, MeshBasicMaterial, Quaternion, Sprite, Vector3 } from 'three';
import type { Vec3 } from '../../math/index.ts';
import { AngleArc, Arrow, coneGeometry, marker, setLabelAnchor, textLabel, type Track } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { productName, UNITS, unitProduct, unitText, type IjkTableOutputs, type IjkTableParams } from './index.ts';

const FACTOR_LENGTH = 0.85;
const CURL_RADIUS = 0.5;
const UP = new Vector3(0, 1, 0);

function basis(n: number, length = 1): Vec3 {
  return [n === 1 ? length : 0, n === 2 ? length : 0, n === 3 ? length : 0];
}

/** A small cone pointing along `dir` with its tip at `at`. */
function head(track: Track, color: string, size = 0.07): Mesh {
  const g = coneGeometry(track, size * 0.55, size * 1.6, 20);
  g.translate(0, -size * 0.8, 0);
  return new Mesh(g, track(new MeshBasicMaterial({ color: new Color(color) })));
}
function pointHead(mesh: Mesh, at: Vector3, dir: Vector3): void {
  mesh.position.copy(at);
  mesh.quaternion.copy(new Quaternion().setFromUnitVectors(UP, dir.clone().normalize()));
}

export function createView({ track }: ViewTools): DemoView<IjkTableParams, IjkTableOutputs> {
  const view = standardScene(track, { eye: [4.5, 3.3, 3.0], target: [0.1, 0.1, 0.3], axes: { length: 1.42 } });
  const { palette, halo, scene } = view;

  // The cycle i → j → k → i: the circle through the three tips, three heads along it.
  const n = new Vector3(1, 1, 1).normalize();
  const centre = new Vector3(1, 1, 1).multiplyScalar(1 / 3);
  const ring = new AngleArc(track, palette.neutral);
  ring.set([1, 1, 1], [1, 0, 0], Math.PI * 2);
  scene.add(ring);
  for (const deg of [60, 180, 300]) {
    const r = new Vector3(1, 0, 0).sub(centre).applyAxisAngle(n, (deg * Math.PI) / 180);
    const cone = head(track, palette.neutral, 0.06);
    pointHead(cone, centre.clone().add(r), new Vector3().crossVectors(n, r));
    scene.add(cone);
  }

  const left = new Arrow(track, palette.input, { radius: 0.03 });
  const right = new Arrow(track, palette.accent, { radius: 0.022 });
  const leftLabel = textLabel(track, 'left', palette.input, 0.17, halo);
  const rightLabel = textLabel(track, 'right', palette.accent, 0.17, halo);
  const product = new Arrow(track, palette.output, { radius: 0.026 });
  const curl = new AngleArc(track, palette.output);
  const curlHead = head(track, palette.output, 0.07);
  const origin = marker(track, palette.output, 0.05);
  // One label per cell of the table ("ij = k"), shown one at a time.
  const labels = new Map<string, Sprite>();
  UNITS.forEach((_, a) =>
    UNITS.forEach((__, b) => {
      const { sign, unit } = unitProduct(a, b);
      const s = textLabel(track, `${productName(a, b)} = ${unitText(sign, unit)}`, palette.output, 0.19, halo);
      labels.set(`${a}${b}`, s);
      scene.add(s);
    }),
  );
  scene.add(left, right, leftLabel, rightLabel, product, curl, curlHead, origin);

  return {
    panes: [view.pane('3D view of the product on the i, j, k axes')],
    update(p, o) {
      const a = UNITS.indexOf(p.row);
      const b = UNITS.indexOf(p.col);
      left.visible = a > 0;
      leftLabel.visible = a > 0;
      if (a > 0) {
        left.set([0, 0, 0], basis(a, FACTOR_LENGTH));
        leftLabel.position.set(...basis(a, FACTOR_LENGTH + 0.12));
        setLabelAnchor(leftLabel, ...basis(a, FACTOR_LENGTH));
      }
      right.visible = b > 0;
      rightLabel.visible = b > 0;
      if (b > 0) {
        right.set([0, 0, 0], basis(b, FACTOR_LENGTH));
        rightLabel.position.set(...basis(b, FACTOR_LENGTH + 0.12));
        setLabelAnchor(rightLabel, ...basis(b, FACTOR_LENGTH));
      }
      const isVector = o.unit > 0;
      product.visible = isVector;
      origin.visible = !isVector;
      if (isVector) product.set([0, 0, 0], o.vector);
      for (const [key, s] of labels) s.visible = key === `${a}${b}`;
      const label = labels.get(`${a}${b}`)!;
      if (isVector) {
        label.position.set(o.vector[0] * 1.14 + 0.05, o.vector[1] * 1.14 + 0.05, o.vector[2] * 1.14 + (o.vector[2] < 0 ? -0.1 : 0.12));
        label.center.set(0.5, 0.5);
        setLabelAnchor(label, ...o.vector);
      } else {
        // A real product has no arrow: its equation sits just above and to the right of the dot at the origin,
        // between the axes k (up) and j (right and down), whichever factors are drawn.
        label.position.set(0, 0, 0);
        label.center.set(-0.08, -0.3);
        setLabelAnchor(label, 0, 0, 0);
      }
      // The curl: from the left factor to the right one, a quarter turn about the product.
      const mixed = o.cycle === 'forward' || o.cycle === 'backward';
      curl.visible = mixed;
      curlHead.visible = mixed;
      if (mixed) {
        curl.set(o.vector, basis(a, CURL_RADIUS), Math.PI / 2);
        pointHead(curlHead, new Vector3(...basis(b, CURL_RADIUS)), new Vector3(...basis(a, -1)));
      }
    },
  };
}
