// The plane of a rotation, as a translucent disc through the tip of the vector it turns.
import { Color, DoubleSide, Mesh, MeshBasicMaterial, RingGeometry, Vector3 } from 'three';
import type { Vec3 } from '../../math/index.ts';
import type { Track } from './track.ts';

const tmpA = new Vector3();

/** A translucent disc in the plane perpendicular to `normal`, centred on `center`: the plane of rotation. */
export class RotationPlaneDisc extends Mesh {
  constructor(track: Track, color: string, opacity = 0.12) {
    super(
      track(new RingGeometry(0, 1, 64, 1)),
      track(new MeshBasicMaterial({ color: new Color(color), transparent: true, opacity, side: DoubleSide, depthWrite: false })),
    );
  }

  set(normal: Vec3, center: Vec3, radius: number): this {
    this.visible = radius > 1e-6;
    this.position.set(center[0], center[1], center[2]);
    this.quaternion.setFromUnitVectors(new Vector3(0, 0, 1), tmpA.set(normal[0], normal[1], normal[2]).normalize());
    this.scale.setScalar(Math.max(radius, 1e-6));
    return this;
  }
}
