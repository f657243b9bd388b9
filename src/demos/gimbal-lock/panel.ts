// The gimbal-lock panel: the live lock indicator (from the lock verdict of angles.ts) and the
// buttons that turn the quaternion about a world axis. A turn is q ← q_axis(±step) · q (a world
// axis multiplies from the left); the new Euler angles come from toEuler and go back into the
// params, so the link keeps the state and both panes always show the same orientation. The note
// under the buttons says how far each angle moved (turnJump, in angles.ts).
import type { EulerOrder } from '../../math/index.ts';
import { h } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import { num, numKeep } from '../common/format.ts';
import { lockSense, TURN_STEP, turnJump, type EulerAngles, type TurnJump, type WorldAxisName } from './angles.ts';
import type { GimbalLockOutputs, GimbalLockParams } from './index.ts';
import './style.css';

export { TURN_STEP, turnedAngles } from './angles.ts';

const WORLD: readonly WorldAxisName[] = ['x', 'y', 'z'];

/** "+7.3°", "−29.6°" or "0°", the sign read off the rounded number. */
function signed(d: number): string {
  const s = num(d, 1);
  return s === '0' || s.startsWith('−') ? `${s}°` : `+${s}°`;
}

/** The note under the buttons after the turn `step` about `axis` from `before` (which `t` turned into `t.after`). */
export function turnNote(before: GimbalLockParams, axis: WorldAxisName, step: number, t: TurnJump): string {
  const change = (j: EulerAngles): string => `yaw ${signed(j.yaw)}, pitch ${signed(j.pitch)}, roll ${signed(j.roll)}`;
  const turned = `Turned ${signed(step)} about ${axis}.`;
  if (t.state !== 'locked') return `${turned} The Euler angles had to change by ${change(t.jump)}.`;
  // At the lock the new angles are one choice of many: only yaw + roll (or yaw − roll) is fixed.
  const fixed = lockSense(before.order, t.after.yaw, t.after.pitch) < 0 ? 'yaw − roll' : 'yaw + roll';
  return `${turned} The new orientation is at the gimbal lock, where only ${fixed} is fixed (the demo set roll to ${num(t.after.roll, 1)}°): the Euler angles changed by ${change(t.jump)}.`;
}

export function createPanel(tools: PanelTools<GimbalLockParams>): DemoPanel<GimbalLockParams, GimbalLockOutputs> {
  let current: { order: EulerOrder; params: GimbalLockParams } | null = null;
  let pending: EulerAngles | null = null;

  const badge = h('span', { class: 'gl-badge' });
  const meter = h('meter', { class: 'gl-meter', min: 0, max: 1, low: 0.9, high: 0.985, optimum: 0 });
  const meterLabel = h('span', { class: 'gl-meter-label' });
  const explain = h('p', { class: 'gl-explain' });
  const indicator = h(
    'div',
    { class: 'gl-indicator', 'data-state': 'free' },
    h('div', { class: 'gl-indicator-head' }, h('span', { class: 'gl-indicator-title' }, 'Gimbal lock indicator'), badge),
    h('label', { class: 'gl-meter-row' }, meterLabel, meter),
    explain,
  );

  const last = h('p', { class: 'gl-last', 'aria-live': 'polite' });
  const table = h('table', { class: 'gl-turns' });
  const head = h('tr', {}, h('th', { scope: 'col' }, 'World axis'), h('th', { scope: 'col' }, 'Clockwise'), h('th', { scope: 'col' }, 'Counter-clockwise'));
  table.append(h('thead', {}, head));
  const body = h('tbody');
  for (const w of WORLD) {
    const cells = [-TURN_STEP, TURN_STEP].map((step) => {
      const b = h(
        'button',
        {
          type: 'button',
          class: 'chip gl-turn',
          'data-axis': w,
          'data-step': step,
          'aria-label': `${step > 0 ? '+' : '−'}${Math.abs(step)}° about ${w}: turn the quaternion ${step > 0 ? 'counter-clockwise' : 'clockwise'} about the world ${w} axis`,
        },
        `${step > 0 ? '+' : '−'}${Math.abs(step)}° about ${w}`,
      );
      b.addEventListener('click', () => {
        if (!current) return;
        const before = current.params;
        const t = turnJump({ yaw: before.yaw, pitch: before.pitch, roll: before.roll, order: current.order }, w, step);
        pending = t.after;
        last.textContent = turnNote(before, w, step, t);
        tools.set({ ...t.after });
      });
      return h('td', {}, b);
    });
    body.append(h('tr', {}, h('th', { scope: 'row' }, w), ...cells));
  }
  table.append(body);
  const turns = h(
    'div',
    { class: 'gl-turn-box', role: 'group', 'aria-label': 'Turn the quaternion about a world axis' },
    h('p', { class: 'gl-turn-title' }, `Turn the quaternion (right-hand pane) by ${TURN_STEP}° about a world axis`),
    table,
    last,
  );

  const element = h('div', { class: 'gl-panel' }, indicator, turns);

  return {
    element,
    update(p, o) {
      current = { order: p.order, params: { ...p } };
      // The note about the last turn stays while the angles are the ones that turn produced.
      if (pending && !(pending.yaw === p.yaw && pending.pitch === p.pitch && pending.roll === p.roll)) {
        last.textContent = '';
        pending = null;
      }
      indicator.dataset.state = o.state;
      badge.textContent = o.state === 'locked' ? 'Gimbal lock' : o.state === 'near' ? 'Near lock' : 'Free';
      meter.value = o.closeness;
      meterLabel.textContent = `|sin θ| = ${numKeep(o.closeness)}`;
      const l1 = p.order[0]!.toLowerCase();
      explain.textContent =
        o.state === 'locked'
          ? `The inner ring's axis lies along the outer ring's axis (${l1}). Yaw and roll now give the same turn${o.sense < 0 ? ' (in opposite senses)' : ''}; no slider turns the aircraft about the third direction. The quaternion buttons still turn it about any world axis.`
          : o.state === 'near'
            ? `The inner ring's axis is ${numKeep(o.fromLock, 1)}° from the line of the outer ring's axis. Turning about the third direction takes big swings of yaw and roll.`
            : 'The three rings turn about three independent axes: any small turn of the aircraft is a small change of the three angles.';
    },
  };
}
