// The errata demo's verdicts in words, pure functions of the reader's numbers and compute()'s outputs
// (no DOM), so that a test can hold each sentence against the mathematics it states. A card's
// printed formula "fails" when its result differs from the corrected one by more than 1e-9 (GAP_TOL
// in index.ts); when it does not, the words say why, from the factors of the difference, tested
// exactly on the numbers as the reader set them (a zero component, equal components, β in degrees).
import { cross, length3 } from '../../math/index.ts';
import { deg, num, quatWords } from '../common/format.ts';
import type { ErrataOutputs, ErrataParams } from './index.ts';

export type MatrixItemId = 'eq1' | 'term1' | 'term2' | 'final';

/** "1e-9" in words, the tolerance every card uses. */
const TINY = '10⁻⁹';

const isWholeTurns = (angle: number): boolean => angle % 360 === 0;
const isHalfTurn = (angle: number): boolean => Math.abs(angle % 360) === 180;

/**
 * Whether row 3 of eq. 1 as printed is exactly right, and why. Printed − correct is (1−c)·u_x(u_y − u_z)
 * in column 1 and (1−c)·u_z(u_x − u_y) in column 2; both vanish exactly when c = 1 or
 * û = ±i, ±j, ±k or ±(1, 1, 1)/√3.
 */
export function eq1RowRight(p: ErrataParams): string | null {
  const [x, y, z] = p.axis;
  if (isWholeTurns(p.angle)) return `β = ${deg(p.angle)} is a whole number of turns (c = 1)`;
  const sign = (a: number): string => (a > 0 ? '' : '−');
  if (y === 0 && z === 0) return `û = ${sign(x)}i`;
  if (x === 0 && z === 0) return `û = ${sign(y)}j`;
  if (x === 0 && y === 0) return `û = ${sign(z)}k`;
  if (x === y && y === z) return `û = ${sign(x)}(1, 1, 1)/√3`;
  return null;
}

/** Eq. 1: the results differ only in their third component, by v₁(P₃₁ − R₃₁) + v₂(P₃₂ − R₃₂). */
function eq1Luck(p: ErrataParams): string {
  const always = 'Row 3 is right for every v only when û is ±i, ±j, ±k or ±(1, 1, 1)/√3, or β is a whole number of turns.';
  const right = eq1RowRight(p);
  if (right !== null) return `Row 3 itself is right here, because ${right}. ${always}`;
  const [x, y, z] = p.axis;
  // Each wrong entry does no harm when its own difference is exactly 0 or it multiplies a 0 of v.
  const entry31 = isWholeTurns(p.angle) || x === 0 || y === z;
  const entry32 = isWholeTurns(p.angle) || z === 0 || x === y;
  const harmless = (col: 1 | 2, rightHere: boolean): string | null =>
    rightHere ? `entry (3, ${col}) is right for this axis` : p.v[col - 1] === 0 ? `entry (3, ${col}) multiplies v${col === 1 ? '₁' : '₂'} = 0` : null;
  const h1 = harmless(1, entry31);
  const h2 = harmless(2, entry32);
  if (h1 && h2) return `Row 3 is wrong for this axis and angle, but not in a way this v shows: ${h1}, and ${h2}. ${always}`;
  return `Row 3 is wrong for this axis and angle, but for this v the error it makes, v₁(P₃₁ − R₃₁) + v₂(P₃₂ − R₃₂), is less than ${TINY}. ${always}`;
}

/** §5's first term: the stray entry adds (2q₀² − 1)·v₃ = cos β · v₃ to the first component. */
function term1Luck(p: ErrataParams): string {
  const always = 'It does nothing only when v₃ = 0 or cos β = 0.';
  if (p.v[2] === 0) return `The stray entry multiplies v₃, which is 0 here. ${always}`;
  if (Math.abs(p.angle % 180) === 90) return `The stray entry is 2q₀² − 1 = cos β, which is 0 at β = ${deg(p.angle)}. ${always}`;
  return `Here the stray entry times v₃ is less than ${TINY}. ${always}`;
}

/** §5's second term: the slip adds (2q₃ − 2q₃²)·v₃ to the third component; q₃ = u_z sin(β/2). */
function term2Luck(p: ErrataParams): string {
  const always = '2q₃ and 2q₃² are equal only when q₃ is 0 or 1, and the entry multiplies v₃.';
  const [x, y, z] = p.axis;
  if (p.v[2] === 0) return `The entry multiplies v₃, which is 0 here. ${always}`;
  if (z === 0) return `q₃ = u_z sin(β/2) is 0 here, because û has no k component. ${always}`;
  if (isWholeTurns(p.angle)) return `q₃ = u_z sin(β/2) is 0 here, because β is a whole number of turns. ${always}`;
  if (x === 0 && y === 0 && ((z > 0 && p.angle === 180) || (z < 0 && p.angle === -180))) return `q₃ = 1 here (a half turn about k). ${always}`;
  return `Here (2q₃ − 2q₃²)·v₃ is less than ${TINY}. ${always}`;
}

/** §5's final matrix: the wrong entry adds (2q₀² − 1 − 2q₁q₃ − 2q₀q₂)·v₃ to the first component. */
function finalLuck(p: ErrataParams): string {
  if (p.v[2] === 0) return 'The wrong entry multiplies v₃, which is 0 here; for most v it shows.';
  return `Here 2q₀² − 1 and 2q₁q₃ + 2q₀q₂, each times v₃, differ by less than ${TINY}: a coincidence of these numbers.`;
}

/** Why a printed matrix gives the right result for these numbers (said only when it does). */
export function matrixLuck(id: MatrixItemId, p: ErrataParams): string {
  switch (id) {
    case 'eq1':
      return eq1Luck(p);
    case 'term1':
      return term1Luck(p);
    case 'term2':
      return term2Luck(p);
    case 'final':
      return finalLuck(p);
  }
}

/** The verdict of a matrix card: fails, or agrees by luck and why. */
export function matrixVerdict(id: MatrixItemId, p: ErrataParams, o: ErrataOutputs, where: string): { fails: boolean; text: string } {
  const gap = o[`${id}Gap`];
  const fails = gap > 1e-9;
  if (!fails) return { fails, text: `The two agree for these numbers, by luck. ${matrixLuck(id, p)}` };
  const entries = where ? `the boxed entries, ${where}, differ` : `its entries differ from the corrected ones by less than ${TINY} each, but v multiplies them`;
  // A wrong row 3 can still give a vector of the right length (by chance): say so only when it shows.
  const lengths =
    id === 'eq1' && Math.abs(o.eq1PrintedLength - o.vLength) >= 1e-3
      ? ` It does not even keep lengths: |v| = ${num(o.vLength)}, but the printed matrix gives a vector of length ${num(o.eq1PrintedLength)}.`
      : '';
  return { fails, text: `The printed formula fails here: its result is off by up to ${num(gap)} (${entries}).${lengths}` };
}

/**
 * §5's third matrix: its label 2q₀²(v × q⃗) minus what it gives, 2q₀(q⃗ × v) = −2q₀(v × q⃗), is
 * 2q₀(q₀ + 1)(v × q⃗): 0 when q₀ = 0 (β = ±180°), q₀ = −1 or q⃗ = 0 (β = ±360° or 0), or v × q⃗ = 0.
 */
export function term3Verdict(p: ErrataParams, o: ErrataOutputs): { fails: boolean; text: string } {
  const fails = o.term3Gap > 1e-9;
  if (fails) return { fails, text: `The printed label fails here: it is off from what the matrix gives by up to ${num(o.term3Gap)}.` };
  const always = 'They are equal only when q₀ is 0 or −1, or v × q⃗ = 0.';
  // v along û, to rounding: |v × û| below 1e-12 of |v|·|û| (exact parallelism cannot be read off floats).
  const along = length3(cross(p.v, p.axis)) <= 1e-12 * length3(p.v) * length3(p.axis);
  const why = isHalfTurn(p.angle)
    ? 'q₀ = cos(β/2) is 0 here (a half turn), so both are 0'
    : isWholeTurns(p.angle)
      ? 'q⃗ = û sin(β/2) is 0 here (β is a whole number of turns), so both are 0'
      : p.v.every((x) => x === 0)
        ? 'v = 0'
        : along
          ? 'v × q⃗ is 0 here (v is along û, to rounding), so both cross products are 0'
          : `the difference 2q₀(q₀ + 1)(v × q⃗) is less than ${TINY} here`;
  return { fails, text: `The two agree for these numbers, by luck: ${why}. ${always}` };
}

/** ERRATA 11: is the reader's Q a counterexample to "the quaternions that are not pure are closed"? */
export function closureVerdict(p: ErrataParams, o: ErrataOutputs): { fails: boolean; text: string } {
  const always = '(1 + i)(1 + i) = 2i is a counterexample whatever you set.';
  if (o.closureQPure) {
    return {
      fails: false,
      text: `Your Q is pure itself (β = ${deg(p.angle)}, a half turn), so it is not one of the quaternions the sentence is about; Q·Q = −1. ${always}`,
    };
  }
  if (o.closureSquarePure) {
    return {
      fails: true,
      text: `The printed sentence fails here: Q is not pure, but Q·Q = cos β + û sin β has real part cos β = 0 at β = ${deg(p.angle)}, so Q·Q is pure. ${always}`,
    };
  }
  return {
    fails: false,
    text: `Q·Q = cos β + û sin β has real part cos β, which is not 0 (β is not ±90° or ±270°), so your Q is no counterexample: try β = 90°. ${always}`,
  };
}

/** ERRATA 12: the two printed steps on p⃗ = v, q⃗ = the vector part of Q, r⃗ = w = Q v Q*. */
export function tripleVerdict(p: ErrataParams, o: ErrataOutputs): { fails: boolean; text: string } {
  const wrong: string[] = [];
  if (o.tripleSwapFails) wrong.push(`(p⃗ × r⃗)·q⃗ = ${num(o.triplePRQ)} is not (p⃗ × q⃗)·r⃗ = ${num(o.triplePQR)} but minus it`);
  if (o.tripleGroupFails) {
    wrong.push(`−q₀(q⃗ − r⃗)·p⃗ = ${num(o.tripleGroupedPrinted)} is not −q₀(q⃗·p⃗) − q₀(p⃗·r⃗) = ${num(o.tripleUngrouped)}, which is −q₀(q⃗ + r⃗)·p⃗`);
  }
  const real = `The real part of Q p⃗ R by the Hamilton product is ${num(o.tripleReal)}, as the corrected line gives; the printed line gives ${num(o.triplePrintedLine)}.`;
  if (wrong.length) return { fails: true, text: `The printed steps fail here: ${wrong.join('; and ')}. ${real}` };
  const why = isHalfTurn(p.angle)
    ? `at β = ${deg(p.angle)}, q₀ = 0 and r⃗ = w lies in the plane of p⃗ and q⃗, so (p⃗ × q⃗)·r⃗ and q₀(p⃗·r⃗) are 0`
    : p.v.every((x) => x === 0)
      ? 'p⃗ = v = 0, so every term is 0'
      : `(p⃗ × q⃗)·r⃗ and q₀(p⃗·r⃗), the terms the slips turn the wrong way, are both less than ${TINY} here`;
  return { fails: false, text: `Both printed steps give the right numbers here, by luck: ${why}. ${real}` };
}

/** ERRATA 13: §4's worked example has fixed numbers; the verdict states what src/math computes. */
export function exampleVerdict(o: ErrataOutputs): string {
  const asQuat = (v: readonly number[]): string => quatWords([0, ...v]);
  return `Read literally, the printed line adds up to ${asQuat(o.examplePrintedSum)} = √2 k, not k; the corrected line adds up to ${asQuat(o.exampleSum)}, as the Hamilton product gives: Q j Q* = ${quatWords(o.exampleProduct)}.`;
}
