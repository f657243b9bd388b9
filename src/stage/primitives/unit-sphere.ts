// The unit sphere, faint enough to see through: what every rotation of a unit vector keeps its tip on.
import { Color, Group, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import { circle } from './circle.ts';
import type { Track } from './track.ts';

/** The unit sphere: a faint surface with its equator and two meridians. */
export function unitSphere(track: Track, color: string, radius = 1): Group {
  const group = new Group();
  const surface = new Mesh(
    track(new SphereGeometry(radius, 48, 24)),
    track(new MeshBasicMaterial({ color: new Color(color), transparent: true, opacity: 0.07, depthWrite: false })),
  );
  group.add(surface);
  group.add(circle(track, color, radius, [0, 0, 1], 0.45));
  group.add(circle(track, color, radius, [1, 0, 0], 0.3));
  group.add(circle(track, color, radius, [0, 1, 0], 0.3));
  return group;
}
