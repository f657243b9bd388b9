// The set-up the views share. Most 3D views are one scene seen by a perspective camera with z up, looking at a
// point the reader can orbit about, with the lettered axes and the palette's colours (and, where lit objects are,
// soft studio lights): standardScene() makes all of that, and a view says only what differs. Flat views use
// flatCamera(), looking straight down −z.
import { AmbientLight, DirectionalLight, Group, OrthographicCamera, PerspectiveCamera, Scene } from 'three';
import type { Vec3 } from '../math/index.ts';
import { currentPalette, type Palette } from './palette.ts';
import { axes as letteredAxes } from './primitives/axes.ts';
import type { Track } from './primitives/track.ts';
import type { Pane } from './view.ts';

export interface LightOptions {
  /** The key light's intensity (default 1.9). */
  readonly key?: number;
  /** The fill light's, from below and behind (default 0.6; 0 for none). */
  readonly fill?: number;
}

/** Soft light for the lit (Lambert) parts: an ambient fill, a key light from above and in front, and a weaker fill
 * light from below and behind. */
export function studioLights(options: LightOptions = {}): Group {
  const group = new Group();
  group.add(new AmbientLight(0xffffff, 1.6));
  const key = new DirectionalLight(0xffffff, options.key ?? 1.9);
  key.position.set(3, 1.5, 5);
  group.add(key);
  const fillIntensity = options.fill ?? 0.6;
  if (fillIntensity > 0) {
    const fill = new DirectionalLight(0xffffff, fillIntensity);
    fill.position.set(-3, -2, -1);
    group.add(fill);
  }
  return group;
}

export interface StandardSceneOptions {
  /** Where the camera stands. */
  readonly eye: Vec3;
  /** The point it looks at, which the reader orbits about (default the origin). */
  readonly target?: Vec3;
  /** The vertical field of view in degrees (default 30). */
  readonly fov?: number;
  /** The far plane (default 100). */
  readonly far?: number;
  /** The camera's up (default +z). */
  readonly up?: Vec3;
  /**
   * The axes' letters (default i, j, k), colours (default the palette's i, j, k: red, green, blue) and length
   * (default 1.4); false for no axes.
   */
  readonly axes?:
    | false
    | { readonly letters?: readonly [string, string, string]; readonly colors?: readonly [string, string, string]; readonly length?: number };
  /** Studio lights, for views with lit objects (default none: the primitives are unlit). */
  readonly lights?: boolean | LightOptions;
}

export interface StandardScene {
  readonly palette: Palette;
  /** The colour of the halo round labels: the background's. */
  readonly halo: string;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  readonly target: Vec3;
  /** The axes (null when the view asked for none), e.g. to put each on a layer of its own. */
  readonly axes: Group | null;
  /** The pane that shows this scene through this camera, orbiting about the target (name 'main' by default). */
  pane(label: string, more?: { readonly name?: string; readonly size?: Pane['size'] }): Pane;
}

/** A perspective camera at `eye` looking at `target`, with `up` up. */
export function perspectiveCamera(eye: Vec3, target: Vec3, fov = 30, far = 100, up: Vec3 = [0, 0, 1]): PerspectiveCamera {
  const camera = new PerspectiveCamera(fov, 4 / 3, 0.1, far);
  camera.up.set(up[0], up[1], up[2]);
  camera.position.set(eye[0], eye[1], eye[2]);
  camera.lookAt(target[0], target[1], target[2]);
  return camera;
}

export function standardScene(track: Track, options: StandardSceneOptions): StandardScene {
  const palette = currentPalette();
  const halo = palette.background;
  const target = options.target ?? [0, 0, 0];
  const scene = new Scene();
  const camera = perspectiveCamera(options.eye, target, options.fov, options.far, options.up);
  if (options.lights) scene.add(studioLights(options.lights === true ? {} : options.lights));
  const style = options.axes ?? {};
  const axes = style ? letteredAxes(track, style.colors ?? [palette.x, palette.y, palette.z], style.letters ?? ['i', 'j', 'k'], style.length ?? 1.4, halo) : null;
  if (axes) scene.add(axes);
  return {
    palette,
    halo,
    scene,
    camera,
    target,
    axes,
    pane: (label, more = {}) => ({ name: more.name ?? 'main', label, scene, camera, orbitTarget: target, size: more.size }),
  };
}

/** An orthographic camera looking down −z at the origin, y up, showing ±halfWidth across and ±halfHeight up and
 * down (the stage widens or narrows it with its element, keeping the height). */
export function flatCamera(halfWidth: number, halfHeight = halfWidth, { distance = 5, far = 10 } = {}): OrthographicCamera {
  const camera = new OrthographicCamera(-halfWidth, halfWidth, halfHeight, -halfHeight, 0.1, far);
  camera.up.set(0, 1, 0);
  camera.position.set(0, 0, distance);
  camera.lookAt(0, 0, 0);
  return camera;
}

/** Zooms a camera (without moving it, so that orbiting is not disturbed), e.g. out to fit long vectors. */
export function setZoom(camera: PerspectiveCamera, zoom: number): void {
  if (Math.abs(camera.zoom - zoom) <= 1e-9) return;
  camera.zoom = zoom;
  camera.updateProjectionMatrix();
}
