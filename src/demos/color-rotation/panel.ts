// The file picker of color-rotation: the reader's own image, decoded in the browser (never sent
// anywhere) and handed to the view through the mount's LocalState, not through the URL.
import { h, uid } from '../../dom/dom.ts';
import type { DemoPanel, PanelTools } from '../contract.ts';
import type { RgbaImage } from './images.ts';
import { FILE_KEY, type ColorRotationOutputs, type ColorRotationParams } from './index.ts';
import './style.css';

/** Larger pictures are scaled down to this many pixels on their longer side (the CPU path and the cube's samples read them). */
export const MAX_SIDE = 480;

export interface PickedImage {
  readonly name: string;
  readonly image: RgbaImage;
  readonly originalWidth: number;
  readonly originalHeight: number;
}

/**
 * Decodes an image file to RGBA bytes exactly as stored: no colour-profile conversion and no
 * premultiplication; transparent parts are laid on white.
 */
export async function decodeImageFile(file: Blob, name: string): Promise<PickedImage> {
  const bitmap = await createImageBitmap(file, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  try {
    const scale = Math.min(1, MAX_SIDE / Math.max(bitmap.width, bitmap.height));
    const width = Math.max(1, Math.round(bitmap.width * scale));
    const height = Math.max(1, Math.round(bitmap.height * scale));
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const ctx = canvas.getContext('2d', { willReadFrequently: true });
    if (!ctx) throw new Error('no 2D canvas');
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, width, height);
    ctx.imageSmoothingQuality = 'high';
    ctx.drawImage(bitmap, 0, 0, width, height);
    const data = ctx.getImageData(0, 0, width, height).data;
    return { name, image: { width, height, data }, originalWidth: bitmap.width, originalHeight: bitmap.height };
  } finally {
    bitmap.close();
  }
}

export function createPanel(tools: PanelTools<ColorRotationParams>): DemoPanel<ColorRotationParams, ColorRotationOutputs> {
  const id = uid('color-rotation-file');
  const input = h('input', { type: 'file', id, accept: 'image/*', class: 'cr-file-input', 'aria-describedby': `${id}-note ${id}-status` });
  const status = h('p', { class: 'control-note cr-file-status', id: `${id}-status`, role: 'status' });
  const element = h(
    'div',
    { class: 'control cr-file' },
    h('label', { for: id, class: 'control-label' }, 'Your own image file'),
    input,
    h('p', { class: 'control-note', id: `${id}-note` }, 'It is read here, in your browser: never uploaded, and not part of the link.'),
    status,
  );
  let last: ColorRotationParams | null = null;
  let problem: string | null = null;

  function showStatus(): void {
    const picked = tools.local.get<PickedImage>(FILE_KEY);
    if (problem) status.textContent = problem;
    else if (picked) {
      const { width, height } = picked.image;
      const scaled = width !== picked.originalWidth ? `, scaled down from ${picked.originalWidth} × ${picked.originalHeight}` : '';
      const hint = last && last.image !== 'file' ? ' Choose “Your own file” under Image to show it again.' : '';
      status.textContent = `Showing “${picked.name}” (${width} × ${height} pixels${scaled}).${hint}`;
    } else
      status.textContent =
        last?.image === 'file' ? 'No file picked yet: a grey checkerboard stands in for it.' : 'No file picked.';
  }

  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (!file) return;
    status.textContent = `Reading “${file.name}”…`;
    decodeImageFile(file, file.name).then(
      (picked) => {
        problem = null;
        tools.local.set(FILE_KEY, picked);
        tools.set({ image: 'file' });
        showStatus();
      },
      () => {
        problem = `“${file.name}” could not be read as an image; the last picture stays.`;
        showStatus();
      },
    );
  });

  return {
    element,
    update(p) {
      last = p;
      showStatus();
    },
  };
}
