// A text label: the text drawn once on a canvas (italic serif, with a halo in the background's colour so that it
// reads over lines and surfaces), shown as a sprite that faces the camera and is drawn over everything. Its size
// and place on screen are kept readable before each draw by label-layout.ts, and apart from the pane's other labels
// by label-placement.ts.
import { CanvasTexture, Sprite, SpriteMaterial, SRGBColorSpace } from 'three';
import { LABEL_FONT_PX, LABEL_PAD_PX, registerLabel } from './label-layout.ts';
import { placeLabel } from './label-placement.ts';
import type { Track } from './track.ts';

/** A text label that always faces the camera; `height` is its height in world units (at least MIN_LABEL_CSS_PX on
 * screen). */
export function textLabel(track: Track, text: string, color: string, height = 0.18, halo = 'rgba(255,255,255,0.85)'): Sprite {
  const canvas = document.createElement('canvas');
  // A canvas kept in the CPU's memory (willReadFrequently): the texture is uploaded from there. A canvas the
  // browser draws on the GPU must be read back for an upload it cannot do on the GPU (into an sRGB texture, with
  // three.js's flip), which Chrome logs as "GPU stall due to ReadPixels", once a label, as demos mount.
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  const fontPx = LABEL_FONT_PX;
  const font = `italic 600 ${fontPx}px "Times New Roman", "STIX Two Text", Georgia, serif`;
  let width = fontPx;
  if (ctx) {
    ctx.font = font;
    width = Math.ceil(ctx.measureText(text).width) + LABEL_PAD_PX;
  }
  canvas.width = Math.max(width, 32);
  canvas.height = fontPx + LABEL_PAD_PX;
  if (ctx) {
    ctx.font = font;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.lineJoin = 'round';
    ctx.lineWidth = 12;
    ctx.strokeStyle = halo;
    ctx.strokeText(text, canvas.width / 2, canvas.height / 2);
    ctx.fillStyle = color;
    ctx.fillText(text, canvas.width / 2, canvas.height / 2);
  }
  const texture = track(new CanvasTexture(canvas));
  texture.colorSpace = SRGBColorSpace;
  const material = track(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  const sprite = new Sprite(material);
  sprite.name = text;
  sprite.renderOrder = 10;
  const baseX = (height * canvas.width) / canvas.height;
  sprite.scale.set(baseX, height, 1);
  registerLabel(sprite, baseX, height);
  // Never culled: a label whose own place is out of view may be brought into it (label-layout.ts).
  sprite.frustumCulled = false;
  sprite.onBeforeRender = (renderer, _scene, camera) => placeLabel(sprite, renderer, camera, baseX, height);
  return sprite;
}
