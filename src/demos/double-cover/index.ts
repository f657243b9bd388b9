// Demo double-cover (paper §4): q = cos(θ/2) + û sin(θ/2) and −q turn an object the same way, so
// as θ runs from 0° to 720° the object turns twice while q goes once round its circle: at 360° the
// object is back where it started, but q = −1; only at 720° is q = 1 again.
import {
  add3,
  cross,
  degToRad,
  dot3,
  fromAxisAngle,
  maxAbsDiff,
  negate,
  normalize3,
  rotateVector,
  scale3,
  sub3,
  toMatrix3,
  type Quat,
  type Vec3,
} from '../../math/index.ts';
import { basisAxis, param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { num, texMatrix, texNum, vecWords } from '../common/format.ts';

const params = [
  basisAxis({ default: [0, 0, 1], help: 'The axis of the turn; normalised before use.' }),
  param.angle({
    name: 'angle',
    label: 'Turn θ',
    default: 0,
    min: 0,
    max: 720,
    step: 1,
    playSeconds: 16,
    help: 'How far the object has turned, from 0° to two full turns (720°).',
  }),
  param.toggle({
    name: 'negate',
    label: 'Use −q instead of q',
    default: false,
    help: 'Turn the object with −q: the quaternion jumps to the other side of its circle, the object does not move.',
  }),
] as const;

export type DoubleCoverParams = ParamsOf<typeof params>;

/**
 * A unit vector perpendicular to u: the basis vector least along u, with its u part removed. The
 * object starts turned 30° from it about u, so that it does not lie on one of the drawn axes.
 */
export function perpendicular(u: Vec3): Vec3 {
  const basis: Vec3[] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  let best = basis[0]!;
  for (const b of basis) if (Math.abs(dot3(b, u)) < Math.abs(dot3(best, u)) - 1e-12) best = b;
  return normalize3(sub3(best, scale3(u, dot3(best, u))));
}

/**
 * q for a turn by θ degrees, with the parts that are 0 in exact arithmetic set to 0: the vector part
 * when θ is a whole number of turns (q = ±1), the real part when θ is an odd number of half-turns
 * (q = ±û). Elsewhere no part of q is 0 unless û's is, so nothing else is rounding residue.
 */
export function exactQ(u: Vec3, angle: number): Quat {
  const q = fromAxisAngle(u, degToRad(angle));
  if (angle % 360 === 0) return [(angle / 360) % 2 === 0 ? 1 : -1, 0, 0, 0];
  if (Math.abs(angle % 360) === 180) return [0, q[1], q[2], q[3]];
  return q;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** |x| ≠ 0 with 2 significant digits: "1.2 × 10⁻¹³" (TeX: 1.2 \\times 10^{-13}). */
function sci(x: number, tex: boolean): string {
  const [m, e] = Math.abs(x).toExponential(1).split('e') as [string, string];
  const mantissa = String(Number(m));
  const exponent = Number(e);
  if (tex) return `${mantissa} \\times 10^{${exponent}}`;
  return `${mantissa} × 10${[...String(exponent)].map((c) => (c === '-' ? '⁻' : SUPERSCRIPT[Number(c)])).join('')}`;
}

/**
 * num(n, digits), but never a whole number that n is not: more decimals (up to 12) when `digits`
 * would round n to one (359.96 is not "360", 0.9999 turns not "1", 0.0003 not "0"), and past that
 * the whole number and what n is off it by ("360 − 1.1 × 10⁻¹³", "8.7 × 10⁻³⁰³"). In TeX if `tex`.
 */
export function keep(n: number, digits: number, tex = false): string {
  const out = (s: string): string => (tex ? s.replace('−', '-') : s);
  if (Number.isInteger(n)) return out(num(n, digits));
  for (let d = digits; d <= 12; d++) {
    const s = num(n, d);
    if (s.includes('e')) break;
    if (!Number.isInteger(Number(s.replace('−', '-')))) return out(s);
  }
  const whole = Math.round(n);
  const off = n - whole;
  if (whole === 0) return `${off < 0 ? (tex ? '-' : '−') : ''}${sci(off, tex)}`;
  return `${out(num(whole, 0))} ${off < 0 ? (tex ? '-' : '−') : '+'} ${sci(off, tex)}`;
}

export function compute(p: DoubleCoverParams) {
  const u = normalize3(p.axis);
  const q = exactQ(u, p.angle);
  const minusQ = negate(q);
  const used: Quat = p.negate ? minusQ : q;
  const other: Quat = p.negate ? q : minusQ;
  const matrix = toMatrix3(used);
  const otherMatrix = toMatrix3(other);
  const b1 = perpendicular(u);
  const b2 = cross(u, b1);
  const e1 = add3(scale3(b1, Math.cos(Math.PI / 6)), scale3(b2, Math.sin(Math.PI / 6)));
  const e2 = cross(u, e1);
  const w = rotateVector(used, e1);
  const flag = rotateVector(used, e2);
  // Back where it started exactly when R is the identity: when θ is a whole number of turns. Decided
  // on θ as set, not on the matrix, whose rounding cannot tell 360° from 359.9999999999°.
  const back = p.angle % 360 === 0;
  return {
    q,
    minusQ,
    used,
    matrix,
    /** Largest difference between the rotation matrices of q and −q: always 0. */
    signDifference: maxAbsDiff(matrix, otherMatrix),
    unitAxis: u,
    start: e1,
    side: e2,
    w,
    flag,
    back,
    /** The angle of q on its circle, θ/2 in degrees. */
    qAngle: p.angle / 2,
    turns: p.angle / 360,
    qTurns: p.angle / 720,
  };
}
export type DoubleCoverOutputs = ReturnType<typeof compute>;

/** In parentheses when it is itself a sum: "(360 − 1.1 × 10⁻¹³)". */
const paren = (s: string): string => (/ [+−-] /.test(s) ? `(${s})` : s);
/** In parentheses when it is more than one number, before a degree sign: "(1.2 × 10⁻¹³)°". */
const beforeDegree = (s: string): string => (s.includes(' ') ? `(${s})` : s);

/** A part's size for a sum: keep(|x|), in parentheses when it is itself a sum. */
function size(x: number, tex: boolean): string {
  return paren(keep(Math.abs(x), 3, tex));
}

/** q in words, each part with keep(): "−0.9999999 + 0.0003k", never "−1" for a q that is not −1. */
function quatKeep(q: readonly number[]): string {
  const parts: string[] = [];
  q.forEach((x, i) => {
    if (x === 0) return;
    if (parts.length === 0 && i === 0) return parts.push(keep(x, 3));
    const s = size(x, false);
    const body = i === 0 ? s : `${s === '1' ? '' : s.includes('×') ? `${s} ` : s}${'ijk'[i - 1]}`;
    parts.push(parts.length === 0 ? (x < 0 ? `−${body}` : body) : `${x < 0 ? '−' : '+'} ${body}`);
  });
  return parts.length ? parts.join(' ') : '0';
}

/** The same in TeX, every part written: -0.9999999 + 0\\,i + 0\\,j + 0.0003\\,k. */
function texQuatKeep(q: readonly number[]): string {
  return [keep(q[0]!, 3, true), ...['i', 'j', 'k'].map((unit, i) => `${q[i + 1]! < 0 ? '-' : '+'} ${size(q[i + 1]!, true)}\\,${unit}`)].join(' ');
}

export default defineDemo({
  id: 'double-cover',
  title: 'Two turns of the object, one turn of q',
  summary:
    'The object turns by θ about u with q = cos(θ/2) + u sin(θ/2). From 0° to 720° the object goes round twice and q once; at 360° the object is back but q = −1. q and −q always turn it alike.',
  paperRef: '§4, eq. 9',
  params,
  presets: [
    { label: 'Half a turn: 180°', params: { angle: 180 } },
    { label: 'One turn: 360°, q = −1', params: { angle: 360 } },
    { label: 'Two turns: 720°, q = 1 again', params: { angle: 720 } },
    { label: '360° with −q', params: { angle: 360, negate: true } },
  ],
  compute,
  readouts(p, o) {
    const name = p.negate ? '-q' : 'q';
    const otherName = p.negate ? 'q' : '-q';
    return [
      { label: 'Quaternion', tex: `q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2} = ${texQuatKeep(o.q)},\\ \\tfrac{\\theta}{2} = ${beforeDegree(keep(o.qAngle, 1, true))}^\\circ` },
      { label: 'Its negative', tex: `-q = ${texQuatKeep(o.minusQ)}` },
      { label: 'Turns so far', tex: `\\text{object: } ${keep(o.turns, 3, true)},\\quad q\\text{ on its circle: } ${keep(o.qTurns, 3, true)}` },
      { label: `Matrix of ${p.negate ? '−q' : 'q'}`, tex: `R(${name}) = ${texMatrix(o.matrix, 3, 3)}` },
      { label: 'Same turn', tex: `\\max\\lvert R(${otherName}) - R(${name})\\rvert = ${texNum(o.signDifference, 6)}` },
      {
        label: 'Object back?',
        text: o.back ? 'Yes: R is the identity, every point is where it started.' : 'No: θ is not a whole number of turns (360° each), so R is not the identity.',
      },
    ];
  },
  describe(p, o) {
    const name = p.negate ? '−q' : 'q';
    const count = keep(o.turns, 2);
    const head = `Turned ${beforeDegree(keep(p.angle, 1))}° about ${vecWords(o.unitAxis)} (${count} ${count === '1' ? 'turn' : 'turns'})`;
    const value = quatKeep(o.used);
    let body: string;
    if (o.back && o.used[0] < 0) body = `the object is back where it started, but ${name} = ${value}`;
    else if (o.back) body = `the object is back where it started, and ${name} = ${value}`;
    // A turn too small for a double (5 × 10⁻³²⁴°) leaves q's vector part 0 in the computer.
    else if (o.used.slice(1).every((x) => x === 0)) body = `${name} is within double precision of ${value}, but not ${value}`;
    else body = `${name} = ${value}`;
    const tail = p.negate ? ` q = ${quatKeep(o.q)} gives the same turn.` : '';
    return `${head}: ${body}.${tail}`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
});
