// A plain line with a thickness: a thin cylinder from one point to another, unlit, like an arrow's shaft
// without its head (the faint tail of an axis, a gap, a pointer, a path). Also what Rod and Arrow share:
// their flat material, the unit shaft and the placing of a piece along a segment.
import { Color, CylinderGeometry, Mesh, MeshBasicMaterial, Quaternion, Vector3 } from 'three';
import type { Object3D } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

const UP = new Vector3(0, 1, 0);
const start = new Vector3();
const dir = new Vector3();
const turn = new Quaternion();

/** An unlit material of one colour; translucent (and not hiding what is behind it) when `opacity` is under 1. */
export function flatMaterial(track: Track, color: string, opacity = 1): MeshBasicMaterial {
  return track(new MeshBasicMaterial({ color: new Color(color), transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
}

/** A cylinder of the given radius from y = 0 to y = 1: scaled along y to a length. */
export function unitShaft(track: Track, radius: number): CylinderGeometry {
  const geometry = track(new CylinderGeometry(radius, radius, 1, 16, 1));
  geometry.translate(0, 0.5, 0);
  return geometry;
}

/**
 * A cone along +y, centred on the origin, its point up: three.js's ConeGeometry is exactly this cylinder with a top of
 * radius 0, and the class alone would add 0.1 KB gzipped to every view's code.
 */
export function coneGeometry(track: Track, radius: number, height: number, segments: number): CylinderGeometry {
  return track(new CylinderGeometry(0, radius, height, segments, 1));
}

/** Puts `object` at `from` with its +y turned towards `to`, and returns the distance (0, and the object hidden,
 * when the two points coincide). */
export function placeAlong(object: Object3D, from: Vec3, to: Vec3): number {
  start.set(from[0], from[1], from[2]);
  dir.set(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  const length = dir.length();
  object.visible = length > 1e-9;
  if (!object.visible) return 0;
  dir.divideScalar(length);
  turn.setFromUnitVectors(UP, dir);
  object.position.copy(start);
  object.quaternion.copy(turn);
  return length;
}

export interface RodOptions {
  /** Default 0.012, an axis's thickness. */
  radius?: number;
  opacity?: number;
}

/** A straight rod from one point to another. */
export class Rod extends Mesh {
  declare material: MeshBasicMaterial;

  constructor(track: Track, color: string, options: RodOptions = {}) {
    super(unitShaft(track, options.radius ?? 0.012), flatMaterial(track, color, options.opacity));
  }

  /** Runs the rod from `from` to `to`; a zero-length rod is hidden. */
  set(from: Vec3, to: Vec3): this {
    const length = placeAlong(this, from, to);
    if (length > 0) this.scale.set(1, length, 1);
    return this;
  }
}
