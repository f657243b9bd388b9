// color-rotation on the built site, read from real screenshots: the paper's preset turns the centre
// pixel from blue to red (and BGR order with M gives black), the grey-axis 120° turn maps red to
// green, and the GPU image (the fragment shader) agrees with the CPU path (rotateVectors) within
// 1/255 on every pixel of a small image picked as a file. The quads' layout comes from the demo's
// test hook window.__colorRotation (see src/demos/color-rotation/view.ts).
import type { Page } from '@playwright/test';
import { deflateSync } from 'node:zlib';
import { Matrix3, Matrix4, Vector3 } from 'three';
import { expect, projectInTest, settle, type Shot, shotOf, test, waitForPane } from './fixtures/index.ts';

const KEY = 'color-rotation/image';
type Rect = { left: number; right: number; top: number; bottom: number };
type V3 = [number, number, number];

/** A screenshot of the image pane only, read in page coordinates. */
async function shot(page: Page): Promise<Shot> {
  return shotOf(page, (await page.locator('[data-pane="image"]').first().boundingBox())!);
}
function rgbAt(s: Shot, x: number, y: number): V3 {
  const i = ((Math.floor(y) - s.oy) * s.img.width + (Math.floor(x) - s.ox)) * 4;
  return [s.img.data[i]!, s.img.data[i + 1]!, s.img.data[i + 2]!];
}

/** Screen positions of the texel centres of a quad (texel (i, j): column i, row j from the top). */
async function texelCentres(page: Page, rect: Rect, width: number, height: number): Promise<{ x: number; y: number }[]> {
  const out: { x: number; y: number }[] = [];
  // Two projections fix the affine map of the orthographic pane.
  const a = await projectInTest(page, KEY, new Vector3(rect.left, rect.top, 0));
  const b = await projectInTest(page, KEY, new Vector3(rect.right, rect.bottom, 0));
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++) out.push({ x: a.x + ((i + 0.5) / width) * (b.x - a.x), y: a.y + ((j + 0.5) / height) * (b.y - a.y) });
  return out;
}

async function layout(page: Page): Promise<{ before: Rect; after: Rect }> {
  return page.evaluate(() => window.__colorRotation!.layout());
}
async function source(page: Page): Promise<{ width: number; height: number; data: number[] }> {
  return page.evaluate(() => window.__colorRotation!.source());
}

/** The colour drawn at the centre of the "after" (or "before") quad. */
async function centrePixel(page: Page, which: 'before' | 'after'): Promise<V3> {
  const r = (await layout(page))[which];
  const at = await projectInTest(page, KEY, new Vector3((r.left + r.right) / 2, (r.top + r.bottom) / 2, 0));
  return rgbAt(await shot(page), at.x, at.y);
}

function near(a: readonly number[], b: readonly number[], tol: number): boolean {
  return a.every((x, i) => Math.abs(x - b[i]!) <= tol);
}

/** A minimal PNG encoder (8-bit RGB, no filter), for the test's own image file. */
function encodePng(width: number, height: number, rgb: Uint8Array): Buffer {
  const table = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (buf: Buffer): number => {
    let c = 0xffffffff;
    for (const byte of buf) c = table[(c ^ byte) & 255]! ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type: string, body: Buffer): Buffer => {
    const len = Buffer.alloc(4);
    len.writeUInt32BE(body.length);
    const tb = Buffer.concat([Buffer.from(type, 'ascii'), body]);
    const c = Buffer.alloc(4);
    c.writeUInt32BE(crc(tb));
    return Buffer.concat([len, tb, c]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, 2, 0, 0, 0], 8);
  const raw = Buffer.alloc(height * (width * 3 + 1));
  for (let y = 0; y < height; y++) raw.set(rgb.subarray(y * width * 3, (y + 1) * width * 3), y * (width * 3 + 1) + 1);
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr), chunk('IDAT', deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}

test.describe('color-rotation', () => {
  test("article: the paper's preset turns the centre pixel from blue to red; BGR with M gives black", async ({ page }) => {
    await page.goto('index.html#demo-color-rotation');
    const figure = page.locator('#demo-color-rotation');
    await figure.scrollIntoViewIfNeeded();
    await waitForPane(page, KEY);
    expect(await centrePixel(page, 'after'), 'before the turn').toEqual([0, 0, 255]);

    await figure.getByRole('button', { name: "The paper's experiment" }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toHaveText('Flat blue (0, 0, 1), turned 90° about green (RGB order, Q v Q*), becomes (1, 0, 0), red.');
    const red = await centrePixel(page, 'after');
    expect(near(red, [255, 0, 0], 1), `after the paper's turn: ${red.join(', ')}`).toBe(true);
    expect(await centrePixel(page, 'before')).toEqual([0, 0, 255]);

    // The paper's own code: BGR order and the transposed matrix, red again.
    await figure.getByRole('button', { name: "The paper's code" }).click();
    await settle(page);
    expect(near(await centrePixel(page, 'after'), [255, 0, 0], 1)).toBe(true);

    // BGR order with M: −red, clipped to black, and marked with stripes (this preset turns marking on).
    await figure.getByRole('button', { name: 'BGR order with M' }).click();
    await settle(page);
    await expect(figure.locator('.demo-summary')).toContainText('outside the cube, which clips to black');
    const r = (await layout(page)).after;
    const c = await projectInTest(page, KEY, new Vector3((r.left + r.right) / 2, (r.top + r.bottom) / 2, 0));
    const s = await shot(page);
    let black = 0;
    let white = 0;
    for (let dy = -6; dy <= 6; dy++)
      for (let dx = -6; dx <= 6; dx++) {
        const p = rgbAt(s, c.x + dx, c.y + dy);
        if (near(p, [0, 0, 0], 2)) black++;
        else if (near(p, [255, 255, 255], 2)) white++;
      }
    expect(black + white, 'every pixel black or a white stripe').toBe(169);
    expect(white, 'stripes').toBeGreaterThan(10);
    expect(black).toBeGreaterThan(100);
  });

  test('the grey-axis 120° turn maps red to green (and green to blue) on screen', async ({ page }) => {
    await page.goto('embed.html?demo=color-rotation&image=wheel&axis=1,1,1&angle=120');
    await waitForPane(page, KEY);
    const src = await source(page);
    const { before, after } = await layout(page);
    const beforeCentres = await texelCentres(page, before, src.width, src.height);
    const afterCentres = await texelCentres(page, after, src.width, src.height);
    const s = await shot(page);
    const texel = (k: number): V3 => [src.data[k * 4]!, src.data[k * 4 + 1]!, src.data[k * 4 + 2]!];
    let reds = 0;
    let greens = 0;
    for (let k = 0; k < src.width * src.height; k++) {
      if (near(texel(k), [255, 0, 0], 4)) {
        reds++;
        expect(near(rgbAt(s, beforeCentres[k]!.x, beforeCentres[k]!.y), texel(k), 1), `before, red texel ${k}`).toBe(true);
        const out = rgbAt(s, afterCentres[k]!.x, afterCentres[k]!.y);
        expect(near(out, [0, 255, 0], 5), `red texel ${k} after the turn: ${out.join(', ')}`).toBe(true);
      } else if (near(texel(k), [0, 255, 0], 4)) {
        greens++;
        const out = rgbAt(s, afterCentres[k]!.x, afterCentres[k]!.y);
        expect(near(out, [0, 0, 255], 5), `green texel ${k} after the turn: ${out.join(', ')}`).toBe(true);
      }
    }
    expect(reds).toBeGreaterThan(10);
    expect(greens).toBeGreaterThan(10);
    await expect(page.locator('.demo-summary')).toContainText('red becomes (0, 1, 0), green');
  });

  test('GPU and CPU agree within 1/255 on every pixel of a small picked file', async ({ page }) => {
    // BGR order and the transposed matrix about a tilted axis: every part of the pipeline matters.
    const axis: V3 = [1, -2, 0.5];
    const angle = 137;
    await page.goto(`embed.html?demo=color-rotation&axis=${axis.join(',')}&angle=${angle}&order=bgr&direction=cw`);
    await waitForPane(page, KEY);

    const W = 16;
    const H = 12;
    const rgb = new Uint8Array(W * H * 3);
    let seed = 12345;
    const rand = (): number => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) >>> 8) & 255;
    for (let i = 0; i < rgb.length; i++) rgb[i] = rand();
    rgb.set([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 128, 128, 128], 0);
    await page.getByLabel('Your own image file').setInputFiles({ name: 'test-colours.png', mimeType: 'image/png', buffer: encodePng(W, H, rgb) });
    await expect(page.locator('.cr-file-status')).toContainText('Showing “test-colours.png” (16 × 12 pixels)');
    await expect(page.getByRole('radio', { name: 'Your own file' })).toBeChecked();
    await settle(page);

    // The file is read as stored: no colour conversion on the way in.
    const src = await source(page);
    expect([src.width, src.height]).toEqual([W, H]);
    for (let k = 0; k < W * H; k++) expect([src.data[k * 4], src.data[k * 4 + 1], src.data[k * 4 + 2]]).toEqual([...rgb.subarray(k * 3, k * 3 + 3)]);

    // The CPU path (the page's rotateVectors) against three.js here: BGR with Mᵀ is a turn by +angle read in RGB
    // (the mirror and the transpose each flip the sense).
    const cpu = await page.evaluate(() => window.__colorRotation!.cpu());
    const m = new Matrix3().setFromMatrix4(new Matrix4().makeRotationAxis(new Vector3(...axis).normalize(), (angle * Math.PI) / 180));
    let outside = 0;
    for (let k = 0; k < W * H; k++) {
      const v = new Vector3(rgb[k * 3]! / 255, rgb[k * 3 + 1]! / 255, rgb[k * 3 + 2]! / 255).applyMatrix3(m).toArray();
      if (v.some((x) => x < -0.5 / 255 || x > 1 + 0.5 / 255)) outside++;
      const want = v.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255));
      expect(near(cpu.data.slice(k * 4, k * 4 + 3), want, 1), `CPU texel ${k}`).toBe(true);
    }
    expect(cpu.clipped).toBe(outside);
    expect(outside, 'some colours leave the cube').toBeGreaterThan(20);

    // The GPU: every texel of both quads, read from the screenshot.
    const { before, after } = await layout(page);
    const s = await shot(page);
    const beforeAt = await texelCentres(page, before, W, H);
    const afterAt = await texelCentres(page, after, W, H);
    let worst = 0;
    for (let k = 0; k < W * H; k++) {
      const shown = rgbAt(s, beforeAt[k]!.x, beforeAt[k]!.y);
      expect(shown, `before, texel ${k}`).toEqual([...rgb.subarray(k * 3, k * 3 + 3)]);
      const gpu = rgbAt(s, afterAt[k]!.x, afterAt[k]!.y);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(gpu[c]! - cpu.data[k * 4 + c]!));
    }
    expect(worst, 'largest GPU − CPU difference, in steps of 1/255').toBeLessThanOrEqual(1);
  });
});
