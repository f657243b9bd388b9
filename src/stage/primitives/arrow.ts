// An arrow from one point to another: a cylinder shaft and a cone head, unlit, with an optional letter beyond
// its tip (anchored to the tip, so that the label layout keeps it off the head). The tip is marked for the label
// placement, so that no other label covers it.
import { PROJECTOR_ARROW, projectorOn } from '../projector.ts';
import { Group, Mesh } from 'three';
import type { MeshBasicMaterial, Sprite } from 'three';
import type { Vec3 } from '../../math/index.ts';
import { setLabelAnchor, setTipPoint } from './label-layout.ts';
import { coneGeometry, flatMaterial, placeAlong, unitShaft } from './rod.ts';
import { textLabel } from './text-label.ts';
import type { Track } from './track.ts';

export interface ArrowOptions {
  radius?: number;
  headLength?: number;
  headRadius?: number;
  label?: string;
  labelHalo?: string;
  opacity?: number;
}

/** An arrow from `from` to `to` (a cylinder shaft and a cone head), with an optional letter at its tip. */
export class Arrow extends Group {
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private readonly label: Sprite | null;
  readonly material: MeshBasicMaterial;
  private readonly headLength: number;

  constructor(track: Track, color: string, options: ArrowOptions = {}) {
    super();
    const thick = projectorOn() ? PROJECTOR_ARROW : 1;
    const radius = (options.radius ?? 0.025) * thick;
    this.headLength = options.headLength ?? 0.16;
    const headRadius = options.headRadius !== undefined ? options.headRadius * thick : radius * 2.8;
    this.material = flatMaterial(track, color, options.opacity);
    const shaftGeometry = unitShaft(track, radius);
    const headGeometry = coneGeometry(track, headRadius, this.headLength, 24);
    headGeometry.translate(0, -this.headLength / 2, 0);
    this.shaft = new Mesh(shaftGeometry, this.material);
    this.head = new Mesh(headGeometry, this.material);
    this.add(this.shaft, this.head);
    this.label = options.label ? textLabel(track, options.label, color, 0.2, options.labelHalo) : null;
    if (this.label) this.add(this.label);
  }

  /** Shows or hides the arrow's letter (an arrow drawn over another may be named by a label of its own). */
  showLabel(shown: boolean): this {
    if (this.label) this.label.visible = shown;
    return this;
  }

  /** Points the arrow from `from` to `to`; a zero-length arrow is hidden. */
  set(from: Vec3, to: Vec3): this {
    const length = placeAlong(this, from, to);
    if (length === 0) return this;
    const headLength = Math.min(this.headLength, length * 0.5);
    this.shaft.scale.set(1, Math.max(length - headLength, 1e-6), 1);
    this.head.position.set(0, length, 0);
    this.head.scale.set(1, headLength / this.headLength, 1);
    setTipPoint(this, 0, length, 0);
    if (this.label) {
      this.label.position.set(0, length + 0.16, 0);
      setLabelAnchor(this.label, 0, length, 0);
    }
    return this;
  }
}
