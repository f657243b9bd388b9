// gimbal-lock's compute() and the quaternion turn buttons, checked against three.js's Euler and
// Quaternion: the orientation for every order, the lock for every order at ±90°, the two sliders
// that give the same turn at the lock, and the world-axis turns written back as Euler angles.
import fc from 'fast-check';
import { Euler, Quaternion, Vector3, type EulerOrder as ThreeOrder } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { angleChange, compute, dirWords, ORDERS, turnJump, type GimbalLockParams, type WorldAxisName } from '../../../src/demos/gimbal-lock/index.ts';
import { turnedAngles, turnNote } from '../../../src/demos/gimbal-lock/panel.ts';
import { defaults } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as GimbalLockParams;
const rad = (d: number): number => (d * Math.PI) / 180;

/** three.js's quaternion for yaw/pitch/roll as the first/middle/last angle of the order. */
function threeQ(yaw: number, pitch: number, roll: number, order: string): Quaternion {
  const byAxis: Record<string, number> = {};
  byAxis[order[0]!] = rad(yaw);
  byAxis[order[1]!] = rad(pitch);
  byAxis[order[2]!] = rad(roll);
  return new Quaternion().setFromEuler(new Euler(byAxis.X, byAxis.Y, byAxis.Z, order as ThreeOrder));
}

/** Angle in degrees between two orientations (q and −q the same). */
function apart(a: Quaternion, b: Quaternion): number {
  return (a.angleTo(b) * 180) / Math.PI;
}

const toThree = (q: readonly number[]): Quaternion => new Quaternion(q[1], q[2], q[3], q[0]);
const angleArb = fc.double({ min: -180, max: 180, noNaN: true });
const pitchArb = fc.double({ min: -89, max: 89, noNaN: true });

describe('gimbal-lock compute', () => {
  it('gives three.js’s orientation for all six orders', () => {
    fc.assert(
      fc.property(angleArb, pitchArb, angleArb, fc.constantFrom(...ORDERS), (yaw, pitch, roll, order) => {
        const o = compute({ yaw, pitch, roll, order });
        expect(apart(toThree(o.q), threeQ(yaw, pitch, roll, order))).toBeLessThan(1e-5);
      }),
      { numRuns: 300 },
    );
  });

  it('reports the lock exactly at pitch ±90° in every order, near it within 10°, and free far from it', () => {
    for (const order of ORDERS) {
      for (const pitch of [90, -90]) {
        const o = compute({ yaw: 25, pitch, roll: -40, order });
        expect(o.locked, `${order} ${pitch}`).toBe(true);
        expect(o.state).toBe('locked');
        expect(o.closeness).toBeCloseTo(1, 12);
        expect(o.reach).toBeLessThan(1e-9);
      }
      expect(compute({ yaw: 25, pitch: 85, roll: -40, order }).state).toBe('near');
      expect(compute({ yaw: 25, pitch: -81, roll: -40, order }).state).toBe('near');
      const free = compute({ yaw: 25, pitch: 30, roll: -40, order });
      expect(free.state).toBe('free');
      expect(free.closeness).toBeCloseTo(Math.sin(rad(30)), 12);
    }
  });

  it('at the lock the inner axis lies along the outer one, and the lost axis is perpendicular to both', () => {
    const o = compute({ yaw: -30, pitch: -90, roll: 20, order: 'ZYX' });
    const outer = new Vector3(...o.axisOuter);
    const inner = new Vector3(...o.axisInner);
    expect(Math.abs(outer.dot(inner))).toBeCloseTo(1, 12);
    const lost = new Vector3(...o.lostAxis);
    expect(lost.dot(outer)).toBeCloseTo(0, 12);
    expect(lost.dot(new Vector3(...o.axisMiddle))).toBeCloseTo(0, 12);
    // Away from the lock the inner ring still reaches the lost direction by |cos θ|.
    expect(compute({ yaw: -30, pitch: 50, roll: 20, order: 'ZYX' }).reach).toBeCloseTo(Math.cos(rad(50)), 12);
  });

  it('at pitch 90° yaw and roll give the same change of orientation (opposite senses), at −90° the same sense', () => {
    const at = (yaw: number, pitch: number, roll: number) => toThree(compute({ yaw, pitch, roll, order: 'ZYX' }).q);
    expect(apart(at(20, 90, 0), at(0, 90, -20))).toBeLessThan(1e-5);
    expect(apart(at(20, -90, 0), at(0, -90, 20))).toBeLessThan(1e-5);
    expect(compute({ yaw: 0, pitch: 90, roll: 0, order: 'ZYX' }).sense).toBe(-1);
    expect(compute({ yaw: 0, pitch: -90, roll: 0, order: 'ZYX' }).sense).toBe(1);
    // The same in three.js's own terms.
    expect(apart(threeQ(20, 90, 0, 'ZYX'), threeQ(0, 90, -20, 'ZYX'))).toBeLessThan(1e-5);
    // Away from the lock the two sliders differ.
    expect(apart(at(20, 30, 0), at(0, 30, -20))).toBeGreaterThan(5);
  });

  it('says the lock in words', () => {
    const p = { ...base, yaw: 0, pitch: 90, roll: 0, order: 'ZYX' as const };
    const words = demo.describe(p, compute(p));
    expect(words).toContain('gimbal lock');
    expect(words).toContain('both turn the aircraft about z');
    // It said "far from gimbal lock" for every pitch up to 79.99°, where a 10° turn already swings
    // yaw and roll by 30° and more; now it says how far: 90° − 35° = 55°.
    expect(demo.describe(base, compute(base))).toContain('55° from gimbal lock (|sin θ| = 0.574)');
  });
});

describe('gimbal-lock quaternion turns', () => {
  it('turning about a world axis and writing back Euler angles gives three.js’s turned orientation, locked or not', () => {
    const axes: [number, number, number][] = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ];
    fc.assert(
      fc.property(angleArb, fc.constantFrom(-90, -80, -35, 0, 60, 90, 17.5), angleArb, fc.constantFrom(...ORDERS), fc.constantFrom(0, 1, 2), fc.constantFrom(-10, 10), (yaw, pitch, roll, order, k, step) => {
        const before = compute({ yaw, pitch, roll, order });
        const next = turnedAngles(before.q, order, axes[k]!, step);
        expect(next.pitch).toBeGreaterThanOrEqual(-90);
        expect(next.pitch).toBeLessThanOrEqual(90);
        expect(Math.abs(next.yaw)).toBeLessThanOrEqual(180);
        expect(Math.abs(next.roll)).toBeLessThanOrEqual(180);
        const expected = new Quaternion().setFromAxisAngle(new Vector3(...axes[k]!), rad(step)).multiply(threeQ(yaw, pitch, roll, order));
        // Four decimals of a degree in the link: the orientation agrees to well under a thousandth of a degree.
        expect(apart(threeQ(next.yaw, next.pitch, next.roll, order), expected)).toBeLessThan(1e-3);
      }),
      { numRuns: 300 },
    );
  });

  it('near the lock a small turn needs large swings of yaw and roll, far from it small ones', () => {
    const near = compute({ yaw: -30, pitch: -80, roll: 20, order: 'ZYX' });
    const n = turnedAngles(near.q, 'ZYX', [1, 0, 0], 10);
    expect(Math.abs(n.yaw - -30)).toBeGreaterThan(25);
    expect(Math.abs(n.roll - 20)).toBeGreaterThan(25);
    const far = compute({ yaw: -30, pitch: -30, roll: 20, order: 'ZYX' });
    const f = turnedAngles(far.q, 'ZYX', [1, 0, 0], 10);
    for (const d of [f.yaw - -30, f.pitch - -30, f.roll - 20]) expect(Math.abs(d)).toBeLessThanOrEqual(10.001);
  });
});

const WORLD: Record<WorldAxisName, Vector3> = { x: new Vector3(1, 0, 0), y: new Vector3(0, 1, 0), z: new Vector3(0, 0, 1) };
/** Edge cases first: the lock itself, the values next to it the text field and the buttons can give, the "near" boundary. */
const pitchEdge = fc.oneof(
  fc.constantFrom(90, -90, 89.9999, -89.9999, 89.998, -89.998, 80, -80, 79.99, -79.99, 0, 45, -45),
  fc.double({ min: -90, max: 90, noNaN: true }),
);
const angleEdge = fc.oneof(fc.constantFrom(180, -180, 0, 90, -90, 179.99), angleArb);

/** The lock verdict from its definition: the middle angle θ is ±90° (to 1e-4°), near within 10° of it. */
function expectedState(pitch: number): 'locked' | 'near' | 'free' | 'either' {
  const d = 90 - Math.abs(pitch);
  if (d < 5e-5) return 'locked';
  if (d < 1e-4 + 1e-9) return 'either';
  return d <= 10 ? 'near' : 'free';
}

describe('gimbal-lock verdicts', () => {
  it('calls the state locked only at pitch ±90°, near within 10° of it, free otherwise, in every order', () => {
    fc.assert(
      fc.property(angleEdge, pitchEdge, angleEdge, fc.constantFrom(...ORDERS), (yaw, pitch, roll, order) => {
        const o = compute({ yaw, pitch, roll, order });
        const want = expectedState(pitch);
        if (want !== 'either') expect(o.state, `${order} pitch ${pitch}`).toBe(want);
        expect(o.locked).toBe(o.state === 'locked');
        // The lock in three.js's terms: the inner ring's axis (the last axis turned by the first two
        // turns) lies along the outer ring's axis exactly when the state is locked.
        const outer = new Vector3(...o.axisOuter);
        const partial = new Quaternion()
          .setFromAxisAngle(WORLD[order[0]!.toLowerCase() as WorldAxisName], rad(yaw))
          .multiply(new Quaternion().setFromAxisAngle(WORLD[order[1]!.toLowerCase() as WorldAxisName], rad(pitch)));
        const inner = WORLD[order[2]!.toLowerCase() as WorldAxisName].clone().applyQuaternion(partial);
        inner.toArray().forEach((x, i) => expect(o.axisInner[i]).toBeCloseTo(x, 9));
        const between = (Math.acos(Math.min(1, Math.abs(outer.dot(inner)))) * 180) / Math.PI;
        // "… is X° from the line of the outer ring's axis" (the panel) and "X° from gimbal lock" (describe).
        expect(o.fromLock).toBeCloseTo(90 - Math.abs(pitch), 5);
        expect(Math.abs(o.fromLock - between)).toBeLessThan(1e-5);
        // "the nose points along …"
        new Vector3(1, 0, 0).applyQuaternion(threeQ(yaw, pitch, roll, order)).toArray().forEach((x, i) => expect(o.nose[i]).toBeCloseTo(x, 9));
      }),
      { numRuns: 600 },
    );
  });

  it('near the lock the words never round |sin θ| to 1 or the reach of roll to 0', () => {
    // Old: pitch 89.998° was "Locked: |sin θ| = 1. The inner axis lies along the outer axis.", and
    // pitch 89.99° "Near: |sin θ| = 1; … reaches 0 of its speed".
    const at = (pitch: number) => {
      const p = { ...base, pitch };
      const o = compute(p);
      return { o, words: demo.describe(p, o), gimbal: demo.readouts(p, o).find((r) => r.label === 'Gimbal lock')! };
    };
    const a = at(89.998);
    expect(a.o.state).toBe('near');
    expect(a.words).toContain('close to gimbal lock, 0.002° from it (|sin θ| = 0.999999999)');
    const b = at(89.99);
    expect('text' in b.gimbal && b.gimbal.text).toBe(`Near: |sin θ| = 0.99999998; only roll turns the aircraft about ${dirWords(b.o.lostAxis)}, by 0.0002° for each degree of roll.`);
    fc.assert(
      fc.property(angleEdge, pitchEdge, angleEdge, fc.constantFrom(...ORDERS), (yaw, pitch, roll, order) => {
        const p = { yaw, pitch, roll, order };
        const o = compute(p);
        const words = demo.describe(p, o);
        if (o.state === 'locked') {
          expect(words).toContain('gimbal lock: yaw and roll now both turn the aircraft about');
          return;
        }
        const m = /\(\|sin θ\| = ([\d.]+)\)/.exec(words)!;
        expect(m[1]).not.toBe('1');
        expect(Math.abs(Number(m[1]) - Math.abs(Math.sin(rad(pitch))))).toBeLessThan(1e-3);
        const text = demo.readouts(p, o).find((r) => r.label === 'Gimbal lock')!;
        const reach = /by ([\d.]+)° for each degree of roll/.exec('text' in text ? text.text : '')!;
        expect(reach[1]).not.toBe('0');
        expect(Math.abs(Number(reach[1]) - Math.cos(rad(pitch)))).toBeLessThan(1e-3);
        expect(words).toContain(o.state === 'near' ? 'close to gimbal lock' : 'from gimbal lock');
      }),
      { numRuns: 400 },
    );
  });

  it('at the lock, "in the same sense" and "in opposite senses" are what three.js does with yaw and roll', () => {
    fc.assert(
      fc.property(angleEdge, fc.constantFrom(90, -90), angleEdge, fc.constantFrom(...ORDERS), (yaw, pitch, roll, order) => {
        const p = { yaw, pitch, roll, order };
        const o = compute(p);
        expect(o.state).toBe('locked');
        const same = demo.describe(p, o).includes('(in the same sense)');
        expect(same).toBe(!demo.describe(p, o).includes('(in opposite senses)'));
        // Yaw +7° is roll +7° (same sense) or roll −7° (opposite senses), in three.js.
        const s = same ? 1 : -1;
        expect(apart(threeQ(yaw + 7, pitch, roll, order), threeQ(yaw, pitch, roll + 7 * s, order))).toBeLessThan(1e-5);
        expect(apart(threeQ(yaw + 7, pitch, roll, order), threeQ(yaw, pitch, roll - 7 * s, order))).toBeGreaterThan(1);
      }),
      { numRuns: 200 },
    );
  });
});

describe('gimbal-lock turn buttons: the jumps of the three angles', () => {
  it("the article's scenario, the preset near the lock: +10° about x moves yaw −29.6°, roll +30.4°; −10° moves them +59.6°, −60.4°", () => {
    const preset = demo.presets!.find((p) => p.label.startsWith('Near lock'))!.params;
    expect(preset).toEqual({ yaw: -30, pitch: -80, roll: 20, order: 'ZYX' });
    const s = { yaw: -30, pitch: -80, roll: 20, order: 'ZYX' as const };
    const plus = turnJump(s, 'x', 10);
    expect(plus.after).toEqual({ yaw: -59.6187, pitch: -72.7017, roll: 50.3813 });
    expect([plus.jump.yaw, plus.jump.pitch, plus.jump.roll].map((x) => x.toFixed(1))).toEqual(['-29.6', '7.3', '30.4']);
    const minus = turnJump(s, 'x', -10);
    expect([minus.jump.yaw, minus.jump.pitch, minus.jump.roll].map((x) => x.toFixed(1))).toEqual(['59.6', '-0.0', '-60.4']);
    const p = { ...base, ...s };
    expect(turnNote(p, 'x', 10, plus)).toBe('Turned +10° about x. The Euler angles had to change by yaw −29.6°, pitch +7.3°, roll +30.4°.');
    expect(turnNote(p, 'x', -10, minus)).toBe('Turned −10° about x. The Euler angles had to change by yaw +59.6°, pitch 0°, roll −60.4°.');
  });

  it('a change across ±180° is a change by the turn, not by 350° (the old note said yaw −350°)', () => {
    expect(angleChange(175, -175)).toBe(10);
    expect(angleChange(-175, 175)).toBe(-10);
    expect(angleChange(180, -180)).toBe(0);
    const s = { yaw: 175, pitch: 0, roll: 0, order: 'ZYX' as const };
    const t = turnJump(s, 'z', 10);
    expect(t.after.yaw).toBe(-175);
    expect(turnNote({ ...base, ...s }, 'z', 10, t)).toBe('Turned +10° about z. The Euler angles had to change by yaw +10°, pitch 0°, roll 0°.');
  });

  it('onto the lock the note says the angles are one choice of many, and which sum is fixed', () => {
    // −10° about y from pitch −80° (yaw 0, roll 0, ZYX) lands on pitch −90°.
    const s = { yaw: 0, pitch: -80, roll: 0, order: 'ZYX' as const };
    const t = turnJump(s, 'y', -10);
    expect(t.after.pitch).toBe(-90);
    expect(t.state).toBe('locked');
    expect(turnNote({ ...base, ...s }, 'y', -10, t)).toBe(
      'Turned −10° about y. The new orientation is at the gimbal lock, where only yaw + roll is fixed (the demo set roll to 0°): the Euler angles changed by yaw 0°, pitch −10°, roll 0°.',
    );
    // Only yaw + roll is fixed there (three.js): yaw +20°, roll −20° is the same orientation.
    expect(apart(threeQ(20, -90, -20, 'ZYX'), threeQ(0, -90, 0, 'ZYX'))).toBeLessThan(1e-5);
    const up = turnJump({ yaw: 0, pitch: 80, roll: 0, order: 'ZYX' }, 'y', 10);
    expect(up.state).toBe('locked');
    expect(turnNote({ ...base, yaw: 0, pitch: 80, roll: 0 }, 'y', 10, up)).toContain('where only yaw − roll is fixed');
    expect(apart(threeQ(20, 90, 20, 'ZYX'), threeQ(0, 90, 0, 'ZYX'))).toBeLessThan(1e-5);
  });

  it('the jumps are the change, as a turn, to the only angles (three.js) of the new orientation, and the note says them', () => {
    fc.assert(
      fc.property(angleEdge, pitchEdge, angleEdge, fc.constantFrom(...ORDERS), fc.constantFrom<WorldAxisName>('x', 'y', 'z'), fc.constantFrom(-10, 10), (yaw, pitch, roll, order, axis, step) => {
        // The state as the link holds it (four decimals).
        const s = { yaw: Number(yaw.toFixed(4)), pitch: Number(pitch.toFixed(4)), roll: Number(roll.toFixed(4)), order };
        const t = turnJump(s, axis, step);
        const expected = new Quaternion().setFromAxisAngle(WORLD[axis], rad(step)).multiply(threeQ(s.yaw, s.pitch, s.roll, order));
        expect(apart(threeQ(t.after.yaw, t.after.pitch, t.after.roll, order), expected)).toBeLessThan(1e-3);
        for (const k of ['yaw', 'pitch', 'roll'] as const) {
          expect(t.jump[k]).toBeGreaterThan(-180 - 1e-9);
          expect(t.jump[k]).toBeLessThanOrEqual(180);
          // before + jump = after, up to whole turns
          const r = (((s[k] + t.jump[k] - t.after[k]) % 360) + 360) % 360;
          expect(Math.min(r, 360 - r)).toBeLessThan(1e-9);
        }
        const note = turnNote({ ...base, ...s }, axis, step, t);
        expect(note.startsWith(`Turned ${step > 0 ? '+' : '−'}10° about ${axis}.`)).toBe(true);
        const nums = [...note.matchAll(/(yaw|pitch|roll) ([+−]?[\d.]+)°/g)].map((m) => [m[1], Number(m[2]!.replace('−', '-'))] as const);
        for (const [k, v] of nums.slice(-3)) expect(Math.abs(v - t.jump[k as 'yaw'])).toBeLessThanOrEqual(0.05 + 1e-9);
        if (t.state === 'locked') {
          expect(note).toContain('at the gimbal lock, where only');
          return;
        }
        expect(note).toContain('had to change by');
        // Off the lock the angles are unique up to whole turns: three.js's own Euler angles of the
        // new orientation are the same, so no other slider setting needed a smaller jump.
        const byAxis = new Euler().setFromQuaternion(expected, order);
        const three: Record<string, number> = { X: (byAxis.x * 180) / Math.PI, Y: (byAxis.y * 180) / Math.PI, Z: (byAxis.z * 180) / Math.PI };
        const mine = { yaw: t.after.yaw, pitch: t.after.pitch, roll: t.after.roll };
        const theirs = { yaw: three[order[0]!]!, pitch: three[order[1]!]!, roll: three[order[2]!]! };
        // Near the lock yaw and roll are ill-conditioned in three.js's formulas: compare where |pitch| ≤ 89°.
        if (Math.abs(theirs.pitch) <= 89) {
          for (const k of ['yaw', 'pitch', 'roll'] as const) expect(Math.abs(angleChange(mine[k], theirs[k]))).toBeLessThan(0.01);
        }
      }),
      { numRuns: 500 },
    );
  });
});
