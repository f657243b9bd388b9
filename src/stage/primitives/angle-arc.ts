// The arc a rotated vector's tip sweeps: a line of a fixed number of points, rewritten in place.
import { BufferAttribute, BufferGeometry, Color, Line, LineBasicMaterial, Vector3 } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

const tmpA = new Vector3();
const tmpB = new Vector3();

/**
 * An arc of `angle` radians about `axis` through the origin, starting at the tip of `from`'s
 * component perpendicular to the axis and offset along the axis like the tip (the path a rotated
 * vector's tip sweeps). Rebuilt in place.
 */
export class AngleArc extends Line {
  private readonly positions: Float32Array;
  private readonly segments: number;

  constructor(track: Track, color: string, segments = 128) {
    const positions = new Float32Array((segments + 1) * 3);
    const geometry = track(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    super(geometry, track(new LineBasicMaterial({ color: new Color(color) })));
    this.positions = positions;
    this.segments = segments;
  }

  set(axis: Vec3, from: Vec3, angle: number): this {
    const u = tmpA.set(axis[0], axis[1], axis[2]).normalize();
    const v = tmpB.set(from[0], from[1], from[2]);
    const along = u.clone().multiplyScalar(v.dot(u));
    const perp = v.clone().sub(along);
    const radius = perp.length();
    this.visible = radius > 1e-6 && Math.abs(angle) > 1e-9;
    if (!this.visible) return this;
    const e1 = perp.clone().divideScalar(radius);
    const e2 = new Vector3().crossVectors(u, e1);
    for (let i = 0; i <= this.segments; i++) {
      const t = (i / this.segments) * angle;
      const c = Math.cos(t) * radius;
      const s = Math.sin(t) * radius;
      this.positions[i * 3] = along.x + e1.x * c + e2.x * s;
      this.positions[i * 3 + 1] = along.y + e1.y * c + e2.y * s;
      this.positions[i * 3 + 2] = along.z + e1.z * c + e2.z * s;
    }
    const attr = this.geometry.getAttribute('position') as BufferAttribute;
    attr.needsUpdate = true;
    this.geometry.computeBoundingSphere();
    return this;
  }
}
