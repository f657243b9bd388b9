// The stage's shared set-up and its plain pieces, in plain Node: standardScene's camera, axes, lights and pane; the
// flat camera; and where a rod, an arrow, a rotation axis and a polyline put their ends. Labels draw on a canvas, so
// the document is a stand-in whose canvases have no 2D context (textLabel then only sizes the label), removed after.
import { AmbientLight, DirectionalLight, LineDashedMaterial, PerspectiveCamera, Vector3, type Mesh, type Object3D } from 'three';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Vec3 } from '../../../src/math/index.ts';
import { LIGHT } from '../../../src/stage/palette.ts';
import { Arrow, Polyline, Rod, RotationAxis } from '../../../src/stage/primitives/index.ts';
import { flatCamera, setZoom, standardScene } from '../../../src/stage/scene.ts';

const track = <T>(resource: T): T => resource;

beforeAll(() => {
  vi.stubGlobal('document', { createElement: () => ({ width: 0, height: 0, getContext: () => null }) });
});
afterAll(() => {
  vi.unstubAllGlobals();
});

/** A point of an object's own space, in world space. */
function world(object: Object3D, x: number, y: number, z: number): number[] {
  object.updateWorldMatrix(true, false);
  return new Vector3(x, y, z).applyMatrix4(object.matrixWorld).toArray();
}

function expectClose(actual: readonly number[], expected: readonly number[], digits = 12): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((a, i) => expect(a).toBeCloseTo(expected[i]!, digits));
}

/** The lights of a scene, by kind. */
function lights(root: Object3D): { ambient: number[]; directional: { intensity: number; at: number[] }[] } {
  const found = { ambient: [] as number[], directional: [] as { intensity: number; at: number[] }[] };
  root.traverse((o) => {
    if (o instanceof AmbientLight) found.ambient.push(o.intensity);
    if (o instanceof DirectionalLight) found.directional.push({ intensity: o.intensity, at: o.position.toArray() });
  });
  return found;
}

describe('standardScene', () => {
  it('sets up the camera every 3D view had: 30°, 4:3, near 0.1, far 100, z up, at the eye, looking at the target', () => {
    const eye: Vec3 = [4.2, 2.8, 2.5];
    const target: Vec3 = [0, 0, 0.15];
    const { camera } = standardScene(track, { eye, target });
    expect(camera).toBeInstanceOf(PerspectiveCamera);
    expect([camera.fov, camera.aspect, camera.near, camera.far, camera.zoom]).toEqual([30, 4 / 3, 0.1, 100, 1]);
    expect(camera.up.toArray()).toEqual([0, 0, 1]);
    expect(camera.position.toArray()).toEqual(eye);
    const forward = camera.getWorldDirection(new Vector3());
    expectClose(forward.toArray(), new Vector3(...target).sub(new Vector3(...eye)).normalize().toArray());
    // Its projection is that of a camera built by hand with the same numbers.
    expect(camera.projectionMatrix.toArray()).toEqual(new PerspectiveCamera(30, 4 / 3, 0.1, 100).projectionMatrix.toArray());
  });

  it('takes what a view changes: the field of view, the far plane and which way is up', () => {
    const { camera } = standardScene(track, { eye: [3.6, 2.3, 5.1], target: [0, -0.22, 0], fov: 34, far: 200, up: [0, 1, 0], axes: false });
    expect([camera.fov, camera.far]).toEqual([34, 200]);
    expect(camera.up.toArray()).toEqual([0, 1, 0]);
  });

  it('adds the lettered axes (i, j, k, 1.4 long by default, in the palette’s x, y, z colours), or none', () => {
    const view = standardScene(track, { eye: [5, 3, 3] });
    expect(view.palette).toBe(LIGHT);
    expect(view.halo).toBe(LIGHT.background);
    const axes = view.axes!;
    expect(axes.parent).toBe(view.scene);
    expect(axes.children).toHaveLength(3);
    const arrows = axes.children as Arrow[];
    expect(arrows.map((a) => `#${a.material.color.getHexString()}`)).toEqual([LIGHT.x, LIGHT.y, LIGHT.z]);
    // Each arrow runs from the origin to its axis's end, 1.4 along it.
    expectClose(arrows.map((a) => world(a, 0, 1.4, 0)).flat(), [1.4, 0, 0, 0, 1.4, 0, 0, 0, 1.4]);
    const short = standardScene(track, { eye: [5, 3, 3], axes: { letters: ['r', 'g', 'b'], length: 1.3 } }).axes!;
    expectClose(short.children.map((a) => world(a, 0, 1.3, 0)).flat(), [1.3, 0, 0, 0, 1.3, 0, 0, 0, 1.3]);
    // triplet-modulus's axes 1, i, j: i and j keep the site's red and green, 1 takes the axis grey.
    const triplet = standardScene(track, { eye: [5, 3, 3], axes: { letters: ['1', 'i', 'j'], colors: [LIGHT.axis, LIGHT.x, LIGHT.y] } }).axes!;
    expect((triplet.children as Arrow[]).map((a) => `#${a.material.color.getHexString()}`)).toEqual([LIGHT.axis, LIGHT.x, LIGHT.y]);
    const none = standardScene(track, { eye: [5, 3, 3], axes: false });
    expect(none.axes).toBeNull();
    expect(none.scene.children).toHaveLength(0);
  });

  it('lights only views that ask: the studio lights, or the key light alone at another strength', () => {
    expect(lights(standardScene(track, { eye: [5, 3, 3], axes: false }).scene).directional).toHaveLength(0);
    expect(lights(standardScene(track, { eye: [5, 3, 3], lights: true }).scene)).toEqual({
      ambient: [1.6],
      directional: [
        { intensity: 1.9, at: [3, 1.5, 5] },
        { intensity: 0.6, at: [-3, -2, -1] },
      ],
    });
    expect(lights(standardScene(track, { eye: [5, 3, 3], lights: { key: 1.8, fill: 0 } }).scene)).toEqual({
      ambient: [1.6],
      directional: [{ intensity: 1.8, at: [3, 1.5, 5] }],
    });
  });

  it('gives the pane that orbits about the target', () => {
    const view = standardScene(track, { eye: [6, 4, 3.3], target: [0, 0, 0.12] });
    expect(view.pane('PQ', { name: 'pq', size: 'inset' })).toEqual({
      name: 'pq',
      label: 'PQ',
      scene: view.scene,
      camera: view.camera,
      orbitTarget: [0, 0, 0.12],
      size: 'inset',
    });
    expect(view.pane('3D view')).toMatchObject({ name: 'main', label: '3D view', orbitTarget: [0, 0, 0.12] });
  });
});

describe('flatCamera and setZoom', () => {
  it('looks straight down −z with y up, showing the half-width and half-height asked for', () => {
    const c = flatCamera(1.65, 1.45, { distance: 10, far: 50 });
    expect([c.left, c.right, c.top, c.bottom, c.near, c.far]).toEqual([-1.65, 1.65, 1.45, -1.45, 0.1, 50]);
    expect(c.position.toArray()).toEqual([0, 0, 10]);
    expectClose(c.getWorldDirection(new Vector3()).toArray(), [0, 0, -1]);
    const square = flatCamera(1.55);
    expect([square.right, square.top, square.far, square.position.z]).toEqual([1.55, 1.55, 10, 5]);
  });

  it('zooms without moving the camera, and leaves an unchanged zoom alone', () => {
    const { camera } = standardScene(track, { eye: [4.3, 2.9, 2.6], axes: false });
    const before = camera.projectionMatrix.elements[0];
    setZoom(camera, 0.5);
    expect(camera.zoom).toBe(0.5);
    expect(camera.projectionMatrix.elements[0]).toBeCloseTo(before * 0.5, 12);
    expect(camera.position.toArray()).toEqual([4.3, 2.9, 2.6]);
    const spy = vi.spyOn(camera, 'updateProjectionMatrix');
    setZoom(camera, 0.5);
    expect(spy).not.toHaveBeenCalled();
  });
});

describe('rods, arrows and rotation axes', () => {
  it('a rod runs from one point to the other (its unit shaft’s ends land there), and hides when they coincide', () => {
    const rod = new Rod(track, '#888888', { radius: 0.006, opacity: 0.6 }).set([0.9, 0, 0], [1.12, 0.3, -0.2]);
    expectClose(world(rod, 0, 0, 0), [0.9, 0, 0]);
    expectClose(world(rod, 0, 1, 0), [1.12, 0.3, -0.2]);
    rod.geometry.computeBoundingBox();
    const box = rod.geometry.boundingBox!;
    expectClose([box.min.y, box.max.y, box.max.x], [0, 1, 0.006], 6); // the geometry is stored in 32-bit floats
    expect(rod.material.transparent).toBe(true);
    expect(rod.material.depthWrite).toBe(false);
    expect(rod.visible).toBe(true);
    rod.set([1, 2, 3], [1, 2, 3]);
    expect(rod.visible).toBe(false);
  });

  it('an arrow’s head ends at its tip, its shaft where the head begins', () => {
    const arrow = new Arrow(track, '#6741d9', { headLength: 0.16 }).set([0, 0, 0], [0, 0, 2]);
    const [shaft, head] = arrow.children as Mesh[];
    expectClose(world(head!, 0, 0, 0), [0, 0, 2]);
    expectClose(world(shaft!, 0, 1, 0), [0, 0, 2 - 0.16]);
  });

  it('a rotation axis: the lettered arrow along +u, the faint tail along −u, each as long as asked', () => {
    const axis = new RotationAxis(track, LIGHT.axis, { tailOpacity: 0.45 });
    const u: Vec3 = [0.6, 0, 0.8];
    axis.set(u, 1.85, 0.6);
    expect(axis.children).toEqual([axis.tail, axis.arrow]);
    const head = axis.arrow.children[1]!;
    expectClose(world(head, 0, 0, 0), [0.6 * 1.85, 0, 0.8 * 1.85]);
    expectClose(world(axis.tail, 0, 1, 0), [-0.6 * 0.6, 0, -0.8 * 0.6]);
    expect(axis.tail.material.opacity).toBe(0.45);
    axis.set(u, 1.55);
    expectClose(world(axis.tail, 0, 1, 0), [-0.6 * 1.55, 0, -0.8 * 1.55]);
  });
});

describe('Polyline', () => {
  it('holds the points it is given, draws only those, and hides with fewer than two', () => {
    const line = new Polyline(track, '#868e96', 3, { opacity: 0.8 });
    line.setPoints([1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(Array.from(line.positions)).toEqual([1, 0, 0, 1, 1, 0, 0, 1, 0]);
    expect(line.geometry.drawRange.count).toBe(3);
    expect(line.visible).toBe(true);
    expect(line.geometry.boundingSphere!.center.toArray()).toEqual([0.5, 0.5, 0]);
    line.set([0, 0, 0], [2, 0, 0]);
    expect(Array.from(line.positions.subarray(0, 6))).toEqual([0, 0, 0, 2, 0, 0]);
    expect(line.geometry.drawRange.count).toBe(2);
    line.setPoints([5, 5, 5]);
    expect(line.visible).toBe(false);
  });

  it('a dashed line measures its dashes along itself', () => {
    const dashed = new Polyline(track, '#868e96', 2, { dash: { size: 0.05, gap: 0.04 } }).set([0, 1, 0], [0, -2, 0]);
    expect(dashed.material).toBeInstanceOf(LineDashedMaterial);
    expect(Array.from(dashed.geometry.getAttribute('lineDistance').array)).toEqual([0, 3]);
  });
});
