// A rotation axis through the origin: an arrow along +û with its letter, and a faint rod along −û, so that the
// line reads as a whole axis while its arrow still says which way û points (and so which way is a positive turn).
import { Group } from 'three';
import { scale3, type Vec3 } from '../../math/index.ts';
import { Arrow } from './arrow.ts';
import { Rod } from './rod.ts';
import type { Track } from './track.ts';

export interface RotationAxisOptions {
  /** The thickness of both halves (default 0.012). */
  radius?: number;
  headLength?: number;
  headRadius?: number;
  /** The arrow's letter (default u). */
  label?: string;
  labelHalo?: string;
  /** The opacity of the tail along −û (default 0.5). */
  tailOpacity?: number;
}

export class RotationAxis extends Group {
  readonly arrow: Arrow;
  readonly tail: Rod;

  constructor(track: Track, color: string, options: RotationAxisOptions = {}) {
    const { radius = 0.012, headLength = 0.12, headRadius = 0.04, label = 'u', labelHalo, tailOpacity = 0.5 } = options;
    super();
    this.arrow = new Arrow(track, color, { radius, headLength, headRadius, label, labelHalo });
    this.tail = new Rod(track, color, { radius, opacity: tailOpacity });
    this.add(this.tail, this.arrow);
  }

  /** Along the unit vector `u`: the arrow `reach` long, the tail `tailReach` long (by default as long). */
  set(u: Vec3, reach: number, tailReach = reach): this {
    this.arrow.set([0, 0, 0], scale3(u, reach));
    this.tail.set([0, 0, 0], scale3(u, -tailReach));
    return this;
  }
}
