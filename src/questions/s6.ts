// §6, the paper's two experiments (demos circle-simulation and color-rotation): the "incomplete" turn about y, where
// the point really goes, and blue turned about green in RGB and in BGR order.
import { degToRad, fromAxisAngle, rotateVector, type Vec3 } from '../math/index.ts';
import { colourTurn, turnColour } from '../demos/color-rotation/images.ts';
import { field } from './check.ts';
import { choices, defineQuestion } from './define.ts';
import type { Choice, MistakeId, QuestionDef } from './types.ts';
import { asVector, clean, hiding, m, texDeg, texN, texV, within, wordsN, wordsV } from './words.ts';

const AXES = { y: [0, 1, 0], x: [1, 0, 0] } as const satisfies Record<string, Vec3>;

const incompleteTurn = defineQuestion({
  id: 's6-incomplete-turn',
  section: 's6',
  kind: 'choose',
  demo: 'circle-simulation',
  mistakes: ['misconception', 'turn-not-doubled', 'other-direction'],
  draw(r) {
    const about = r.pick(['y', 'x'] as const);
    const saw = about === 'y' ? 'it “doesn’t complete the cycle”' : 'the point moves “on a straight line”';
    return {
      prompt: `The paper turns the point ${m('(\\cos t, \\sin t, 0)')} of the circle about the ${m(about)} axis and reports that ${saw}. Why?`,
      params: { axis: AXES[about], angle: 300, view: 'paper' },
      answer: choices(
        r,
        { id: 'edge-on', text: `The paper's view looks down the ${m('z')} axis and drops the depth: the circle the point travels is seen edge-on.`, explanation: `About ${about} the point keeps its ${about === 'y' ? 'y = sin t' : 'x = cos t'} and moves in a plane that contains the z direction, which the front view throws away; the far half of the circle looks like the near half undone. In 3D the path is a full circle.` },
        [
          { id: 'rounding', text: `Rounding errors shrink ${m('Q')} away from length 1, so the turn stops short.`, mistake: 'misconception', explanation: 'Each Q here is built fresh from cos(θ/2) and sin(θ/2), and a tiny error would only stretch the point a little, never stop it: the turn about z, with the same code, goes all the way round.' },
          { id: 'half-angle', text: `Table 3 puts half the angle into ${m('Q')}, so the point only turns by ${m('180^\\circ')}.`, mistake: 'turn-not-doubled', explanation: 'Q = cos(θ/2) + û sin(θ/2) acts twice in Q v Q*, once from each side: the point turns by the whole θ, and about z it does go all the way round.' },
          { id: 'operator', text: `About this axis ${m('Q\\,v\\,Q^{*}')} turns the wrong way; ${m('Q^{*}v\\,Q')} would complete it.`, mistake: 'other-direction', explanation: 'Q* v Q only turns the other way round the same circle: it completes the cycle no more and no less than Q v Q*.' },
        ],
      ),
      hint: 'Switch the demo to 3D and run the same turn.',
      right: 'Right.',
      solution: [
        about === 'y' ? `\\text{about } y:\\ w = (\\cos t\\cos\\theta,\\ \\sin t,\\ -\\cos t\\sin\\theta)` : `\\text{about } x:\\ w = (\\cos t,\\ \\sin t\\cos\\theta,\\ \\sin t\\sin\\theta)`,
        `\\text{the front view shows } (x, y)\\ \\text{and drops } z`,
      ],
    };
  },
});

/** The circle's point at t turned by θ about the axis (degrees). */
function circleImage(axis: Vec3, theta: number, t: number): Vec3 {
  const v: Vec3 = [Math.cos(degToRad(t)), Math.sin(degToRad(t)), 0];
  return clean(rotateVector(fromAxisAngle(axis, degToRad(theta)), v));
}

const frontView = defineQuestion({
  id: 's6-front-view',
  section: 's6',
  kind: 'predict',
  demo: 'circle-simulation',
  mistakes: ['other-direction', 'half-of-turn'],
  draw(r) {
    const about = r.pick(['y', 'x'] as const);
    const axis = AXES[about];
    const theta = r.pick([60, 90, 120, 150, 210, 240, 270, 300]);
    // Not a point on the axis, which the turn leaves where it is.
    const t = r.pick(about === 'y' ? [0, 30, 45, 60, 120, 135] : [30, 45, 60, 90, 120, 135]);
    const w = circleImage(axis, theta, t);
    const formula =
      about === 'y' ? `w = (\\cos t\\cos\\theta,\\ \\sin t,\\ -\\cos t\\sin\\theta)` : `w = (\\cos t,\\ \\sin t\\cos\\theta,\\ \\sin t\\sin\\theta)`;
    return {
      prompt: `The simulation turns the point ${m(`v = (\\cos t, \\sin t, 0)`)} with ${m(`t = ${texDeg(t)}`)} by ${m(`\\theta = ${texDeg(theta)}`)} about the ${m(about)} axis, with ${m('Q = \\cos\\tfrac{\\theta}{2} + \\hat u\\sin\\tfrac{\\theta}{2}')}. Where is ${m('w = Q\\,v\\,Q^{*}')}, with its depth ${m('z')} too? Each component to within 0.01.`,
      params: { axis, angle: theta, t, view: 'paper' },
      hide: hiding(['Q v Q*', 'Drawn point', "The paper's screen", 'Whole path'], true, false),
      answer: {
        type: 'fields',
        fields: [field('w', 'w =', 'vector', asVector(w), within(0.01), [
          { id: 'other-direction', value: asVector(circleImage(axis, -theta, t)), feedback: `That is the turn the other way, by ${-theta}°. Q v Q* turns counter-clockwise seen from the tip of the ${about} axis.` },
          { id: 'half-of-turn', value: asVector(circleImage(axis, theta / 2, t)), feedback: `That turns by θ/2 = ${theta / 2}° only. The half angle is in Q, but Q v Q* applies it twice: the point turns by θ = ${theta}°.` },
        ])],
      },
      hint: `A turn about ${about} keeps the ${about} coordinate and turns the other two; switch the demo to 3D after you reveal.`,
      right: `Right: w = ${wordsV(w)}; the paper's view shows only (${wordsN(w[0])}, ${wordsN(w[1])}).`,
      solution: [
        `${formula},\\quad t = ${texDeg(t)},\\ \\theta = ${texDeg(theta)}`,
        `\\text{the paper's view draws } (x, y) = (${texN(w[0])},\\ ${texN(w[1])})\\ \\text{and drops } z = ${texN(w[2])}`,
        `w = ${texV(w)}`,
      ],
    };
  },
});

type ColourId = 'red' | 'black' | 'blue' | 'green';

/** The colour flat blue is shown in after the turn: red, or black (−red clipped). */
function blueShownAs(angle: number, order: 'rgb' | 'bgr', direction: 'ccw' | 'cw'): 'red' | 'black' {
  const c = turnColour(colourTurn([0, 1, 0], angle, order, direction), [0, 0, 1]);
  return c[0] > 0.5 ? 'red' : 'black';
}

const blueAboutGreen = defineQuestion({
  id: 's6-blue-about-green',
  section: 's6',
  kind: 'predict',
  demo: 'color-rotation',
  mistakes: ['bgr-as-rgb', 'other-direction', 'misconception'],
  draw(r) {
    const order = r.pick(['rgb', 'bgr'] as const);
    const direction = r.pick(['ccw', 'cw'] as const);
    const angle = r.pick([90, -90]);
    const shown = blueShownAs(angle, order, direction);
    const other: ColourId = shown === 'red' ? 'black' : 'red';
    const flips = (order === 'bgr' ? 1 : 0) + (direction === 'cw' ? 1 : 0);
    const effective = angle * (flips % 2 ? -1 : 1);
    const why = `The code stores colours as ${order === 'bgr' ? '(b, g, r), a mirror of (r, g, b) that turns the sense round,' : '(r, g, b),'} and multiplies by ${direction === 'cw' ? 'Mᵀ, the turn by −θ' : 'M, the turn by θ'}: in RGB the turn is ${effective}° about green, which takes blue (0, 0, 1) to ${shown === 'red' ? '(1, 0, 0), red' : '(−1, 0, 0), minus red, clipped to black'}.`;
    const otherMistake: MistakeId = order === 'bgr' ? 'bgr-as-rgb' : 'other-direction';
    const text: Record<ColourId, string> = { red: 'Red.', black: 'Black.', blue: 'Blue: it does not change.', green: 'Green.' };
    const wrong: (Omit<Choice, 'correct'> & { mistake: MistakeId })[] = [
      { id: other, text: text[other], mistake: otherMistake, explanation: `That is the turn the other way. ${why}` },
      { id: 'blue', text: text.blue, mistake: 'misconception', explanation: 'Only the colours along the axis stay; blue is across green, and a quarter turn moves it a quarter of the way round.' },
      { id: 'green', text: text.green, mistake: 'misconception', explanation: 'A turn about green keeps green where it is, and nothing across it is turned onto it: blue stays at right angles to green.' },
    ];
    const storage = order === 'bgr' ? '(b, g, r), as OpenCV does' : '(r, g, b)';
    const matrix = direction === 'cw' ? m('M^{\\mathsf T}') : m('M');
    return {
      prompt: `The flat blue image is turned by ${m(texDeg(angle))} about green by code that stores each colour as ${storage} and multiplies it by ${matrix}${direction === 'cw' ? ' (the transposed matrix, as the paper’s Table 4 does)' : ''}. Which colour does the screen show?`,
      params: { image: 'blue', axis: [0, 1, 0], angle, order, direction, clip: false },
      hide: hiding(['Red, green, blue go to', 'The turn, in RGB', 'Centre pixel', 'Clipped pixels'], true),
      answer: choices(r, { id: shown, text: text[shown], explanation: why }, wrong),
      hint: 'Count the flips: BGR order is a mirror, and the transpose is the turn the other way.',
      right: 'Right.',
      solution: [
        `\\theta_{\\text{RGB}} = ${texDeg(angle)} \\cdot (${order === 'bgr' ? '-1' : '1'}) \\cdot (${direction === 'cw' ? '-1' : '1'}) = ${texDeg(effective)}`,
        `b = (0, 0, 1) \\mapsto (\\sin\\theta_{\\text{RGB}},\\ 0,\\ \\cos\\theta_{\\text{RGB}}) = ${texV(shown === 'red' ? [1, 0, 0] : [-1, 0, 0])}${shown === 'red' ? '\\ \\text{red}' : '\\ \\to (0, 0, 0)\\ \\text{black}'}`,
      ],
    };
  },
});

export const S6: readonly QuestionDef[] = [incompleteTurn, frontView, blueAboutGreen];
