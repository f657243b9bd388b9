// Demo color-rotation (paper §6, Table 4, Fig. 4): colours are vectors of the RGB cube, so a
// quaternion turns them. Every pixel of an image is turned about a colour axis, on the GPU (a
// fragment shader with the quaternion's 3×3 matrix as a uniform) and, for the numbers here, on the
// CPU with rotateVectors. The channel order (RGB, or OpenCV's BGR) and the direction (Q v Q* or the
// transposed matrix) explain why the paper's code needed its "clockwise" matrix (ERRATA 9).
import { multiplyMat3, normalize3, type Mat3, type Vec3 } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo } from '../contract.ts';
import { deg, num, texMatrix, texNum, texQuat, texVec } from '../common/format.ts';
import {
  centreColour,
  clip01,
  colourTurn,
  generatedImage,
  isClipped,
  rotateImageCpu,
  turnColour,
  type ChannelOrder,
  type Direction,
} from './images.ts';

const params = [
  param.axis({
    name: 'axis',
    label: 'Colour axis',
    default: [0, 1, 0],
    help: 'The axis in colour space, as (red, green, blue) in the x, y, z fields; any non-zero vector (type your own), normalised before use.',
    presets: [
      { label: 'red', value: [1, 0, 0] },
      { label: 'green', value: [0, 1, 0] },
      { label: 'blue', value: [0, 0, 1] },
      { label: 'grey diagonal (1, 1, 1)', value: [1, 1, 1] },
      { label: 'free: yellow (1, 1, 0)', value: [1, 1, 0] },
    ],
  }),
  param.angle({
    name: 'angle',
    label: 'Angle',
    default: 0,
    min: -360,
    max: 360,
    step: 1,
    playSeconds: 12,
    help: 'The angle θ of the turn the code asks for. With RGB order and M every colour turns by θ, counter-clockwise seen from the tip of the axis; the BGR order and the transposed matrix Mᵀ each turn it the other way.',
  }),
  param.choice({
    name: 'image',
    label: 'Image',
    default: 'blue',
    options: [
      { value: 'blue', label: "Flat blue (the paper's)" },
      { value: 'wheel', label: 'Colour wheel' },
      { value: 'photo', label: 'Landscape (painted in code)' },
      { value: 'file', label: 'Your own file' },
    ],
    help: 'The picture whose colours are turned. Your own file is read in this browser only, never uploaded, and not kept in the link.',
  }),
  param.choice({
    name: 'order',
    label: 'Channel order in the code',
    default: 'rgb',
    options: [
      { value: 'rgb', label: 'RGB: (r, g, b)' },
      { value: 'bgr', label: "BGR: (b, g, r), OpenCV's" },
    ],
    help: "How the code lays out each colour as a vector: (r, g, b), or (b, g, r) as OpenCV stores images and the paper's code uses.",
  }),
  param.choice({
    name: 'direction',
    label: 'Matrix',
    default: 'ccw',
    options: [
      { value: 'ccw', label: 'M, for Q v Q*' },
      { value: 'cw', label: "Mᵀ, for Q* v Q (the paper's code)" },
    ],
    help: "M turns counter-clockwise (Q v Q*); its transpose Mᵀ turns the other way (Q* v Q), which is what the paper's Table 4 multiplies by.",
  }),
  param.toggle({
    name: 'clip',
    label: 'Mark clipped pixels',
    default: false,
    help: 'Stripes over the pixels whose turned colour left the cube and had to be clipped.',
  }),
] as const;

export type ColorRotationParams = ParamsOf<typeof params>;

/** The LocalState key of the picture the reader picked (the panel sets it, the view reads it). */
export const FILE_KEY = 'color-rotation.file';

const NAMED: [Vec3, string][] = [
  [[0, 0, 0], 'black'],
  [[1, 1, 1], 'white'],
  [[1, 0, 0], 'red'],
  [[0, 1, 0], 'green'],
  [[0, 0, 1], 'blue'],
  [[1, 1, 0], 'yellow'],
  [[0, 1, 1], 'cyan'],
  [[1, 0, 1], 'magenta'],
];

/** "red", "grey" or null: the name of a colour of the cube when it is (within 0.02) one of the eight corners or a grey. */
export function colourName(c: Vec3): string | null {
  for (const [v, name] of NAMED) if (Math.max(...v.map((x, i) => Math.abs(x - c[i]!))) < 0.02) return name;
  if (Math.max(...c) - Math.min(...c) < 0.02 && Math.min(...c) >= 0 && Math.max(...c) <= 1) return 'grey';
  return null;
}

/**
 * Decimals for a colour's components: 2, or 3 when it left the cube, so that the numbers show it
 * (a component out by more than CLIP_EPSILON = 0.00196 reads as 1.002 or −0.002, not 1 or 0).
 */
function colourDigits(c: Vec3): number {
  return isClipped(c) ? 3 : 2;
}

/** "(1, 0, 0), red" / "(−1, 0, 0), outside the cube, which clips to black". */
export function colourWords(c: Vec3): string {
  const tuple = `(${c.map((x) => num(x, colourDigits(c))).join(', ')})`;
  if (isClipped(c)) {
    const shown = clip01(c);
    const name = colourName(shown);
    return `${tuple}, outside the cube, which clips to ${name ?? `(${shown.map((x) => num(x, 2)).join(', ')})`}`;
  }
  const name = colourName(c);
  return name ? `${tuple}, ${name}` : tuple;
}

/** "green", "the grey diagonal", "−red" or "(0.6, 0.8, 0)". */
export function axisName(u: Vec3): string {
  for (const [v, name] of NAMED.slice(2, 5)) {
    if (Math.max(...v.map((x, i) => Math.abs(x - u[i]!))) < 1e-6) return name;
    if (Math.max(...v.map((x, i) => Math.abs(-x - u[i]!))) < 1e-6) return `−${name}`;
  }
  const g = 1 / Math.sqrt(3);
  if (u.every((x) => Math.abs(x - g) < 1e-6)) return 'the grey diagonal';
  if (u.every((x) => Math.abs(x + g) < 1e-6)) return 'the grey diagonal, pointing to black';
  return `(${u.map((x) => num(x)).join(', ')})`;
}

/** "No pixel leaves the cube", "All the pixels leave the cube", "12.5% of the pixels leave the cube". */
function clippedSentence(count: number, total: number): string {
  const w = clippedWords(count, total);
  if (w === 'none') return 'No pixel leaves the cube';
  if (w === 'all') return 'All the pixels leave the cube';
  return `${w.charAt(0).toUpperCase()}${w.slice(1)} of the pixels leave the cube`;
}

/** "no pixel is clipped", "all its pixels are clipped", "12.5% of its pixels are clipped". */
function clippedPart(count: number, total: number): string {
  const w = clippedWords(count, total);
  if (w === 'none') return 'no pixel is clipped';
  if (w === 'all') return 'all its pixels are clipped';
  return `${w} of its pixels are clipped`;
}

const IMAGE_WORDS: Record<ColorRotationParams['image'], string> = {
  blue: 'The flat blue image',
  wheel: 'The colour wheel',
  photo: 'The landscape',
  file: 'Your image',
};

function orderWords(order: ChannelOrder, direction: Direction): string {
  const o = order === 'bgr' ? 'BGR order' : 'RGB order';
  return `${o}, ${direction === 'cw' ? 'transposed matrix (Q* v Q)' : 'Q v Q*'}`;
}

/** How many of the image's pixels are clipped, for reading: "none", "all", "12.5%", "less than 0.1%", "more than 99.9%". */
export function clippedWords(count: number, total: number): string {
  if (count === 0) return 'none';
  if (count === total) return 'all';
  const pct = num((100 * count) / total, 1);
  if (pct === '0') return 'less than 0.1%';
  if (pct === '100') return 'more than 99.9%';
  return `${pct}%`;
}

/** The 3×3 matrix that swaps the first and third components (a mirror: determinant −1). */
const SWAP: Mat3 = [0, 0, 1, 0, 1, 0, 1, 0, 0];

export function compute(p: ColorRotationParams) {
  const unitAxis = normalize3(p.axis);
  const turn = colourTurn(unitAxis, p.angle, p.order, p.direction);
  // What the code's matrix does to (r, g, b) vectors: P M P in BGR order (P swaps r and b).
  const effective = p.order === 'bgr' ? multiplyMat3(SWAP, multiplyMat3(turn.matrix, SWAP)) : turn.matrix;
  // The same turn, seen in RGB: the mirror P flips its sense, and so does the transpose.
  const effectiveAngle = p.angle * (p.order === 'bgr' ? -1 : 1) * (p.direction === 'cw' ? -1 : 1);
  const img = p.image === 'file' ? null : generatedImage(p.image);
  const centre = img ? centreColour(img) : null;
  const centreTurned = centre ? turnColour(turn, centre) : null;
  const cpu = img ? rotateImageCpu(img, turn) : null;
  return {
    unitAxis,
    storedAxis: turn.storedAxis,
    q: turn.q,
    matrix: turn.matrix,
    effective,
    effectiveAngle,
    centre,
    centreTurned,
    centreShown: centreTurned ? clip01(centreTurned) : null,
    /** Share of the image's pixels that leave the cube (CPU path), or null for the reader's file. */
    clippedShare: cpu && img ? cpu.clipped / (img.width * img.height) : null,
    /** How many pixels leave the cube, and of how many (null for the reader's file). */
    clippedCount: cpu ? cpu.clipped : null,
    pixelCount: img ? img.width * img.height : null,
    redTo: turnColour(turn, [1, 0, 0]),
    greenTo: turnColour(turn, [0, 1, 0]),
    blueTo: turnColour(turn, [0, 0, 1]),
  };
}
export type ColorRotationOutputs = ReturnType<typeof compute>;

export default defineDemo({
  id: 'color-rotation',
  title: "Turning an image's colours with a quaternion",
  summary:
    "Table 4's experiment rerun: every colour of an image is a vector of the RGB cube, turned about a colour axis by a quaternion's matrix, on the GPU; the paper's flat blue turned 90° about green becomes red, the BGR/RGB order explains the paper's transposed matrix, and a turn about the grey diagonal is a hue rotation.",
  paperRef: '§6, Table 4, Fig. 4',
  params,
  presets: [
    { label: "The paper's experiment: blue about green, 90°", params: { image: 'blue', axis: [0, 1, 0], angle: 90 } },
    { label: "The paper's code: BGR order, transposed matrix", params: { image: 'blue', axis: [0, 1, 0], angle: 90, order: 'bgr', direction: 'cw' } },
    { label: 'BGR order with M: blue goes to −red, black', params: { image: 'blue', axis: [0, 1, 0], angle: 90, order: 'bgr', direction: 'ccw', clip: true } },
    { label: 'Hue rotation: the wheel about grey, 120°', params: { image: 'wheel', axis: [1, 1, 1], angle: 120 } },
    { label: 'The landscape about grey, 60°', params: { image: 'photo', axis: [1, 1, 1], angle: 60, clip: true } },
  ],
  compute,
  readouts(p, o) {
    const bgr = p.order === 'bgr';
    const mName = p.direction === 'cw' ? 'M^{\\mathsf T}' : 'M';
    const lines: ({ label: string; tex: string; display?: boolean } | { label: string; text: string })[] = [
      {
        label: 'Unit axis',
        tex: bgr
          ? `\\hat u = ${texVec(o.unitAxis)}_{rgb} = ${texVec(o.storedAxis)}_{bgr}`
          : `\\hat u = ${texVec(o.unitAxis)}_{rgb}`,
      },
      {
        label: bgr ? 'Quaternion, on (b, g, r)' : 'Quaternion',
        tex: `Q = \\cos\\tfrac{\\theta}{2} + \\hat u${bgr ? '_{bgr}' : ''}\\sin\\tfrac{\\theta}{2} = ${texQuat(o.q)}`,
      },
      {
        label: bgr ? 'Matrix, on (b, g, r)' : 'Matrix, on (r, g, b)',
        tex: `${mName} = ${texMatrix(o.matrix, 3, 3)}`,
        display: true,
      },
      {
        label: 'Red, green, blue go to',
        tex: `r \\mapsto ${texVec(o.redTo, 2)},\\ g \\mapsto ${texVec(o.greenTo, 2)},\\ b \\mapsto ${texVec(o.blueTo, 2)}`,
      },
      {
        label: 'The turn, in RGB',
        tex: `{${texNum(o.effectiveAngle, 1)}^\\circ} \\text{ about } \\hat u${bgr ? '\\quad \\text{(BGR is a mirror: the sense flips)}' : ''}`,
      },
    ];
    if (o.centre && o.centreTurned && o.centreShown) {
      lines.push({
        label: 'Centre pixel',
        tex: `c = ${texVec(o.centre, 2)} \\mapsto ${texVec(o.centreTurned, colourDigits(o.centreTurned))}${isClipped(o.centreTurned) ? ` \\to ${texVec(o.centreShown, 2)}\\ \\text{clipped}` : ''}`,
      });
    }
    lines.push({
      label: 'Clipped pixels',
      text:
        o.clippedCount === null || o.pixelCount === null
          ? p.clip
            ? 'Your file: the striped pixels are the clipped ones.'
            : 'Your file: turn on “Mark clipped pixels” to see them.'
          : `${clippedSentence(o.clippedCount, o.pixelCount)} (counted on the CPU with rotateVectors).`,
    });
    return lines;
  },
  describe(p, o) {
    const how = `${deg(p.angle)} about ${axisName(o.unitAxis)} (${orderWords(p.order, p.direction)})`;
    if (p.image === 'blue' && o.centreTurned) return `Flat blue (0, 0, 1), turned ${how}, becomes ${colourWords(o.centreTurned)}.`;
    const share = o.clippedCount === null || o.pixelCount === null ? '' : `; ${clippedPart(o.clippedCount, o.pixelCount)}`;
    return `${IMAGE_WORDS[p.image]}, turned ${how}: red becomes ${colourWords(o.redTo)}, green becomes ${colourWords(o.greenTo)}, blue becomes ${colourWords(o.blueTo)}${share}.`;
  },
  loadView: () => import('./view.ts').then((m) => m.createView),
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
});
