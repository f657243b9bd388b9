// The two panes of composition, PQ and QP: each with the i, j, k axes, a faint aircraft where both
// start, the aircraft as the two turns have left it, the axis of each turn (in the aircraft's own
// frame the second axis moves with the aircraft during the first turn) and the arcs its nose swept.
import { scale3, type Vec3 } from '../../math/index.ts';
import { toQuaternion } from '../../stage/adapter.ts';
import { currentScheme } from '../../stage/palette.ts';
import { Aircraft, aircraftColours } from '../../stage/primitives/aircraft.ts';
import { AngleArc, Arrow } from '../../stage/primitives/index.ts';
import { standardScene } from '../../stage/scene.ts';
import type { DemoView } from '../../stage/view.ts';
import type { ViewTools } from '../contract.ts';
import type { CompositionOutputs, CompositionParams } from './index.ts';

export const CRAFT_SIZE = 0.85;
const AXIS_LENGTH = 1.6;

export function createView({ track }: ViewTools): DemoView<CompositionParams, CompositionOutputs> {
  function pane(name: 'pq' | 'qp', label: string) {
    const view = standardScene(track, { eye: [6.0, 4.0, 3.3], target: [0, 0, 0.12], axes: { length: 1.3 }, lights: true });
    const { palette, halo } = view;
    const ghost = new Aircraft(track, aircraftColours(currentScheme(), palette.neutral), { size: CRAFT_SIZE, opacity: 0.22 });
    const craft = new Aircraft(track, aircraftColours(currentScheme(), palette.output), { size: CRAFT_SIZE, noseOnTop: true });
    // One arrow per factor, coloured and lettered by the factor (P or Q), and one arc per turn.
    const arrows: Record<string, Arrow> = {
      P: new Arrow(track, palette.input, { radius: 0.016, headLength: 0.13, headRadius: 0.05, label: 'P', labelHalo: halo }),
      Q: new Arrow(track, palette.accent, { radius: 0.016, headLength: 0.13, headRadius: 0.05, label: 'Q', labelHalo: halo }),
    };
    const arcs: Record<string, AngleArc> = { P: new AngleArc(track, palette.input), Q: new AngleArc(track, palette.accent) };
    view.scene.add(ghost, craft, arrows.P!, arrows.Q!, arcs.P!, arcs.Q!);
    return {
      pane: view.pane(label, { name, size: 'inset' }),
      set(q: CompositionOutputs['qLeft'], first: string, second: string, firstAxis: Vec3, secondAxis: Vec3, a1: number, a2: number, done1: number, done2: number, noseMid: Vec3) {
        toQuaternion(q, craft.quaternion);
        arrows[first]!.set([0, 0, 0], scale3(firstAxis, AXIS_LENGTH));
        arrows[second]!.set([0, 0, 0], scale3(secondAxis, AXIS_LENGTH));
        arcs[first]!.set(firstAxis, [CRAFT_SIZE, 0, 0], (done1 * a1 * Math.PI) / 180);
        arcs[second]!.set(secondAxis, scale3(noseMid, CRAFT_SIZE), (done2 * a2 * Math.PI) / 180);
      },
    };
  }

  const left = pane('pq', 'PQ');
  const right = pane('qp', 'QP');
  return {
    panes: [left.pane, right.pane],
    update(_p, o) {
      left.set(o.qLeft, o.leftFirst, o.leftSecond, o.leftFirstAxis, o.leftSecondAxis, o.leftFirstAngle, o.leftSecondAngle, o.firstDone, o.secondDone, o.leftNoseAfterFirst);
      right.set(o.qRight, o.rightFirst, o.rightSecond, o.rightFirstAxis, o.rightSecondAxis, o.rightFirstAngle, o.rightSecondAngle, o.firstDone, o.secondDone, o.rightNoseAfterFirst);
    },
  };
}
