// A fading trail: where a point has been, old parts faint and new parts opaque.
import { BufferAttribute, BufferGeometry, Color, Line, LineBasicMaterial } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

/** A polyline of the last `capacity` points, fading from old (transparent) to new (opaque). */
export class Trail extends Line {
  private readonly positions: Float32Array;
  private readonly colors: Float32Array;
  private readonly capacity: number;
  private pointCount = 0;

  constructor(track: Track, color: string, capacity = 256) {
    const positions = new Float32Array(capacity * 3);
    const colors = new Float32Array(capacity * 4);
    const geometry = track(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    geometry.setAttribute('color', new BufferAttribute(colors, 4));
    geometry.setDrawRange(0, 0);
    super(geometry, track(new LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false })));
    this.positions = positions;
    this.colors = colors;
    this.capacity = capacity;
    const c = new Color(color);
    for (let i = 0; i < capacity; i++) this.colors.set([c.r, c.g, c.b, 1], i * 4);
  }

  /** Replaces the trail with these points (oldest first); only the last `capacity` are kept. */
  setPoints(points: readonly Vec3[], fade = true): this {
    const pts = points.slice(-this.capacity);
    this.pointCount = pts.length;
    pts.forEach((p, i) => {
      this.positions.set(p, i * 3);
      this.colors[i * 4 + 3] = fade && pts.length > 1 ? 0.15 + (0.85 * i) / (pts.length - 1) : 1;
    });
    this.geometry.setDrawRange(0, this.pointCount);
    (this.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    (this.geometry.getAttribute('color') as BufferAttribute).needsUpdate = true;
    this.geometry.computeBoundingSphere();
    this.visible = this.pointCount > 1;
    return this;
  }
}
