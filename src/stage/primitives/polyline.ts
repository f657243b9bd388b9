// A thin line (one pixel wide, as WebGL draws lines) through up to a fixed number of points, solid or dashed,
// rewritten in place: a ray, a drop line, a mirror line, the edges of a face, a path.
import { BufferAttribute, BufferGeometry, Color, Line, LineBasicMaterial, LineDashedMaterial } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

export interface PolylineOptions {
  opacity?: number;
  /** Dashed: the length of a dash and of the gap after it, in world units. */
  dash?: { readonly size: number; readonly gap: number };
}

export class Polyline extends Line {
  /** The points, flat (x, y, z, x, y, z, …): a view may write them itself and then call changed(). */
  readonly positions: Float32Array;

  constructor(track: Track, color: string, capacity = 2, options: PolylineOptions = {}) {
    const positions = new Float32Array(capacity * 3);
    const geometry = track(new BufferGeometry());
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    const opacity = options.opacity ?? 1;
    const look = { color: new Color(color), transparent: opacity < 1, opacity };
    const dash = options.dash;
    super(geometry, track(dash ? new LineDashedMaterial({ ...look, dashSize: dash.size, gapSize: dash.gap }) : new LineBasicMaterial(look)));
    this.positions = positions;
  }

  /** The line from `a` to `b`. */
  set(a: Vec3, b: Vec3): this {
    return this.setPoints([a[0], a[1], a[2], b[0], b[1], b[2]]);
  }

  /** The line through these points, given flat (as many as it holds); hidden with fewer than two. */
  setPoints(flat: ArrayLike<number>): this {
    const n = Math.min(flat.length, this.positions.length);
    for (let i = 0; i < n; i++) this.positions[i] = flat[i]!;
    this.geometry.setDrawRange(0, Math.floor(n / 3));
    this.visible = n >= 6;
    return this.changed();
  }

  /** After the positions changed: uploads them, and updates the bounds (for culling and for sorting it among
   * translucent objects) and the dashes. */
  changed(): this {
    (this.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    this.geometry.computeBoundingSphere();
    if (this.material instanceof LineDashedMaterial) this.computeLineDistances();
    return this;
  }
}
