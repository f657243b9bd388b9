// Demo composition (beyond the paper): two rotations P and Q applied to an aircraft in both orders,
// the product PQ in one pane and QP in the other. As rotations, PQ means "Q first, then P" when both
// turn about the fixed world axes, and equally "P first, then Q about the aircraft's own, already
// turned axis" (the turned axis is P u_Q P*, and (P Q P*) P = PQ). The frame toggle picks which of
// the two stories the panes act out, step by step; the end result of each pane is the same either
// way. The two products differ by 2 p⃗ × q⃗ (eq. 6): they are the same quaternion exactly when the axes
// lie along one line or a turn is by a whole number of turns (then p⃗ or q⃗ is 0). As rotations they
// also agree when PQ = −QP, which happens exactly for two half-turns about perpendicular axes.
import {
  add,
  cross,
  degToRad,
  fromAxisAngle,
  multiply,
  norm,
  normalize3,
  radToDeg,
  rotateVector,
  scale3,
  sub,
  vectorPart,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { BASIS_AXIS_PRESETS, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, texQuat, texVec, vecWords } from '../common/format.ts';
import { log10Big, numSci, overCommonScale, sciFromLog10 } from '../common/numbers.ts';

const params = [
  param.axis({ name: 'axisP', label: 'Axis of P', default: [0, 0, 1], presets: BASIS_AXIS_PRESETS, help: 'P turns about this axis.' }),
  param.angle({ name: 'angleP', label: 'Angle of P', default: 90, min: -360, max: 360, step: 1, help: 'The angle of P.' }),
  param.axis({ name: 'axisQ', label: 'Axis of Q', default: [1, 0, 0], presets: BASIS_AXIS_PRESETS, help: 'Q turns about this axis.' }),
  param.angle({ name: 'angleQ', label: 'Angle of Q', default: 90, min: -360, max: 360, step: 1, help: 'The angle of Q.' }),
  param.choice({
    name: 'frame',
    label: 'Turn about',
    default: 'world',
    options: [
      { value: 'world', label: 'the world’s fixed axes' },
      { value: 'object', label: 'the aircraft’s own axes' },
    ],
    help: 'World axes: PQ is Q first, then P. The aircraft’s own axes: PQ is P first, then Q about the turned axis.',
  }),
  param.number({
    name: 'progress',
    label: 'Progress (0–1 first turn, 1–2 second)',
    default: 2,
    min: 0,
    max: 2,
    step: 0.01,
    playSeconds: 6,
    help: 'Acts out the two turns one after the other; 2 is the finished product.',
  }),
] as const;

export type CompositionParams = ParamsOf<typeof params>;

const NOSE: Vec3 = [1, 0, 0];

/** One pane's story: which factor turns first, about which axis, and where the aircraft is now. */
function story(first: { name: 'P' | 'Q'; u: Vec3; angle: number }, second: { name: 'P' | 'Q'; u: Vec3; angle: number }, frame: string, s: number) {
  const s1 = Math.min(1, Math.max(0, s));
  const s2 = Math.min(1, Math.max(0, s - 1));
  const F = (f: number): Quat => fromAxisAngle(first.u, f * first.angle);
  const S = (f: number): Quat => fromAxisAngle(second.u, f * second.angle);
  const firstNow = F(s1);
  // About the world's axes the second turn multiplies from the left; about the aircraft's own axes
  // it multiplies from the right (the same as a left factor about the turned axis F u F*).
  const q = frame === 'world' ? multiply(S(s2), firstNow) : multiply(firstNow, S(s2));
  const secondAxis = frame === 'world' ? second.u : rotateVector(firstNow, second.u);
  return {
    q,
    firstName: first.name,
    secondName: second.name,
    firstAxis: first.u,
    secondAxis,
    firstAngle: radToDeg(first.angle),
    secondAngle: radToDeg(second.angle),
    step: s < 1 ? 1 : 2,
    /** How far each turn has gone (0–1), and the nose after the first turn (where the second starts). */
    firstDone: s1,
    secondDone: s2,
    noseAfterFirst: rotateVector(F(1), NOSE),
  };
}

/** A turn by a whole number of turns (0°, ±360°): its quaternion is ±1, and it moves nothing. */
const wholeTurns = (angle: number): boolean => angle % 360 === 0;
/** A half-turn (±180°, or 540°): its quaternion is ±û, a pure quaternion. */
const halfTurn = (angle: number): boolean => Math.abs(angle % 360) === 180;

/**
 * How the two axes lie, decided exactly on the numbers as set (read as decimals, see numbers.ts), so
 * that (1, 1, 1) and (0.2, 0.2, 0.2) are parallel and (1, 1, 1) and (1, −1, 0) perpendicular with no
 * rounding tolerance: along one line (u × v = 0), and the sign of u · v.
 */
export function axesRelation(u: Vec3, v: Vec3): { alongOneLine: boolean; dotSign: -1 | 0 | 1 } {
  const { ns } = overCommonScale([...u, ...v]);
  const [a, b, c, d, e, f] = ns as [bigint, bigint, bigint, bigint, bigint, bigint];
  const alongOneLine = b * f - c * e === 0n && c * d - a * f === 0n && a * e - b * d === 0n;
  const dot = a * d + b * e + c * f;
  return { alongOneLine, dotSign: dot > 0n ? 1 : dot < 0n ? -1 : 0 };
}

/**
 * PQ against QP. 'equal': the same quaternion (so the same rotation); 'opposite': PQ = −QP, the same
 * rotation but not the same quaternion; 'different': different rotations. With P = cos(α) + û sin(α)
 * and Q = cos(β) + v̂ sin(β) (α, β half the angles): PQ − QP = 2 sin α sin β (û × v̂), zero exactly when
 * a turn is whole (sin = 0) or û × v̂ = 0; PQ + QP = 2(cos α cos β − sin α sin β û·v̂) + 2(cos α sin β v̂ +
 * cos β sin α û), zero exactly when cos α = cos β = 0 and û · v̂ = 0: two half-turns about perpendicular
 * axes (the only other way, sin β = 0 = sin α, leaves cos α cos β = ±1). Decided from the parameters,
 * exactly; the numbers only measure how far apart the rotations are.
 */
export function orderVerdict(p: Pick<CompositionParams, 'axisP' | 'angleP' | 'axisQ' | 'angleQ'>): {
  order: 'equal' | 'opposite' | 'different';
  wholeP: boolean;
  wholeQ: boolean;
  alongOneLine: boolean;
  dotSign: -1 | 0 | 1;
} {
  const wholeP = wholeTurns(p.angleP);
  const wholeQ = wholeTurns(p.angleQ);
  const { alongOneLine, dotSign } = axesRelation(p.axisP, p.axisQ);
  const order = wholeP || wholeQ || alongOneLine ? 'equal' : halfTurn(p.angleP) && halfTurn(p.angleQ) && dotSign === 0 ? 'opposite' : 'different';
  return { order, wholeP, wholeQ, alongOneLine, dotSign };
}

/**
 * How far apart PQ and QP are as rotations: the angle of the turn PQ (QP)* that takes QP to PQ, in
 * degrees (0–180), and in words. Unit quaternions A, B at the angle φ (in 4D) have |A − B| = 2 sin(φ/2)
 * and |A + B| = 2 cos(φ/2), and A B* turns by 2φ (or, as −A B*, by 2(180° − φ)): the angle is 4 atan2 of
 * the shorter over the longer. |PQ − QP| = 2 |sin α sin β| |û × v̂| is taken from the angles and from
 * u × v worked exactly (through logarithms, so no factor underflows), so a tiny difference keeps its
 * digits; an angle below the smallest double is written from its logarithm.
 */
function apart(p: Pick<CompositionParams, 'axisP' | 'angleP' | 'axisQ' | 'angleQ'>, PQ: Quat, QP: Quat): { degrees: number; words: string } {
  const { ns } = overCommonScale([...p.axisP, ...p.axisQ]);
  const [u1, u2, u3, v1, v2, v3] = ns as [bigint, bigint, bigint, bigint, bigint, bigint];
  const c1 = u2 * v3 - u3 * v2, c2 = u3 * v1 - u1 * v3, c3 = u1 * v2 - u2 * v1;
  // log₁₀ |û × v̂| = log₁₀ (|u × v| / (|u| |v|)); u × v ≠ 0 here (axes along one line give 'equal').
  const logSinAxes = (log10Big(c1 * c1 + c2 * c2 + c3 * c3) - log10Big((u1 * u1 + u2 * u2 + u3 * u3) * (v1 * v1 + v2 * v2 + v3 * v3))) / 2;
  const logMinus = Math.log10(2) + Math.log10(Math.abs(Math.sin(degToRad(p.angleP) / 2))) + Math.log10(Math.abs(Math.sin(degToRad(p.angleQ) / 2))) + logSinAxes;
  const minus = 10 ** logMinus;
  const plus = norm(add(PQ, QP));
  const degrees = radToDeg(4 * Math.atan2(Math.min(minus, plus), Math.max(minus, plus)));
  if (degrees >= 0.05) return { degrees, words: deg(degrees) };
  if (degrees > 0) return { degrees, words: `${numSci(degrees)}°` };
  // Below the smallest double: then 4 atan2(s, l) = 4 s/l to every digit shown.
  const logSmall = minus < plus ? logMinus : Math.log10(plus);
  const logDegrees = Math.log10(4 * (180 / Math.PI)) + logSmall - Math.log10(Math.max(minus, plus));
  if (Number.isFinite(logDegrees)) return { degrees, words: `${sciFromLog10(logDegrees)}°` };
  return { degrees, words: '' };
}

export function compute(p: CompositionParams) {
  const P = fromAxisAngle(p.axisP, degToRad(p.angleP));
  const Q = fromAxisAngle(p.axisQ, degToRad(p.angleQ));
  const PQ = multiply(P, Q);
  const QP = multiply(Q, P);
  const fP = { name: 'P' as const, u: normalize3(p.axisP), angle: degToRad(p.angleP) };
  const fQ = { name: 'Q' as const, u: normalize3(p.axisQ), angle: degToRad(p.angleQ) };
  const world = p.frame === 'world';
  const left = world ? story(fQ, fP, p.frame, p.progress) : story(fP, fQ, p.frame, p.progress);
  const right = world ? story(fP, fQ, p.frame, p.progress) : story(fQ, fP, p.frame, p.progress);
  const diff = sub(PQ, QP);
  const verdict = orderVerdict(p);
  const away = verdict.order === 'different' ? apart(p, PQ, QP) : null;
  return {
    P,
    Q,
    PQ,
    QP,
    ...verdict,
    /** PQ and QP are the same rotation (equal, or opposite quaternions). */
    commute: verdict.order !== 'different',
    difference: diff,
    crossTwice: scale3(cross(vectorPart(P), vectorPart(Q)), 2),
    /** How far apart the two results are: the angle of the turn PQ (QP)*, in degrees. */
    apartAngle: away?.degrees ?? 0,
    /** The same in words ("120°", "5.7 × 10⁻⁶°"), '' when it is too small to compute. */
    apartWords: away?.words ?? '0°',
    qLeft: left.q,
    qRight: right.q,
    leftFirst: left.firstName,
    leftSecond: left.secondName,
    rightFirst: right.firstName,
    rightSecond: right.secondName,
    leftFirstAxis: left.firstAxis,
    leftSecondAxis: left.secondAxis,
    rightFirstAxis: right.firstAxis,
    rightSecondAxis: right.secondAxis,
    leftFirstAngle: left.firstAngle,
    leftSecondAngle: left.secondAngle,
    rightFirstAngle: right.firstAngle,
    rightSecondAngle: right.secondAngle,
    step: left.step,
    firstDone: left.firstDone,
    secondDone: left.secondDone,
    leftNoseAfterFirst: left.noseAfterFirst,
    rightNoseAfterFirst: right.noseAfterFirst,
    noseLeft: rotateVector(left.q, NOSE),
    noseRight: rotateVector(right.q, NOSE),
    nosePQ: rotateVector(PQ, NOSE),
    noseQP: rotateVector(QP, NOSE),
  };
}
export type CompositionOutputs = ReturnType<typeof compute>;

/** "P turns by 360° (P = −1, so p⃗ = 0)": why a whole turn commutes with everything. */
function wholeTurnWords(name: 'P' | 'Q', angle: number): string {
  const value = (angle / 360) % 2 === 0 ? '1' : '−1';
  return `${name} turns by ${deg(angle)} (${name} = ${value}, so ${name.toLowerCase()}⃗ = 0)`;
}

/** The verdict on the two orders, as the "Apart by" readout says it. */
export function orderWords(p: CompositionParams, o: CompositionOutputs): string {
  if (o.order === 'equal') {
    const reasons: string[] = [];
    if (o.wholeP) reasons.push(wholeTurnWords('P', p.angleP));
    if (o.wholeQ) reasons.push(wholeTurnWords('Q', p.angleQ));
    if (o.alongOneLine) reasons.push(o.dotSign > 0 ? 'the axes point the same way' : 'the axes point opposite ways');
    return `PQ = QP: the same quaternion, so the same rotation. p⃗ × q⃗ = 0 because ${reasons.join(' and ')}.`;
  }
  if (o.order === 'opposite') {
    return 'PQ = −QP: the same rotation (a quaternion and its negative turn alike), but not the same quaternion. That happens only for two half-turns about perpendicular axes, as here.';
  }
  return o.apartWords
    ? `PQ and QP are different rotations: they differ by a turn of ${o.apartWords}.`
    : 'PQ and QP are different rotations, but too close for the computer’s numbers to say by how much.';
}

/** x to `digits` decimals, trailing zeros dropped, never in exponent form: "0.0000001", "−0.5". */
function fixed(x: number, digits: number): string {
  const s = x.toFixed(digits).replace(/\.?0+$/, '');
  return s === '-0' || s === '0' ? '0' : s.replace('-', '−');
}

/** Where PQ and QP leave the nose, with enough decimals (3 to 12) to tell two different places apart. */
function noseWords(o: CompositionOutputs): string {
  const a = vecWords(o.nosePQ);
  const b = vecWords(o.noseQP);
  if (a !== b) return `PQ leaves the nose along ${a} but QP along ${b}`;
  for (let d = 4; d <= 12; d++) {
    const x = `(${o.nosePQ.map((v) => fixed(v, d)).join(', ')})`;
    const y = `(${o.noseQP.map((v) => fixed(v, d)).join(', ')})`;
    if (x !== y) return `PQ leaves the nose along ${x} but QP along ${y}`;
  }
  return `PQ and QP leave the nose along ${a} (to 12 decimals), but they are different rotations`;
}

export default defineDemo({
  id: 'composition',
  layout: 'wide',
  title: 'PQ or QP: the order of two turns',
  summary:
    'Two rotations P and Q applied to an aircraft in both orders, PQ beside QP, acted out step by step about the world’s axes or about the aircraft’s own. PQ = QP when the axes lie along one line or a turn is by a whole number of turns; two half-turns about perpendicular axes give PQ = −QP, the same rotation; any other two turns give different rotations.',
  paperRef: 'Beyond the paper (eq. 6: p⃗ × q⃗ makes the product non-commutative)',
  params,
  presets: [
    { label: 'Quarter turns about k and i', params: { axisP: [0, 0, 1], angleP: 90, axisQ: [1, 0, 0], angleQ: 90, progress: 2 } },
    { label: 'The same axis: they commute', params: { axisP: [0, 0, 1], angleP: 90, axisQ: [0, 0, 1], angleQ: 45, progress: 2 } },
    { label: 'Half-turns about i and j', params: { axisP: [1, 0, 0], angleP: 180, axisQ: [0, 1, 0], angleQ: 180, progress: 2 } },
    { label: 'Small turns nearly commute', params: { axisP: [0, 0, 1], angleP: 10, axisQ: [1, 0, 0], angleQ: 10, progress: 2 } },
  ],
  compute,
  readouts(p, o) {
    return [
      { label: 'P and Q', tex: `P = ${texQuat(o.P)},\\quad Q = ${texQuat(o.Q)}` },
      { label: 'PQ', tex: `PQ = ${texQuat(o.PQ)}` },
      { label: 'QP', tex: `QP = ${texQuat(o.QP)}` },
      { label: 'Difference', tex: `PQ - QP = 2\\,\\vec p\\times\\vec q = ${texVec(o.crossTwice)}` },
      { label: 'Apart by', text: orderWords(p, o) },
    ];
  },
  describe(p, o) {
    const how = p.frame === 'world' ? 'about the world’s axes' : 'about the aircraft’s own axes';
    const result = o.commute ? `both orders give the same result, nose along ${vecWords(o.nosePQ)}` : noseWords(o);
    const stage = p.progress < 2 ? ` (acting out, turn ${o.step} of 2, ${num(p.progress, 2)})` : '';
    return `Turning ${how}, PQ is ${o.leftFirst} first, then ${o.leftSecond}; QP is ${o.rightFirst} first, then ${o.rightSecond}: ${result}${stage}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
