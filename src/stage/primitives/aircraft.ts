// A small aircraft built from boxes: an object with no rotational symmetry, so that every
// orientation looks different. Body axes: the nose points along +x, the left wing along +y and the
// tail fin up along +z (the same x, y, z as the scene's axes when the aircraft is not turned).
// The wings' upper surfaces are light and their undersides dark, so up and down read at a glance.
// The nose tip carries an unlit marker (flat colour, optionally drawn on top) that a demo can
// track and a test can find: its centre is at (size, 0, 0) in the aircraft's own frame. Its lit parts need
// lights: standardScene's (src/stage/scene.ts, studioLights).
import {
  BoxGeometry,
  Color,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  SphereGeometry,
} from 'three';
import { coneGeometry } from './rod.ts';
import type { Track } from './track.ts';

export interface AircraftColours {
  /** Fuselage, fin and the wings' upper surfaces. */
  readonly body: string;
  /** The wings' and tailplane's undersides and the canopy. */
  readonly under: string;
  /** The nose marker. */
  readonly nose: string;
}

export interface AircraftOptions {
  /** Distance from the centre to the nose tip (world units). */
  readonly size?: number;
  /** Draw the nose marker over everything else (it stays visible behind rings and wings). */
  readonly noseOnTop?: boolean;
  /** Radius of the nose marker, in units of `size`. */
  readonly noseRadius?: number;
  /** Opacity of the whole model (1: opaque). A ghost copy uses about 0.25. */
  readonly opacity?: number;
}

/** Where the nose marker sits in the aircraft's frame, for size 1. */
export const AIRCRAFT_NOSE: readonly [number, number, number] = [1, 0, 0];

export class Aircraft extends Group {
  /** The nose marker (a flat-coloured sphere). */
  readonly nose: Mesh;
  readonly size: number;

  constructor(track: Track, colours: AircraftColours, options: AircraftOptions = {}) {
    super();
    const s = options.size ?? 1;
    const opacity = options.opacity ?? 1;
    this.size = s;
    const see = opacity < 1 ? { transparent: true, opacity, depthWrite: false } : {};
    const body = track(new MeshLambertMaterial({ color: new Color(colours.body), ...see }));
    const under = track(new MeshLambertMaterial({ color: new Color(colours.under), ...see }));
    const box = (w: number, d: number, h: number, x: number, y: number, z: number, material: MeshLambertMaterial): Mesh => {
      const m = new Mesh(track(new BoxGeometry(w * s, d * s, h * s)), material);
      m.position.set(x * s, y * s, z * s);
      return m;
    };
    // Fuselage from the tail (x = −0.62) to the base of the nose cone (x = 0.62).
    this.add(box(1.24, 0.17, 0.17, 0, 0, 0, body));
    // Nose cone: base at x = 0.62, tip at x = 0.96, just behind the marker's centre.
    const noseGeometry = coneGeometry(track, 0.085 * s, 0.34 * s, 4);
    noseGeometry.rotateY(Math.PI / 4);
    noseGeometry.rotateZ(-Math.PI / 2);
    const cone = new Mesh(noseGeometry, body);
    cone.position.set(0.79 * s, 0, 0);
    this.add(cone);
    // Canopy: on top, towards the front.
    this.add(box(0.26, 0.12, 0.07, 0.38, 0, 0.115, under));
    // Main wings (upper half light, lower half dark), a little ahead of the middle.
    this.add(box(0.3, 1.36, 0.022, 0.08, 0, 0.011, body));
    this.add(box(0.3, 1.36, 0.022, 0.08, 0, -0.011, under));
    // Tailplane (upper light, lower dark) and the fin, which points up (+z) only.
    this.add(box(0.17, 0.52, 0.018, -0.52, 0, 0.009, body));
    this.add(box(0.17, 0.52, 0.018, -0.52, 0, -0.009, under));
    this.add(box(0.2, 0.024, 0.3, -0.5, 0, 0.23, body));

    const noseTop = options.noseOnTop ?? false;
    this.nose = new Mesh(
      track(new SphereGeometry((options.noseRadius ?? 0.06) * s, 20, 12)),
      // On top: transparent too, so that it is drawn after every other transparent part (renderOrder).
      track(new MeshBasicMaterial({ color: new Color(colours.nose), depthTest: !noseTop, transparent: noseTop || opacity < 1, opacity })),
    );
    this.nose.position.set(AIRCRAFT_NOSE[0] * s, AIRCRAFT_NOSE[1] * s, AIRCRAFT_NOSE[2] * s);
    if (noseTop) this.nose.renderOrder = 8;
    this.add(this.nose);
  }
}

/** The aircraft's colours for a palette's scheme (light parts on a light page, and the reverse). */
export function aircraftColours(scheme: 'light' | 'dark', nose: string): AircraftColours {
  return scheme === 'dark' ? { body: '#c9ced6', under: '#5b6470', nose } : { body: '#b8c0cc', under: '#4a525e', nose };
}
