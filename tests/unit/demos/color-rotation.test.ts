// color-rotation's compute() and CPU path: the paper's experiment, the BGR/RGB handedness (ERRATA 9),
// the grey-axis hue rotation, and the CPU image path against three.js (an independent implementation).
import fc from 'fast-check';
import { Matrix3, Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { axisName, clippedWords, colourName, colourWords, compute, type ColorRotationParams } from '../../../src/demos/color-rotation/index.ts';
import {
  colourTurn,
  CLIP_EPSILON,
  colourWheel,
  generatedImage,
  hsv,
  landscape,
  pixelColour,
  rotateImageCpu,
  sampleColours,
  turnColour,
} from '../../../src/demos/color-rotation/images.ts';
import { defaults, isValid } from '../../../src/params/schema.ts';

const base = defaults(demo.params) as ColorRotationParams;
const close = (a: readonly number[], b: readonly number[], digits = 12): void => a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, digits));

/** c turned by `deg` degrees about `axis`, counter-clockwise, with three.js. */
function threeTurn(axis: [number, number, number], deg: number, c: [number, number, number]): Vector3 {
  const m = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (deg * Math.PI) / 180);
  return new Vector3(...c).applyMatrix4(m);
}

describe('color-rotation: the paper’s experiment and the channel order', () => {
  it('flat blue turned 90° about green becomes red (RGB order, Q v Q*)', () => {
    const p = { ...base, image: 'blue' as const, axis: [0, 1, 0] as [number, number, number], angle: 90 };
    const o = compute(p);
    close(o.centre!, [0, 0, 1]);
    close(o.centreTurned!, [1, 0, 0]);
    expect(o.clippedShare).toBe(0);
    expect(demo.describe(p, o)).toBe('Flat blue (0, 0, 1), turned 90° about green (RGB order, Q v Q*), becomes (1, 0, 0), red.');
  });

  it('in BGR order the same counter-clockwise matrix sends blue to −red, which clips to black (ERRATA 9)', () => {
    const p = { ...base, angle: 90, order: 'bgr' as const, direction: 'ccw' as const };
    const o = compute(p);
    close(o.storedAxis, [0, 1, 0]);
    close(o.centreTurned!, [-1, 0, 0]);
    close(o.centreShown!, [0, 0, 0]);
    expect(o.clippedShare).toBe(1);
    expect(o.effectiveAngle).toBe(-90);
    expect(demo.describe(p, o)).toContain('becomes (−1, 0, 0), outside the cube, which clips to black.');
  });

  it("the paper's code, BGR order with the transposed matrix, gives red again", () => {
    const o = compute({ ...base, angle: 90, order: 'bgr', direction: 'cw' });
    close(o.centreTurned!, [1, 0, 0]);
    // …and in RGB order the transposed matrix is the one that fails.
    close(compute({ ...base, angle: 90, order: 'rgb', direction: 'cw' }).centreTurned!, [-1, 0, 0]);
  });

  it('the BGR layout is a mirror: its matrix, read in RGB, is the turn by the opposite angle', () => {
    for (const axis of [[0, 1, 0], [1, 0, 0], [1, 2, 3], [-2, 0.5, 1]] as [number, number, number][])
      for (const angle of [30, 90, 200]) {
        const o = compute({ ...base, axis, angle, order: 'bgr', direction: 'ccw' });
        const m = new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (-angle * Math.PI) / 180);
        const rows = m.clone().transpose().toArray();
        close(o.effective, [rows[0], rows[1], rows[2], rows[4], rows[5], rows[6], rows[8], rows[9], rows[10]]);
        for (const c of [[1, 0, 0], [0.2, 0.5, 0.9]] as [number, number, number][])
          close(turnColour(colourTurn(axis, angle, 'bgr', 'ccw'), c), threeTurn(axis, -angle, c).toArray());
      }
  });
});

describe('color-rotation: turning about the grey diagonal', () => {
  it('120° maps red to green, green to blue and blue to red', () => {
    const o = compute({ ...base, axis: [1, 1, 1], angle: 120 });
    close(o.redTo, [0, 1, 0]);
    close(o.greenTo, [0, 0, 1]);
    close(o.blueTo, [1, 0, 0]);
    close(o.matrix, [0, 0, 1, 1, 0, 0, 0, 1, 0]);
  });

  it('keeps greys and the sum r + g + b: it only turns the hue', () => {
    const turn = colourTurn([1, 1, 1], 73, 'rgb', 'ccw');
    close(turnColour(turn, [0.4, 0.4, 0.4]), [0.4, 0.4, 0.4]);
    for (const c of [[0.9, 0.2, 0.1], [0.1, 0.6, 0.3], [0.5, 0.5, 0.95]] as [number, number, number][]) {
      const w = turnColour(turn, c);
      expect(w[0] + w[1] + w[2]).toBeCloseTo(c[0] + c[1] + c[2], 12);
    }
    // The fully saturated wheel colours at 120° land on the colours 120° further round the wheel.
    for (const hue of [0, 30, 200]) close(turnColour(colourTurn([1, 1, 1], 120, 'rgb', 'ccw'), hsv(hue, 1, 1)), hsv(hue + 120, 1, 1));
  });
});

describe('color-rotation: the CPU path and the images', () => {
  it('turns every pixel as three.js would, clipped and rounded (within one step of 1/255)', () => {
    const img = generatedImage('photo');
    for (const [axis, angle, order, direction] of [
      [[1, 1, 1], 60, 'rgb', 'ccw'],
      [[1, -2, 0.5], 137, 'bgr', 'cw'],
    ] as const) {
      const turn = colourTurn(axis, angle, order, direction);
      const { data, clipped } = rotateImageCpu(img, turn);
      const sense = (order === 'bgr' ? -1 : 1) * (direction === 'cw' ? -1 : 1);
      const m = new Matrix3().setFromMatrix4(new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (sense * angle * Math.PI) / 180));
      let worst = 0;
      let outside = 0;
      for (let i = 0; i < img.width * img.height; i++) {
        const v = new Vector3(img.data[i * 4]! / 255, img.data[i * 4 + 1]! / 255, img.data[i * 4 + 2]! / 255).applyMatrix3(m);
        const comps = v.toArray();
        if (comps.some((x) => x < -0.5 / 255 || x > 1 + 0.5 / 255)) outside++;
        comps.forEach((x, k) => (worst = Math.max(worst, Math.abs(Math.round(Math.min(1, Math.max(0, x)) * 255) - data[i * 4 + k]!))));
        if (data[i * 4 + 3] !== 255) worst = Infinity;
      }
      expect(worst).toBeLessThanOrEqual(1);
      expect(clipped).toBe(outside);
      expect(clipped).toBeGreaterThan(0);
    }
  });

  it('makes the same images every time, photograph-like and varied', () => {
    expect(generatedImage('photo')).toBe(generatedImage('photo'));
    const a = landscape();
    expect(a.data).toEqual(generatedImage('photo').data);
    expect([a.width, a.height]).toEqual([160, 120]);
    const distinct = new Set<number>();
    for (let i = 0; i < a.data.length; i += 4) distinct.add((a.data[i]! << 16) | (a.data[i + 1]! << 8) | a.data[i + 2]!);
    expect(distinct.size).toBeGreaterThan(2000);
    // Blue sky at the top, green grass at the bottom right.
    const sky = pixelColour(a, 20, 2);
    expect(sky[2]).toBeGreaterThan(sky[0] + 0.3);
    const grass = pixelColour(a, 150, 110);
    expect(grass[1]).toBeGreaterThan(grass[0]);
    const flat = generatedImage('blue');
    for (let i = 0; i < flat.data.length; i += 4) expect([...flat.data.slice(i, i + 4)]).toEqual([0, 0, 255, 255]);
  });

  it('the wheel is red on the right and white in the centre, and the samples are distinct colours', () => {
    const w = colourWheel();
    const [r, g, b] = pixelColour(w, 120, 63);
    expect(r).toBe(1);
    expect(Math.max(g, b)).toBeLessThan(0.03);
    expect(pixelColour(w, 64, 64).every((x) => x > 0.95)).toBe(true);
    const samples = sampleColours(w);
    expect(samples.length).toBeGreaterThan(40);
    expect(samples.length).toBeLessThanOrEqual(144);
  });

  it('names colours and axes for the sentences', () => {
    expect(colourName([1, 0, 0])).toBe('red');
    expect(colourName([0.5, 0.5, 0.5])).toBe('grey');
    expect(colourName([0.3, 0.5, 0.1])).toBeNull();
    expect(axisName([0, -1, 0])).toBe('−green');
    expect(axisName([1, 1, 1].map((x) => x / Math.sqrt(3)) as unknown as [number, number, number])).toBe('the grey diagonal');
  });

  it('has valid presets, and says nothing it cannot know about a file', () => {
    for (const preset of demo.presets ?? [])
      for (const [name, value] of Object.entries(preset.params)) {
        const spec = demo.params.find((s) => s.name === name)!;
        expect(isValid(spec, value as never), `${preset.label}: ${name}`).toBe(true);
      }
    const p = { ...base, image: 'file' as const, axis: [1, 1, 1] as [number, number, number], angle: 120 };
    const o = compute(p);
    expect(o.centre).toBeNull();
    expect(o.clippedShare).toBeNull();
    expect(demo.describe(p, o)).toBe(
      'Your image, turned 120° about the grey diagonal (RGB order, Q v Q*): red becomes (0, 1, 0), green, green becomes (0, 0, 1), blue, blue becomes (1, 0, 0), red.',
    );
  });
});

const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const axisEdge = fc.oneof(
  fc.constantFrom<[number, number, number]>([1, 1, 1], [-1, -1, -1], [0, 1, 0], [1, 0, 0], [0, 0, 1], [1, 1, 0], [1e-6, 0, 0]),
  fc.tuple(real(-3, 3), real(-3, 3), real(-3, 3)).filter((a) => Math.hypot(...a) > 0.01),
);
const angleEdge = fc.oneof(fc.constantFrom(0, 90, -90, 180, -180, 360, -360, 359, 120), real(-360, 360));

describe('color-rotation: every sentence, for every setting', () => {
  it('the angle’s help says which way the colours turn in each order and matrix (it said counter-clockwise always)', () => {
    const help = demo.params.find((s) => s.name === 'angle')!.help!;
    expect(help).toBe('The angle θ of the turn the code asks for. With RGB order and M every colour turns by θ, counter-clockwise seen from the tip of the axis; the BGR order and the transposed matrix Mᵀ each turn it the other way.');
    fc.assert(
      fc.property(axisEdge, angleEdge, fc.constantFrom('rgb' as const, 'bgr' as const), fc.constantFrom('ccw' as const, 'cw' as const), (axis, angle, order, direction) => {
        const o = compute({ ...base, axis, angle, order, direction });
        // "each turn it the other way": the sense flips once for BGR and once for Mᵀ.
        const sense = (order === 'bgr' ? -1 : 1) * (direction === 'cw' ? -1 : 1);
        expect(o.effectiveAngle).toBe(sense * angle);
        for (const c of [[1, 0, 0], [0.2, 0.5, 0.9]] as [number, number, number][]) close(turnColour(colourTurn(axis, angle, order, direction), c), threeTurn(axis, sense * angle, c).toArray(), 9);
        // "The turn, in RGB: …° about û"
        const line = demo.readouts({ ...base, axis, angle, order, direction }, o).find((r) => r.label === 'The turn, in RGB')!;
        expect('tex' in line && Number(/^\{(-?[\d.]+)\^\\circ\}/.exec(line.tex)![1])).toBeCloseTo(sense * angle, 1);
      }),
      { numRuns: 200 },
    );
  });

  it('in BGR order the quaternion is written with the stored axis û_bgr, whose components it holds', () => {
    const p = { ...base, axis: [1, 0, 0] as [number, number, number], angle: 90, order: 'bgr' as const };
    const o = compute(p);
    // Q = cos 45° + k sin 45°: the red axis is (0, 0, 1) in (b, g, r).
    close(o.q, [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    const q = demo.readouts(p, o).find((r) => r.label.startsWith('Quaternion'))!;
    expect(q.label).toBe('Quaternion, on (b, g, r)');
    expect('tex' in q && q.tex).toBe('Q = \\cos\\tfrac{\\theta}{2} + \\hat u_{bgr}\\sin\\tfrac{\\theta}{2} = 0.707 + 0\\,i + 0\\,j + 0.707\\,k');
    fc.assert(
      fc.property(axisEdge, angleEdge, fc.constantFrom('rgb' as const, 'bgr' as const), (axis, angle, order) => {
        const o = compute({ ...base, axis, angle, order });
        const s = Math.sin((angle * Math.PI) / 360);
        close(o.q, [Math.cos((angle * Math.PI) / 360), ...o.storedAxis.map((x) => x * s)], 12);
      }),
      { numRuns: 100 },
    );
  });

  it('a colour called outside the cube shows a number outside [0, 1]; one inside never does', () => {
    // Old: "(1, 0, 0), outside the cube, which clips to red" for (1.003, 0, 0).
    expect(colourWords([1.003, 0, 0])).toBe('(1.003, 0, 0), outside the cube, which clips to red');
    expect(colourWords([1.001, 0, 0])).toBe('(1, 0, 0), red');
    fc.assert(
      fc.property(fc.tuple(real(-0.1, 1.1), real(-0.1, 1.1), real(-0.1, 1.1)), (c) => {
        const words = colourWords(c);
        const shown = /^\(([^)]*)\)/.exec(words)![1]!.split(', ').map((x) => Number(x.replace('−', '-')));
        const outside = c.some((x) => x < -CLIP_EPSILON || x > 1 + CLIP_EPSILON);
        expect(words.includes('outside the cube')).toBe(outside);
        expect(shown.some((x) => x < 0 || x > 1)).toBe(outside);
      }),
      { numRuns: 500 },
    );
  });

  it('the share of clipped pixels never reads 0% when some are, or 100% when not all are', () => {
    // Old: "0% of its pixels are clipped" for 1 pixel in 19 200.
    expect(clippedWords(1, 19200)).toBe('less than 0.1%');
    expect(clippedWords(19199, 19200)).toBe('more than 99.9%');
    expect(clippedWords(0, 19200)).toBe('none');
    expect(clippedWords(19200, 19200)).toBe('all');
    expect(clippedWords(2400, 19200)).toBe('12.5%');
    const img = generatedImage('wheel');
    fc.assert(
      fc.property(axisEdge, angleEdge, fc.constantFrom('rgb' as const, 'bgr' as const), fc.constantFrom('ccw' as const, 'cw' as const), (axis, angle, order, direction) => {
        const p = { ...base, image: 'wheel' as const, axis, angle, order, direction };
        const o = compute(p);
        // The count from three.js: each pixel turned by the sense-corrected angle, outside the cube by more than CLIP_EPSILON.
        const sense = (order === 'bgr' ? -1 : 1) * (direction === 'cw' ? -1 : 1);
        const m = new Matrix3().setFromMatrix4(new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (sense * angle * Math.PI) / 180));
        let outside = 0;
        let borderline = 0;
        for (let i = 0; i < img.width * img.height; i++) {
          const v = new Vector3(img.data[i * 4]! / 255, img.data[i * 4 + 1]! / 255, img.data[i * 4 + 2]! / 255).applyMatrix3(m).toArray();
          if (v.some((x) => x < -CLIP_EPSILON || x > 1 + CLIP_EPSILON)) outside++;
          if (v.some((x) => Math.abs(x + CLIP_EPSILON) < 1e-9 || Math.abs(x - 1 - CLIP_EPSILON) < 1e-9)) borderline++;
        }
        expect(Math.abs(o.clippedCount! - outside)).toBeLessThanOrEqual(borderline);
        const words = demo.describe(p, o);
        const total = img.width * img.height;
        if (o.clippedCount === 0) expect(words).toContain('; no pixel is clipped.');
        else if (o.clippedCount === total) expect(words).toContain('; all its pixels are clipped.');
        else {
          const pct = /; (less than 0\.1%|more than 99\.9%|([\d.]+)%) of its pixels are clipped\.$/.exec(words)!;
          expect(pct, words).not.toBeNull();
          if (pct[2]) {
            expect(Number(pct[2])).toBeGreaterThan(0);
            expect(Number(pct[2])).toBeLessThan(100);
            expect(Math.abs(Number(pct[2]) - (100 * o.clippedCount!) / total)).toBeLessThanOrEqual(0.05 + 1e-9);
          }
        }
      }),
      { numRuns: 60 },
    );
  });

  it('for your own file the readout does not ask to turn on marking that is already on', () => {
    const on = { ...base, image: 'file' as const, clip: true };
    const off = { ...base, image: 'file' as const, clip: false };
    const text = (p: ColorRotationParams) => {
      const r = demo.readouts(p, compute(p)).find((l) => l.label === 'Clipped pixels')!;
      return 'text' in r ? r.text : '';
    };
    expect(text(on)).toBe('Your file: the striped pixels are the clipped ones.');
    expect(text(off)).toBe('Your file: turn on “Mark clipped pixels” to see them.');
  });
});
