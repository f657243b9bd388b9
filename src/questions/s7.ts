// Beyond the paper (demos gimbal-lock, interpolation, composition and hypersphere): gimbal lock and the order of Euler
// angles, slerp against nlerp, PQ against QP, and points of the 3-sphere.
import { degToRad, fromAxisAngle, multiply, radToDeg, rotateVector, sameRotation, scale, type Quat, type Vec3 } from '../math/index.ts';
import gimbalLock, { quatOf } from '../demos/gimbal-lock/index.ts';
import hypersphere from '../demos/hypersphere/index.ts';
import { rotationAngleBetween } from '../demos/interpolation/index.ts';
import { field, taskOf } from './check.ts';
import { choices, defineQuestion, defineSetDemo } from './define.ts';
import type { Rng } from './seed.ts';
import type { QuestionDef } from './types.ts';
import { BASIS, UNIT_NAMES, asNumber, asQuat, asVector, clean, EXACT_MATCH, hiding, m, ROTATION_MATCH, signed, texDeg, texN, texQ, texV, within, wordsN, wordsQ, wordsV } from './words.ts';

/** An angle in degrees brought into (−180°, 180°]. */
const wrap = (a: number): number => {
  const r = ((((a + 180) % 360) + 360) % 360) - 180;
  return r === -180 ? 180 : r;
};

const Z: Vec3 = [0, 0, 1];
const Y: Vec3 = [0, 1, 0];
const X: Vec3 = [1, 0, 0];
const turn = (axis: Vec3, deg: number): Quat => fromAxisAngle(axis, degToRad(deg));

const GIMBAL_TOL = 0.001;

const sameOrientation = defineSetDemo({
  id: 's7-gimbal-same-orientation',
  section: 's7',
  kind: 'set-demo',
  demo: 'gimbal-lock',
  model: gimbalLock,
  mistakes: ['euler-sum', 'given-changed'],
  draw(r) {
    const pitch = r.pick([90, -90]);
    const yaw = 10 * r.int(-15, 15);
    const roll = 10 * r.int(-15, 15);
    let newYaw: number;
    do newYaw = 10 * r.int(-15, 15);
    while (newYaw === yaw || wrap(2 * (newYaw - yaw)) === 0);
    const difference = wrap(newYaw - yaw + roll);
    const sum = wrap(yaw + roll - newYaw);
    const [rightRoll, wrongRoll] = pitch > 0 ? [difference, sum] : [sum, difference];
    const q = quatOf({ yaw, pitch, roll, order: 'ZYX' });
    const kept = pitch > 0 ? 'the difference ψ − φ' : 'the sum ψ + φ';
    return {
      prompt: `In the order ZYX the aircraft is at yaw ${m(`\\psi = ${texDeg(yaw)}`)}, pitch ${m(`\\theta = ${texDeg(pitch)}`)} and roll ${m(`\\varphi = ${texDeg(roll)}`)}: gimbal lock. Set the yaw to ${m(texDeg(newYaw))}, keep the pitch at ${m(texDeg(pitch))}, and find the roll that puts the aircraft back in the same orientation: its quaternion ${m(`q = ${texQ(clean(q))}`)} (or ${m('-q')}) to within ${GIMBAL_TOL} in each part.`,
      params: { yaw, pitch, roll, order: 'ZYX' },
      answer: {
        type: 'demo',
        task: {
          requires: { yaw: newYaw, pitch, order: 'ZYX' },
          tolerance: GIMBAL_TOL,
          target: [...q, wrongRoll],
          examples: { right: { yaw: newYaw, roll: rightRoll }, wrong: [{ mistake: 'euler-sum', params: { yaw: newYaw, roll: wrongRoll } }] },
        },
      },
      hint: `At pitch ${pitch}° yaw and roll turn about the same line, so only ${kept} matters. Keep it as it was.`,
      right: `Right: at pitch ${pitch}° only ${kept} matters, and roll ${rightRoll}° keeps it.`,
      solution: [
        pitch > 0 ? `q_z(\\psi)\\,q_y(90^\\circ)\\,q_x(\\varphi) = q_z(\\psi - \\varphi)\\,q_y(90^\\circ)` : `q_z(\\psi)\\,q_y(-90^\\circ)\\,q_x(\\varphi) = q_z(\\psi + \\varphi)\\,q_y(-90^\\circ)`,
        pitch > 0
          ? `${texDeg(newYaw)} - \\varphi' = ${texDeg(yaw)} - ${signed(texDeg(roll))} \\Rightarrow \\varphi' = ${texDeg(rightRoll)}`
          : `${texDeg(newYaw)} + \\varphi' = ${texDeg(yaw)} + ${signed(texDeg(roll))} \\Rightarrow \\varphi' = ${texDeg(rightRoll)}`,
      ],
    };
  },
  judge(variant, o, p) {
    const t = taskOf(variant).target;
    const target = t.slice(0, 4) as unknown as Quat;
    if (sameRotation(o.q, target, GIMBAL_TOL)) return { correct: true, feedback: variant.right };
    if (Math.abs(wrap(p.roll - t[4]!)) < 0.5) {
      const [kept, shared] = p.pitch > 0 ? ['the sum ψ + φ', 'the difference ψ − φ'] : ['the difference ψ − φ', 'the sum ψ + φ'];
      return { correct: false, mistake: 'euler-sum', feedback: `That keeps ${kept}. At pitch ${p.pitch}° yaw and roll share ${shared}: q_z(ψ) q_y(${p.pitch}°) q_x(φ) = q_z(ψ ${p.pitch > 0 ? '−' : '+'} φ) q_y(${p.pitch}°).` };
    }
    return { correct: false, feedback: `Not the same orientation yet (the nose points along ${wordsV(clean(o.nose))}). ${variant.hint}` };
  },
});

const eulerOrder = defineQuestion({
  id: 's7-euler-order',
  section: 's7',
  kind: 'compute',
  demo: 'gimbal-lock',
  mistakes: ['euler-order', 'full-angle'],
  draw(r) {
    const yaw = r.pick([90, -90, 180]);
    const pitch = r.pick([90, -90, 0]);
    const roll = r.pick([90, -90]);
    const [qz, qy, qx] = [turn(Z, yaw), turn(Y, pitch), turn(X, roll)];
    const q = clean(quatOf({ yaw, pitch, roll, order: 'ZYX' }));
    const reversed = clean(multiply(qx, multiply(qy, qz)));
    const full = clean(multiply(turn(Z, 2 * yaw), multiply(turn(Y, 2 * pitch), turn(X, 2 * roll))));
    return {
      prompt: `In the order ZYX, yaw ${m('\\psi')}, pitch ${m('\\theta')} and roll ${m('\\varphi')} give ${m('q = q_z(\\psi)\\,q_y(\\theta)\\,q_x(\\varphi)')}, with ${m('q_u(\\alpha) = \\cos\\tfrac{\\alpha}{2} + u\\sin\\tfrac{\\alpha}{2}')}. Compute ${m('q')} for ${m(`\\psi = ${texDeg(yaw)}`)}, ${m(`\\theta = ${texDeg(pitch)}`)}, ${m(`\\varphi = ${texDeg(roll)}`)}.`,
      params: { yaw, pitch, roll, order: 'ZYX' },
      hide: hiding(['Quaternion'], false),
      answer: {
        type: 'fields',
        fields: [field('q', 'q =', 'quaternion', asQuat(q), ROTATION_MATCH, [
          { id: 'euler-order', value: asQuat(reversed), feedback: 'That is q_x(φ) q_y(θ) q_z(ψ), the three turns multiplied in the other order. In ZYX the yaw about z is the left factor: q = q_z(ψ) q_y(θ) q_x(φ), and the product does not commute.' },
          { id: 'full-angle', value: asQuat(full), feedback: 'That puts the whole angles into the three quaternions. Each one holds half of its turn: q_z(ψ) = cos(ψ/2) + k sin(ψ/2).' },
        ])],
      },
      hint: 'Write each of the three quaternions with its half angle, then multiply them from the left, two at a time, with eq. 6.',
      right: `Right: q = ${wordsQ(q)} (or its negative).`,
      solution: [
        `q_z(${texDeg(yaw)}) = ${texQ(clean(qz))},\\quad q_y(${texDeg(pitch)}) = ${texQ(clean(qy))},\\quad q_x(${texDeg(roll)}) = ${texQ(clean(qx))}`,
        `q = q_z\\,q_y\\,q_x = ${texQ(q)}`,
      ],
    };
  },
});

/** Two orientations about one axis, the turn between them neither small nor near a half-turn. */
function sameAxisPair(r: Rng): { axis: Vec3; angleA: number; angleB: number } {
  const axis = r.pick<Vec3>([Z, X, Y, [1, 1, 1]]);
  for (;;) {
    const angleA = 10 * r.int(-18, 18);
    const angleB = 10 * r.int(-36, 36);
    const d = Math.abs(angleB - angleA) % 360;
    if (d >= 20 && d <= 340 && Math.abs(d - 180) >= 20) return { axis, angleA, angleB };
  }
}

const slerpSpeed = defineQuestion({
  id: 's7-slerp-speed',
  section: 's7',
  kind: 'predict',
  demo: 'interpolation',
  mistakes: ['half-of-turn', 'long-way'],
  draw(r) {
    const { axis, angleA, angleB } = sameAxisPair(r);
    const qA = turn(axis, angleA);
    const qB = turn(axis, angleB);
    const speed = Math.round(rotationAngleBetween(qA, qB) * 1e9) / 1e9;
    return {
      prompt: `A turns by ${m(texDeg(angleA))} and B by ${m(texDeg(angleB))}, both about ${m(`\\hat u = ${texV(axis)}`)}. As ${m('t')} runs from 0 to 1, how fast does slerp turn the aircraft, in degrees per unit of ${m('t')}?`,
      params: { axisA: axis, angleA, axisB: axis, angleB, t: 0.5, method: 'slerp' },
      hide: hiding(['Shorter arc', 'slerp'], true),
      answer: {
        type: 'fields',
        fields: [field('speed', 'speed =', 'number', asNumber(speed), EXACT_MATCH, [
          { id: 'half-of-turn', value: asNumber(speed / 2), feedback: `That is Ω, the angle between A and B on the sphere of unit quaternions (cos Ω = A·B). A quaternion holds half its turn, so the aircraft turns by 2Ω = ${speed}°.` },
          { id: 'long-way', value: asNumber(360 - speed), feedback: `That is the long way round, 360° − ${speed}°. slerp takes the shorter arc: when A·B < 0 it uses −B, the same rotation as B.` },
        ])],
      },
      hint: 'slerp moves at a steady pace, so its speed is the whole turn from A to B, taken the short way.',
      right: `Right: slerp turns at a constant ${speed}° per unit of t, the short turn from A to B.`,
      solution: [
        `B\\,A^{*}\\ \\text{turns by}\\ ${texDeg(angleB)} - ${signed(texDeg(angleA))} = ${texDeg(angleB - angleA)}\\ \\text{about}\\ \\hat u`,
        `\\cos\\Omega = \\lvert A\\cdot B\\rvert = ${texN(Math.cos(degToRad(speed / 2)))},\\quad \\text{the short way: } 2\\Omega = ${texDeg(speed)}`,
      ],
    };
  },
});

const nlerpAgainstSlerp = defineQuestion({
  id: 's7-nlerp-vs-slerp',
  section: 's7',
  kind: 'choose',
  demo: 'interpolation',
  mistakes: ['misconception', 'long-way'],
  draw(r) {
    const { axis, angleA, angleB } = sameAxisPair(r);
    return {
      prompt: `A turns by ${m(texDeg(angleA))} and B by ${m(texDeg(angleB))} about ${m(texV(axis))}. How does nlerp, ${m('\\frac{(1-t)A + tB}{\\lvert (1-t)A + tB\\rvert}')}, compare with slerp from A to B?`,
      params: { axisA: axis, angleA, axisB: axis, angleB, t: 0.5, method: 'nlerp' },
      answer: choices(
        r,
        { id: 'same-path', text: 'The same path, but nlerp is faster in the middle and slower at the ends.', explanation: 'nlerp moves along the straight chord from A to B and pushes each point out to the sphere: the same great arc, but equal steps along the chord are unequal steps along the arc. slerp keeps a steady speed.' },
        [
          { id: 'chord', text: 'A different path: nlerp cuts through the inside of the sphere.', mistake: 'misconception', explanation: 'Dividing by the length puts every point back on the unit sphere, on the same great arc as slerp; only the speed along it differs.' },
          { id: 'identical', text: 'Nothing: they give the same orientation at every t.', mistake: 'misconception', explanation: 'They agree at t = 0, ½ and 1 only. In between nlerp lags near the ends and hurries in the middle: watch the speed plot.' },
          { id: 'long-way', text: 'nlerp takes the short way round and slerp the long way.', mistake: 'long-way', explanation: 'Both use −B when A·B < 0 (the same rotation as B), and both turn the short way.' },
        ],
      ),
      hint: 'Play t in the demo and watch the three markers and the speed plot.',
      right: 'Right.',
      solution: [`\\operatorname{slerp}(A,B;t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}A + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}B:\\ \\text{constant speed } 2\\Omega`],
    };
  },
});

const NOSE: Vec3 = [1, 0, 0];

const pqAgainstQp = defineQuestion({
  id: 's7-pq-qp',
  section: 's7',
  kind: 'predict',
  demo: 'composition',
  mistakes: ['other-order'],
  draw(r) {
    for (;;) {
      const a = r.int(0, 2);
      const b = (a + r.int(1, 2)) % 3;
      const [angleP, angleQ] = [r.pick([90, -90, 180]), r.pick([90, -90, 180])];
      const P = turn(BASIS[a]!, angleP);
      const Q = turn(BASIS[b]!, angleQ);
      const w = clean(rotateVector(multiply(P, Q), NOSE));
      const wrong = clean(rotateVector(multiply(Q, P), NOSE));
      if (w.every((x, i) => Math.abs(x - wrong[i]!) < 0.1)) continue;
      const afterQ = clean(rotateVector(Q, NOSE));
      return {
        prompt: `${m('P')} turns by ${m(texDeg(angleP))} about ${m(UNIT_NAMES[a]!)} and ${m('Q')} by ${m(texDeg(angleQ))} about ${m(UNIT_NAMES[b]!)}, both about the world's fixed axes. The aircraft's nose points along ${m('x = (1, 0, 0)')}. Where does it point after the rotation ${m('PQ')}, that is ${m('w = (PQ)\\,v\\,(PQ)^{*}')}? Each component to within 0.01.`,
        params: { axisP: BASIS[a]!, angleP, axisQ: BASIS[b]!, angleQ, frame: 'world', progress: 2 },
        hide: hiding(['PQ', 'QP', 'Difference', 'Apart by'], true),
        answer: {
          type: 'fields',
          fields: [field('w', 'w =', 'vector', asVector(w), within(0.01), [
            { id: 'other-order', value: asVector(wrong), feedback: `That is where QP takes the nose: P first, then Q. In PQ the factor on the right acts first, (PQ) v (PQ)* = P (Q v Q*) P*: Q turns the nose to ${wordsV(afterQ)}, then P turns that.` },
          ])],
        },
        hint: 'Turn the nose by Q first, then turn the result by P.',
        right: `Right: Q takes the nose to ${wordsV(afterQ)}, then P takes it to ${wordsV(w)}.`,
        solution: [`(PQ)\\,v\\,(PQ)^{*} = P\\,(Q\\,v\\,Q^{*})\\,P^{*}`, `Q\\,v\\,Q^{*} = ${texV(afterQ)},\\qquad P\\,${texV(afterQ)}\\,P^{*} = ${texV(w)}`],
      };
    }
  },
});

const DISTANCE_TOL = 0.01;

/** A turn θ (degrees) whose projected distance tan(θ/4), its inverse and the tan(θ/2) slip are all told apart. */
function distanceTask(r: Rng): { theta: number; d: number; minusAngle: number; quarterAngle: number } {
  for (;;) {
    const theta = r.int(20, 300);
    const d = Number(Math.tan(degToRad(theta / 4)).toFixed(3));
    const minusAngle = radToDeg(4 * Math.atan(1 / d));
    const quarterAngle = radToDeg(2 * Math.atan(d));
    const at = (angle: number): number => Math.tan(degToRad(angle / 4));
    const apart = [at(minusAngle), at(quarterAngle), 1 / at(quarterAngle), Math.tan(degToRad(minusAngle / 2))].every((x) => Math.abs(x - d) > 5 * DISTANCE_TOL);
    if (apart && Math.abs(theta - 180) > 30) return { theta, d, minusAngle, quarterAngle };
  }
}

const sphereDistance = defineSetDemo({
  id: 's7-3sphere-distance',
  section: 's7',
  kind: 'set-demo',
  demo: 'hypersphere',
  model: hypersphere,
  mistakes: ['minus-q', 'quarter-angle'],
  draw(r) {
    const { theta, d, minusAngle, quarterAngle } = distanceTask(r);
    return {
      prompt: `Set the angle ${m('\\theta')} so that ${m('q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2}')} projects to a point ${m('p = \\frac{(q_1,\\,q_2,\\,q_3)}{1 + q_0}')} at distance ${m(texN(d))} from the centre, to within ${DISTANCE_TOL}.`,
      params: { angle: 0 },
      answer: {
        type: 'demo',
        task: {
          requires: {},
          tolerance: DISTANCE_TOL,
          target: [d],
          examples: {
            right: { angle: theta },
            wrong: [
              { mistake: 'minus-q', params: { angle: minusAngle } },
              { mistake: 'quarter-angle', params: { angle: quarterAngle } },
            ],
          },
        },
      },
      hint: 'The readout Distance shows |p|; the point runs out along û as θ grows.',
      right: `Right: |p| = tan(θ/4) = ${wordsN(d)}.`,
      solution: [`\\lvert p\\rvert = \\tan\\tfrac{\\theta}{4} = ${texN(d)} \\Rightarrow \\theta = 4\\arctan ${texN(d)} = ${texDeg(theta)}`],
    };
  },
  judge(variant, o, p) {
    const d = taskOf(variant).target[0]!;
    if (o.distance === null) return { correct: false, feedback: 'At 360° q = −1, which the projection sends to infinity.' };
    if (Math.abs(o.distance - d) <= DISTANCE_TOL) return { correct: true, feedback: variant.right };
    if (o.minusDistance !== null && Math.abs(o.minusDistance - d) <= DISTANCE_TOL) {
      return { correct: false, mistake: 'minus-q', feedback: `That puts −q, the grey point, at ${wordsN(d)}; q itself is at ${wordsN(o.distance)}, on the other side of the centre at 1/|p|.` };
    }
    if (p.angle < 180 && Math.abs(Math.tan(degToRad(p.angle / 2)) - d) <= DISTANCE_TOL) {
      return { correct: false, mistake: 'quarter-angle', feedback: `That makes tan(θ/2) = ${wordsN(d)}. q holds half the turn, and the projection halves it again: |p| = tan(θ/4), here ${wordsN(o.distance)}.` };
    }
    return { correct: false, feedback: `|p| = ${wordsN(o.distance)} here. ${variant.hint}` };
  },
});

/** Points p with rational |p|, whose quaternion has rational parts: q₀ = (1 − |p|²)/(1 + |p|²), q⃗ = 2p/(1 + |p|²). */
function projectedPoint(r: Rng): Vec3 {
  const sign = r.sign();
  const e = r.int(0, 2);
  if (r.next() < 0.3) {
    const f = (e + 1) % 3;
    return BASIS[e]!.map((x, i) => sign * 0.5 * x + (i === f ? r.sign() * 0.5 : 0)) as unknown as Vec3;
  }
  const d = r.pick([0.5, 2, 1 / 3, 3]);
  return BASIS[e]!.map((x) => sign * d * x) as unknown as Vec3;
}

const spherePoint = defineQuestion({
  id: 's7-3sphere-point',
  section: 's7',
  kind: 'compute',
  demo: 'hypersphere',
  mistakes: ['minus-q', 'not-unit'],
  draw(r) {
    const p = projectedPoint(r);
    const p2 = p[0] ** 2 + p[1] ** 2 + p[2] ** 2;
    const q: Quat = clean([(1 - p2) / (1 + p2), ...p.map((x) => (2 * x) / (1 + p2))] as unknown as Quat);
    const length = Math.sqrt(p2);
    return {
      prompt: `The unit quaternions are projected from ${m('-1')} into space by ${m('p = \\frac{(q_1,\\,q_2,\\,q_3)}{1 + q_0}')}. Which unit quaternion ${m('q')} lands at ${m(`p = ${texV(p)}`)}?`,
      params: { axis: p, angle: radToDeg(4 * Math.atan(length)) },
      hide: hiding(['Quaternion'], false, false),
      answer: {
        type: 'fields',
        fields: [field('q', 'q =', 'quaternion', asQuat(q), EXACT_MATCH, [
          { id: 'minus-q', value: asQuat(scale(q, -1)), feedback: `That is −q, the other quaternion of the same rotation. As points of the 3-sphere q and −q are different: −q lands at p/|p|², on the other side of the centre.` },
          { id: 'not-unit', value: [1 - p2, 2 * p[0], 2 * p[1], 2 * p[2]], feedback: `That has the right direction but is not of length 1: divide every part by 1 + |p|² = ${wordsN(1 + p2)}.` },
        ])],
      },
      hint: 'Write q₀ and q⃗ = |q⃗| p/|p|, and use q₀² + |q⃗|² = 1 with |p| = |q⃗|/(1 + q₀).',
      right: `Right: q = ${wordsQ(q)}.`,
      solution: [
        `\\lvert p\\rvert^2 = ${texN(p2)},\\qquad q_0 = \\frac{1 - \\lvert p\\rvert^2}{1 + \\lvert p\\rvert^2} = ${texN(q[0])},\\qquad \\vec q = \\frac{2p}{1 + \\lvert p\\rvert^2} = ${texV(q.slice(1))}`,
        `q = ${texQ(q)}`,
      ],
    };
  },
});

export const S7: readonly QuestionDef[] = [sameOrientation, eulerOrder, slerpSpeed, nlerpAgainstSlerp, pqAgainstQp, sphereDistance, spherePoint];
