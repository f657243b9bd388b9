// The views of circle-simulation. One scene, drawn by five cameras:
//  - main, view = paper: orthographic, looking down −z with y up, as the paper's OpenGL window did;
//    no depth cue at all (the trail does not fade, there is no floor).
//  - main, view = 3d: perspective, orbitable, with depth cues on their own layer (a floor grid, the
//    point's drop line and shadow, the trail's shadow) and a fading trail.
//  - three small insets, as in an engineering drawing: front (down −z, the paper's view), side (from
//    +x) and top (from +y).
// The frame is the paper's: y up on the screen, z toward the viewer of the front view.
// The panes are fixed when the view is built, so the main pane keeps both cameras and its `camera`
// is a getter that returns the one the `view` parameter asks for (the stage reads it every frame).
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  type Object3D,
  OrthographicCamera,
  Quaternion,
  RingGeometry,
  Vector3,
} from 'three';
import { rotateVectors, type Vec3 } from '../../math/index.ts';
import { toVector3 } from '../../stage/adapter.ts';
import { circle, marker, Polyline, RotationAxis, setLabelAnchor, textLabel, Trail, type Track } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView, Pane } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import { pathPoints, type CircleSimulationOutputs, type CircleSimulationParams } from './index.ts';

/** Layers: what each camera sees. */
const LAYER = { common: 0, depthCues: 1, xAxis: 2, yAxis: 3, zAxis: 4, zTowardYou: 5 } as const;
const FLOOR = -1.35;
const SEGMENTS = 128;
const HALF_HEIGHT = 1.68;
/** The point the 3D camera looks at and orbits about. */
export const ORBIT_TARGET: Vec3 = [0, -0.22, 0];

/**
 * The floor grid, 3 wide in 6 squares at y = 0, in one colour, translucent: the lines three.js's GridHelper(3, 6)
 * draws, without the 0.3 KB (gzipped) that class adds to the views' code.
 */
function floorGrid(track: Track, colour: string): LineSegments {
  const ends: number[] = [];
  for (let i = 0; i <= 6; i++) {
    const k = -1.5 + i * 0.5;
    ends.push(-1.5, 0, k, 1.5, 0, k, k, 0, -1.5, k, 0, 1.5);
  }
  const geometry = track(new BufferGeometry().setAttribute('position', new BufferAttribute(new Float32Array(ends), 3)));
  return new LineSegments(geometry, track(new LineBasicMaterial({ color: new Color(colour), transparent: true, opacity: 0.45 })));
}

function onLayer(object: Object3D, layer: number): void {
  object.traverse((o) => o.layers.set(layer));
}

function ortho(position: Vec3, up: Vec3, aspect: number, layers: number[]): OrthographicCamera {
  const cam = new OrthographicCamera(-HALF_HEIGHT * aspect, HALF_HEIGHT * aspect, HALF_HEIGHT, -HALF_HEIGHT, 0.1, 40);
  cam.up.set(up[0], up[1], up[2]);
  cam.position.set(position[0], position[1], position[2]);
  cam.lookAt(0, 0, 0);
  cam.layers.disableAll();
  for (const l of layers) cam.layers.enable(l);
  return cam;
}

export function createView({ track }: ViewTools): DemoView<CircleSimulationParams, CircleSimulationOutputs> {
  // ---- the scene, its 3D camera, and the coordinate axes, each on its own layer so that a view along an axis
  // does not show it end-on
  const view = standardScene(track, { eye: [3.6, 2.3, 5.1], target: ORBIT_TARGET, fov: 34, up: [0, 1, 0], axes: { letters: ['x', 'y', 'z'], length: 1.3 } });
  const { palette, halo, scene } = view;
  const axisLayers = [LAYER.xAxis, LAYER.yAxis, LAYER.zAxis];
  view.axes?.children.forEach((arrow, i) => onLayer(arrow, axisLayers[i]!));

  // ---- cameras
  const paperCamera = ortho([0, 0, 10], [0, 1, 0], 4 / 3, [LAYER.common, LAYER.xAxis, LAYER.yAxis, LAYER.zTowardYou]);
  const perspCamera = view.camera;
  perspCamera.layers.enableAll();
  perspCamera.layers.disable(LAYER.zTowardYou);
  const frontCamera = ortho([0, 0, 10], [0, 1, 0], 1, [LAYER.common, LAYER.xAxis, LAYER.yAxis]);
  const sideCamera = ortho([10, 0, 0], [0, 1, 0], 1, [LAYER.common, LAYER.yAxis, LAYER.zAxis]);
  const topCamera = ortho([0, 10, 0], [0, 0, -1], 1, [LAYER.common, LAYER.xAxis, LAYER.zAxis]);

  // In the paper's view the z axis is seen end on, at the origin. Its note sits below and left of the unit circle,
  // where no circle of the simulation can pass (they all stay inside it).
  const towardYou = textLabel(track, 'z points at you', palette.z, 0.13, halo);
  towardYou.center.set(1, 1);
  towardYou.position.set(-0.55, -1, 0);
  setLabelAnchor(towardYou, -0.55, -1, 0);
  onLayer(towardYou, LAYER.zTowardYou);
  scene.add(towardYou);

  // ---- the circle before the turn, the circle after it, and the tracked point's full path
  const original = circle(track, palette.neutral, 1, [0, 0, 1], 0.55, SEGMENTS);
  const baseCircle = new Float32Array((SEGMENTS + 1) * 3);
  for (let i = 0; i <= SEGMENTS; i++) {
    const a = (i / SEGMENTS) * Math.PI * 2;
    baseCircle.set([Math.cos(a), Math.sin(a), 0], i * 3);
  }
  const turned = new Polyline(track, palette.input, SEGMENTS + 1);
  const orbit = circle(track, palette.accent, 1, [0, 0, 1], 0.3, SEGMENTS);

  const axis = new RotationAxis(track, palette.axis, { labelHalo: halo, tailOpacity: 0.45 });

  const trail = new Trail(track, palette.accent, 200);
  const start = marker(track, palette.neutral, 0.035);
  const point = marker(track, palette.output, 0.065);
  // Always in front, even of the transparent lines (which three.js draws after every opaque object).
  Object.assign(point.material as MeshBasicMaterial, { depthTest: false, transparent: true });
  point.renderOrder = 6;
  const pointLabel = textLabel(track, 'p', palette.output, 0.2, halo);
  scene.add(original, orbit, turned, axis, trail, start, point, pointLabel);

  // ---- depth cues (the 3D camera alone sees this layer)
  const grid = floorGrid(track, palette.neutral);
  grid.position.y = FLOOR;
  const drop = new Polyline(track, palette.output, 2, { opacity: 0.6 });
  const shadow = new Mesh(
    // A disc: a ring of inner radius 0 has the triangles of three.js's CircleGeometry (and one of zero area a
    // segment), and RingGeometry is in the views' code already.
    track(new RingGeometry(0, 0.075, 28, 1)),
    track(new MeshBasicMaterial({ color: new Color(palette.text), transparent: true, opacity: 0.4, depthWrite: false })),
  );
  shadow.rotation.x = -Math.PI / 2;
  const trailShadow = new Trail(track, palette.neutral, 200);
  const cues = [grid, drop, shadow, trailShadow];
  for (const c of cues) {
    onLayer(c, LAYER.depthCues);
    scene.add(c);
  }

  // ---- the main pane swaps its camera with the `view` parameter
  let mode: CircleSimulationParams['view'] = '3d';
  const main: Pane = {
    name: 'main',
    label: 'The simulation',
    scene,
    get camera() {
      return mode === 'paper' ? paperCamera : perspCamera;
    },
    orbitTarget: ORBIT_TARGET,
    // The paper's view is fixed, as in its figures; only the 3D view turns.
    orbitEnabled: () => mode === '3d',
  };
  const zUp = new Vector3(0, 0, 1);
  const tmp = new Vector3();

  return {
    panes: [
      main,
      { name: 'front', label: "Front (paper's view)", scene, camera: frontCamera, size: 'inset' },
      { name: 'side', label: 'Side (from +x)', scene, camera: sideCamera, size: 'inset' },
      { name: 'top', label: 'Top (from +y)', scene, camera: topCamera, size: 'inset' },
    ],
    update(p, o) {
      mode = p.view;
      const u = o.unitAxis;
      axis.set(u, 1.45);
      rotateVectors(o.q, baseCircle, turned.positions);
      turned.changed();

      orbit.visible = o.orbitRadius > 1e-6;
      orbit.position.set(o.orbitCentre[0], o.orbitCentre[1], o.orbitCentre[2]);
      orbit.quaternion.copy(new Quaternion().setFromUnitVectors(zUp, toVector3(u, tmp)));
      orbit.scale.setScalar(Math.max(o.orbitRadius, 1e-6));

      const path = pathPoints(u, p.t, p.angle);
      trail.setPoints(path, mode === '3d');
      start.position.set(o.v[0], o.v[1], o.v[2]);
      const [x, y, z] = o.w;
      point.position.set(x, y, z);
      pointLabel.position.set(x + 0.14, y + 0.14, z);
      setLabelAnchor(pointLabel, x, y, z);

      drop.set([x, y, z], [x, FLOOR, z]);
      shadow.position.set(x, FLOOR + 0.003, z);
      trailShadow.setPoints(path.map((q): Vec3 => [q[0], FLOOR + 0.002, q[2]]), true);
    },
  };
}
