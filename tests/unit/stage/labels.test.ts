// 3D labels keep a readable size and stay in their view: keepReadable, which every textLabel runs before it is
// drawn, against a perspective camera and a stand-in renderer that reports a view's size and pixel ratio.
import { Group, PerspectiveCamera, Sprite, Vector3, Vector4 } from 'three';
import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { keepReadable, MIN_LABEL_CSS_PX, setLabelAnchor } from '../../../src/stage/primitives/label-layout.ts';

const FONT_SHARE = 64 / 88; // textLabel's font size over its canvas height

function renderer(viewHeightCss: number, ratio: number): WebGLRenderer {
  return {
    getCurrentViewport: (v: Vector4) => v.set(0, 0, viewHeightCss * 1.5 * ratio, viewHeightCss * ratio),
    getPixelRatio: () => ratio,
  } as unknown as WebGLRenderer;
}

/** A label of world height 0.2 at (x, y, 0), seen from 5 units away with a 40° field of view. */
function scene(x = 0, y = 0): { label: Sprite; camera: PerspectiveCamera; parent: Group } {
  const parent = new Group();
  const label = new Sprite();
  label.scale.set(0.3, 0.2, 1);
  label.position.set(x, y, 0);
  parent.add(label);
  const camera = new PerspectiveCamera(40, 1.5, 0.1, 100);
  camera.position.set(0, 0, 5);
  camera.updateMatrixWorld();
  parent.updateMatrixWorld(true);
  return { label, camera, parent };
}

/** The label's font size on screen, in CSS px, as drawn with its current world matrix. */
function fontCssPx(label: Sprite, camera: PerspectiveCamera, viewHeightCss: number): number {
  const worldHeight = new Vector3().setFromMatrixScale(label.matrixWorld).y;
  const depth = -new Vector3().setFromMatrixPosition(label.matrixWorld).applyMatrix4(camera.matrixWorldInverse).z;
  const visible = 2 * depth * Math.tan((camera.fov * Math.PI) / 360);
  return (worldHeight / visible) * viewHeightCss * FONT_SHARE;
}

describe('keepReadable', () => {
  it('leaves a label alone in a view where it is already large enough', () => {
    const { label, camera } = scene();
    expect(fontCssPx(label, camera, 600)).toBeGreaterThan(MIN_LABEL_CSS_PX);
    keepReadable(label, renderer(600, 2), camera, 0.3, 0.2);
    expect(label.scale.toArray()).toEqual([0.3, 0.2, 1]);
  });

  it('grows a label to the least font size in a small view, at any pixel ratio, and back when the view grows', () => {
    for (const ratio of [1, 2, 3]) {
      const { label, camera } = scene();
      expect(fontCssPx(label, camera, 150)).toBeLessThan(MIN_LABEL_CSS_PX);
      keepReadable(label, renderer(150, ratio), camera, 0.3, 0.2);
      expect(fontCssPx(label, camera, 150)).toBeCloseTo(MIN_LABEL_CSS_PX, 6);
      expect(label.scale.x / label.scale.y).toBeCloseTo(1.5, 12);
      keepReadable(label, renderer(600, ratio), camera, 0.3, 0.2);
      expect(label.scale.toArray()).toEqual([0.3, 0.2, 1]);
    }
  });

  it('moves a grown label away from its anchor by half its growth, keeping the gap to what it names', () => {
    const { label, camera } = scene(0, 1.16);
    setLabelAnchor(label, 0, 1, 0);
    keepReadable(label, renderer(150, 2), camera, 0.3, 0.2);
    const grown = label.scale.y;
    expect(grown).toBeGreaterThan(0.2);
    const at = new Vector3().setFromMatrixPosition(label.matrixWorld);
    // Its lower edge is as far above the anchor as before: 0.16 − 0.1 = 0.06.
    expect(at.y - grown / 2 - 1).toBeCloseTo(0.06, 12);
    expect(at.x).toBeCloseTo(0, 12);
    // Its own position (which the view sets) is untouched.
    expect(label.position.y).toBe(1.16);
  });

  it('moves a label that is partly out of the view in until all of it shows, and leaves one wholly out of sight', () => {
    const halfView = 5 * Math.tan((20 * Math.PI) / 180); // half the height the camera sees at the label's depth
    const { label, camera } = scene(0.5, halfView - 0.02); // its top edge 0.08 past the view's
    keepReadable(label, renderer(600, 1), camera, 0.3, 0.2);
    const at = new Vector3().setFromMatrixPosition(label.matrixWorld);
    expect(at.y + 0.1).toBeCloseTo(halfView, 9);
    expect(at.x).toBeCloseTo(0.5, 12);
    expect(label.position.y).toBe(halfView - 0.02);

    const gone = scene(0, halfView + 0.2); // its bottom edge above the view
    keepReadable(gone.label, renderer(600, 1), gone.camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(gone.label.matrixWorld).y).toBe(halfView + 0.2);

    const inside = scene(0, 0.5);
    keepReadable(inside.label, renderer(600, 1), inside.camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(inside.label.matrixWorld).y).toBe(0.5);
  });

  it('brings in a label wholly out of the view when what it names is in the view, or at its very edge', () => {
    const halfView = 5 * Math.tan((20 * Math.PI) / 180);
    const { label, camera } = scene(0, halfView + 0.2); // wholly above the view, 0.16 above its anchor
    setLabelAnchor(label, 0, halfView + 0.04, 0); // an arrow's tip just past the top edge
    keepReadable(label, renderer(600, 1), camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(label.matrixWorld).y + 0.1).toBeCloseTo(halfView, 9);

    const far = scene(0, halfView + 1.2);
    setLabelAnchor(far.label, 0, halfView + 1, 0); // its anchor well out of sight
    keepReadable(far.label, renderer(600, 1), far.camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(far.label.matrixWorld).y).toBe(halfView + 1.2);
  });

  it('slides a label moved in sideways off the point it names, above it where there is room (an arrow’s tip at the edge)', () => {
    const halfView = 5 * Math.tan((20 * Math.PI) / 180);
    const halfWidth = halfView * 1.5;
    // An arrow's tip just inside the left edge, its label 0.2 to the left of it, half out of the view.
    const { label, camera } = scene(-halfWidth - 0.1, 0);
    setLabelAnchor(label, -halfWidth + 0.1, 0, 0);
    keepReadable(label, renderer(600, 1), camera, 0.3, 0.2);
    const at = new Vector3().setFromMatrixPosition(label.matrixWorld);
    expect(at.x - 0.15).toBeCloseTo(-halfWidth, 9); // all of it shows
    expect(at.y - 0.1).toBeGreaterThan(0); // its lower edge above the tip: it no longer covers it
    expect(at.y - 0.1).toBeLessThan(0.05); // and it stays beside it

    // Near the top edge there is no room above: it goes below the tip.
    const top = scene(-halfWidth - 0.1, halfView - 0.15);
    setLabelAnchor(top.label, -halfWidth + 0.1, halfView - 0.15, 0);
    keepReadable(top.label, renderer(600, 1), top.camera, 0.3, 0.2);
    const low = new Vector3().setFromMatrixPosition(top.label.matrixWorld);
    expect(low.y + 0.1).toBeLessThan(halfView - 0.15);

    // A label moved in that does not cover its anchor stays at its height.
    const clear = scene(-halfWidth - 0.1, 0);
    setLabelAnchor(clear.label, -halfWidth + 0.1, 0.6, 0);
    keepReadable(clear.label, renderer(600, 1), clear.camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(clear.label.matrixWorld).y).toBe(0);
  });

  it('moves a label that covers the point it names away from it, along the line from the point to the label', () => {
    // A wide label whose centre is 0.1 right of and 0.05 below an arrow's tip: it covers the tip.
    const { label, camera, parent } = scene(0.1, -0.05);
    label.scale.set(0.6, 0.2, 1);
    parent.updateMatrixWorld(true);
    setLabelAnchor(label, 0, 0, 0);
    keepReadable(label, renderer(600, 1), camera, 0.6, 0.2);
    const at = new Vector3().setFromMatrixPosition(label.matrixWorld);
    // Still on the same side of the tip, in the same direction (2 : −1), and now clear of it, by a fifth of its height.
    expect(at.x / -at.y).toBeCloseTo(2, 9);
    expect(Math.max(Math.abs(at.x) - 0.3, Math.abs(at.y) - 0.1)).toBeCloseTo(0.2 * 0.1, 9);
    // A label beside its anchor is not moved.
    const beside = scene(0.4, 0);
    beside.label.scale.set(0.6, 0.2, 1);
    beside.parent.updateMatrixWorld(true);
    setLabelAnchor(beside.label, 0, 0, 0);
    keepReadable(beside.label, renderer(600, 1), beside.camera, 0.6, 0.2);
    expect(new Vector3().setFromMatrixPosition(beside.label.matrixWorld).x).toBe(0.4);
  });

  it('reckons with where a label sits on its position (its center): one drawn to the right of it', () => {
    const halfView = 5 * Math.tan((20 * Math.PI) / 180);
    const halfWidth = halfView * 1.5;
    const { label, camera } = scene(halfWidth - 0.2, 0); // its position 0.2 in from the right edge
    label.center.set(0, 0.5); // the label starts at its position and runs 0.3 to the right: 0.1 out of the view
    keepReadable(label, renderer(600, 1), camera, 0.3, 0.2);
    expect(new Vector3().setFromMatrixPosition(label.matrixWorld).x + 0.3).toBeCloseTo(halfWidth, 9);
  });
});
