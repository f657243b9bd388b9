// A point marker: a small sphere of one flat colour (a test can read its exact colour).
import { Color, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import type { Track } from './track.ts';

/** A small sphere marking a point. */
export function marker(track: Track, color: string, radius = 0.045): Mesh {
  return new Mesh(track(new SphereGeometry(radius, 20, 12)), track(new MeshBasicMaterial({ color: new Color(color) })));
}
