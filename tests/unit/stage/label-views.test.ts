// Every demo's labels, where they land on screen: each 3D view is built in plain Node (three.js objects need no
// WebGL context), set to its defaults, to each of its presets, to each axis chip and to the end of each Play, and
// drawn as the stage draws it (the pane's camera fitted to the pane's size on a laptop and on a phone, the pane's
// label pass, then each label's onBeforeRender) against a stand-in renderer. Then, pane by pane: no two labels
// overlap, none runs into the pane's caption, each lies inside its pane, each is within its own height of the
// thing it names, none covers an arrow's tip, and every arrow's tip is in the pane.
// Labels draw their text on a canvas: the stand-in canvas measures text with the widths of the serif the site's
// labels fall back to here (Chromium on Linux), per character class, rounded up. A label is known by its text
// (textLabel names its sprite after it).
import { Camera, Object3D, Sprite, Vector3, Vector4, type WebGLRenderer } from 'three';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { AnyDemo, AnyParams, ViewTools } from '../../../src/demos/contract.ts';
import { DEMO_IDS, loadDemo } from '../../../src/demos/registry.ts';
import { defaults } from '../../../src/params/schema.ts';
import { labelAnchor, labelBase, LABEL_FONT_PX, tipPoint } from '../../../src/stage/primitives/label-layout.ts';
import { layoutLabels, type ScreenBox } from '../../../src/stage/primitives/label-placement.ts';
import { fitCamera, pictureBox } from '../../../src/stage/pane-fit.ts';
import type { DemoView, Pane } from '../../../src/stage/view.ts';

type Size = readonly [width: number, height: number];
interface Screen {
  readonly name: string;
  readonly main: Size;
  readonly inset: Size;
}

/** The panes' sizes in CSS pixels, measured on the embed page at 1280 × 800 and at 360 × 780. */
const SCREENS: readonly Screen[] = [
  { name: '1280 × 800', main: [666, 499], inset: [216, 216] },
  { name: '360 × 780', main: [340, 255], inset: [166, 166] },
];
/** Panes whose demo lays them out otherwise (wide layouts, hypersphere's own), per screen. */
const PANE_SIZES: Readonly<Record<string, readonly [Size, Size]>> = {
  'double-cover/dial': [[329, 329], [166, 166]],
  'double-cover/q': [[329, 329], [166, 166]],
  'gimbal-lock/gimbal': [[626, 626], [238, 238]],
  'gimbal-lock/quaternion': [[626, 626], [238, 238]],
  'composition/pq': [[626, 626], [238, 238]],
  'composition/qp': [[626, 626], [238, 238]],
  'hypersphere/circle': [[626, 417], [166, 110]],
  'hypersphere/sphere': [[626, 417], [166, 110]],
  'hypersphere/space': [[1260, 709], [340, 255]],
  'color-rotation/image': [[666, 333], [340, 170]],
};
/** An inset's caption: 0.4rem from the left and 0.2rem from the top, in 0.8rem sans-serif (hypersphere's in 0.9rem,
 * bold); its height a line and the width of a character, rounded up from those measured. */
const CAPTION = { left: 6.8, top: 3.4 };
const CAPTION_FONT: Readonly<Record<string, { line: number; char: number }>> = { hypersphere: { line: 24.5, char: 9 } };
const CAPTION_DEFAULT = { line: 21.8, char: 7 };

/** Widths (in em) of the labels' serif, by character, rounded up to a class. */
function serifWidth(ch: string): number {
  if ('ijl|:,. ′'.includes(ch)) return 0.38;
  if ('ft()IJ*'.includes(ch)) return 0.47;
  if ('rsvxyz⁻¹²³₁₂₃°'.includes(ch)) return 0.58;
  if ('mwMW−=×ψφ'.includes(ch)) return 1.06;
  return 0.75;
}

function fakeCanvas(): object {
  const context = {
    font: '',
    measureText: (text: string) => ({ width: [...text].reduce((sum, ch) => sum + serifWidth(ch) * LABEL_FONT_PX, 0) }),
    strokeText: () => undefined,
    fillText: () => undefined,
  };
  return { width: 0, height: 0, getContext: () => context };
}

function renderer(size: Size): WebGLRenderer {
  return {
    getCurrentViewport: (v: Vector4) => v.set(0, 0, size[0], size[1]),
    getPixelRatio: () => 1,
  } as unknown as WebGLRenderer;
}

/** What the reader sees of one pane: each label's box and what it names, each arrow's tip, the caption (in CSS
 * pixels of the pane). */
interface Drawn {
  readonly labels: { text: string; box: ScreenBox; anchor: Vector3 | null }[];
  readonly tips: Vector3[];
  readonly caption: ScreenBox | null;
  /** Where the picture is drawn: the pane less the caption's strip. */
  readonly picture: ScreenBox;
}

/** The objects the renderer would draw: visible, with every ancestor visible, on a layer the camera sees. */
function drawnObjects(root: Object3D, camera: Camera): Object3D[] {
  const found: Object3D[] = [];
  root.traverseVisible((o) => {
    if (o.layers.test(camera.layers)) found.push(o);
  });
  return found;
}

/** A world point in the pane's CSS pixels, for a picture `size` drawn `top` pixels down the pane (z: its depth in
 * normalised device coordinates). */
function onScreen(world: Vector3, camera: Camera, size: Size, top: number): Vector3 {
  const v = world.clone().project(camera);
  return new Vector3(((v.x + 1) / 2) * size[0], top + ((1 - v.y) / 2) * size[1], v.z);
}

const below = (b: ScreenBox, top: number): ScreenBox => ({ ...b, top: b.top + top, bottom: b.bottom + top });

/** A label's rectangle as drawn: its world matrix's position and size seen through the camera, from its center. */
function labelBox(sprite: Sprite, camera: Camera, size: Size): ScreenBox {
  const m = sprite.matrixWorld.elements;
  const width = Math.hypot(m[0], m[1], m[2]);
  const height = Math.hypot(m[4], m[5], m[6]);
  const c = new Vector3().setFromMatrixPosition(sprite.matrixWorld).applyMatrix4(camera.matrixWorldInverse);
  const corner = (sx: number, sy: number): Vector3 => {
    const v = new Vector3(c.x + (sx - sprite.center.x) * width, c.y + (sy - sprite.center.y) * height, c.z).applyMatrix4(camera.projectionMatrix);
    return new Vector3(((v.x + 1) / 2) * size[0], ((1 - v.y) / 2) * size[1], 0);
  };
  const a = corner(0, 1);
  const b = corner(1, 0);
  return { left: a.x, top: a.y, right: b.x, bottom: b.y };
}

function captionBox(id: string, pane: Pane, size: Size): ScreenBox | null {
  if (pane.size !== 'inset') return null;
  const font = CAPTION_FONT[id] ?? CAPTION_DEFAULT;
  const room = size[0] - 2 * CAPTION.left;
  const width = [...pane.label].length * font.char;
  const lines = Math.ceil(width / room);
  return { left: CAPTION.left, top: CAPTION.top, right: CAPTION.left + Math.min(width, room), bottom: CAPTION.top + lines * font.line };
}

/** Draws one pane as the stage does (the picture below the caption, the camera fitted to it, the label pass, the
 * renderer's own matrix update, then each drawn object's onBeforeRender), and reads what lands where. */
function draw(id: string, pane: Pane, paneSize: Size): Drawn {
  const { scene, camera } = pane;
  const caption = captionBox(id, pane, paneSize);
  const picture = pictureBox(paneSize[0], paneSize[1], caption ? [caption] : []);
  const size: Size = [picture.width, picture.height];
  fitCamera(camera, size[0] / size[1]);
  const r = renderer(size);
  scene.updateMatrixWorld();
  camera.updateMatrixWorld();
  layoutLabels(scene, camera, r, picture.keepOut);
  scene.updateMatrixWorld();
  const objects = drawnObjects(scene, camera);
  for (const o of objects) o.onBeforeRender(r, scene, camera, null as never, null as never, null as never);
  const labels: Drawn['labels'] = [];
  const tips: Vector3[] = [];
  for (const o of objects) {
    if (o instanceof Sprite && labelBase(o)) {
      const sprite = o as Sprite;
      const anchor = labelAnchor(sprite);
      const world = anchor && anchor.clone().applyMatrix4(sprite.parent!.matrixWorld);
      labels.push({ text: sprite.name, box: below(labelBox(sprite, camera, size), picture.top), anchor: world ? onScreen(world, camera, size, picture.top) : null });
    }
    const tip = tipPoint(o);
    if (tip) tips.push(onScreen(tip.clone().applyMatrix4(o.matrixWorld), camera, size, picture.top));
  }
  return { labels, tips, caption, picture: { left: 0, top: picture.top, right: paneSize[0], bottom: paneSize[1] } };
}

const overlapArea = (a: ScreenBox, b: ScreenBox): number =>
  Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left)) * Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top));
const inside = (p: { x: number; y: number }, b: ScreenBox, inset = 0): boolean =>
  p.x > b.left + inset && p.x < b.right - inset && p.y > b.top + inset && p.y < b.bottom - inset;
const within = (b: ScreenBox, p: ScreenBox, slack = 1): boolean => b.left >= p.left - slack && b.top >= p.top - slack && b.right <= p.right + slack && b.bottom <= p.bottom + slack;
const gapTo = (p: { x: number; y: number }, b: ScreenBox): number => Math.hypot(Math.max(b.left - p.x, 0, p.x - b.right), Math.max(b.top - p.y, 0, p.y - b.bottom));
const visibleIn = (p: Vector3, picture: ScreenBox): boolean => inside(p, picture) && Math.abs(p.z) <= 1;

/** What is wrong with one drawn pane, in words (empty when nothing is). */
function faults(d: Drawn): string[] {
  const out: string[] = [];
  const shown = d.labels.filter((l) => within(l.box, d.picture, 0) || (l.anchor !== null && visibleIn(l.anchor, d.picture)));
  shown.forEach((l, i) => {
    const h = l.box.bottom - l.box.top;
    if (!within(l.box, d.picture)) out.push(`"${l.text}" runs out of the pane`);
    if (d.caption && overlapArea(l.box, { ...d.caption, bottom: d.caption.bottom - 1 }) > 0) out.push(`"${l.text}" runs into the caption`);
    if (!l.anchor) out.push(`"${l.text}" names no point`);
    else if (gapTo(l.anchor, l.box) > h) out.push(`"${l.text}" is ${gapTo(l.anchor, l.box).toFixed(0)} px from what it names (height ${h.toFixed(0)})`);
    // The padding round a label's text is clear but for the halo: a tip may sit in its outer half.
    const inset = (12 / 88 / 2) * h;
    for (const t of d.tips) if (inside(t, l.box, inset)) out.push(`"${l.text}" covers an arrow's tip`);
    for (const other of shown.slice(i + 1)) if (overlapArea(l.box, other.box) > 0.5) out.push(`"${l.text}" and "${other.text}" overlap`);
  });
  for (const t of d.tips) if (Math.abs(t.z) <= 1 && !visibleIn(t, d.picture)) out.push(`an arrow's tip is cut off at (${t.x.toFixed(0)}, ${t.y.toFixed(0)})`);
  return out;
}

/** The settings a demo is looked at in: its defaults, each preset, each axis chip, and the end of each Play. */
function settings(demo: AnyDemo): { name: string; params: AnyParams }[] {
  const base = defaults(demo.params) as AnyParams;
  const out = [{ name: 'defaults', params: base }];
  for (const p of demo.presets ?? []) out.push({ name: `preset "${p.label}"`, params: { ...base, ...p.params } as AnyParams });
  for (const spec of demo.params) {
    if (spec.kind === 'axis') for (const chip of spec.presets ?? []) out.push({ name: `${spec.name} ${chip.label}`, params: { ...base, [spec.name]: chip.value } });
    if ((spec.kind === 'angle' || spec.kind === 'number') && spec.playSeconds) out.push({ name: `the end of Play ${spec.name}`, params: { ...base, [spec.name]: spec.max } });
  }
  return out;
}

function localState(): ViewTools['local'] {
  return { get: () => undefined, set: () => undefined, subscribe: () => () => undefined };
}

beforeAll(() => {
  vi.stubGlobal('document', { createElement: fakeCanvas });
  vi.stubGlobal('window', {});
});
afterAll(() => {
  vi.unstubAllGlobals();
});

describe('labels in every view', () => {
  it.each(DEMO_IDS)('%s: readable, apart, on what they name, in the pane', async (id) => {
    const demo = await loadDemo(id);
    if (!demo.loadView) return;
    const view = (await demo.loadView())({ track: (r) => r, reducedMotion: true, local: localState() }) as DemoView<AnyParams, never>;
    // Each fault once, with where it was seen.
    const found = new Map<string, string[]>();
    for (const s of settings(demo)) {
      view.update(s.params, demo.compute(s.params) as never);
      for (const [i, screen] of SCREENS.entries()) {
        for (const pane of view.panes) {
          const size = PANE_SIZES[`${id}/${pane.name}`]?.[i] ?? (pane.size === 'inset' ? screen.inset : screen.main);
          for (const f of faults(draw(id, pane, size))) {
            const key = `${pane.name}: ${f.replace(/-?\d+(\.\d+)? px/g, '… px').replace(/\(-?\d+, -?\d+\)/, '(…)')}`;
            found.set(key, [...(found.get(key) ?? []), `${s.name} at ${screen.name}`]);
          }
        }
      }
    }
    expect([...found].map(([f, where]) => `${f}: ${where.length === 1 ? where[0] : `${where.length} cases, e.g. ${where[0]}`}`)).toEqual([]);
  });
});

