// Coordinate axes: the three lettered axes of a 3D view, and the two axes of a flat one.
import { Group } from 'three';
import type { Vec3 } from '../../math/index.ts';
import { Arrow, type ArrowOptions } from './arrow.ts';
import type { Track } from './track.ts';

/** Three axes through the origin, each a thin arrow with its letter (x, y, z or i, j, k). */
export function axes(
  track: Track,
  colors: readonly [string, string, string],
  letters: readonly [string, string, string] = ['x', 'y', 'z'],
  length = 1.35,
  halo?: string,
): Group {
  const group = new Group();
  const ends: Vec3[] = [
    [length, 0, 0],
    [0, length, 0],
    [0, 0, length],
  ];
  ends.forEach((end, i) => {
    const arrow = new Arrow(track, colors[i]!, { radius: 0.008, headLength: 0.08, headRadius: 0.028, label: letters[i]!, labelHalo: halo });
    arrow.set([0, 0, 0], end);
    group.add(arrow);
  });
  return group;
}

/** The two axes of a flat view, in the x–y plane: arrows across from −reachX to reachX and up from −reachY to
 * reachY, unlettered (a flat view names them with its own labels). */
export function flatAxes(track: Track, color: string, reachX: number, reachY: number, style: ArrowOptions): Group {
  const across = new Arrow(track, color, style).set([-reachX, 0, 0], [reachX, 0, 0]);
  const up = new Arrow(track, color, style).set([0, -reachY, 0], [0, reachY, 0]);
  return new Group().add(across, up);
}
