// A circle drawn as a one-pixel line loop: a great circle of the unit sphere, a dial, an orbit.
import { BufferAttribute, BufferGeometry, Color, Line, LineBasicMaterial, Vector3 } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

/** A circle as a line loop, of radius r, centred at the origin, in the plane with the given normal. */
export function circle(track: Track, color: string, radius = 1, normal: Vec3 = [0, 0, 1], opacity = 1, segments = 96): Line {
  const positions = new Float32Array((segments + 1) * 3);
  for (let i = 0; i <= segments; i++) {
    const t = (i / segments) * Math.PI * 2;
    positions.set([Math.cos(t) * radius, Math.sin(t) * radius, 0], i * 3);
  }
  const geometry = track(new BufferGeometry());
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  const material = track(new LineBasicMaterial({ color: new Color(color), transparent: opacity < 1, opacity }));
  const line = new Line(geometry, material);
  line.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), new Vector3(normal[0], normal[1], normal[2]).normalize());
  return line;
}
