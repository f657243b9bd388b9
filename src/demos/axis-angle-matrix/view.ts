// The 3D view of axis-angle-matrix: the i, j, k axes, the axis û through the origin, a faint F where
// it starts, the F turned by eq. 1 (its matrix applied as is), the path of the F's tip, the column of
// the chosen entry as the arrow R i, R j or R k, and, if asked, the F under the misprinted matrix.
import {
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  Group,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type Material,
  Vector3,
} from 'three';
import type { Vec3 } from '../../math/index.ts';
import { toMatrix4 } from '../../stage/adapter.ts';
import { AngleArc, Arrow, marker, RotationAxis, setLabelAnchor, textLabel, type Track } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { CELL_KEY, block3, type AxisAngleMatrixOutputs, type AxisAngleMatrixParams } from './index.ts';

/** The F, in the j–k plane: a stem up k and two bars along j (centre and size of each box). */
const F_BOXES: readonly { centre: Vec3; size: Vec3 }[] = [
  { centre: [0, 0.18, 0.5], size: [0.08, 0.16, 1] },
  { centre: [0, 0.45, 0.92], size: [0.08, 0.7, 0.16] },
  { centre: [0, 0.35, 0.51], size: [0.08, 0.5, 0.14] },
];
/** The marked tip of the F: just past the end of its top bar. */
export const F_TIP: Vec3 = [0, 0.86, 0.92];

/**
 * The twelve edges of a box, by its corners (bit i of a corner's number set: the high side in coordinate i), in the
 * order and direction three.js's EdgesGeometry gives them on a BoxGeometry, so that the lines are drawn as they were.
 */
const BOX_EDGES = [2, 6, 7, 3, 4, 0, 1, 5, 6, 4, 7, 6, 4, 5, 5, 7, 3, 1, 2, 3, 1, 0, 0, 2];

/**
 * The edges of a box, as pairs of ends: what EdgesGeometry finds on a BoxGeometry, without the 0.6 KB (gzipped) that
 * class adds to the views' code. Each end is rounded as the box's own corner is (half the size to single precision,
 * then moved by the centre), so that the edges lie exactly on the faces' borders and meet the depth test as before.
 */
function boxEdges(track: Track, centre: Vec3, size: Vec3): BufferGeometry {
  const corner = (bits: number): number[] => centre.map((c, i) => c + (bits & (1 << i) ? 1 : -1) * Math.fround(size[i]! / 2));
  const ends = new Float32Array(BOX_EDGES.flatMap(corner));
  return track(new BufferGeometry().setAttribute('position', new BufferAttribute(ends, 3)));
}

function letterF(track: Track, material: Material, edgeColor: string, edgeOpacity = 1): Group {
  const group = new Group();
  const edgeMaterial = track(new LineBasicMaterial({ color: new Color(edgeColor), transparent: edgeOpacity < 1, opacity: edgeOpacity }));
  for (const b of F_BOXES) {
    const geometry = track(new BoxGeometry(b.size[0], b.size[1], b.size[2]));
    geometry.translate(b.centre[0], b.centre[1], b.centre[2]);
    group.add(new Mesh(geometry, material));
    group.add(new LineSegments(boxEdges(track, b.centre, b.size), edgeMaterial));
  }
  group.matrixAutoUpdate = false;
  return group;
}

export function createView({ track, local }: ViewTools): DemoView<AxisAngleMatrixParams, AxisAngleMatrixOutputs> {
  // Lit as the F always was: the key light a little weaker than the aircraft views', and no fill light.
  const view = standardScene(track, { eye: [3.75, 2.5, 2.15], target: [0, 0.1, 0.3], axes: { length: 1.3 }, lights: { key: 1.8, fill: 0 } });
  const { palette, halo, scene } = view;
  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo });

  const ghost = letterF(
    track,
    track(new MeshBasicMaterial({ color: new Color(palette.neutral), transparent: true, opacity: 0.16, depthWrite: false })),
    palette.neutral,
    0.55,
  );
  ghost.matrix.identity();
  const turned = letterF(track, track(new MeshLambertMaterial({ color: new Color(palette.output) })), palette.text, 0.6);
  const tip = marker(track, palette.accent, 0.055);
  tip.position.set(F_TIP[0], F_TIP[1], F_TIP[2]);
  turned.add(tip);

  const printed = letterF(
    track,
    track(new MeshBasicMaterial({ color: new Color(palette.x), transparent: true, opacity: 0.25, depthWrite: false, depthTest: false })),
    palette.x,
    0.9,
  );
  // Drawn over the correct F, so that where the two differ the reader sees it.
  printed.traverse((o) => {
    o.renderOrder = 5;
    const m = (o as Mesh).material as Material | undefined;
    if (m && 'depthTest' in m) m.depthTest = false;
  });
  const printedLabel = textLabel(track, 'as printed', palette.x, 0.16, halo);
  const printedLabelAt = new Vector3();

  const arc = new AngleArc(track, palette.accent);
  const columns = (['i', 'j', 'k'] as const).map((u) => new Arrow(track, palette.input, { radius: 0.02, label: `R${u}`, labelHalo: halo }));
  scene.add(axis, ghost, printed, printedLabel, turned, arc, ...columns);

  const m4 = new Matrix4();
  return {
    panes: [view.pane('3D view of the turned letter F')],
    update(p, o) {
      const u = o.unitAxis;
      axis.set(u, 1.55);
      turned.matrix.copy(toMatrix4(block3(o.matrix), m4));
      turned.matrixWorldNeedsUpdate = true;
      printed.visible = p.printed;
      printedLabel.visible = p.printed;
      if (p.printed) {
        printed.matrix.copy(toMatrix4(block3(o.printed), m4));
        printed.matrixWorldNeedsUpdate = true;
        // The label sits beside the printed image of the F's top bar, outside the (possibly singular) group.
        printedLabel.position.copy(printedLabelAt.set(0, 0.45, 1.12).applyMatrix4(m4));
        setLabelAnchor(printedLabel, ...printedLabelAt.set(0, 0.45, 1).applyMatrix4(m4).toArray());
      }
      arc.set(u, F_TIP, (p.angle * Math.PI) / 180);
      const cell = local.get<number>(CELL_KEY) ?? 0;
      const col = cell % 4;
      const images = [o.imageI, o.imageJ, o.imageK];
      columns.forEach((arrow, j) => {
        arrow.set([0, 0, 0], images[j]!);
        arrow.visible = j === col && cell < 12;
      });
    },
  };
}
