// The views of color-rotation.
//  - image: the picture before and after the turn, each a textured quad. The "after" quad's
//    fragment shader applies the quaternion's 3×3 matrix (toMatrix3 from src/math, or its
//    transpose) to every texel, in the code's channel order, clips to the cube and, when asked,
//    stripes the clipped pixels. Colour values pass straight through: the texture has no colour
//    space (bytes / 255, no sRGB decoding) and the ShaderMaterial writes its result unconverted.
//    Nearest filtering: every texel is drawn as a flat square.
//  - cube: the RGB colour cube (black at the origin, r, g, b along x, y, z), sample colours of the
//    image after the turn (big dots, each in its clipped colour, with a thin line to the cube where it
//    was clipped) and before it (small dots), the centre pixel's colour c and its image c′ with the
//    arc between them, and the axis u through the cube.
//
// Test hook (for the e2e tests; read-only): window.__colorRotation, set while the view is mounted:
//   source()  → { width, height, data }: the image shown, RGBA bytes, row 0 at the top;
//   cpu()     → { width, height, data, clipped }: the CPU path's result for the current parameters
//               (rotateVectors over every pixel, clipped and rounded);
//   layout()  → { before, after }: the quads' edges { left, right, top, bottom } in world units of the
//               'image' pane (z = 0); texel (i, j) is centred at left + (i + ½)·(right − left)/width,
//               top − (j + ½)·(top − bottom)/height.
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DataTexture,
  DoubleSide,
  InstancedMesh,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Matrix3,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  NoColorSpace,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  ShaderMaterial,
  SphereGeometry,
  SRGBColorSpace,
  UnsignedByteType,
} from 'three';
import { degToRad, type Vec3 } from '../../math/index.ts';
import { currentPalette, type Palette } from '../../stage/palette.ts';
import { AngleArc, Arrow, marker, RotationAxis, setLabelAnchor, textLabel, type Track } from '../../stage/primitives/index.ts';
import { flatCamera, standardScene } from '../../stage/scene.ts';
import type { DemoView, Pane } from '../../stage/view.ts';
import type { LocalState, ViewTools } from '../contract.ts';
import {
  centreColour,
  clip01,
  colourTurn,
  generatedImage,
  isClipped,
  placeholder,
  rotateImageCpu,
  sampleColours,
  turnColours,
  type RgbaImage,
} from './images.ts';
import { FILE_KEY, type ColorRotationOutputs, type ColorRotationParams } from './index.ts';
import type { PickedImage } from './panel.ts';

export interface QuadRect {
  left: number;
  right: number;
  top: number;
  bottom: number;
}

export interface ColorRotationHook {
  source(): { width: number; height: number; data: number[] };
  cpu(): { width: number; height: number; data: number[]; clipped: number };
  layout(): { before: QuadRect; after: QuadRect };
}

declare global {
  interface Window {
    __colorRotation?: ColorRotationHook;
  }
}

const VERTEX = /* glsl */ `
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

// No colorspace_fragment chunk: the result is written as it is computed, numbers in [0, 1].
const FRAGMENT = /* glsl */ `
uniform sampler2D uImage;
uniform mat3 uMatrix;
uniform bool uTurn;
uniform bool uBgr;
uniform bool uMarkClipped;
varying vec2 vUv;
const float EPS = 0.5 / 255.0;
void main() {
  // Row 0 of the image is its top row.
  vec3 c = texture2D(uImage, vec2(vUv.x, 1.0 - vUv.y)).rgb;
  vec3 o = c;
  bool clipped = false;
  if (uTurn) {
    vec3 v = uBgr ? c.bgr : c;
    vec3 w = uMatrix * v;
    o = uBgr ? w.bgr : w;
    clipped = any(lessThan(o, vec3(-EPS))) || any(greaterThan(o, vec3(1.0 + EPS)));
    o = clamp(o, 0.0, 1.0);
  }
  if (uMarkClipped && clipped) {
    float s = mod(gl_FragCoord.x + gl_FragCoord.y, 7.0);
    if (s < 1.5) o = vec3(0.0);
    else if (s < 3.0) o = vec3(1.0);
  }
  gl_FragColor = vec4(o, 1.0);
}
`;

/** The image pane's layout: two boxes, side by side, in world units (the camera shows ±0.8 vertically, and ±1.6
 * across in its 2 : 1 pane; style.css), with room above each for its caption. */
const BOX = { width: 1.45, height: 1.1, centreY: -0.12, centreX: 0.8 };
const IMAGE_HALF_HEIGHT = 0.8;
const MAX_SAMPLES = 144;

function fit(img: RgbaImage, centreX: number): QuadRect {
  const aspect = img.width / img.height;
  let w = BOX.width;
  let hgt = w / aspect;
  if (hgt > BOX.height) {
    hgt = BOX.height;
    w = hgt * aspect;
  }
  return { left: centreX - w / 2, right: centreX + w / 2, top: BOX.centreY + hgt / 2, bottom: BOX.centreY - hgt / 2 };
}

/** A colour given as numbers of the image (sRGB-encoded) for a built-in material, which converts back on output. */
function imageColour(c: Vec3, out = new Color()): Color {
  return out.setRGB(c[0], c[1], c[2], SRGBColorSpace);
}

/** The material that draws the image on a quad: as it is, or (`turn`) with every texel's colour turned. */
function imageMaterial(track: Track, turn: boolean): ShaderMaterial {
  return track(
    new ShaderMaterial({
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      uniforms: {
        uImage: { value: null },
        uMatrix: { value: new Matrix3() },
        uTurn: { value: turn },
        uBgr: { value: false },
        uMarkClipped: { value: false },
      },
      side: DoubleSide,
    }),
  );
}

interface ImagePane {
  readonly pane: Pane;
  /** Shows this image (its texture) in both quads, each fitted into its box. */
  show(img: RgbaImage, texture: DataTexture): void;
  /** The turn the "after" quad applies. */
  turn(p: ColorRotationParams, o: ColorRotationOutputs): void;
  layout(): { before: QuadRect; after: QuadRect };
}

/** The image pane: the picture before and after the turn, each a textured quad in a frame, with a caption. */
function imagePane(track: Track, palette: Palette): ImagePane {
  const halo = palette.background;
  const scene = new Scene();
  const camera = flatCamera(2 * IMAGE_HALF_HEIGHT, IMAGE_HALF_HEIGHT);
  const beforeMaterial = imageMaterial(track, false);
  const afterMaterial = imageMaterial(track, true);
  const quadGeometry = track(new PlaneGeometry(1, 1));
  const beforeQuad = new Mesh(quadGeometry, beforeMaterial);
  const afterQuad = new Mesh(quadGeometry, afterMaterial);
  const frameGeometry = track(new BufferGeometry());
  frameGeometry.setAttribute('position', new BufferAttribute(new Float32Array([-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0]), 3));
  const frameMaterial = track(new LineBasicMaterial({ color: new Color(palette.neutral) }));
  const beforeFrame = new LineLoop(frameGeometry, frameMaterial);
  const afterFrame = new LineLoop(frameGeometry, frameMaterial);
  const beforeLabel = textLabel(track, 'before', palette.text, 0.17, halo);
  const afterLabel = textLabel(track, 'after the turn', palette.text, 0.17, halo);
  scene.add(beforeQuad, afterQuad, beforeFrame, afterFrame, beforeLabel, afterLabel);
  let beforeRect: QuadRect = { left: 0, right: 0, top: 0, bottom: 0 };
  let afterRect: QuadRect = beforeRect;

  function place(quad: Mesh, frame: LineLoop, r: QuadRect): void {
    for (const o of [quad, frame]) {
      o.position.set((r.left + r.right) / 2, (r.top + r.bottom) / 2, 0);
      o.scale.set(r.right - r.left, r.top - r.bottom, 1);
    }
    frame.position.z = 0.01;
  }

  return {
    pane: { name: 'image', label: 'The image before and after the turn', scene, camera },
    show(img, texture) {
      beforeMaterial.uniforms.uImage!.value = texture;
      afterMaterial.uniforms.uImage!.value = texture;
      beforeRect = fit(img, -BOX.centreX);
      afterRect = fit(img, BOX.centreX);
      place(beforeQuad, beforeFrame, beforeRect);
      place(afterQuad, afterFrame, afterRect);
      beforeLabel.position.set(-BOX.centreX, beforeRect.top + 0.14, 0.02);
      afterLabel.position.set(BOX.centreX, afterRect.top + 0.14, 0.02);
      setLabelAnchor(beforeLabel, -BOX.centreX, beforeRect.top, 0.02);
      setLabelAnchor(afterLabel, BOX.centreX, afterRect.top, 0.02);
    },
    turn(p, o) {
      const m = o.matrix;
      (afterMaterial.uniforms.uMatrix!.value as Matrix3).set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
      afterMaterial.uniforms.uBgr!.value = p.order === 'bgr';
      afterMaterial.uniforms.uMarkClipped!.value = p.clip;
    },
    layout: () => ({ before: { ...beforeRect }, after: { ...afterRect } }),
  };
}

/** The RGB cube's twelve edges, black at the origin. */
function cubeEdges(track: Track, colour: string): LineSegments {
  const edges: number[] = [];
  for (const [a, b] of [
    [[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 0, 1]],
    [[1, 1, 1], [0, 1, 1]], [[1, 1, 1], [1, 0, 1]], [[1, 1, 1], [1, 1, 0]],
    [[1, 0, 0], [1, 1, 0]], [[1, 0, 0], [1, 0, 1]], [[0, 1, 0], [1, 1, 0]],
    [[0, 1, 0], [0, 1, 1]], [[0, 0, 1], [1, 0, 1]], [[0, 0, 1], [0, 1, 1]],
  ] as const)
    edges.push(...a, ...b);
  const geometry = track(new BufferGeometry());
  geometry.setAttribute('position', new BufferAttribute(new Float32Array(edges), 3));
  return new LineSegments(geometry, track(new LineBasicMaterial({ color: new Color(colour) })));
}

/** The cube's corners, each a dot of its own colour, the named ones with their names. */
function cubeCorners(track: Track, scene: Scene, palette: Palette): void {
  const corners: [Vec3, string | null][] = [
    [[0, 0, 0], 'black'], [[1, 1, 1], 'white'], [[1, 0, 0], null], [[0, 1, 0], null], [[0, 0, 1], null],
    [[1, 1, 0], 'yellow'], [[0, 1, 1], 'cyan'], [[1, 0, 1], 'magenta'],
  ];
  for (const [c, name] of corners) {
    const m = marker(track, palette.neutral, 0.03);
    (m.material as MeshBasicMaterial).color = imageColour(c);
    m.position.set(c[0], c[1], c[2]);
    scene.add(m);
    if (name) {
      const label = textLabel(track, name, palette.text, 0.11, palette.background);
      label.position.set(c[0] + (c[0] - 0.5) * 0.2, c[1] + (c[1] - 0.5) * 0.2, c[2] + (c[2] - 0.5) * 0.2);
      setLabelAnchor(label, ...c);
      scene.add(label);
    }
  }
}

/** Sample colours as dots in the cube: after the turn (big, in their clipped colour, with a thin line to the cube
 * where they were clipped) and before it (small). */
function colourDots(track: Track, scene: Scene, palette: Palette): (turned: Float64Array, samples: readonly Vec3[]) => void {
  const dotGeometry = track(new SphereGeometry(1, 14, 10));
  // Tracked too: disposing an InstancedMesh frees its instance buffers.
  const after = track(new InstancedMesh(dotGeometry, track(new MeshBasicMaterial()), MAX_SAMPLES));
  const before = track(new InstancedMesh(dotGeometry, track(new MeshBasicMaterial({ transparent: true, opacity: 0.55 })), MAX_SAMPLES));
  const clipPositions = new Float32Array(MAX_SAMPLES * 6);
  const clipGeometry = track(new BufferGeometry());
  clipGeometry.setAttribute('position', new BufferAttribute(clipPositions, 3));
  const clipLines = new LineSegments(clipGeometry, track(new LineBasicMaterial({ color: new Color(palette.neutral), transparent: true, opacity: 0.7 })));
  scene.add(before, after, clipLines);
  const tmpMatrix = new Matrix4();
  const tmpColour = new Color();

  return (turned, samples) => {
    const n = samples.length;
    let clippedCount = 0;
    for (let i = 0; i < n; i++) {
      const s = samples[i]!;
      const w: Vec3 = [turned[i * 3]!, turned[i * 3 + 1]!, turned[i * 3 + 2]!];
      const shownColour = clip01(w);
      after.setMatrixAt(i, tmpMatrix.makeScale(0.032, 0.032, 0.032).setPosition(w[0], w[1], w[2]));
      after.setColorAt(i, imageColour(shownColour, tmpColour));
      before.setMatrixAt(i, tmpMatrix.makeScale(0.016, 0.016, 0.016).setPosition(s[0], s[1], s[2]));
      before.setColorAt(i, imageColour(s, tmpColour));
      if (isClipped(w)) {
        clipPositions.set([...w, ...shownColour], clippedCount * 6);
        clippedCount++;
      }
    }
    after.count = n;
    before.count = n;
    for (const m of [after, before]) {
      m.instanceMatrix.needsUpdate = true;
      if (m.instanceColor) m.instanceColor.needsUpdate = true;
      m.computeBoundingSphere();
    }
    clipGeometry.setDrawRange(0, clippedCount * 2);
    (clipGeometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    clipGeometry.computeBoundingSphere();
  };
}

/** How far the axis u runs from black: out of the cube by 0.45 (1.45 along an edge, 1.85 at most, along the grey
 * diagonal and near it), so that its head stands clear of the cube but stays in the pane. */
function axisReach(u: Vec3): number {
  // Where the ray from black along u leaves the cube [0, 1]³ (at once if u points out of it).
  let leaves = Infinity;
  for (const c of u) leaves = Math.min(leaves, c > 1e-9 ? 1 / c : c < -1e-9 ? 0 : Infinity);
  return Math.min(1.85, Math.max(1.45, leaves + 0.45));
}

interface CubePane {
  readonly pane: Pane;
  update(p: ColorRotationParams, o: ColorRotationOutputs, img: RgbaImage, samples: readonly Vec3[]): void;
}

/** The cube pane: the RGB colour cube with the image's colours, the centre pixel's colour c, its image c′ and the
 * arc between them, and the axis u through the cube. */
function cubePane(track: Track): CubePane {
  const target: Vec3 = [0.45, 0.45, 0.4];
  const view = standardScene(track, {
    eye: [target[0] + 2.9, target[1] - 3.3, target[2] + 2.1],
    target,
    fov: 32,
    axes: { letters: ['r', 'g', 'b'], length: 1.3 },
  });
  const { palette, halo, scene } = view;
  scene.add(cubeEdges(track, palette.neutral));
  cubeCorners(track, scene, palette);
  const axis = new RotationAxis(track, palette.axis, { radius: 0.01, headLength: 0.1, headRadius: 0.035, labelHalo: halo, tailOpacity: 0.45 });
  const input = new Arrow(track, palette.input, { radius: 0.014, headLength: 0.09, headRadius: 0.035, label: 'c', labelHalo: halo });
  const output = new Arrow(track, palette.output, { radius: 0.014, headLength: 0.09, headRadius: 0.035, label: 'c′', labelHalo: halo });
  const arc = new AngleArc(track, palette.output);
  scene.add(axis, arc, input, output);
  const showDots = colourDots(track, scene, palette);

  return {
    pane: view.pane('The RGB colour cube with the image’s colours', { name: 'cube' }),
    update(p, o, img, samples) {
      const u = o.unitAxis;
      axis.set(u, axisReach(u), 0.6);
      const turn = colourTurn(p.axis, p.angle, p.order, p.direction);
      showDots(turnColours(turn, Float64Array.from(samples.flat())), samples);
      const c = centreColour(img);
      const c2 = turnColours(turn, Float64Array.from(c));
      input.set([0, 0, 0], c);
      output.set([0, 0, 0], [c2[0]!, c2[1]!, c2[2]!]);
      arc.set(u, c, degToRad(o.effectiveAngle));
    },
  };
}

/** The image the parameters ask for, and its texture (made once an image; a newly picked file's replaces the last
 * file's, which is freed). */
function imageSource(track: Track, local: LocalState): { image(p: ColorRotationParams): RgbaImage; texture(img: RgbaImage): DataTexture } {
  const textures = new Map<RgbaImage, DataTexture>();
  const generatedPlaceholder = placeholder();
  let fileImage: RgbaImage | null = null;
  return {
    image(p) {
      if (p.image !== 'file') return generatedImage(p.image);
      const picked = local.get<PickedImage>(FILE_KEY);
      const img = picked?.image ?? generatedPlaceholder;
      if (picked && fileImage !== img) {
        // A new file replaces the last one: free the old texture.
        if (fileImage) {
          textures.get(fileImage)?.dispose();
          textures.delete(fileImage);
        }
        fileImage = img;
      }
      return img;
    },
    texture(img) {
      let t = textures.get(img);
      if (!t) {
        t = track(new DataTexture(new Uint8Array(img.data.buffer, img.data.byteOffset, img.data.byteLength), img.width, img.height, RGBAFormat, UnsignedByteType));
        t.colorSpace = NoColorSpace;
        t.magFilter = NearestFilter;
        t.minFilter = NearestFilter;
        t.generateMipmaps = false;
        t.needsUpdate = true;
        textures.set(img, t);
      }
      return t;
    },
  };
}

export function createView({ track, local }: ViewTools): DemoView<ColorRotationParams, ColorRotationOutputs> {
  const images = imagePane(track, currentPalette());
  const cube = cubePane(track);
  const source = imageSource(track, local);
  let shown: RgbaImage | null = null;
  let samples: Vec3[] = [];
  let lastParams: ColorRotationParams | null = null;

  window.__colorRotation = {
    source: () => ({ width: shown?.width ?? 0, height: shown?.height ?? 0, data: shown ? Array.from(shown.data) : [] }),
    cpu: () => {
      if (!shown || !lastParams) return { width: 0, height: 0, data: [], clipped: 0 };
      const p = lastParams;
      const r = rotateImageCpu(shown, colourTurn(p.axis, p.angle, p.order, p.direction));
      return { width: shown.width, height: shown.height, data: Array.from(r.data), clipped: r.clipped };
    },
    layout: () => images.layout(),
  };

  return {
    panes: [images.pane, cube.pane],
    update(p, o) {
      lastParams = p;
      const img = source.image(p);
      if (img !== shown) {
        shown = img;
        images.show(img, source.texture(img));
        samples = sampleColours(img, MAX_SAMPLES);
      }
      images.turn(p, o);
      cube.update(p, o, img, samples);
    },
    dispose() {
      if (window.__colorRotation) delete window.__colorRotation;
    },
  };
}
