// The 3D view of interpolation: the unit sphere, the paths the aircraft's nose traces from A to B
// under each method (a line, and dots at every 0.05 of t, so that bunched dots mean slow and spread
// dots fast), a marker of its own shape for each method at the current t, the long way round
// (dashed) when B's quaternion had to be negated and that way is longer, and the aircraft turned
// by the chosen method.
import { BoxGeometry, BufferGeometry, Color, InstancedMesh, Matrix4, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import { toQuaternion } from '../../stage/adapter.ts';
import { currentScheme } from '../../stage/palette.ts';
import { Aircraft, aircraftColours } from '../../stage/primitives/aircraft.ts';
import { marker, Polyline, Rod, setLabelAnchor, textLabel, unitSphere } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { METHODS, PATH_POINTS, noseOf, pathOf, type InterpolationOutputs, type InterpolationParams, type Method } from './index.ts';

const CRAFT_SIZE = 0.6;
/** Dots every 0.05 of t. */
const DOT_EVERY = (PATH_POINTS - 1) / 20;

export function createView({ track }: ViewTools): DemoView<InterpolationParams, InterpolationOutputs> {
  // A field of view of 32° (not 30°): the z axis's head and letter stay inside the pane.
  const view = standardScene(track, { eye: [4.2, -2.2, 2.25], fov: 32, axes: { letters: ['x', 'y', 'z'] }, lights: true });
  const { palette, halo, scene } = view;
  const colour: Record<Method, string> = { slerp: palette.output, nlerp: palette.accent, euler: palette.input };
  scene.add(unitSphere(track, palette.neutral));

  // The aircraft sits inside the sphere; a thin pointer carries its nose direction out to the sphere.
  const craft = new Aircraft(track, aircraftColours(currentScheme(), palette.neutral), { size: CRAFT_SIZE });
  craft.nose.visible = false;
  const pointer = new Rod(track, palette.axis, { radius: 0.007, opacity: 0.7 }).set([CRAFT_SIZE, 0, 0], [1, 0, 0]);
  craft.add(pointer);
  scene.add(craft);

  const markerGeometry: Record<Method, BufferGeometry> = {
    slerp: track(new SphereGeometry(0.065, 20, 12)),
    nlerp: track(new BoxGeometry(0.1, 0.1, 0.1)),
    // An octahedron: a sphere of 4 × 2 segments has its six vertices on the axes, as three.js's OctahedronGeometry
    // does, and spares the views' code that class (1 KB gzipped).
    euler: track(new SphereGeometry(0.085, 4, 2)),
  };
  const labelText: Record<Method, string> = { slerp: 'slerp', nlerp: 'nlerp', euler: 'Euler' };
  // Anchors put the labels to the right of, to the left of and above their markers.
  const labelCenter: Record<Method, [number, number]> = { slerp: [-0.12, 0.5], nlerp: [1.12, 0.5], euler: [0.5, -0.45] };
  const dotMatrix = new Matrix4();
  const parts = METHODS.map((m) => {
    const line = new Polyline(track, colour[m], PATH_POINTS, { opacity: 0.9 });
    // The instanced mesh is tracked too: its dispose() frees the per-instance matrices.
    const dots = track(new InstancedMesh(track(new SphereGeometry(0.02, 10, 6)), track(new MeshBasicMaterial({ color: new Color(colour[m]) })), 21));
    dots.frustumCulled = false;
    const mark = new Mesh(markerGeometry[m], track(new MeshBasicMaterial({ color: new Color(colour[m]), depthTest: false })));
    mark.renderOrder = 9;
    const label = textLabel(track, labelText[m], colour[m], 0.17, halo);
    label.center.set(...labelCenter[m]);
    scene.add(line, dots, mark, label);
    return { m, line, dots, mark, label };
  });

  const longLine = new Polyline(track, palette.neutral, PATH_POINTS, { dash: { size: 0.06, gap: 0.05 } });
  const longLabel = textLabel(track, 'long way', palette.neutral, 0.15, halo);
  scene.add(longLine, longLabel);

  const ends = (['A', 'B'] as const).map((name) => {
    const m = marker(track, palette.axis, 0.03);
    const l = textLabel(track, name, palette.axis, 0.18, halo);
    l.center.set(0.5, -0.35);
    scene.add(m, l);
    return { m, l };
  });

  return {
    panes: [view.pane('The unit sphere with the nose paths of the three methods')],
    update(p, o) {
      for (const part of parts) {
        const path = pathOf(o, part.m);
        part.line.setPoints(path);
        for (let k = 0; k <= 20; k++) {
          const i = Math.round(k * DOT_EVERY) * 3;
          dotMatrix.makeTranslation(path[i]!, path[i + 1]!, path[i + 2]!);
          part.dots.setMatrixAt(k, dotMatrix);
        }
        part.dots.instanceMatrix.needsUpdate = true;
        const nose = noseOf(o, part.m);
        part.mark.position.set(nose[0], nose[1], nose[2]);
        part.label.position.copy(part.mark.position).multiplyScalar(1.04);
        setLabelAnchor(part.label, ...nose);
        const chosen = p.method === part.m;
        part.mark.scale.setScalar(chosen ? 1.25 : 1);
      }
      const first = o.pathSlerp;
      const last = first.length - 3;
      ends[0]!.m.position.set(first[0]!, first[1]!, first[2]);
      ends[1]!.m.position.set(first[last]!, first[last + 1]!, first[last + 2]);
      for (const e of ends) {
        e.l.position.copy(e.m.position).multiplyScalar(1.08);
        setLabelAnchor(e.l, e.m.position.x, e.m.position.y, e.m.position.z);
      }
      longLine.setPoints(o.pathLong);
      longLabel.visible = longLine.visible;
      if (longLine.visible) {
        const mid = Math.floor(o.pathLong.length / 6) * 3;
        longLabel.position.set(o.pathLong[mid]! * 1.1, o.pathLong[mid + 1]! * 1.1, o.pathLong[mid + 2]! * 1.1);
        setLabelAnchor(longLabel, o.pathLong[mid]!, o.pathLong[mid + 1]!, o.pathLong[mid + 2]!);
      }
      toQuaternion(o.q, craft.quaternion);
    },
  };
}
